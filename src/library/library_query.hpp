#pragma once
// A query of a library (docs/library.md, "Queries"): its matching lines in
// the library's rank order, from an SQLite library (LIB.sqlite, LIB.db:
// indexed) or a JSON Lines one (any other name: scanned). `fcregions query`
// prints them; Python's fcregions.query returns them (python/_query.cpp).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fcregions {

struct LibraryQuery {
  std::string library;                // the library's path: SQLite by extension (is_sqlite_path), else JSON Lines
  std::vector<std::size_t> edges;     // each one a finger on that edge (repeated: as many fingers)
  std::optional<double> min_length;   // a shortest region at least this long
  std::uint64_t top = 10;             // the best `top` matches; 0: every match
  std::optional<double> min_quality;  // a worst epsilon (the line's quality.epsilon) at least this
  std::string edges_field = "edges";  // what errors call `edges` (the CLI: "--edge")
};

// A matching row: its line, as the library holds it, and the values that
// summarise the line (library_sqlite.cpp's columns), so a caller need not
// parse it to print a summary.
struct QueryRow {
  std::string line;     // the whole library line, JSON text
  std::string edges;    // the assignment, a JSON array
  std::string status;   // found, none or refused
  double min_length = 0.0;
  std::string regions;  // the line's regions, a JSON array
  bool pruned = false;
  std::optional<double> quality;  // the regions' worst epsilon (quality.epsilon), for lines with regions
};

// What a query handed over, and what it found wrong with the library as a whole.
struct QueryAnswer {
  std::uint64_t rows = 0;  // rows handed to on_row
  bool more = false;       // more rows match than the `top` handed over
  // One sentence each, for a partial library: missing shards, missing
  // lines (an interrupted run, a shard, library --top), a torn last line.
  std::vector<std::string> warnings;
};

// Hands each matching row to `on_row`, best first (the library's rank
// order). Nothing counts the matches: an SQLite query reads the `top` + 1
// best rows by the rank index (and streams them, keeping none); a JSON Lines
// library is scanned once, keeping 40 bytes and 8 a finger per match.
// Throws InputError for a query no line can answer (a min_length or
// min_quality not finite; more fingers than the assignments have, or an
// edge of none of them: field `edges_field`), and FileError when the file
// is not a library.
QueryAnswer query_library(const LibraryQuery& query, const std::function<void(const QueryRow&)>& on_row);

}  // namespace fcregions
