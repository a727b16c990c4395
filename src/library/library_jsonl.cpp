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
#include <functional>

#include "base/file_error.hpp"
#include "base/number_text.hpp"
#include "base/replace_file.hpp"
#include "library/library_json.hpp"
#include "library/library_lock.hpp"
#include "library/library_meta.hpp"
#include "quality/quality.hpp"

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
// `write` (in pieces of about a MiB), and sets their offsets to where they
// now are; returns the bytes written.
std::uint64_t copy_lines(const Reader& from, std::vector<Placed>& lines,
                         const std::function<void(const std::string&)>& write) {
  constexpr std::size_t kPiece = 1 << 20;
  std::string text, piece;
  std::uint64_t offset = 0;
  for (Placed& p : lines) {
    from.read(p.offset, p.length + 1, text);
    piece += text;
    if (piece.size() >= kPiece) write(piece), piece.clear();
    p.offset = offset;
    offset += p.length + 1;
  }
  write(piece);
  return offset;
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
    check_replaceable(path_);  // before the lock creates it: /dev/stdout is refused, not written
    lock_ = LibraryLock::of_path(path_);
    remove_stale_temporaries(path_);
    remove_stale_temporaries(finished_record_path(path_));
    const std::uint64_t size = std::filesystem::file_size(path_), complete = read(r);
    // Dropped lines leave the file before new ones are appended to it; a
    // torn last line is cut off.
    if (dropped_)
      rewrite();
    else if (complete < size && ::truncate(path_.c_str(), static_cast<off_t>(complete)) != 0)
      throw FileError(path_, InputError("", "cannot be written"));
    resume_finished(r, complete == size && !dropped_ ? size : 0);
    file_.reset(std::fopen(path_.c_str(), "ab"));
    if (!file_) throw FileError(path_, InputError("", "cannot be written"));
    size_ = std::filesystem::file_size(path_);
    tally_ = r.tally;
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
    tally_.add(line.value("pruned", false), line.value("status", ""));
    ranked_ = false;
  }

  void finish() override {
    const std::uint64_t top = run_.top;
    const bool drops = top > 0 && top < lines_.size();
    auto by_rank = [](const Placed& a, const Placed& b) { return ranks_before(a.key, b.key); };
    if (drops) {
      std::partial_sort(lines_.begin(), lines_.begin() + static_cast<std::ptrdiff_t>(top), lines_.end(), by_rank);
      lines_.resize(top);
    } else if (!ranked_) {
      std::sort(lines_.begin(), lines_.end(), by_rank);
    }
    if (path_.empty()) {
      std::fflush(file_.get());
      const std::string self = "/proc/self/fd/" + std::to_string(::fileno(file_.get()));
      copy_lines(Reader(self), lines_, [](const std::string& piece) { write_or_throw(stdout, piece, "stdout"); });
      return;
    }
    file_.reset();
    if (!drops && ranked_) return;  // the file is the finished one already: a finished run does nothing again
    rewrite();
    if (drops) write_finished_record(path_, {run_meta(run_), {top, tally_}, size_});
  }

 private:
  // Reads the file's lines into lines_ and `r`; returns the bytes of its
  // complete lines (the rest is a torn last line).
  std::uint64_t read(Resumed& r) {
    std::ifstream in{path_, std::ios::binary};
    std::string row;
    std::uint64_t offset = 0, number = 0;
    while (std::getline(in, row)) {
      const std::uint64_t begin = offset;
      ++number;
      if (in.eof()) return begin;  // no newline: a write cut short by an interruption
      offset += row.size() + 1;
      if (row.empty()) {
        ranked_ = false;  // the finished file has none: rewritten at the end
        continue;
      }
      const std::string where = "line " + std::to_string(number);
      const json line = json::parse(row, nullptr, false);
      if (line.is_discarded()) throw FileError(path_, InputError(where, "is not JSON"));
      const std::uint64_t index = check(line, where);
      const std::string assignment = line[assignment_field(line)].dump();
      if (r.done[index])
        throw FileError(path_, InputError(where + "." + assignment_field(line), assignment + " appears twice"));
      r.done[index] = true;
      if (failed_certificate(line)) {
        r.uncertified.push_back(where + " " + assignment);
        r.done[index] = false;
        dropped_ = true;
        continue;
      }
      const RankKey key = rank_key(line);
      const Placed placed{{key.min_length, index, key.found}, begin, row.size()};
      if (!lines_.empty() && !ranks_before(lines_.back().key, placed.key)) ranked_ = false;
      lines_.push_back(placed);
      r.tally.add(line.value("pruned", false), line.value("status", ""));
    }
    return offset;
  }

  // A finished run's record beside the file (library_meta.hpp), when it
  // describes this file (of `intact_size` bytes: 0 when the file was cut or
  // rewritten) and covers this run's --top, marks every assignment done;
  // any other record is removed, before anything is appended.
  void resume_finished(Resumed& r, std::uint64_t intact_size) {
    const std::optional<FinishedRecord> record = read_finished_record(path_);
    if (!record) return;
    if (intact_size > 0 && record->bytes == intact_size && record->finished.covers(run_.top) &&
        record->meta == run_meta(run_) && lines_.size() == std::min(record->finished.top, record->finished.tally.lines)) {
      r.done.assign(run_.assignments, true);
      r.tally = record->finished.tally;
      return;
    }
    std::error_code ec;
    std::filesystem::remove(finished_record_path(path_), ec);
    if (ec) throw FileError(finished_record_path(path_), InputError("", "cannot be removed: " + ec.message()));
  }

  // Replaces the file by lines_, in their order, in one step; the lock
  // moves to the new file before it takes the name.
  void rewrite() {
    Replacement out(path_);
    size_ = copy_lines(Reader(path_), lines_, [&](const std::string& piece) { out.write(piece); });
    LibraryLock next = LibraryLock::of_descriptor(out.fd(), path_);
    out.commit();
    lock_ = std::move(next);
  }

  // A line's quality records its object's torque_scale: another one is
  // another object's, and none is no line's (the message once read it,
  // json's out_of_range: a fuzz find).
  void check_torque_scale(const json& line, const std::string& where) const {
    const auto rho = line.find("quality");
    if (rho == line.end() || !rho->is_object()) return;
    const double mine = torque_scale(run_.object);
    const auto scale = rho->find("torque_scale");
    if (scale != rho->end() && *scale == mine) return;
    const std::string why = scale == rho->end()
                                ? "is missing (a line with a quality records its object's, this run's " +
                                      json(mine).dump() + ")"
                                : "is " + scale->dump() + ", this run's is " + json(mine).dump() +
                                      " (another object's torque_scale)";
    throw FileError(path_, InputError(where + ".quality.torque_scale", why + "; use another --out"));
  }

  // The assignment index of a line of this run; throws naming the field
  // when it is not one.
  std::uint64_t check(const json& line, const std::string& where) const {
    try {
      check_line_fields(line);
      rank_key(line);
    } catch (const InputError& error) {
      throw FileError(path_, at(where, error));
    }
    if (line.value("method", "") != run_.method || line.value("problem", "") != run_.object.name ||
        !line.contains("friction") || line["friction"] != run_.friction ||
        line.value("details", "full") != to_string(run_.details))
      throw FileError(path_, InputError(where, "was written for another run (its problem, method, friction or "
                                               "details differ); use another --out"));
    check_max_turn(line, where);
    check_torque_scale(line, where);
    if (const double q = line_min_quality(line); q != run_.min_quality)
      throw FileError(path_, InputError(where, "was written for another run (its min_quality is " + json(q).dump() +
                                               ", this run's is " + json(run_.min_quality).dump() +
                                               "); use another --out"));
    const char* field = assignment_field(line);
    const std::optional<Assignment> a = run_assignment(run_, line_places(line), line.contains("assigned_faces"));
    if (!a || a->size() != run_.fingers || !run_.in_shard(assignment_index(*a, run_.places())))
      throw FileError(path_, InputError(where + "." + field,
                                        line[field].dump() + " is not an assignment of this run (check --fingers" +
                                            (run_.faces.empty() ? " and --shard)" : ", --shard and --faces)")));
    return assignment_index(*a, run_.places());
  }

  // A line of library --faces records its DEG: lines on edges and lines on
  // faces, or on faces of another DEG, are other runs'.
  void check_max_turn(const json& line, const std::string& where) const {
    const auto turn = line.find("max_turn");
    const json mine = run_.max_turn ? json(*run_.max_turn) : json();
    if (turn == line.end() ? mine.is_null() : *turn == mine) return;
    auto run_of = [](const json& deg) {
      return deg.is_number() ? "--faces " + exact_number(deg.get<double>()) : std::string("on edges");
    };
    throw FileError(path_, InputError(where, "was written for another run (" +
                                                 run_of(turn == line.end() ? json() : *turn) + ", this run's is " +
                                                 run_of(mine) + "); use another --out"));
  }

  std::string path_;
  LibraryRun run_;
  LibraryLock lock_;
  File file_;
  std::uint64_t size_ = 0;  // bytes in file_
  std::vector<Placed> lines_;
  Tally tally_;             // of every line answered, kept or not
  bool dropped_ = false;    // lines were dropped (uncertified): the file was rewritten
  bool ranked_ = true;      // lines_ is in rank order (nothing appended to a ranked file)
};

}  // namespace

std::unique_ptr<LibraryStore> jsonl_store(const std::string& path, const LibraryRun& run) {
  return std::make_unique<JsonlStore>(path, run);
}

LineKey line_key(const RankKey& key, std::size_t edge_count) {
  return {key.min_length, assignment_index(key.edges, edge_count), key.found};
}

}  // namespace fcregions
