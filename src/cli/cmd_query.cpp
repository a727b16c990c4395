// fcregions query: the best assignments of a library that match
// (docs/library.md, "Queries"), printed as library lines or as a table.

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "format.hpp"
#include "library/library_query.hpp"

namespace fcregions::cli {

using nlohmann::json;

namespace {

// The table's columns: the fixed-width ones first, the edges and regions
// (as wide as the assignment) last.
constexpr std::size_t kStatus = 7, kNumber = 11;

// `faces` for a library of `library --faces`: its assignments are faces.
void print_header(std::size_t rank_width, bool faces) {
  std::cout << align_right("rank", rank_width) << "  " << align_left("status", kStatus) << "  "
            << align_right("min_length", kNumber) << "  " << align_right("quality", kNumber)
            << (faces ? "  faces  regions\n" : "  edges  regions\n");
}

// Rank, status, min_length, quality, edges (or faces) and each finger's
// edge (face [first, last], as f5-38) and interval.
void print_row(std::uint64_t rank, std::size_t rank_width, const QueryRow& row) {
  std::cout << align_right(std::to_string(rank), rank_width) << "  " << align_left(row.status, kStatus) << "  "
            << align_right(format_number(row.min_length), kNumber) << "  "
            << align_right(row.quality ? format_number(*row.quality) : "-", kNumber) << "  " << row.edges;
  for (const json& r : json::parse(row.regions))
    std::cout << "  "
              << (r.contains("face") ? "f" + r["face"][0].dump() + "-" + r["face"][1].dump() : "e" + r.at("edge").dump())
              << " [" << format_number(r.at("s")[0].get<double>()) << ", "
              << format_number(r.at("s")[1].get<double>()) << "]";
  if (row.pruned) std::cout << "  (pruned)";
  std::cout << "\n";
}

}  // namespace

int run_query(const QueryArgs& args) {
  // Wide enough for the last rank shown: for every match, the first 9999.
  const std::size_t rank_width = std::max<std::size_t>(4, args.top ? std::to_string(args.top).size() : 0);
  std::uint64_t shown = 0, found = 0;
  const QueryAnswer answer = query_library(
      {args.library, args.edges, args.min_length, args.top, args.min_quality, "--edge"}, [&](const QueryRow& row) {
        // Rows come once the library is read, so bad input prints nothing on stdout.
        if (!args.json && shown == 0) print_header(rank_width, row.edges.rfind("[[", 0) == 0);
        ++shown;
        found += row.status == "found";
        if (args.json)
          std::cout << row.line << "\n";
        else
          print_row(shown, rank_width, row);
      });
  if (!args.json && shown == 0) print_header(rank_width, false);
  for (const std::string& warning : answer.warnings)
    std::cerr << "warning: " << args.library << ": " << warning << "\n";
  const std::string count = std::to_string(shown) + (shown == 1 ? " matching assignment" : " matching assignments");
  if (answer.more)
    std::cerr << "query: the best " << count << "; more match (--top 0 shows them all)\n";
  else
    std::cerr << "query: " << count << "\n";
  return found > 0 ? 0 : 1;
}

}  // namespace fcregions::cli
