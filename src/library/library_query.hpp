#pragma once
// A query of an SQLite library (docs/library.md, "Queries"): its matching
// lines in the library's rank order. `fcregions query` prints them;
// Python's fcregions.query returns them (python/_query.cpp).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fcregions {

struct LibraryQuery {
  std::string library;               // the SQLite library's path
  std::vector<std::size_t> edges;    // each one a finger on that edge (repeated: as many fingers)
  std::optional<double> min_length;  // a shortest region at least this long
  std::uint64_t top = 10;            // the best `top` matches; 0: every match
  std::optional<double> min_quality;  // a worst epsilon (the line's quality.epsilon) at least this
};

// A matching row: its line, as the library holds it, and the columns that
// summarise the line (library_sqlite.cpp's schema), so a caller need not
// parse it to print a summary.
struct QueryRow {
  std::string line;     // the whole library line, JSON text
  std::string edges;    // the assignment, a JSON array
  std::string status;   // found, none or refused
  double min_length = 0.0;
  std::string regions;  // the line's regions, a JSON array
  bool pruned = false;
};

// Hands each matching row to `on_row`, best first (the library's rank
// order), and returns how many rows match (all of them, not only the `top`
// handed over). Rows are streamed, not kept, so asking for every line of a
// large library takes no memory for them. Throws InputError("min_length",
// ...) or ("min_quality", ...) when either is not finite, and FileError when
// the file is not an SQLite library.
std::uint64_t query_library(const LibraryQuery& query, const std::function<void(const QueryRow&)>& on_row);

}  // namespace fcregions
