// Exclusive ownership of an output file.
//
// A run, a resume, a repair and a sweep hold an OutputLock on their output
// for as long as they may touch it.  The lock is an flock(2) on FILE.lock
// beside the output, a small file holding the owner's PID; the kernel drops
// the lock when the owner exits, however it exits (SIGKILL included), so a
// stale FILE.lock never blocks a later run.  A second process asking for the
// same output is refused at once with InputError "FILE: locked by PID n"
// (exit status 2) before it has read or written anything.
#pragma once

#include <string>

namespace arisim {

// FILE.lock for output FILE.
std::string lock_path(const std::string& output_file);

class OutputLock {
 public:
  // Takes the lock or throws InputError naming `output_file` and the holder's
  // PID ("locked by PID n: another arisim run, resume or sweep writes it").
  // RunError when the lock file cannot be created (e.g. the folder is not
  // writable).
  explicit OutputLock(const std::string& output_file);
  ~OutputLock();  // removes FILE.lock and releases the lock
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace arisim
