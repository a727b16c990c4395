#pragma once
// Where `fcregions library` keeps its lines (docs/library.md): a JSON Lines
// file (library_jsonl.cpp) or an SQLite database (library_sqlite.cpp). Both
// take lines one at a time as they are solved and hold only a few tens of
// bytes per line in memory, so a library's size is bounded by the disk.

#include <cstdint>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fcregions/library.hpp"
#include "model/smooth_faces.hpp"

namespace fcregions {

// What a library file belongs to: lines of another run are refused.
struct LibraryRun {
  Problem object;
  std::size_t fingers = 0;
  std::string method;
  double friction = 0.0;
  double min_quality = 0.0;  // the object's, or --min-quality
  Details details = Details::full;
  Shard shard;
  std::uint64_t assignments = 0;  // of the whole space, every shard's
  std::uint64_t top = 0;          // --top: the lines kept at the end (0: all)
  // library --faces DEG: the faces fingers are assigned to (library_faces)
  // and DEG; empty and none: the edges.
  std::vector<Finger> faces = {};
  std::optional<double> max_turn = std::nullopt;

  bool in_shard(std::uint64_t index) const { return index % shard.count == shard.index; }
  // The places an assignment takes fingers from: edges, or faces.
  std::size_t places() const { return faces.empty() ? object.polygon.size() : faces.size(); }
};

// A line as the stores rank it: the order of ranks_before, with the edge
// list replaced by its assignment_index (the same lexicographic order).
struct LineKey {
  double min_length = 0.0;
  std::uint64_t index = 0;
  bool found = false;
};
inline bool ranks_before(const LineKey& a, const LineKey& b) {
  if (a.found != b.found) return a.found;
  if (a.min_length != b.min_length) return a.min_length > b.min_length;
  return a.index < b.index;
}

// Counts for the summary line.
struct Tally {
  std::uint64_t lines = 0, pruned = 0, found = 0, refused = 0;
  void add(bool is_pruned, const std::string& status) {
    ++lines;
    pruned += is_pruned;
    found += status == "found";
    refused += status == "refused";
  }
};

// What a file already holds for its run.
struct Resumed {
  std::vector<bool> done;  // by assignment index, over the whole space
  Tally tally;             // of the lines kept, or of every line a finished run answered
  // Lines found without "certified": true, dropped to be solved again
  // (a bug's output): "line N [edges]" or "row [edges]".
  std::vector<std::string> uncertified;
};

class LibraryStore {
 public:
  virtual ~LibraryStore() = default;
  // Takes the library's lock (library/library_lock.hpp), reads what the
  // file holds, drops what must be solved again, and checks the rest
  // belongs to the run; anything else is bad input (FileError), and the
  // file is left as it was. A library its run finished (with a --top that
  // covers this run's) has every assignment done.
  virtual Resumed resume() = 0;
  // One solved, certified-or-regionless line: its JSON and its text (the
  // JSON's dump, without newline).
  virtual void add(std::uint64_t index, const nlohmann::json& line, const std::string& text) = 0;
  // Ends the run, keeping the run's `top` best lines (0: all), and records
  // that it finished.
  virtual void finish() = 0;
};

// A JSON Lines file at `path`, or on stdout at the end when `path` is empty.
std::unique_ptr<LibraryStore> jsonl_store(const std::string& path, const LibraryRun& run);
// An SQLite database at `path` (docs/library.md, "SQLite libraries").
std::unique_ptr<LibraryStore> sqlite_store(const std::string& path, const LibraryRun& run);

// Whether --out names an SQLite library: it ends in .sqlite or .db.
bool is_sqlite_path(const std::string& path);

// The LineKey of a line that rank_key accepts.
LineKey line_key(const RankKey& key, std::size_t edge_count);

// The assignment (place numbers, library.hpp) of a line's places
// (line_places) in `run`: nothing when one is not a place of the run (an
// edge the object lacks, a face that is not one of the run's, a face on a
// run on edges or an edge on a run on faces, as `on_faces` says the line is).
std::optional<Assignment> run_assignment(const LibraryRun& run, const std::vector<FaceSpan>& places, bool on_faces);
// Assignment `index` of the run as its lines write it: "[3,3,7]", or with
// faces "[[0,33],[0,33],[34,67]]".
std::string assignment_text(const LibraryRun& run, std::uint64_t index);

}  // namespace fcregions
