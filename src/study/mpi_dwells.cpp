// The sine dwells over MPI ranks; see include/arisim/study/mpi_dwells.hpp.
#include "arisim/study/mpi_dwells.hpp"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <optional>
#include <thread>

#include "arisim/analysis/parallel.hpp"
#include "arisim/error.hpp"

#ifdef ARISIM_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#include <mpi.h>

#include "mpi_poll.hpp"
#endif

namespace arisim::study {

#ifdef ARISIM_MPI
namespace {

constexpr int kTagResult = 11, kTagWork = 12;

// A point on the wire: every field as a double (periods is an int, exact).
constexpr int kPointDoubles = 9;
static_assert(sizeof(linear::SineDwellPoint) == 9 * sizeof(double),
              "pack() and unpack() must carry every field of SineDwellPoint");
void pack(const linear::SineDwellPoint& p, double* d) {
  const double v[kPointDoubles] = {p.frequency_hz, p.amplitude, p.h.real(),   p.h.imag(),
                                   p.settle_s,     p.fit_s,     double(p.periods), p.residual_rel, p.dc};
  std::memcpy(d, v, sizeof v);
}
linear::SineDwellPoint unpack(const double* d) {
  linear::SineDwellPoint p;
  p.frequency_hz = d[0], p.amplitude = d[1], p.h = {d[2], d[3]};
  p.settle_s = d[4], p.fit_s = d[5], p.periods = static_cast<int>(d[6]), p.residual_rel = d[7], p.dc = d[8];
  return p;
}

// worker -> rank 0: [index (-1: ready), failed (0/1), point doubles] then the error text (if failed)
std::vector<char> message(int64_t index, const linear::SineDwellPoint* p, const std::string& error) {
  std::vector<char> b(2 * sizeof(int64_t) + kPointDoubles * sizeof(double) + error.size());
  const int64_t head[2] = {index, p ? 0 : 1};
  std::memcpy(b.data(), head, sizeof head);
  if (p) pack(*p, reinterpret_cast<double*>(b.data() + sizeof head));
  if (!error.empty()) std::memcpy(b.data() + sizeof head + kPointDoubles * sizeof(double), error.data(), error.size());
  return b;
}

// What rank 0 collects: the points and the lowest failed index's error.
struct Collected {
  explicit Collected(size_t n) : points(n) {}
  std::mutex mu;
  std::vector<linear::SineDwellPoint> points;
  size_t failed = SIZE_MAX;
  std::string error;
  void put(size_t i, const linear::SineDwellPoint& p) {
    const std::lock_guard<std::mutex> lock(mu);
    points[i] = p;
  }
  void fail(size_t i, const std::string& e) {
    const std::lock_guard<std::mutex> lock(mu);
    if (i < failed) failed = i, error = e;
  }
};

void run_master(size_t n, int jobs, int size, const std::function<linear::SineDwellPoint(size_t)>& dwell,
                Collected& c) {
  std::vector<size_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  analysis::TaskQueue q(std::move(ids));
  std::thread local;
  if (jobs > 0)
    local = std::thread([&]() {
      analysis::run_in_threads(jobs, q, [&](size_t i) {
        try {
          c.put(i, dwell(i));
        } catch (const std::exception& e) {
          q.stop();
          c.fail(i, e.what());
        } catch (...) {
          q.stop();
          c.fail(i, "sine dwell failed");
        }
      });
    });
  int active = size - 1;
  while (active > 0) {
    int source = 0;
    const std::vector<char> b = mpi_receive_polling(kTagResult, &source);
    int64_t head[2];
    std::memcpy(head, b.data(), sizeof head);
    if (head[0] >= 0) {
      const size_t off = sizeof head + kPointDoubles * sizeof(double);
      if (head[1] == 0) {
        c.put(static_cast<size_t>(head[0]), unpack(reinterpret_cast<const double*>(b.data() + sizeof head)));
      } else {
        q.stop();
        c.fail(static_cast<size_t>(head[0]), std::string(b.data() + off, b.data() + b.size()));
      }
    }
    const std::optional<size_t> next = q.next();
    const int64_t id = next ? static_cast<int64_t>(*next) : -1;
    MPI_Send(&id, 1, MPI_INT64_T, source, kTagWork, MPI_COMM_WORLD);
    if (id < 0) --active;
  }
  if (local.joinable()) local.join();
}

void run_worker(const std::function<linear::SineDwellPoint(size_t)>& dwell) {
  std::vector<char> msg = message(-1, nullptr, "");
  for (;;) {
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
    int64_t id = -1;
    MPI_Recv(&id, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (id < 0) return;
    try {
      const linear::SineDwellPoint p = dwell(static_cast<size_t>(id));
      msg = message(id, &p, "");
    } catch (const std::exception& e) {
      msg = message(id, nullptr, e.what());
    } catch (...) {
      msg = message(id, nullptr, "sine dwell failed");
    }
  }
}

}  // namespace

MpiDwells::MpiDwells(int jobs) : jobs_(jobs) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiDwells::~MpiDwells() { MPI_Finalize(); }

linear::DwellMap MpiDwells::map() const {
  const int jobs = size_ > 1 ? jobs_ : std::max(1, jobs_), rank = rank_, size = size_;
  return [jobs, rank, size](size_t n, const std::function<linear::SineDwellPoint(size_t)>& dwell) {
    Collected c(n);
    if (rank == 0) run_master(n, jobs, size, dwell, c);
    else run_worker(dwell);
    // rank 0 -> every rank: the error (length, text), else the points
    int64_t elen = c.failed == SIZE_MAX ? -1 : static_cast<int64_t>(c.error.size());
    MPI_Bcast(&elen, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
    if (elen >= 0) {
      c.error.resize(static_cast<size_t>(elen));
      if (elen > 0) MPI_Bcast(c.error.data(), static_cast<int>(elen), MPI_CHAR, 0, MPI_COMM_WORLD);
      throw RunError(c.error);
    }
    std::vector<double> flat(n * kPointDoubles);
    if (rank == 0)
      for (size_t i = 0; i < n; ++i) pack(c.points[i], flat.data() + i * kPointDoubles);
    if (n > 0) MPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::vector<linear::SineDwellPoint> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = unpack(flat.data() + i * kPointDoubles);
    return out;
  };
}
#else
MpiDwells::MpiDwells(int jobs) : jobs_(jobs) { throw RunError("this arisim was built without MPI"); }
MpiDwells::~MpiDwells() = default;
linear::DwellMap MpiDwells::map() const { return {}; }
#endif

}  // namespace arisim::study
