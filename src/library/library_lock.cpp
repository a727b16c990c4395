#include "library/library_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "base/file_error.hpp"

namespace fcregions {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw FileError(path, InputError("", what + ": " + std::strerror(errno)));
}

// Takes the lock on `fd` or refuses the run: another one holds it.
void lock_or_refuse(int fd, const std::string& path, const std::string& instead) {
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    ::close(fd);
    errno = error;
    if (error != EWOULDBLOCK) fail(path, "cannot be locked");
    throw FileError(path, InputError("", "is being written by another run, which holds its lock; wait for it to "
                                         "end, or " + instead));
  }
}

// Whether `fd` is still the file named `path` (not renamed away meanwhile).
bool is_named(int fd, const std::string& path) {
  struct stat open {}, named {};
  return ::fstat(fd, &open) == 0 && ::stat(path.c_str(), &named) == 0 && open.st_dev == named.st_dev &&
         open.st_ino == named.st_ino;
}

}  // namespace

LibraryLock LibraryLock::of_path(const std::string& path, const std::string& instead) {
  // A rename can only come from the run that holds the lock, and each one
  // ends that run's writing, so a few attempts suffice.
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) fail(path, "cannot be written");
    lock_or_refuse(fd, path, instead);
    if (is_named(fd, path)) return LibraryLock(fd);
    ::close(fd);
    if (attempt == 100) throw FileError(path, InputError("", "cannot be locked: it keeps being replaced"));
  }
}

LibraryLock LibraryLock::of_descriptor(int fd, const std::string& path) {
  const int own = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
  if (own < 0) fail(path, "cannot be locked");
  lock_or_refuse(own, path, "use another --out");
  return LibraryLock(own);
}

LibraryLock::~LibraryLock() {
  if (fd_ >= 0) ::close(fd_);
}

LibraryLock::LibraryLock(LibraryLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

LibraryLock& LibraryLock::operator=(LibraryLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

}  // namespace fcregions
