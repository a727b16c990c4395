#pragma once
// One run at a time writes a library (docs/library.md, "Resume"). A run
// holds an exclusive flock(2) on the library file from before it reads it
// until it ends; a second run that finds the lock held is refused at once
// (FileError, exit 2), before it reads or writes anything, so two runs
// never interleave their lines. The lock is the kernel's: a run that dies,
// however it dies, holds it no more.
//
// The JSON Lines store replaces its file by a rename (base/replace_file.hpp),
// which puts a new file under the name: it locks the new file before the
// rename (of_descriptor), and a run that locked a file which has since been
// renamed away tries again on the file now there.

#include <string>

namespace fcregions {

class LibraryLock {
 public:
  LibraryLock() = default;
  // The lock on the file at `path`, created empty when there is none.
  // `instead` ends the refusal: what the user may do instead of waiting.
  static LibraryLock of_path(const std::string& path, const std::string& instead = "use another --out");
  // The lock on an open file nobody else can have locked yet (a
  // replacement's temporary), to hold once it is renamed to `path`.
  static LibraryLock of_descriptor(int fd, const std::string& path);

  ~LibraryLock();
  LibraryLock(LibraryLock&& other) noexcept;
  LibraryLock& operator=(LibraryLock&& other) noexcept;
  LibraryLock(const LibraryLock&) = delete;
  LibraryLock& operator=(const LibraryLock&) = delete;

 private:
  explicit LibraryLock(int fd) : fd_(fd) {}
  int fd_ = -1;  // its own descriptor: the lock lasts until it is closed
};

}  // namespace fcregions
