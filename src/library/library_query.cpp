// The query of a library (docs/library.md, "Queries"): the checks every
// query takes, then the reader of the library's format.

#include "library/library_query.hpp"

#include <cmath>

#include "fcregions/error.hpp"
#include "library/library_query_readers.hpp"
#include "library/library_store.hpp"

namespace fcregions {

std::map<std::size_t, std::size_t> fingers_on(const LibraryQuery& query) {
  std::map<std::size_t, std::size_t> on;
  for (std::size_t e : query.edges) ++on[e];
  return on;
}

std::optional<std::map<std::size_t, std::size_t>> fingers_on_places(
    const std::map<std::size_t, std::size_t>& on, const std::function<std::optional<std::size_t>(std::size_t)>& place_of) {
  std::map<std::size_t, std::size_t> by_place;
  for (const auto& [edge, count] : on) {
    const std::optional<std::size_t> place = place_of(edge);
    if (!place) return std::nullopt;
    by_place[*place] += count;
  }
  return by_place;
}

void check_edges(const LibraryQuery& query, std::size_t fingers, std::size_t edge_count, const std::string& edges) {
  if (query.edges.size() > fingers)
    throw InputError(query.edges_field, "asks for " + std::to_string(query.edges.size()) +
                                            " fingers; the library's assignments have " + std::to_string(fingers));
  for (std::size_t e : query.edges)
    if (e >= edge_count) throw InputError(query.edges_field, std::to_string(e) + " is not an edge of " + edges);
}

std::string missing_lines(std::uint64_t held, std::uint64_t expected, const std::string& of,
                          const std::string& causes) {
  if (held == expected) return "";
  if (held > expected)
    return "holds " + std::to_string(held) + " lines for the " + std::to_string(expected) + " assignments of " + of +
           ": some assignment is there more than once";
  return "holds " + std::to_string(held) + " of the " + std::to_string(expected) + " assignments of " + of +
         ": a partial library (" + causes + ")";
}

QueryAnswer query_library(const LibraryQuery& query, const OnRow& on_row) {
  // Lengths and epsilon are >= 0: a negative bound is a typo, not "all" (as the CLI's parser says).
  auto bound = [](const std::optional<double>& x) { return !x || (std::isfinite(*x) && *x >= 0); };
  if (!bound(query.min_length)) throw InputError("min_length", "must be a finite number >= 0");
  if (!bound(query.min_quality)) throw InputError("min_quality", "must be a finite number >= 0");
  return is_sqlite_path(query.library) ? query_sqlite(query, on_row) : query_jsonl(query, on_row);
}

}  // namespace fcregions
