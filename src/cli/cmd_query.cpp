// fcregions query: the best assignments of an SQLite library that match
// (docs/library.md, "Queries"), printed as library lines or as a table.

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "format.hpp"
#include "library/library_query.hpp"

namespace fcregions::cli {

using nlohmann::json;

namespace {

// Rank, edges, status and, with regions, min_length and each finger's edge and interval.
void print_row(std::uint64_t rank, const QueryRow& row) {
  std::cout << rank << "  " << row.edges << "  " << row.status;
  if (row.status == "found") {
    std::cout << "  min_length " << format_number(row.min_length);
    for (const json& r : json::parse(row.regions))
      std::cout << "  e" << r.at("edge").get<std::size_t>() << " [" << format_number(r.at("s")[0].get<double>())
                << ", " << format_number(r.at("s")[1].get<double>()) << "]";
  } else if (row.pruned) {
    std::cout << " (pruned)";
  }
  std::cout << "\n";
}

}  // namespace

int run_query(const QueryArgs& args) {
  if (args.min_length && !std::isfinite(*args.min_length))
    throw InputError("--min-length", "must be a finite number");
  if (args.min_quality && !std::isfinite(*args.min_quality))
    throw InputError("--min-quality", "must be a finite number");
  std::uint64_t shown = 0, found = 0;
  const std::uint64_t matches =
      query_library({args.library, args.edges, args.min_length, args.top, args.min_quality}, [&](const QueryRow& row) {
        ++shown;
        found += row.status == "found";
        if (args.json)
          std::cout << row.line << "\n";
        else
          print_row(shown, row);
      });
  std::cerr << "query: " << shown << " of " << matches << " matching assignments\n";
  return found > 0 ? 0 : 1;
}

}  // namespace fcregions::cli
