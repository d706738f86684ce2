// The compiled part of the Python package (arisim._arisim): the embedding
// façade include/arisim/arisim.hpp bound with pybind11.  Results come back as
// plain Python objects (dicts, lists, numpy arrays); python/arisim/__init__.py
// builds the public API (Scenario, Result, run, ...) on them.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <arisim/arisim.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <thread>

namespace py = pybind11;
namespace api = arisim::api;

namespace {

PyObject* g_input_error = nullptr;  // arisim.InputError (ValueError)
PyObject* g_run_error = nullptr;    // arisim.RunError (RuntimeError)

// Raises api::Error as arisim.InputError / arisim.RunError with its fields.
void raise_error(const api::Error& e) {
  PyObject* cls = e.kind() == api::Error::Kind::Input ? g_input_error : g_run_error;
  py::object inst = py::reinterpret_borrow<py::object>(cls)(py::str(e.what()));
  inst.attr("file") = e.file();
  inst.attr("line") = e.line();
  inst.attr("key") = e.key();
  inst.attr("reason") = e.reason();
  PyErr_SetObject(cls, inst.ptr());
}

// A matrix as a C-ordered numpy array shaped as the HDF5 dataset (rank 1: (n,)).
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
py::array to_numpy(const Eigen::MatrixXd& m, int rank = 2) {
  const py::ssize_t r = m.rows(), c = m.cols();
  py::array_t<double> a = rank == 2 ? py::array_t<double>({r, c}) : py::array_t<double>({r * c});
  Eigen::Map<RowMajor>(a.mutable_data(), r, c) = m;
  if (rank == 0 && r * c == 1) return a.attr("reshape")(py::tuple());
  return a;
}
py::array vec(const Eigen::VectorXd& v) { return to_numpy(v, 1); }
py::array cvec(const Eigen::VectorXcd& v) {
  py::array_t<std::complex<double>> a(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
  return a;
}
[[maybe_unused]] py::array ivec(const std::vector<int>& v) {
  py::array_t<long> a(static_cast<py::ssize_t>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
  return a;
}

py::dict attrs_dict(const api::Attributes& at) {
  py::dict d;
  for (const auto& [k, v] : at.number) d[py::str(k)] = v;
  for (const auto& [k, v] : at.text) d[py::str(k)] = v;
  return d;
}

// Result -> {"file", "complete", "status", "model", ..., "datasets": {name: (array, units, frame, description)},
//            "attributes": {object: {name: value}}}
py::dict result_dict(const api::Result& r) {
  py::dict d;
  d["file"] = r.file;
  d["complete"] = r.complete;
  d["status"] = r.status;
  d["model"] = r.model;
  d["program_version"] = r.program_version;
  d["git_commit"] = r.git_commit;
  d["scenario_json"] = r.scenario_json;
  d["wall_seconds"] = r.wall_seconds;
  py::dict ds;
  for (const auto& [name, s] : r.datasets) ds[py::str(name)] = py::make_tuple(to_numpy(s.data, s.rank), s.units, s.frame, s.description);
  d["datasets"] = ds;
  py::dict at;
  for (const auto& [obj, a] : r.attributes) at[py::str(obj)] = attrs_dict(a);
  d["attributes"] = at;
  return d;
}

// Python callbacks run under the GIL; a Python exception (KeyboardInterrupt
// from Ctrl-C or raised by the callback) stops the run and is kept for the caller.
struct PyStop {
  std::atomic<bool> flag{false};
  std::optional<py::error_already_set> error;  // touched only with the GIL held
};

// Runs f() (a study whose runs check a stop flag) on a thread of its own while
// this thread, with the GIL released, waits in 50 ms slices and between them
// lets Python handle its pending signals: Ctrl-C (KeyboardInterrupt) sets the
// flag, the study stops at its next step, and the KeyboardInterrupt is kept in
// `stop.error` for the caller.  Exceptions of f() are rethrown here.
template <class F>
auto interruptible(PyStop& stop, F&& f) -> decltype(f()) {
  using R = decltype(f());
  std::packaged_task<R()> task(std::forward<F>(f));
  std::future<R> result = task.get_future();
  std::thread worker(std::move(task));
  for (;;) {
    bool ready;
    {
      py::gil_scoped_release nogil;
      ready = result.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready;
    }
    if (ready) break;
    if (!stop.flag.load() && PyErr_CheckSignals() != 0) {
      stop.error.emplace();  // fetches the KeyboardInterrupt
      stop.flag = true;
    }
  }
  worker.join();
  try {
    return result.get();  // rethrows f()'s exception
  } catch (...) {
    if (stop.error) {  // stopped by Ctrl-C: the KeyboardInterrupt, not the study's "interrupted" error
      stop.error->restore();
      throw py::error_already_set();
    }
    throw;
  }
}

api::LinearOptions linear_options(const std::string& model, const std::string& rack, bool scenario_terms, bool open_loop,
                                  bool closed_loop, std::optional<Eigen::Vector3d> at) {
  api::LinearOptions o;
  if (model == "thesis") o.model = api::LinearModel::Thesis;
  else if (model == "full" || model == "linearized") o.model = api::LinearModel::Full;
  else throw api::Error(api::Error::Kind::Input, "", 0, "--model", "expected thesis or full, got '" + model + "'",
                        "--model: expected thesis or full, got '" + model + "'");
  o.rack = rack;
  o.scenario_terms = scenario_terms;
  o.open_loop = open_loop;
  o.closed_loop = closed_loop;
  o.force_point = at;
  return o;
}

py::dict run(const api::Scenario& sc, const std::string& model, std::optional<double> duration,
             const std::string& integrator, const std::string& linear_stepping, bool allow_unstable,
             const std::string& output, py::object progress, py::object notice) {
  api::RunOptions o;
  if (model == "full") o.model = api::Model::Full;
  else if (model == "thesis") o.model = api::Model::Thesis;
  else if (model == "linearized") o.model = api::Model::Linearized;
  else throw api::Error(api::Error::Kind::Input, "", 0, "--model", "expected full, thesis or linearized, got '" + model + "'",
                        "--model: expected full, thesis or linearized, got '" + model + "'");
  if (linear_stepping == "foh") o.linear_stepping = api::LinearStepping::Foh;
  else if (linear_stepping == "zoh") o.linear_stepping = api::LinearStepping::Zoh;
  else if (linear_stepping == "dopri5") o.linear_stepping = api::LinearStepping::Dopri5;
  else throw api::Error(api::Error::Kind::Input, "", 0, "--linear-stepping", "expected foh, zoh or dopri5",
                        "--linear-stepping: expected foh, zoh or dopri5, got '" + linear_stepping + "'");
  o.duration = duration;
  o.integrator = integrator;
  o.allow_unstable = allow_unstable;
  o.output = output;
  o.keep_partial = true;  // a stop request returns the samples so far (the caller decides what a failure means)
  PyStop stop;
  o.stop = &stop.flag;
  // At most every 50 ms of wall time (and at the first step), with the GIL:
  // Python's pending signals (Ctrl-C) and the user's progress(t, t_end).
  using clock = std::chrono::steady_clock;
  auto last = clock::now() - std::chrono::seconds(1);
  o.progress = [&](double t, double t_end) {
    const auto now = clock::now();
    if (now - last < std::chrono::milliseconds(50) || stop.flag.load()) return;
    last = now;
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!progress.is_none()) progress(t, t_end);
    } catch (py::error_already_set& e) {
      stop.error.emplace(std::move(e));
      stop.flag = true;
    }
  };
  std::vector<std::string> notices;
  o.notice = [&notices](const std::string& s) { notices.push_back(s); };
  api::Result r;
  bool failed = false;
  std::optional<api::Error> err;
  {
    py::gil_scoped_release nogil;
    try {
      r = api::run(sc, o);
    } catch (const api::Error& e) {
      err.emplace(e);
      failed = true;
    }
  }
  if (!notice.is_none())
    for (const auto& s : notices) notice(s);
  if (failed) throw *err;
  py::dict d = result_dict(r);
  d["interrupted"] = stop.error.has_value();
  if (stop.error) {
    if (!stop.error->matches(PyExc_KeyboardInterrupt)) {  // the callback's own error: raise it
      stop.error->restore();
      throw py::error_already_set();
    }
    // KeyboardInterrupt (Ctrl-C): the run stopped cleanly; the result says so
    // (complete false, "interrupted" true) and arisim.run warns
    stop.error.reset();
  }
  return d;
}

}  // namespace

PYBIND11_MODULE(_arisim, m) {
  m.doc() = "arisim's compiled core (include/arisim/arisim.hpp bound with pybind11); use the package arisim";
  // pybind11's numpy API table is a function-local static that imports numpy
  // on first use: set it up now, at import (one thread, GIL held), not
  // first in two threads whose runs end together (that deadlocks on the guard).
  (void)py::array_t<double>(1);
  g_input_error = PyErr_NewExceptionWithDoc(
      "arisim.InputError",
      "Bad input (a scenario value, a key, an option, a file): attributes file ('' for a value given to set), "
      "line (1-based, 0 when unknown), key (the dotted key path, 'racks[0].mass') and reason; str() is "
      "'FILE:LINE: KEY: REASON' as the command line prints it.",
      PyExc_ValueError, nullptr);
  g_run_error = PyErr_NewExceptionWithDoc(
      "arisim.RunError", "A failure during a run or study (integrator, non-finite state, I/O); attribute reason.",
      PyExc_RuntimeError, nullptr);
  m.attr("InputError") = py::handle(g_input_error);
  m.attr("RunError") = py::handle(g_run_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const api::Error& e) {
      raise_error(e);
    }
  });

  // loading and setting re-read and validate the whole scenario: without the
  // GIL, so that threads preparing cases do not wait on each other
  using nogil = py::call_guard<py::gil_scoped_release>;
  py::class_<api::Scenario>(m, "Scenario")
      .def_static("load", &api::Scenario::load, py::arg("path"), nogil())
      .def_static("from_yaml", &api::Scenario::from_yaml, py::arg("text"), py::arg("name_for_messages") = "", nogil())
      .def("set", [](api::Scenario& s, const std::string& k, const std::string& v) { s.set(k, v); }, nogil())
      .def("resolved_json", &api::Scenario::resolved_json, nogil())
      .def("summary", &api::Scenario::summary)
      .def("name", &api::Scenario::name)
      .def("duration", &api::Scenario::duration)
      .def("source_file", &api::Scenario::source_file)
      .def("overrides", &api::Scenario::overrides)
      .def("rack_names", &api::Scenario::rack_names)
      .def("copy", [](const api::Scenario& s) { return api::Scenario(s); }, nogil());

  m.def("run", &run, py::arg("scenario"), py::arg("model"), py::arg("duration"), py::arg("integrator"),
        py::arg("linear_stepping"), py::arg("allow_unstable"), py::arg("output"), py::arg("progress"),
        py::arg("notice"));

  m.def("open", [](const std::string& path) {
    api::Result r;
    {
      py::gil_scoped_release nogil;
      r = api::open(path);
    }
    return result_dict(r);
  });

  // The studies return {"json": the text the command's --json prints (the same
  // library builder), ...}: only what that JSON lacks is added here by name
  // (python/arisim/__init__.py turns the JSON into Python objects and arrays).
  m.def(
      "modes",
      [](const api::Scenario& sc, const std::string& model, const std::string& rack, bool scenario_terms, bool open_loop,
         std::optional<Eigen::Vector3d> at) {
        api::Modes r;
        {
          py::gil_scoped_release nogil;
          r = api::modes(sc, linear_options(model, rack, scenario_terms, open_loop, false, at));
        }
        py::dict d;
        d["json"] = r.json;
        d["notes"] = r.notes;
        return d;
      });

  m.def("freqresp", [](const api::Scenario& sc, const std::string& input, const std::string& output, double fmin,
                       double fmax, int points, std::vector<double> freqs, bool thesis_units, const std::string& model,
                       const std::string& rack, bool scenario_terms, bool open_loop, bool closed_loop,
                       std::optional<Eigen::Vector3d> at, const std::string& method, const std::string& amplitude,
                       double settle, int periods, bool from_rest, bool steady, int jobs) {
    api::FrequencyOptions fo;
    fo.fmin_hz = fmin;
    fo.fmax_hz = fmax;
    fo.points = points;
    fo.frequencies_hz = std::move(freqs);
    fo.thesis_units = thesis_units;
    fo.method = method;
    fo.amplitude = amplitude;
    fo.settle_s = settle;
    fo.periods = periods;
    fo.from_rest = from_rest;
    fo.steady = steady;
    fo.jobs = jobs;
    PyStop stop;
    fo.stop = &stop.flag;
    const api::LinearOptions lo = linear_options(model, rack, scenario_terms, open_loop, closed_loop, at);
    const api::FrequencyResponse r = interruptible(stop, [&] { return api::freqresp(sc, input, output, fo, lo); });
    py::dict d;
    d["json"] = r.json;
    d["response"] = cvec(r.response);
    d["description"] = r.description;
    d["notes"] = r.notes;
    d["method"] = r.method;
    return d;
  });

  m.def("terms", [](const api::Scenario& sc, std::optional<double> duration, double discard,
                    const std::string& requirement, int jobs) {
    api::TermsOptions o;
    o.duration = duration;
    o.discard_s = discard;
    o.requirement = requirement;
    o.jobs = jobs;
    PyStop stop;
    o.stop = &stop.flag;
    const api::TermTable t = interruptible(stop, [&] { return api::terms(sc, o); });
    py::dict d;
    d["json"] = t.json;
    d["cases"] = t.cases;
    return d;
  });

  // analyze: the command's JSON, and the Welch PSD of each signal (in the
  // file's /analysis group, not in the JSON) and the warnings (the command's stderr)
  auto analysis_dict = [](const api::Analysis& a) {
    py::list psd;
    for (const auto& s : a.signals) {
      py::dict j;
      j["psd_frequency_hz"] = vec(s.psd_frequency_hz);
      j["psd_m2s4_per_hz"] = to_numpy(s.psd_m2s4_per_hz);
      psd.append(j);
    }
    py::dict d;
    d["json"] = a.json;
    d["warnings"] = a.warnings;
    d["signals"] = psd;
    return d;
  };
  auto analyze_options = [](std::vector<std::string> signals, const std::string& requirement, double segment,
                            double overlap, double min_bins, bool write, std::optional<double> from_s,
                            std::optional<double> to_s) {
    api::AnalyzeOptions o;
    o.signals = std::move(signals);
    o.requirement = requirement;
    o.segment_s = segment;
    o.overlap = overlap;
    o.min_bins = min_bins;
    o.write = write;
    o.from_s = from_s;
    o.to_s = to_s;
    return o;
  };
  m.def("analyze_file", [=](const std::string& path, std::vector<std::string> signals, const std::string& requirement,
                            double segment, double overlap, double min_bins, bool write, std::optional<double> from_s,
                            std::optional<double> to_s) {
    const api::AnalyzeOptions o =
        analyze_options(std::move(signals), requirement, segment, overlap, min_bins, write, from_s, to_s);
    api::Analysis a;
    {
      py::gil_scoped_release nogil;
      a = api::analyze(path, o);
    }
    return analysis_dict(a);
  });
  // analyze on arrays held in Python: rebuilds the Result the analysis needs
  // (time, the datasets with their units and frames, complete, status).
  m.def("analyze_arrays", [=](py::dict datasets, bool complete, const std::string& status, const std::string& file,
                              std::vector<std::string> signals, const std::string& requirement, double segment,
                              double overlap, double min_bins, std::optional<double> from_s,
                              std::optional<double> to_s) {
    api::Result r;
    r.file = file;
    r.complete = complete;
    r.status = status;
    for (auto kv : datasets) {
      py::tuple t = kv.second.cast<py::tuple>();
      py::array_t<double, py::array::c_style | py::array::forcecast> a = t[0].cast<py::array>();
      api::Dataset d;
      const py::ssize_t rows = a.ndim() >= 1 ? a.shape(0) : 1, cols = a.ndim() == 2 ? a.shape(1) : 1;
      d.data = Eigen::Map<const RowMajor>(a.data(), rows, cols);
      d.units = t[1].cast<std::string>();
      d.frame = t[2].cast<std::string>();
      d.rank = static_cast<int>(a.ndim());
      r.datasets[kv.first.cast<std::string>()] = std::move(d);
    }
    const api::AnalyzeOptions o =
        analyze_options(std::move(signals), requirement, segment, overlap, min_bins, false, from_s, to_s);
    api::Analysis a;
    {
      py::gil_scoped_release nogil;
      a = api::analyze(r, o);
    }
    return analysis_dict(a);
  });

  m.def("rme", [](const api::Scenario& sc, const std::string& rack, const std::string& amplitude,
                  const std::string& factor, const std::string& transition, const std::string& rotation_transition,
                  std::vector<int> bands, const std::string& axes, double settle, double fit, bool steady,
                  bool full, bool amplitude_full, int jobs) {
    api::RmeOptions o;
    o.rack = rack;
    o.amplitude = amplitude;
    o.small_motion_factor = factor;
    o.transition = transition;
    o.rotation_transition = rotation_transition;
    o.bands = std::move(bands);
    o.axes = axes;
    o.settle_s = settle;
    o.fit_s = fit;
    o.steady = steady;
    o.full = full;
    o.amplitude_full = amplitude_full;
    o.jobs = jobs;
    PyStop stop;
    o.stop = &stop.flag;
    const api::Rme r = interruptible(stop, [&] { return api::rme(sc, o); });
    py::dict d;
    d["json"] = r.json;
    d["has_amplitude"] = r.has_amplitude;
    return d;
  });

  m.def("sweep", [](const std::string& file, const std::string& output, int jobs, long max_cases, bool quiet) {
    api::SweepOptions o;
    o.output = output;
    o.jobs = jobs;
    o.max_cases = max_cases;
    o.quiet = quiet;
    PyStop stop;
    o.stop = &stop.flag;
    // Ctrl-C stops the cases in flight; the table keeps the finished ones and is returned (interrupted)
    const api::SweepTable t = interruptible(stop, [&] { return api::sweep(file, o); });
    py::dict cols, units;
    for (const auto& [name, s] : t.columns) {
      // one row per case: an N x 1 column becomes a 1-D array
      cols[py::str(name)] = s.data.cols() == 1 ? to_numpy(s.data, 1) : to_numpy(s.data, 2);
      units[py::str(name)] = s.units;
    }
    cols["name"] = t.name;
    cols["overrides"] = t.overrides;
    cols["status"] = t.status;
    py::dict d;
    d["file"] = t.file;
    d["columns"] = cols;
    d["units"] = units;
    d["attributes"] = attrs_dict(t.attributes);
    d["total"] = t.total;
    d["skipped"] = t.skipped;
    d["ran"] = t.ran;
    d["failed"] = t.failed;
    d["complete"] = t.complete;
    d["interrupted"] = t.interrupted || stop.error.has_value();
    d["keyboard_interrupt"] = stop.error.has_value();
    stop.error.reset();
    d["wall_seconds"] = t.wall_seconds;
    return d;
  });
}
