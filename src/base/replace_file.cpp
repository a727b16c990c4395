#include "base/replace_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <random>

#include "base/file_error.hpp"

namespace fcregions {
namespace {

constexpr std::size_t kMarkLength = 6;  // the XXXXXX of PATH.XXXXXX.tmp
constexpr const char* kSuffix = ".tmp";
constexpr const char* kMarkLetters = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw FileError(path, InputError("", what + ": " + std::strerror(errno)));
}

// What a file that is not a regular one is, in the words of the refusal.
const char* kind_of(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

std::string random_mark() {
  thread_local std::mt19937_64 random(std::random_device{}() ^ static_cast<std::uint64_t>(::getpid()));
  std::string mark(kMarkLength, 'X');
  for (char& c : mark) c = kMarkLetters[random() % std::strlen(kMarkLetters)];
  return mark;
}

// The folder a file is in, for opening it ("." for a bare name).
std::string folder_of(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

// Makes a rename inside `folder` last across a power loss; a folder that
// cannot be opened or flushed (some file systems) keeps the rename anyway.
void flush_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void check_replaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return;  // nothing there (or unreadable: writing says so)
  throw FileError(path, InputError("", std::string("is not a regular file (it is ") + kind_of(st.st_mode) +
                                           "); it is not replaced"));
}

Replacement::Replacement(const std::string& path) : path_(path) {
  check_replaceable(path);
  // O_EXCL on a fresh name, as mkstemp does, but with the mode a new file
  // gets (mkstemp's is 0600).
  for (int attempt = 0; fd_ < 0; ++attempt) {
    temporary_ = path + "." + random_mark() + kSuffix;
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno != EEXIST || attempt == 100)) fail(path, "cannot be written");
  }
}

Replacement::~Replacement() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void Replacement::write(const char* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path_, "cannot be written");
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
}

void Replacement::commit() {
  if (::fsync(fd_) != 0) fail(path_, "cannot be written");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(path_, "cannot be written");
  check_replaceable(path_);  // once more: something may have appeared there meanwhile
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail(path_, "cannot be replaced");
  committed_ = true;
  flush_folder(folder_of(path_));
}

void write_whole(const std::string& path, const std::string& text) {
  Replacement out(path);
  out.write(text);
  out.commit();
}

void remove_stale_temporaries(const std::string& path, const std::vector<std::string>& companions) {
  const std::string name = std::filesystem::path(path).filename().string();
  const std::size_t length = name.size() + 1 + kMarkLength + std::strlen(kSuffix);
  auto is_temporary = [&](const std::string& file) {
    if (file.size() < length || file.compare(0, name.size() + 1, name + ".") != 0 ||
        file.compare(length - std::strlen(kSuffix), std::strlen(kSuffix), kSuffix) != 0)
      return false;
    const std::string mark = file.substr(name.size() + 1, kMarkLength), tail = file.substr(length);
    return mark.find_first_not_of(kMarkLetters) == std::string::npos &&
           (tail.empty() || std::find(companions.begin(), companions.end(), tail) != companions.end());
  };
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder_of(path), ec))
    if (is_temporary(entry.path().filename().string()) && entry.is_regular_file(ec))
      std::filesystem::remove(entry.path(), ec);
}

}  // namespace fcregions
