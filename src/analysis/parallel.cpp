#include "arisim/analysis/parallel.hpp"

#include <algorithm>
#include <thread>

namespace arisim::analysis {

TaskQueue::TaskQueue(std::vector<size_t> indices) : indices_(std::move(indices)) {}

std::optional<size_t> TaskQueue::next() {
  std::lock_guard<std::mutex> lock(mu_);
  if (stopped_ || next_ >= indices_.size()) return std::nullopt;
  return indices_[next_++];
}

void TaskQueue::stop() {
  std::lock_guard<std::mutex> lock(mu_);
  stopped_ = true;
}

void run_in_threads(int jobs, TaskQueue& queue, const std::function<void(size_t)>& task) {
  auto worker = [&]() {
    while (const std::optional<size_t> i = queue.next()) task(*i);
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace arisim::analysis
