// Independent runs spread over threads: a queue of case indices that each
// worker empties one index at a time (dynamic load balancing: runs differ in
// length).  Used by the term study (`arisim terms`), the sweep (`arisim
// sweep`, which also feeds the same queue to MPI ranks) and the sine dwells
// (`arisim freqresp --method sine`, `arisim rme`).
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "arisim/linear/linearize_full.hpp"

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

// task(i) for i = 0 .. n-1 on max(1, jobs) threads (at most n), handed out in
// index order.  A task that throws stops the handing out (tasks already running
// finish); then the exception of the lowest failed index is rethrown: the one a
// loop over i would have thrown, since every lower index was handed out first.
// A stop signal (g_stop_signal: Ctrl-C) makes the running dwells throw, so it
// ends the lot the same way.  jobs <= 1: the plain loop on the calling thread.
void for_each_index(int jobs, size_t n, const std::function<void(size_t)>& task);

// results[i] = task(i), computed by for_each_index.
template <class T>
std::vector<T> parallel_map(int jobs, size_t n, const std::function<T(size_t)>& task) {
  std::vector<T> out(n);
  for_each_index(jobs, n, [&](size_t i) { out[i] = task(i); });
  return out;
}

// The sine dwells of linear::SineOptions::map_dwells on `jobs` threads.
linear::DwellMap dwell_map(int jobs);

// The default --jobs of the dwell commands: the machine's cores (at least 1).
int default_jobs();

}  // namespace arisim::analysis
