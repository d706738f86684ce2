// What the façade's sources share (not installed with arisim.hpp): the
// Scenario handle's contents, the translation of the library's exceptions
// into api::Error, and the reader that turns an HDF5 run output (a file or an
// in-memory image) into a Result.
#pragma once

#include <atomic>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "arisim/arisim.hpp"
#include "arisim/error.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim::api {

struct Scenario::Impl {
  arisim::Scenario sc;  // the validated scenario (source_file, source_text and overrides inside)
};

// Runs f() and rethrows InputError / RunError / other exceptions as Error.
template <class F>
auto guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const InputError& e) {
    throw Error(Error::Kind::Input, e.file, e.line, e.key, e.reason, e.what());
  } catch (const RunError& e) {
    throw Error(Error::Kind::Run, "", 0, "", e.what(), e.what());
  } catch (const std::invalid_argument& e) {  // e.g. a unit that does not parse
    throw Error(Error::Kind::Input, "", 0, "", e.what(), e.what());
  } catch (const std::exception& e) {
    throw Error(Error::Kind::Run, "", 0, "", e.what(), e.what());
  }
}

// The scenario with extra "KEY=VALUE" overrides applied after its own
// (reloaded from its text, as the command line applies --duration after --set).
// A std::vector as an Eigen column (the façade returns Eigen types).
inline Eigen::VectorXd vec(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }

arisim::Scenario with_overrides(const arisim::Scenario& sc, const std::vector<std::string>& extra);

// While it lives, a stop request (*stop becoming true) reaches the library's
// runs as Ctrl-C does the command's (the process-wide stop flag the runs of
// terms, rme, sine dwells and sweep cases check at every step); on
// destruction the flag is cleared again if this raised it.  stop == nullptr:
// nothing.  The flag is process-wide: a stop reaches every study running.
class StopBridge {
 public:
  explicit StopBridge(const std::atomic<bool>* stop);
  ~StopBridge();
  StopBridge(const StopBridge&) = delete;
  StopBridge& operator=(const StopBridge&) = delete;
  bool raised() const { return raised_.load(); }

 private:
  const std::atomic<bool>* stop_;
  std::atomic<bool> done_{false}, raised_{false};
  std::thread watcher_;
};

// Every dataset and attribute of an HDF5 file, or of a file image in memory
// (`name` then only names it in messages).  Throws InputError when the file
// cannot be opened.
Result read_result_file(const std::string& path);
Result read_result_image(const std::vector<unsigned char>& bytes, const std::string& name);

}  // namespace arisim::api
