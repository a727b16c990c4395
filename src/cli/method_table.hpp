#pragma once
// The table of several methods' results on one problem, one row a method
// in aligned columns: `solve --method all`'s, and `compare`'s with each
// result's ratio to global's.

#include <iostream>
#include <optional>
#include <vector>

#include "fcregions/result.hpp"
#include "format.hpp"

namespace fcregions::cli {

// `ratios`, when given, one per result (nothing: no ratio), as a last column.
inline void print_method_table(const std::vector<Result>& results,
                               const std::vector<std::optional<double>>* ratios = nullptr) {
  constexpr std::size_t kMethod = 9, kStatus = 7, kLength = 12, kMs = 10;  // "heuristic", "refused"
  std::cout << align_left("method", kMethod) << "  " << align_left("status", kStatus) << "  "
            << align_right("min length", kLength) << "  " << align_right("ms", kMs) << "  certified"
            << (ratios ? "  ratio to global" : "") << "\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const Result& r = results[k];
    const std::string length = r.status == Status::refused ? "-" : format_number(r.min_length(), 8);
    std::cout << align_left(r.method, kMethod) << "  " << align_left(to_string(r.status), kStatus) << "  "
              << align_right(length, kLength) << "  " << align_right(format_number(r.seconds * 1e3, 3), kMs) << "  "
              << (r.status != Status::found ? "-" : r.certified ? "yes" : "NO");
    if (ratios && k < ratios->size()) {
      const std::string certified = r.status != Status::found ? "-" : r.certified ? "yes" : "NO";
      std::cout << std::string(9 - certified.size(), ' ') << "  "
                << ((*ratios)[k] ? format_number(*(*ratios)[k], 6) : std::string("-"));
    }
    std::cout << "\n";
  }
}

}  // namespace fcregions::cli
