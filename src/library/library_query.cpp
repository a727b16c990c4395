// The query of an SQLite library (docs/library.md, "Queries").

#include "library/library_query.hpp"

#include <cmath>
#include <map>

#include "library/library_sqlite.hpp"

namespace fcregions {

std::uint64_t query_library(const LibraryQuery& query, const std::function<void(const QueryRow&)>& on_row) {
  if (query.min_length && !std::isfinite(*query.min_length))
    throw InputError("min_length", "must be a finite number");
  if (query.min_quality && !std::isfinite(*query.min_quality))
    throw InputError("min_quality", "must be a finite number");
  Database db(query.library, SQLITE_OPEN_READONLY);
  if (read_meta(db).empty()) throw FileError(query.library, InputError("", "is not an SQLite library (no meta table)"));

  // Each distinct edge, and how many of the fingers it must hold at least.
  std::map<std::size_t, std::int64_t> fingers_on;
  for (std::size_t e : query.edges) ++fingers_on[e];
  std::string where = " WHERE 1";
  if (query.min_length) where += " AND min_length >= ?1";
  // Lines without regions have no quality: NULL, which no bound passes.
  if (query.min_quality) where += " AND json_extract(line, '$.quality.epsilon') >= ?2";
  for (std::size_t k = 0; k < fingers_on.size(); ++k)
    where += " AND id IN (SELECT id FROM assignment_edges WHERE edge = ?" + std::to_string(3 + 2 * k) +
             " AND fingers >= ?" + std::to_string(4 + 2 * k) + ")";
  auto bind = [&](Statement& s) {
    if (query.min_length) s.bind(1, *query.min_length);
    if (query.min_quality) s.bind(2, *query.min_quality);
    int i = 3;
    for (const auto& [edge, count] : fingers_on) {
      s.bind(i++, static_cast<std::int64_t>(edge));
      s.bind(i++, count);
    }
  };
  Statement count(db, "SELECT count(*) FROM assignments" + where);
  bind(count);
  count.step();
  const auto matches = static_cast<std::uint64_t>(count.integer(0));

  std::string sql = "SELECT line, edges, status, min_length, regions, pruned FROM assignments" + where +
                    " ORDER BY " + kRankOrder;
  if (query.top > 0) sql += " LIMIT " + std::to_string(query.top);
  Statement rows(db, sql);
  bind(rows);
  while (rows.step())
    on_row({rows.text(0), rows.text(1), rows.text(2), rows.real(3), rows.text(4), rows.integer(5) != 0});
  return matches;
}

}  // namespace fcregions
