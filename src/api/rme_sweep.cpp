// api::rme (`arisim rme`, analysis/rme.hpp) and api::sweep (`arisim sweep`,
// study/sweep.hpp): the options of the commands, the same library calls.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "arisim/analysis/parallel.hpp"
#include "arisim/analysis/rme.hpp"
#include "arisim/linear/scenario_options.hpp"
#include "arisim/study/sweep.hpp"
#include "arisim/units/units.hpp"
#include "internal.hpp"

namespace arisim::api {
namespace {

double si(const std::string& text, const units::Dimension& dim, const std::string& key) {
  try {
    return units::to_si(text, dim);
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, key, e.what());
  }
}

}  // namespace

Rme rme(const Scenario& scenario, const RmeOptions& a) {
  return guarded([&] {
    arisim::Scenario sc = scenario.impl().sc;
    analysis::RmeOptions o;
    o.rack_index = linear::rack_index_named(sc, a.rack);
    o.full = a.full;
    o.amplitude_full = a.amplitude_full;
    if (!(a.settle_s >= 0.0) || !(std::isnan(a.fit_s) || a.fit_s > 0.0))
      throw InputError("", 0, "--settle/--fit", "need settle >= 0, fit > 0");
    o.settle_min = a.settle_s;
    o.steady = a.steady;
    if (a.fit_s > 0.0) (o.steady ? o.steady_fit_min : o.fit_min) = a.fit_s;
    o.amplitude.station_accel = si(a.amplitude, units::kAcceleration, "--amplitude");
    if (!(o.amplitude.station_accel > 0.0)) throw InputError("", 0, "--amplitude", "must be > 0");
    o.axes.clear();
    for (char c : a.axes) {
      const auto k = std::string("xyz").find(c);
      if (k == std::string::npos || std::find(o.axes.begin(), o.axes.end(), int(k)) != o.axes.end())
        throw InputError("", 0, "--axes", "expected distinct letters x, y, z, got '" + a.axes + "'");
      o.axes.push_back(static_cast<int>(k));
    }
    if (o.axes.empty()) throw InputError("", 0, "--axes", "empty");
    for (int b : a.bands) {
      if (b < 15 || b > 29) throw InputError("", 0, "--bands", "band numbers are 15..29, got " + std::to_string(b));
      o.bands.push_back(b - 15);
    }
    if (!a.small_motion_factor.empty() || !a.transition.empty()) {
      if (a.small_motion_factor.empty() || a.transition.empty())
        throw InputError("", 0, "--small-motion-factor/--transition", "give both");
      AmplitudeDependenceSpec ad;
      ad.small_motion_factor = si(a.small_motion_factor, units::kDimensionless, "--small-motion-factor");
      ad.transition = si(a.transition, units::kLength, "--transition");
      if (!a.rotation_transition.empty())
        ad.rotation_transition = si(a.rotation_transition, units::kAngle, "--rotation-transition");
      if (!(ad.small_motion_factor >= 1.0)) throw InputError("", 0, "--small-motion-factor", "must be >= 1");
      if (!(ad.transition > 0.0)) throw InputError("", 0, "--transition", "must be > 0");
      for (auto& u : sc.umbilicals)
        if (u.rack == sc.racks[o.rack_index].name) u.amplitude_dependence = ad;
    }
    o.progress = a.progress;
    o.jobs = a.jobs > 0 ? a.jobs : analysis::default_jobs();
    const StopBridge bridge(a.stop);
    const analysis::RmeResult r = analysis::rme_compare(sc, o);
    Rme out;
    out.center_hz = vec(r.center_hz);
    for (int b : r.bands) out.bands.push_back(b + 15);
    out.has_amplitude = r.has_amplitude;
    out.notes = r.notes;
    out.json = analysis::rme_json(r, sc.source_file);
    for (const auto& x : r.axes) {
      RmeAxis ax;
      ax.axis = x.axis;
      ax.flight_db = vec(x.flight_db);
      ax.thesis_db = vec(x.thesis_db);
      ax.full_db = vec(x.full_db);
      ax.amplitude_thesis_db = vec(x.amplitude_thesis_db);
      ax.amplitude_small_db = vec(x.amplitude_small_db);
      ax.amplitude_full_db = vec(x.amplitude_full_db);
      ax.rms_thesis = x.rms_thesis;
      ax.rms_full = x.rms_full;
      ax.rms_amplitude_thesis = x.rms_amplitude_thesis;
      ax.rms_amplitude_full = x.rms_amplitude_full;
      out.axes.push_back(std::move(ax));
    }
    return out;
  });
}

SweepTable sweep(const std::string& sweep_file, const SweepOptions& a) {
  return guarded([&] {
    study::SweepOptions opt;
    opt.output = a.output.empty() ? std::filesystem::path(sweep_file).stem().string() + ".h5" : a.output;
    opt.max_cases = a.max_cases;
    opt.quiet = a.quiet;
    opt.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const study::SweepSpec sp = study::load_sweep(sweep_file);
    study::SweepReport rep;
    {
      const StopBridge bridge(a.stop);
      rep = study::run_sweep_threads(sp, opt);
    }
    const Result file = read_result_file(opt.output);
    SweepTable t;
    t.file = opt.output;
    for (const auto& kv : file.datasets)
      if (kv.first.rfind("cases/", 0) == 0) t.columns[kv.first.substr(6)] = kv.second;
    auto at = file.attributes.find("cases");
    if (at != file.attributes.end()) t.attributes = at->second;
    t.name = study::read_string_dataset(opt.output, "/cases/name");
    t.overrides = study::read_string_dataset(opt.output, "/cases/overrides");
    t.status = study::read_string_dataset(opt.output, "/cases/status");
    t.total = rep.total;
    t.skipped = rep.skipped;
    t.ran = rep.ran;
    t.failed = rep.failed;
    t.complete = rep.complete;
    t.interrupted = rep.interrupted;
    t.wall_seconds = rep.wall_s;
    return t;
  });
}

}  // namespace arisim::api
