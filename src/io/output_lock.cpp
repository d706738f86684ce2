// Exclusive ownership of an output: see include/arisim/io/output_lock.hpp.
//
// The lock file is removed by its owner at the end.  So that a process that
// opened the file just before its owner removed it cannot think it holds the
// lock on a file nobody else sees, the taker checks after locking that the
// path still names the file it locked (same device and inode), and retries
// otherwise.
#include "arisim/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "arisim/error.hpp"

namespace arisim {

std::string lock_path(const std::string& output_file) { return output_file + ".lock"; }

namespace {

// The PID written in the lock file ("" when unreadable).
std::string holder_pid(int fd) {
  char buf[32] = {0};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char c : s)
    if (c < '0' || c > '9') return "";
  return s;
}

}  // namespace

OutputLock::OutputLock(const std::string& output_file) : path_(lock_path(output_file)) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw RunError(output_file + ": cannot create the lock file " + path_ + " (" + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = holder_pid(fd);
      ::close(fd);
      if (err == EWOULDBLOCK)
        throw InputError(output_file, 0, "",
                         "locked by PID " + (pid.empty() ? std::string("(unknown)") : pid) +
                             ": another arisim run, resume, repair or sweep is writing it (lock file " + path_ + ")");
      throw RunError(output_file + ": cannot lock " + path_ + " (" + std::strerror(err) + ")");
    }
    struct stat a, b;
    if (::fstat(fd, &a) == 0 && ::stat(path_.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        const int err = errno;
        ::unlink(path_.c_str());
        ::close(fd);
        throw RunError(output_file + ": cannot write the lock file " + path_ + " (" + std::strerror(err) + ")");
      }
      fd_ = fd;
      return;
    }
    ::close(fd);  // removed by its previous owner between our open and our lock: take the new one
  }
  throw RunError(output_file + ": cannot take the lock " + path_ + " (it keeps being replaced)");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding it (see the file comment)
  ::close(fd_);
}

}  // namespace arisim
