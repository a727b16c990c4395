// The JSON Lines library file (docs/library.md "Resume"): lines are
// appended as they are solved; at the end the file is ranked by compact
// keys held in memory (LineKey, its offset and length: 32 bytes a line) and
// rewritten by copying each line's bytes from the file in rank order.

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "library/library_json.hpp"
#include "quality/quality.hpp"
#include "base/file_error.hpp"
#include "library/library_store.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

// A line's place in the file, and how it ranks.
struct Placed {
  LineKey key;
  std::uint64_t offset = 0;  // of its first byte
  std::uint64_t length = 0;  // without the newline
};

// A stdio file closed when it goes out of scope.
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// A descriptor for reading, closed when it goes out of scope.
class Reader {
 public:
  explicit Reader(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY)), path_(path) {
    if (fd_ < 0) throw FileError(path, InputError("", "cannot be read"));
  }
  ~Reader() { ::close(fd_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  // The bytes [offset, offset + length).
  void read(std::uint64_t offset, std::uint64_t length, std::string& into) const {
    into.resize(length);
    std::uint64_t got = 0;
    while (got < length) {
      const ssize_t n = ::pread(fd_, &into[got], length - got, static_cast<off_t>(offset + got));
      if (n <= 0) throw FileError(path_, InputError("", "cannot be read"));
      got += static_cast<std::uint64_t>(n);
    }
  }

 private:
  int fd_;
  std::string path_;
};

void write_or_throw(std::FILE* out, const std::string& text, const std::string& name) {
  if (std::fwrite(text.data(), 1, text.size(), out) != text.size())
    throw FileError(name, InputError("", "cannot be written"));
}

// Copies `lines` from `from`, in their order, each with its newline, to
// `out`, and sets their offsets to where they now are.
void copy_lines(const Reader& from, std::vector<Placed>& lines, std::FILE* out, const std::string& name) {
  std::string text;
  std::uint64_t offset = 0;
  for (Placed& p : lines) {
    from.read(p.offset, p.length + 1, text);
    write_or_throw(out, text, name);
    p.offset = offset;
    offset += p.length + 1;
  }
  if (std::fflush(out) != 0) throw FileError(name, InputError("", "cannot be written"));
}

// Replaces `path` by `lines` copied from it, in their order, in one step
// (written to PATH.tmp, renamed over PATH): readers see the old file or the new.
void rewrite(const std::string& path, std::vector<Placed>& lines) {
  const std::string temp = path + ".tmp";
  {
    const Reader from(path);
    File out(std::fopen(temp.c_str(), "wb"));
    if (!out) throw FileError(temp, InputError("", "cannot be written"));
    copy_lines(from, lines, out.get(), temp);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw FileError(path, InputError("", "cannot be replaced: " + ec.message()));
}

// Re-roots an InputError's field at `where` ("line 7").
InputError at(const std::string& where, const InputError& error) {
  const std::string what = error.what();
  const std::string message = error.field().empty() ? what : what.substr(error.field().size() + 2);
  return InputError(error.field().empty() ? where : where + "." + error.field(), message);
}

class JsonlStore : public LibraryStore {
 public:
  JsonlStore(const std::string& path, const LibraryRun& run) : path_(path), run_(run) {}

  Resumed resume() override {
    Resumed r;
    r.done.assign(run_.assignments, false);
    // Every line of the shard, so that the keys never need twice their size while they grow.
    lines_.reserve((run_.assignments - run_.shard.index + run_.shard.count - 1) / run_.shard.count);
    if (path_.empty()) {
      // Lines wait in an anonymous temporary file until they go to stdout.
      file_.reset(std::tmpfile());
      if (!file_) throw FileError("a temporary file", InputError("", "cannot be created"));
      return r;
    }
    bool torn = false;
    if (std::ifstream in{path_, std::ios::binary}) {
      std::string row;
      std::uint64_t offset = 0, number = 0;
      while (std::getline(in, row)) {
        const std::uint64_t begin = offset;
        offset += row.size() + 1;
        ++number;
        if (in.eof()) {  // no newline: a write cut short by an interruption
          torn = true;
          break;
        }
        if (row.empty()) continue;
        const std::string where = "line " + std::to_string(number);
        const json line = json::parse(row, nullptr, false);
        if (line.is_discarded()) throw FileError(path_, InputError(where, "is not JSON"));
        const std::uint64_t index = check(line, where);
        if (r.done[index])
          throw FileError(path_, InputError(where + ".edges", line["edges"].dump() + " appears twice"));
        r.done[index] = true;
        if (failed_certificate(line)) {
          r.uncertified.push_back(where + " " + line["edges"].dump());
          r.done[index] = false;
          dropped_ = true;
          continue;
        }
        lines_.push_back({line_key(rank_key(line), run_.object.polygon.size()), begin, row.size()});
        r.tally.add(line.value("pruned", false), line.value("status", ""));
      }
    }
    // Dropped lines leave the file before new ones are appended to it.
    if (torn || dropped_) rewrite(path_, lines_);
    file_.reset(std::fopen(path_.c_str(), "ab"));
    if (!file_) throw FileError(path_, InputError("", "cannot be written"));
    size_ = std::filesystem::file_size(path_);
    return r;
  }

  // Appends the line and flushes it before the next: after an interruption
  // the file holds every completed line, and at most one torn last line.
  void add(std::uint64_t index, const json& line, const std::string& text) override {
    const std::string name = path_.empty() ? "a temporary file" : path_;
    write_or_throw(file_.get(), text + "\n", name);
    if (std::fflush(file_.get()) != 0) throw FileError(name, InputError("", "cannot be written"));
    lines_.push_back({{line.at("min_length").get<double>(), index, line.at("status") == "found"}, size_, text.size()});
    size_ += text.size() + 1;
  }

  void finish(std::uint64_t top) override {
    auto by_rank = [](const Placed& a, const Placed& b) { return ranks_before(a.key, b.key); };
    if (top > 0 && top < lines_.size()) {
      std::partial_sort(lines_.begin(), lines_.begin() + static_cast<std::ptrdiff_t>(top), lines_.end(), by_rank);
      lines_.resize(top);
    } else {
      std::sort(lines_.begin(), lines_.end(), by_rank);
    }
    if (!path_.empty()) {
      file_.reset();
      rewrite(path_, lines_);
      return;
    }
    std::fflush(file_.get());
    const std::string self = "/proc/self/fd/" + std::to_string(::fileno(file_.get()));
    copy_lines(Reader(self), lines_, stdout, "stdout");
  }

 private:
  // The assignment index of a line of this run; throws naming the field
  // when it is not one.
  std::uint64_t check(const json& line, const std::string& where) const {
    RankKey key;
    try {
      check_line_fields(line);
      key = rank_key(line);
    } catch (const InputError& error) {
      throw FileError(path_, at(where, error));
    }
    if (line.value("method", "") != run_.method || line.value("problem", "") != run_.object.name ||
        !line.contains("friction") || line["friction"] != run_.friction ||
        line.value("details", "full") != to_string(run_.details))
      throw FileError(path_, InputError(where, "was written for another run (its problem, method, friction or "
                                               "details differ); use another --out"));
    if (const auto rho = line.find("quality"); rho != line.end() && rho->is_object() &&
                                               rho->value("torque_scale", 0.0) != torque_scale(run_.object))
      throw FileError(path_, InputError(where + ".quality.torque_scale",
                                        "is " + rho->at("torque_scale").dump() + ", this run's is " +
                                            json(torque_scale(run_.object)).dump() +
                                            " (another object's torque_scale); use another --out"));
    if (const double q = line_min_quality(line); q != run_.min_quality)
      throw FileError(path_, InputError(where, "was written for another run (its min_quality is " + json(q).dump() +
                                               ", this run's is " + json(run_.min_quality).dump() +
                                               "); use another --out"));
    const std::size_t n = run_.object.polygon.size();
    const bool assignment = key.edges.size() == run_.fingers && key.edges.back() < n;
    if (!assignment || !run_.in_shard(assignment_index(key.edges, n)))
      throw FileError(path_, InputError(where + ".edges", json(key.edges).dump() +
                                                              " is not an assignment of this run (check "
                                                              "--fingers and --shard)"));
    return assignment_index(key.edges, n);
  }

  std::string path_;
  LibraryRun run_;
  File file_;
  std::uint64_t size_ = 0;  // bytes in file_
  std::vector<Placed> lines_;
  bool dropped_ = false;
};

}  // namespace

std::unique_ptr<LibraryStore> jsonl_store(const std::string& path, const LibraryRun& run) {
  return std::make_unique<JsonlStore>(path, run);
}

LineKey line_key(const RankKey& key, std::size_t edge_count) {
  return {key.min_length, assignment_index(key.edges, edge_count), key.found};
}

}  // namespace fcregions
