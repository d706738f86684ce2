#include "arisim/analysis/parallel.hpp"

#include <algorithm>
#include <exception>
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

void for_each_index(int jobs, size_t n, const std::function<void(size_t)>& task) {
  if (jobs <= 1 || n <= 1) {
    for (size_t i = 0; i < n; ++i) task(i);
    return;
  }
  std::vector<size_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  TaskQueue q(std::move(ids));
  std::mutex mu;
  size_t failed = n;  // lowest failed index
  std::exception_ptr error;
  run_in_threads(static_cast<int>(std::min<size_t>(static_cast<size_t>(jobs), n)), q, [&](size_t i) {
    try {
      task(i);
    } catch (...) {
      q.stop();
      const std::lock_guard<std::mutex> lock(mu);
      if (i < failed) failed = i, error = std::current_exception();
    }
  });
  if (error) std::rethrow_exception(error);
}

linear::DwellMap dwell_map(int jobs) {
  return [jobs](size_t n, const std::function<linear::SineDwellPoint(size_t)>& dwell) {
    return parallel_map<linear::SineDwellPoint>(jobs, n, dwell);
  };
}

int default_jobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace arisim::analysis
