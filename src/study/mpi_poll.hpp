// Rank 0's side of the studies' work distribution over MPI (arisim sweep and
// the parallel sine dwells): wait for the next message with a tag from any
// rank by polling, so that rank 0's own worker threads keep running, and
// receive it whole.  Only with MPI (ARISIM_MPI), after <mpi.h>.
#pragma once

#include <chrono>
#include <thread>
#include <vector>

namespace arisim::study {

// The next message with `tag` from any rank; *source receives its rank.
inline std::vector<char> mpi_receive_polling(int tag, int* source) {
  for (;;) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    std::vector<char> b(static_cast<size_t>(count));
    MPI_Recv(b.data(), count, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    *source = st.MPI_SOURCE;
    return b;
  }
}

}  // namespace arisim::study
