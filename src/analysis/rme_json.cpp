// rme_json: the JSON `arisim rme --json` prints (and the façade's api::rme hands on).
#include <functional>
#include <limits>

#include "arisim/analysis/rme.hpp"
#include "arisim/json/json.hpp"

namespace arisim::analysis {
namespace {

double at(const std::vector<double>& v, size_t i) {
  return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}

// {"x": v_x, "y": v_y, "z": v_z} of one band (NaN, e.g. a band without a run: null)
json::Json per_axis(const RmeResult& r, size_t i, const std::function<double(const RmeAxisResult&, size_t)>& get) {
  json::Json o = json::Json::object();
  for (const auto& a : r.axes) o[a.axis] = get(a, i);
  return o;
}

}  // namespace

std::string rme_json(const RmeResult& r, const std::string& scenario) {
  using Ax = RmeAxisResult;
  json::Json bands = json::Json::array();
  for (size_t i = 0; i < r.center_hz.size(); ++i) {
    json::Json b;
    b["center_hz"] = r.center_hz[i];
    b["band"] = r.bands[i] + 15;
    b["flight_db"] = per_axis(r, i, [](const Ax& a, size_t k) { return a.flight_db[k]; });
    b["thesis_db"] = per_axis(r, i, [](const Ax& a, size_t k) { return a.thesis_db[k]; });
    b["full_db"] = per_axis(r, i, [](const Ax& a, size_t k) { return a.full_db[k]; });
    if (r.has_amplitude) {
      b["amplitude_thesis_db"] = per_axis(r, i, [](const Ax& a, size_t k) { return at(a.amplitude_thesis_db, k); });
      b["amplitude_small_db"] = per_axis(r, i, [](const Ax& a, size_t k) { return at(a.amplitude_small_db, k); });
      b["amplitude_full_db"] = per_axis(r, i, [](const Ax& a, size_t k) { return at(a.amplitude_full_db, k); });
    }
    json::Json d;
    d["thesis"] = per_axis(r, i, [](const Ax& a, size_t k) { return a.thesis_db[k] - a.flight_db[k]; });
    d["full"] = per_axis(r, i, [](const Ax& a, size_t k) { return a.full_db[k] - a.flight_db[k]; });
    if (r.has_amplitude) {
      d["amplitude_thesis"] =
          per_axis(r, i, [](const Ax& a, size_t k) { return at(a.amplitude_thesis_db, k) - a.flight_db[k]; });
      d["amplitude_full"] =
          per_axis(r, i, [](const Ax& a, size_t k) { return at(a.amplitude_full_db, k) - a.flight_db[k]; });
    }
    b["diff"] = std::move(d);
    bands.push_back(std::move(b));
  }
  json::Json rms;
  rms["thesis"] = per_axis(r, 0, [](const Ax& a, size_t) { return a.rms_thesis; });
  rms["full"] = per_axis(r, 0, [](const Ax& a, size_t) { return a.rms_full; });
  if (r.has_amplitude) {
    rms["amplitude_thesis"] = per_axis(r, 0, [](const Ax& a, size_t) { return a.rms_amplitude_thesis; });
    rms["amplitude_full"] = per_axis(r, 0, [](const Ax& a, size_t) { return a.rms_amplitude_full; });
  }
  json::Json o;
  o["scenario"] = scenario;
  o["units"] = kRmeUnits;
  o["bands"] = std::move(bands);
  o["rms"] = std::move(rms);
  o["notes"] = r.notes;
  return json::pretty(o);
}

}  // namespace arisim::analysis
