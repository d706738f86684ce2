// Requirement curves for `arisim analyze --requirement iss|thesis|FILE`: the
// vibratory limit on the 1/3-octave band RMS, with where it comes from, and the
// quasi-steady limit on the mean.
//
// A built-in curve ("iss", "thesis": requirement_ug in spectrum.hpp) or a CSV
// file in one of two forms (docs/analysis.md "Requirement files"):
//
//   # description: ISS vibratory limit, as tabulated by ...   (optional)
//   band_center [Hz], limit [ug]          one limit per 1/3-octave band
//   0.01, 1.8
//   ...
//
//   frequency [Hz], limit [ug]            breakpoints, straight lines in log-log
//   0.01, 1.8
//   0.1, 1.8
//   100, 1800
//   300, 1800
//
// The header's units may be any frequency unit (Hz, mHz, kHz) and any
// acceleration unit (ug, milli_g, g0, m/s^2).  A band row names the band whose
// centre 10^(n/10) Hz is nearest (nominal centres such as 1.25 Hz are accepted,
// within 1/6 of a band); bands a file does not list have no limit (NaN: not
// judged).  Breakpoints must increase; outside the first and last breakpoint
// the limit is NaN.
#pragma once

#include <string>
#include <vector>

namespace arisim::analysis {

constexpr double kQuasiSteadyLimitUg = 1.0;  // ISS quasi-steady limit at payload locations (docs/references.md)

struct Requirement {
  enum class Kind { builtin, bands, breakpoints };
  std::string name;         // "iss", "thesis", or the file path as given
  std::string path;         // absolute path of the file; "" for a built-in curve
  std::string description;  // where the numbers come from
  Kind kind = Kind::builtin;
  std::vector<double> frequency_hz;  // bands: band centres 10^(n/10); breakpoints: the breakpoints
  std::vector<int> band_index;       // bands: n of each row
  std::vector<double> limit_ug;      // one per row
  double quasi_steady_ug = kQuasiSteadyLimitUg;
  // Band RMS limit [ug] at a band centre f [Hz]; NaN where the curve says nothing.
  double limit_at(double f_hz) const;
  const char* kind_name() const;  // "built-in", "bands", "breakpoints"
};

// "iss" or "thesis" (built-in), else the path of a requirement CSV.  Throws
// InputError: FILE:LINE: COLUMN: REASON for a malformed file, or naming
// --requirement for a name that is neither a curve nor an existing file.
Requirement load_requirement(const std::string& name_or_path);

// The CSV text of `r` sampled at the 45 requirement band centres ("bands") or
// at its own breakpoints ("breakpoints"; a built-in curve has breakpoints
// 0.01, 0.1, 100, 300 Hz).  load_requirement reads it back to the same limits.
std::string requirement_csv(const Requirement& r, Requirement::Kind form);

}  // namespace arisim::analysis
