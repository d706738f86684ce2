#include "arisim/scenario/check_sampling.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arisim/error.hpp"

namespace arisim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The 1-based line of a key path ("disturbers[0].speed", from position i on)
// below node n, 0 when it is not there (a default).
int line_below(const YAML::Node& n, const std::string& path, size_t i) {
  if (i < path.size() && path[i] == '.') ++i;
  if (i >= path.size()) return n.Mark().line + 1;
  if (path[i] == '[') {
    const size_t close = path.find(']', i);
    const size_t k = std::stoul(path.substr(i + 1, close - i - 1));
    if (!n.IsSequence() || k >= n.size()) return 0;
    return line_below(n[k], path, close + 1);
  }
  const size_t end = std::min(path.find_first_of(".[", i), path.size());
  const std::string key = path.substr(i, end - i);
  if (!n.IsMap()) return 0;
  const YAML::Node c = n[key];
  return c ? line_below(c, path, end) : 0;
}

int line_of(const std::string& text, const std::string& path) {
  try {
    const YAML::Node root = YAML::Load(text);
    return line_below(root, path, 0);
  } catch (const std::exception&) {
    return 0;
  }
}

// Where the value of `key` came from: "" and 0 for a --set value.
void locate(const Scenario& s, const std::string& key, std::string& file, int& line) {
  for (const auto& o : s.overrides)
    if (o.compare(0, key.size() + 1, key + "=") == 0) {
      file.clear();
      line = 0;
      return;
    }
  file = s.source_file;
  line = line_of(s.source_text, key);
}

// The frequency an excitation at f shows up at in samples taken at `rate`.
double alias_of(double f, double rate) { return std::abs(f - rate * std::round(f / rate)); }

}  // namespace

std::vector<Excitation> known_excitations(const Scenario& s) {
  std::vector<Excitation> out;
  for (size_t i = 0; i < s.disturbers.size(); ++i)
    out.push_back({"disturbers[" + std::to_string(i) + "].speed", std::abs(s.disturbers[i].speed) / kTwoPi});
  const auto& m = s.station_motion;
  for (size_t i = 0; i < m.sines.size(); ++i)
    out.push_back({"disturbances.station.sines[" + std::to_string(i) + "].frequency", m.sines[i].frequency});
  for (size_t i = 0; i < m.random.size(); ++i)
    out.push_back({"disturbances.station.random[" + std::to_string(i) + "].f_max", m.random[i].f_max});
  for (size_t i = 0; i < s.forces.size(); ++i)
    if (s.forces[i].shape == ForceShape::Sine)
      out.push_back({"disturbances.forces[" + std::to_string(i) + "].frequency", s.forces[i].frequency});
    else if (s.forces[i].shape == ForceShape::Harmonics && !s.forces[i].harmonics.empty()) {  // the highest harmonic counts
      const size_t n = s.forces[i].harmonics.size();
      out.push_back({"disturbances.forces[" + std::to_string(i) + "].harmonics[" + std::to_string(n - 1) + "]",
                     static_cast<double>(n) * s.forces[i].frequency});
    }
  return out;
}

std::vector<std::string> check_sampling(const Scenario& s) {
  std::vector<std::string> notes;
  const double rate = s.output.rate, nyquist = 0.5 * rate;
  std::vector<Excitation> above;
  for (const Excitation& e : known_excitations(s))
    if (e.frequency >= nyquist) above.push_back(e);
  if (!above.empty() && !s.output.allow_aliasing) {
    const Excitation& e = above.front();
    std::string file;
    int line = 0;
    locate(s, e.key, file, line);
    std::string more;
    if (above.size() > 1) {
      more = " (also above it:";
      for (size_t i = 1; i < above.size(); ++i) more += " " + above[i].key + " " + g(above[i].frequency) + " Hz";
      more += ")";
    }
    double need = 0.0;
    for (const Excitation& a : above) need = std::max(need, 2.0 * a.frequency);
    throw InputError(file, line, e.key,
                     g(e.frequency) + " Hz is at or above the output Nyquist frequency " + g(nyquist) +
                         " Hz (output.rate " + g(rate) + " Hz / 2): its samples would alias to " +
                         g(alias_of(e.frequency, rate)) + " Hz" + more + ". The smallest output rate that resolves " +
                         (above.size() > 1 ? "them" : "it") + " is just above " + g(need) + " Hz (output.rate > 2 x " +
                         g(need / 2) + " Hz); or set output.allow_aliasing: true to record aliased samples");
  }
  for (const Excitation& e : above)
    notes.push_back("note: " + e.key + " = " + g(e.frequency) + " Hz is at or above the output Nyquist frequency " +
                    g(nyquist) + " Hz: recorded aliased at " + g(alias_of(e.frequency, rate)) +
                    " Hz, as output.allow_aliasing asks");
  if (const auto& csv = s.station_motion.csv; csv && csv->t.size() >= 2) {
    double widest = 0.0;
    for (size_t k = 1; k < csv->t.size(); ++k) widest = std::max(widest, csv->t[k] - csv->t[k - 1]);
    if (widest > 1.0 / rate)
      notes.push_back("note: disturbances.station.csv: samples up to " + g(widest) + " s apart, coarser than the "
                      "output interval " + g(1.0 / rate) + " s (output.rate " + g(rate) +
                      " Hz): the acceleration is interpolated linearly between the CSV samples");
  }
  return notes;
}

}  // namespace arisim
