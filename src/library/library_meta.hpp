#pragma once
// What run a library belongs to, and whether that run finished
// (docs/library.md): an SQLite library keeps both in its `meta` table; a
// JSON Lines file whose finished --top run dropped lines keeps them beside
// it, in FILE.finished, since the file itself can no longer say that the
// lines it lacks were solved.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "library/library_store.hpp"

namespace fcregions {

inline constexpr const char* kLibraryFormat = "fcregions library 1";

// What run a library's lines belong to. Keys: format, object (the object's
// JSON), fingers, method, friction, min_quality, details, shard_count,
// shards (the 1-based shards the rows cover, a JSON array) and, only for a
// run on faces, max_turn (library --faces DEG).
using Meta = std::map<std::string, std::string>;
Meta run_meta(const LibraryRun& run);
// The first key (in key order) whose value differs, or "" when none does, ignoring `ignored`.
std::string differing_key(const Meta& a, const Meta& b, const std::string& ignored = "");

// A finished run: the --top K it kept (0: every line) and the counts of
// every line it answered, kept or not.
struct Finished {
  std::uint64_t top = 0;
  Tally tally;
  // Whether a run with --top `run_top` over the library has nothing to
  // solve: every line is there, or the `run_top` best are.
  bool covers(std::uint64_t run_top) const { return top == 0 || (run_top > 0 && run_top <= top); }
};
// As JSON text: {"top": K, "lines": L, "pruned": P, "found": F, "refused": R}.
std::string finished_text(const Finished& finished);
// Nothing when `text` is not such an object.
std::optional<Finished> parse_finished(const std::string& text);

// The record beside a JSON Lines file: its run, how it finished, and the
// file's size then (a file changed since is not the one it describes).
struct FinishedRecord {
  Meta meta;
  Finished finished;
  std::uint64_t bytes = 0;
};
// FILE.finished for the JSON Lines file FILE.
std::string finished_record_path(const std::string& file);
// Written whole (base/replace_file.hpp); throws FileError.
void write_finished_record(const std::string& file, const FinishedRecord& record);
// Nothing when there is none, or it is not such a record.
std::optional<FinishedRecord> read_finished_record(const std::string& file);

}  // namespace fcregions
