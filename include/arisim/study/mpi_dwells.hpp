// The sine dwells of `arisim rme` and `arisim freqresp --method sine` over MPI
// ranks (when launched by mpirun; study::launched_by_mpi()): every rank runs
// the command, and at its dwell list (linear::SineOptions::map_dwells,
// analysis::RmeOptions::map_dwells) rank 0 hands the dwell indices out one at a
// time (dynamic load balancing, as the sweep's cases) to the other ranks and to
// `jobs` threads of its own, collects the results and sends them to every rank,
// so that every rank ends with the same numbers, bit for bit those of a serial
// run.  Only rank 0 prints and writes.  A failed dwell (or Ctrl-C) stops the
// handing out; then every rank throws the lowest failed index's error.
#pragma once

#include "arisim/linear/linearize_full.hpp"

namespace arisim::study {

class MpiDwells {
 public:
  // MPI_Init_thread (funneled: only this thread calls MPI); jobs >= 0 threads of rank 0 also run dwells.
  explicit MpiDwells(int jobs);
  ~MpiDwells();  // MPI_Finalize
  MpiDwells(const MpiDwells&) = delete;
  MpiDwells& operator=(const MpiDwells&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // The dwell map; every rank must call it with the same n (each runs the same command).
  linear::DwellMap map() const;

 private:
  int jobs_ = 1, rank_ = 0, size_ = 1;
};

}  // namespace arisim::study
