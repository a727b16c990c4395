#pragma once
// Replacing a file whole, the one way every output file is written (result
// and trade-off files, JSON Lines libraries, merged SQLite libraries): the
// bytes go to a temporary of a name of its own in the same folder
// (PATH.XXXXXX.tmp), which is flushed to the disk (fsync) and renamed over
// PATH. A reader, or a run killed at any moment, finds the old file or the
// new one, never half of one; two writers of one PATH each write their own
// temporary, and the last rename wins. Only a regular file, or nothing, is
// replaced: a symbolic link (`--out /dev/stdout`), a device, a FIFO or a
// folder at PATH is refused (FileError, exit 2), before anything is written.

#include <string>
#include <vector>

namespace fcregions {

// Throws FileError(path, "is not a regular file (it is a symbolic link); it
// is not replaced") when something other than a regular file is at `path`.
void check_replaceable(const std::string& path);

// The temporary of one replacement of `path`, removed unless committed.
class Replacement {
 public:
  // Checks `path` (check_replaceable) and creates its temporary, mode 0666
  // less the umask as a new file gets; throws FileError when it cannot.
  explicit Replacement(const std::string& path);
  ~Replacement();
  Replacement(const Replacement&) = delete;
  Replacement& operator=(const Replacement&) = delete;

  // The temporary, open for writing: its descriptor, and its name for a
  // writer that opens it by name (SQLite).
  int fd() const { return fd_; }
  const std::string& temporary() const { return temporary_; }
  // Appends `bytes` to the temporary; throws FileError naming `path`.
  void write(const char* bytes, std::size_t size);
  void write(const std::string& bytes) { write(bytes.data(), bytes.size()); }
  // Flushes the temporary to the disk and renames it over `path` (then
  // flushes the folder, so the rename lasts too); throws FileError.
  void commit();

 private:
  std::string path_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// Writes `text` as the whole of `path` through a Replacement.
void write_whole(const std::string& path, const std::string& text);

// Removes the temporaries a killed writer of `path` left beside it, and
// the files named after them with one of `companions` appended (an SQLite
// temporary's "-journal"). Only for a writer that knows no other one is
// writing `path` (it holds the file's lock, library/library_lock.hpp).
void remove_stale_temporaries(const std::string& path, const std::vector<std::string>& companions = {});

}  // namespace fcregions
