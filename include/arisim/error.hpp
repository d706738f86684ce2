// Errors that reach the user.  InputError is bad input: the CLI prints it as
//   FILE:LINE: KEY: REASON
// and exits with status 2.  RunError is a failure during a run (NaN, integrator
// failure, I/O): also status 2, after the partial output has been flushed.
#pragma once

#include <stdexcept>
#include <string>

namespace arisim {

struct InputError : std::runtime_error {
  std::string file;   // file the value came from ("" when none, e.g. --set)
  int line = 0;       // 1-based line, 0 when unknown
  std::string key;    // dotted key path, e.g. "racks[0].mass"
  std::string reason;
  InputError(std::string file_, int line_, std::string key_, std::string reason_)
      : std::runtime_error(format(file_, line_, key_, reason_)),
        file(std::move(file_)), line(line_), key(std::move(key_)), reason(std::move(reason_)) {}
  static std::string format(const std::string& f, int l, const std::string& k, const std::string& r) {
    std::string s = f.empty() ? std::string("<input>") : f;
    if (l > 0) s += ":" + std::to_string(l);
    s += ": ";
    if (!k.empty()) s += k + ": ";
    return s + r;
  }
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace arisim
