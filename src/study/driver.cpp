// Scheduling a sweep's cases: threads on one machine, or MPI ranks with rank 0
// handing out case ids one at a time (dynamic load balancing) and writing the
// table.  The same TaskQueue feeds both (analysis/parallel.hpp).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include "arisim/analysis/parallel.hpp"
#include "arisim/error.hpp"
#include "arisim/io/output_lock.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/study/sweep.hpp"

#ifdef ARISIM_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#include <mpi.h>

#include "mpi_poll.hpp"
#endif

namespace arisim::study {
namespace {

namespace fs = std::filesystem;

// Where the case run files go: kept beside the table (FILE stem + "_cases/")
// with outputs.time_histories, else a scratch folder removed at the end.
struct WorkDir {
  std::string path;
  bool scratch = true;
  WorkDir(const SweepSpec& sp, const std::string& table, int rank) {
    if (sp.outputs.time_histories) {
      const fs::path t(table);
      path = (t.parent_path() / (t.stem().string() + "_cases")).string();
      scratch = false;
    } else {
      path = (fs::temp_directory_path() /
              ("arisim_sweep_" + std::to_string(::getpid()) + "_" + std::to_string(rank)))
                 .string();
    }
    fs::create_directories(path);
  }
  ~WorkDir() {
    std::error_code ec;
    if (scratch) fs::remove_all(path, ec);
  }
};

// The table on rank 0 / in the threaded run: every finished case goes in and
// the file is rewritten at once.
class Sink {
 public:
  Sink(const SweepSpec& sp, const SweepOptions& opt, Table t) : sp_(sp), opt_(opt), t_(std::move(t)) {
    for (size_t i = 0; i < t_.status.size(); ++i) rep_.skipped += t_.done(i) ? 1 : 0;
    rep_.total = static_cast<long>(t_.status.size());
    write_table(opt_.output, sp_, t_);
  }
  // false when the case was interrupted (not recorded)
  bool put(const CaseResult& r) {
    std::lock_guard<std::mutex> lock(mu_);
    if (r.status == "interrupted") {
      rep_.interrupted = true;
      return false;
    }
    if (!write_error_.empty()) return false;
    t_.put(r);
    try {
      write_table(opt_.output, sp_, t_);
    } catch (const std::exception& e) {  // on a worker thread: handed to the caller by check()
      write_error_ = e.what();
      return false;
    }
    ++rep_.ran;
    if (r.status != "ok") ++rep_.failed;
    if (!opt_.quiet)
      std::fprintf(stderr, "[%ld/%ld] %s: %s (%.2f s)\n", rep_.skipped + rep_.ran, rep_.total,
                   sp_.cases[r.id].name.c_str(), r.status.c_str(), r.wall_s);
    return true;
  }
  std::vector<size_t> pending(long max_cases) const {
    std::vector<size_t> p;
    for (size_t i = 0; i < t_.status.size(); ++i)
      if (!t_.done(i) && (max_cases < 0 || static_cast<long>(p.size()) < max_cases)) p.push_back(i);
    return p;
  }
  // Throws the table write failure of a worker thread, if any (RunError).
  void check() const {
    if (!write_error_.empty()) throw RunError(write_error_);
  }
  SweepReport report() const {
    SweepReport r = rep_;
    r.complete = true;
    for (size_t i = 0; i < t_.status.size(); ++i) r.complete = r.complete && t_.done(i);
    if (g_stop_signal.load() && !r.complete) r.interrupted = true;  // a signal after the last case changes nothing
    return r;
  }

 private:
  std::mutex mu_;
  const SweepSpec& sp_;
  const SweepOptions& opt_;
  Table t_;
  SweepReport rep_;
  std::string write_error_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs the queue's cases on local threads into the sink; an interrupted case
// stops the queue.
void run_local(const SweepSpec& sp, int jobs, analysis::TaskQueue& q, Sink& sink, const std::string& dir) {
  analysis::run_in_threads(jobs, q, [&](size_t i) {
    if (g_stop_signal.load()) {
      q.stop();
      return;
    }
    if (!sink.put(run_case(sp, i, dir))) q.stop();
  });
}

}  // namespace

SweepReport run_sweep_threads(const SweepSpec& sp, const SweepOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const OutputLock lock(opt.output);  // one sweep per table (io/output_lock.hpp)
  Sink sink(sp, opt, read_table(opt.output, sp));
  WorkDir dir(sp, opt.output, 0);
  analysis::TaskQueue q(sink.pending(opt.max_cases));
  run_local(sp, opt.jobs, q, sink, dir.path);
  sink.check();
  SweepReport r = sink.report();
  r.wall_s = seconds_since(t0);
  return r;
}

bool built_with_mpi() {
#ifdef ARISIM_MPI
  return true;
#else
  return false;
#endif
}

bool launched_by_mpi() {
#ifdef ARISIM_MPI
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
#endif
  return false;
}

#ifdef ARISIM_MPI
namespace {

constexpr int kTagResult = 1, kTagWork = 2;

// A result on the wire: id, wall, n, values[n], status bytes.
std::vector<char> pack(const CaseResult& r) {
  const int64_t id = r.id, n = static_cast<int64_t>(r.values.size());
  std::vector<char> b(sizeof id + sizeof r.wall_s + sizeof n + n * sizeof(double) + r.status.size());
  char* p = b.data();
  std::memcpy(p, &id, sizeof id), p += sizeof id;
  std::memcpy(p, &r.wall_s, sizeof r.wall_s), p += sizeof r.wall_s;
  std::memcpy(p, &n, sizeof n), p += sizeof n;
  if (n) std::memcpy(p, r.values.data(), n * sizeof(double)), p += n * sizeof(double);
  if (!r.status.empty()) std::memcpy(p, r.status.data(), r.status.size());
  return b;
}

CaseResult unpack(const std::vector<char>& b) {
  CaseResult r;
  int64_t id = -1, n = 0;
  const char* p = b.data();
  std::memcpy(&id, p, sizeof id), p += sizeof id;
  std::memcpy(&r.wall_s, p, sizeof r.wall_s), p += sizeof r.wall_s;
  std::memcpy(&n, p, sizeof n), p += sizeof n;
  r.id = id;
  r.values.resize(static_cast<size_t>(n));
  if (n) std::memcpy(r.values.data(), p, n * sizeof(double)), p += n * sizeof(double);
  r.status.assign(p, b.data() + b.size());
  return r;
}

void worker(const SweepSpec& sp, int rank, const std::string& table) {
  WorkDir dir(sp, table, rank);
  CaseResult r;  // id -1: "ready"
  for (;;) {
    const std::vector<char> msg = pack(r);
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
    int64_t id = -1;
    MPI_Recv(&id, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (id < 0) return;
    r = run_case(sp, static_cast<size_t>(id), dir.path);
  }
}

void master(const SweepSpec& sp, const SweepOptions& opt, Sink& sink, int size) {
  WorkDir dir(sp, opt.output, 0);
  analysis::TaskQueue q(sink.pending(opt.max_cases));
  std::thread local;
  if (opt.jobs > 0) local = std::thread([&]() { run_local(sp, opt.jobs, q, sink, dir.path); });
  int active = size - 1;
  while (active > 0) {
    int source = 0;
    const CaseResult r = unpack(mpi_receive_polling(kTagResult, &source));
    if (r.id >= 0 && !sink.put(r)) q.stop();
    if (g_stop_signal.load()) q.stop();
    const std::optional<size_t> next = q.next();
    const int64_t id = next ? static_cast<int64_t>(*next) : -1;
    MPI_Send(&id, 1, MPI_INT64_T, source, kTagWork, MPI_COMM_WORLD);
    if (id < 0) --active;
  }
  if (local.joinable()) local.join();
}

}  // namespace

int run_sweep_mpi(const std::string& sweep_file, const SweepOptions& opt,
                  const std::function<void(const SweepReport&)>& on_done) {
  const auto t0 = std::chrono::steady_clock::now();
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  install_stop_signal_handlers();
  // every rank reads the sweep (the cases are drawn up front, the same on all)
  SweepSpec sp;
  std::string err;
  try {
    sp = load_sweep(sweep_file);
  } catch (const std::exception& e) {
    err = e.what();
  }
  int bad = err.empty() ? 0 : 1, any_bad = 0;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any_bad) {
    if (rank == 0) std::fprintf(stderr, "arisim: error: %s\n", err.empty() ? "the sweep file failed to load on another rank" : err.c_str());
    MPI_Finalize();
    return 2;
  }
  int status = 0;
  if (rank == 0) {
    std::unique_ptr<Sink> sink;
    std::unique_ptr<OutputLock> lock;
    try {
      lock = std::make_unique<OutputLock>(opt.output);
      sink = std::make_unique<Sink>(sp, opt, read_table(opt.output, sp));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "arisim: error: %s\n", e.what());
      status = 2;
    }
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (status == 0) {
      master(sp, opt, *sink, size);
      try {
        sink->check();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "arisim: run failed: %s\n", e.what());
        MPI_Finalize();
        return 2;
      }
      SweepReport r = sink->report();
      r.ranks = size;
      r.wall_s = seconds_since(t0);
      if (on_done) on_done(r);
      status = r.interrupted ? 2 : 0;
    }
  } else {
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (status == 0) worker(sp, rank, opt.output);
  }
  MPI_Finalize();
  return status;
}
#else
int run_sweep_mpi(const std::string&, const SweepOptions&, const std::function<void(const SweepReport&)>&) {
  throw RunError("this arisim was built without MPI");
}
#endif

}  // namespace arisim::study
