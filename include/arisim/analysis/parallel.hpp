// Independent runs spread over threads: a queue of case indices that each
// worker empties one index at a time (dynamic load balancing: runs differ in
// length).  Used by the term study (`arisim terms`) and the sweep
// (`arisim sweep`, which also feeds the same queue to MPI ranks).
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

namespace arisim::analysis {

class TaskQueue {
 public:
  explicit TaskQueue(std::vector<size_t> indices);
  // The next index, in the order given; nullopt when none is left or after stop().
  std::optional<size_t> next();
  // No more indices are handed out (those already taken still finish).
  void stop();

 private:
  std::mutex mu_;
  std::vector<size_t> indices_;
  size_t next_ = 0;
  bool stopped_ = false;
};

// Runs task(i) for the queue's indices on max(1, jobs) threads until the queue
// is empty; returns when every thread has finished.  `task` must not throw
// (each caller records its own failures per index).
void run_in_threads(int jobs, TaskQueue& queue, const std::function<void(size_t)>& task);

}  // namespace arisim::analysis
