#include "arisim/analysis/requirement.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "arisim/analysis/spectrum.hpp"
#include "arisim/error.hpp"
#include "arisim/scenario/scenario.hpp"
#include "arisim/units/units.hpp"

namespace arisim::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// "band_center [Hz]" -> {"band_center", "Hz"}
std::pair<std::string, std::string> name_and_unit(const std::string& cell, const std::string& file, int line,
                                                  const std::string& column) {
  const size_t o = cell.find('['), c = cell.rfind(']');
  if (o == std::string::npos || c == std::string::npos || c < o || trim(cell.substr(c + 1)) != "")
    throw InputError(file, line, column,
                     "header cell '" + cell + "' must be NAME [UNIT], e.g. 'band_center [Hz]', 'limit [ug]'");
  return {trim(cell.substr(0, o)), trim(cell.substr(o + 1, c - o - 1))};
}

double unit_factor_or_throw(const std::string& unit, const units::Dimension& dim, const std::string& file, int line,
                            const std::string& column) {
  try {
    return units::unit_factor(unit, dim);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, line, column, e.what());
  }
}

double number_or_throw(const std::string& cell, const std::string& file, int line, const std::string& column) {
  size_t used = 0;
  double v = kNaN;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || trim(cell.substr(used)) != "")
    throw InputError(file, line, column, "'" + cell + "' is not a number (the unit belongs in the header)");
  if (!std::isfinite(v) || !(v > 0)) throw InputError(file, line, column, "must be a finite number > 0, got " + cell);
  return v;
}

Requirement builtin(const std::string& name) {
  Requirement r;
  r.name = name;
  r.kind = Requirement::Kind::builtin;
  const double floor_ug = requirement_ug(name, 0.05);  // throws for another name
  r.frequency_hz = {0.01, 0.1, 100.0, 300.0};
  r.limit_ug = {floor_ug, floor_ug, requirement_ug(name, 100.0), requirement_ug(name, 300.0)};
  if (name == "iss")
    r.description =
        "ISS vibratory limit of the Microgravity Control Plan (SSP 50036) as NASA PIMS tabulates it: "
        "1.8 ug up to 0.1 Hz, 18 ug x f/Hz up to 100 Hz, 1800 ug up to 300 Hz (1/3-octave band RMS); "
        "not checked against the plan in this repository (docs/references.md)";
  else
    r.description =
        "the thesis's Fig. 2 curve (Sec. 2.2) as this project reads it: 1 ug up to 0.1 Hz, 10 ug x f/Hz up to "
        "100 Hz, 1000 ug up to 300 Hz (1/3-octave band RMS; docs/references.md)";
  return r;
}

}  // namespace

const char* Requirement::kind_name() const {
  switch (kind) {
    case Kind::builtin: return "built-in";
    case Kind::bands: return "bands";
    case Kind::breakpoints: return "breakpoints";
  }
  return "";
}

double Requirement::limit_at(double f) const {
  if (kind == Kind::builtin) return requirement_ug(name, f);
  if (!(f > 0) || !std::isfinite(f)) return kNaN;
  if (kind == Kind::bands) {
    const int n = static_cast<int>(std::lround(10.0 * std::log10(f)));
    for (size_t i = 0; i < band_index.size(); ++i)
      if (band_index[i] == n) return limit_ug[i];
    return kNaN;
  }
  const size_t m = frequency_hz.size();
  constexpr double slack = 1e-12;  // a band centre equal to a breakpoint up to rounding is inside
  if (m == 0 || f < frequency_hz.front() * (1 - slack) || f > frequency_hz.back() * (1 + slack)) return kNaN;
  if (f <= frequency_hz.front()) return limit_ug.front();
  if (f >= frequency_hz.back()) return limit_ug.back();
  size_t k = 1;
  while (frequency_hz[k] < f) ++k;
  const double u = std::log(f / frequency_hz[k - 1]) / std::log(frequency_hz[k] / frequency_hz[k - 1]);
  return std::exp(std::log(limit_ug[k - 1]) + u * std::log(limit_ug[k] / limit_ug[k - 1]));
}

Requirement load_requirement(const std::string& spec) {
  for (const auto& n : requirement_names())
    if (spec == n) return builtin(spec);
  const std::string file = spec;
  if (!std::filesystem::is_regular_file(file))
    throw InputError("", 0, "--requirement",
                     "'" + spec + "' is neither a built-in curve (iss, thesis) nor a requirement file (CSV)");
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, "", "cannot read the requirement file");
  Requirement r;
  r.name = spec;
  r.path = std::filesystem::absolute(file).lexically_normal().string();
  std::string line, comments;
  int lineno = 0;
  bool have_header = false;
  double f_factor = 1, l_factor = 1;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      std::string c = trim(t.substr(1));
      const std::string tag = "description:";
      if (c.compare(0, tag.size(), tag) == 0) r.description = trim(c.substr(tag.size()));
      else if (!c.empty()) comments += (comments.empty() ? "" : " ") + c;
      continue;
    }
    const std::vector<std::string> cells = split_csv(t);
    if (!have_header) {
      if (cells.size() != 2)
        throw InputError(file, lineno, "header",
                         "expected two columns, 'band_center [Hz], limit [ug]' or 'frequency [Hz], limit [ug]'");
      const auto [fname, funit] = name_and_unit(cells[0], file, lineno, "column 1");
      const auto [lname, lunit] = name_and_unit(cells[1], file, lineno, "column 2");
      if (fname == "band_center") r.kind = Requirement::Kind::bands;
      else if (fname == "frequency") r.kind = Requirement::Kind::breakpoints;
      else
        throw InputError(file, lineno, "column 1",
                         "'" + fname + "': the first column is 'band_center' (one limit per 1/3-octave band) or "
                         "'frequency' (breakpoints of a curve)");
      if (lname != "limit") throw InputError(file, lineno, "column 2", "'" + lname + "': the second column is 'limit'");
      f_factor = unit_factor_or_throw(funit, units::kFrequency, file, lineno, "column 1");
      l_factor = unit_factor_or_throw(lunit, units::kAcceleration, file, lineno, "column 2") / kMicroG;
      have_header = true;
      continue;
    }
    if (cells.size() != 2)
      throw InputError(file, lineno, "row", "expected 2 values, got " + std::to_string(cells.size()));
    const double f = number_or_throw(cells[0], file, lineno, "column 1") * f_factor;
    const double lim = number_or_throw(cells[1], file, lineno, "column 2") * l_factor;
    if (r.kind == Requirement::Kind::bands) {
      const double x = 10.0 * std::log10(f);
      const int n = static_cast<int>(std::lround(x));
      if (std::abs(x - n) > 1.0 / 6.0)
        throw InputError(file, lineno, "column 1",
                         fmt(f) + " Hz is not near a 1/3-octave band centre 10^(n/10) Hz (nearest " +
                             fmt(pims_band(n).center) + " Hz)");
      for (size_t i = 0; i < r.band_index.size(); ++i)
        if (r.band_index[i] == n)
          throw InputError(file, lineno, "column 1",
                           "band " + fmt(pims_band(n).center) + " Hz is listed twice (rows for " +
                               fmt(r.frequency_hz[i]) + " and " + fmt(f) + " Hz)");
      if (!r.band_index.empty() && n < r.band_index.back())
        throw InputError(file, lineno, "column 1", "band centres must increase");
      r.band_index.push_back(n);
      r.frequency_hz.push_back(pims_band(n).center);
    } else {
      if (!r.frequency_hz.empty() && !(f > r.frequency_hz.back()))
        throw InputError(file, lineno, "column 1",
                         "breakpoint frequencies must increase (" + fmt(f) + " Hz after " +
                             fmt(r.frequency_hz.back()) + " Hz)");
      r.frequency_hz.push_back(f);
    }
    r.limit_ug.push_back(lim);
  }
  if (!have_header) throw InputError(file, 0, "header", "no header row ('band_center [Hz], limit [ug]')");
  const size_t need = r.kind == Requirement::Kind::bands ? 1 : 2;
  if (r.limit_ug.size() < need)
    throw InputError(file, 0, "rows",
                     std::string("needs at least ") + (need == 1 ? "one band row" : "two breakpoints"));
  if (r.description.empty()) r.description = comments;
  if (r.description.empty())
    r.description = "requirement file " + r.path + " (" + std::to_string(r.limit_ug.size()) + " " + r.kind_name() + ")";
  return r;
}

std::string requirement_csv(const Requirement& r, Requirement::Kind form) {
  std::ostringstream o;
  o << "# description: " << r.description << "\n";
  if (form == Requirement::Kind::bands) {
    o << "band_center [Hz], limit [ug]\n";
    for (const Band& b : requirement_bands()) {
      const double lim = r.limit_at(b.center);
      if (std::isfinite(lim)) o << fmt(b.center) << ", " << fmt(lim) << "\n";
    }
    return o.str();
  }
  if (r.kind == Requirement::Kind::bands)
    throw std::invalid_argument("requirement_csv: a band table has no breakpoints");
  o << "frequency [Hz], limit [ug]\n";
  for (size_t i = 0; i < r.frequency_hz.size(); ++i) o << fmt(r.frequency_hz[i]) << ", " << fmt(r.limit_ug[i]) << "\n";
  return o.str();
}

}  // namespace arisim::analysis
