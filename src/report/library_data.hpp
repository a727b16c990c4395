#pragma once
// What the library report (library_report.hpp) shows of a library: its
// object, what it says of its run, and every line in rank order, read by
// the query's readers (library/library_query.hpp), SQLite or JSON Lines.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "library/library_meta.hpp"

namespace fcregions::report {

// One line of the library, summarised: what the table of assignments shows.
struct LineSummary {
  std::vector<std::size_t> edges;
  char status = 'n';  // 'f' found, 'n' none, 'p' none (pruned), 'r' refused
  bool certified = false;
  double min_length = 0.0;
  std::optional<double> quality;  // the regions' worst epsilon, lines with regions
  double seconds = 0.0;
  std::vector<Interval> regions;  // finger i's on edges[i], lines with regions
};

// A line drawn as a figure: its rank (0-based index into LibraryData::lines),
// the problem it was solved as and its result.
struct DrawnLine {
  std::size_t rank = 0;
  Problem problem;
  Result result;
};

struct LibraryData {
  std::string path;
  Problem object;
  std::string problem, method;  // the lines' problem name and method
  double min_quality = 0.0;     // the run's threshold Q
  std::size_t fingers = 0;
  std::uint64_t expected = 0;  // the run's assignments: C(edges + fingers - 1, fingers)
  Meta meta;                   // an SQLite library's meta, or a JSON Lines file's finished record; else empty
  std::vector<LineSummary> lines;    // rank order
  std::vector<DrawnLine> drawn;      // the `top` best lines with regions
  std::vector<std::string> warnings;  // the query's: a partial library
};

// Reads `library` (SQLite by its extension, else JSON Lines) whole, keeping
// the `top` best lines with regions for figures. Its object is `object_file`
// when given, else the one an SQLite library's meta (or a JSON Lines file's
// finished record) holds. Throws FileError naming the library (or the
// object file) and the field for bad input: a file that is no library, a
// JSON Lines library without a record of its object and no `object_file`,
// an object whose name or edge count is not the lines'.
LibraryData read_library_data(const std::string& library, const std::optional<std::string>& object_file,
                              std::size_t top);

}  // namespace fcregions::report
