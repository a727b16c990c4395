// fcregions query: the best assignments of an SQLite library that match
// (docs/library.md, "Queries").

#include <cmath>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "format.hpp"
#include "library_sqlite.hpp"

namespace fcregions::cli {

using nlohmann::json;

int run_query(const QueryArgs& args) {
  if (args.min_length && !std::isfinite(*args.min_length))
    throw InputError("--min-length", "must be a finite number");
  Database db(args.library, SQLITE_OPEN_READONLY);
  if (read_meta(db).empty()) throw FileError(args.library, InputError("", "is not an SQLite library (no meta table)"));

  // Each distinct edge, and how many of the fingers it must hold at least.
  std::map<std::size_t, std::int64_t> fingers_on;
  for (std::size_t e : args.edges) ++fingers_on[e];
  std::string where = " WHERE 1";
  if (args.min_length) where += " AND min_length >= ?1";
  for (std::size_t k = 0; k < fingers_on.size(); ++k)
    where += " AND id IN (SELECT id FROM assignment_edges WHERE edge = ?" + std::to_string(2 + 2 * k) +
             " AND fingers >= ?" + std::to_string(3 + 2 * k) + ")";
  auto bind = [&](Statement& s) {
    if (args.min_length) s.bind(1, *args.min_length);
    int i = 2;
    for (const auto& [edge, count] : fingers_on) {
      s.bind(i++, static_cast<std::int64_t>(edge));
      s.bind(i++, count);
    }
  };
  Statement count(db, "SELECT count(*) FROM assignments" + where);
  bind(count);
  count.step();
  const std::int64_t matches = count.integer(0);

  std::string sql = "SELECT line, edges, status, min_length, regions, pruned FROM assignments" + where +
                    " ORDER BY " + kRankOrder;
  if (args.top > 0) sql += " LIMIT " + std::to_string(args.top);
  Statement rows(db, sql);
  bind(rows);
  std::int64_t shown = 0, found = 0;
  while (rows.step()) {
    ++shown;
    const std::string status = rows.text(2);
    found += status == "found";
    if (args.json) {
      std::cout << rows.text(0) << "\n";
      continue;
    }
    std::cout << shown << "  " << rows.text(1) << "  " << status;
    if (status == "found") {
      std::cout << "  min_length " << format_number(rows.real(3));
      for (const json& r : json::parse(rows.text(4)))
        std::cout << "  e" << r.at("edge").get<std::size_t>() << " [" << format_number(r.at("s")[0].get<double>())
                  << ", " << format_number(r.at("s")[1].get<double>()) << "]";
    } else if (rows.integer(5) != 0) {
      std::cout << " (pruned)";
    }
    std::cout << "\n";
  }
  std::cerr << "query: " << shown << " of " << matches << " matching assignments\n";
  return found > 0 ? 0 : 1;
}

}  // namespace fcregions::cli
