#pragma once
// The SQLite library's schema and run record (docs/library.md, "SQLite
// libraries"), shared by `library --out LIB.sqlite`, `library-merge` and
// `query`.

#include <string>

#include "library/library_meta.hpp"
#include "library/sqlite.hpp"

namespace fcregions {

// The `meta` table (library_meta.hpp's keys, and `finished` once the run
// has finished): empty when the database has no library in it yet; throws
// FileError when it is not an SQLite file, or another format's. A library
// written before meta held min_quality gets its object's min_quality, else 0.
Meta read_meta(Database& db);
// The tables, created if missing, and `meta` written, in one transaction.
void create_library(Database& db, const Meta& meta);
// The rank index, when the rows are in (a run's end, a merge's).
void create_indices(Database& db);

// The rank order of rows, as ranks_before: found first, longer min_length,
// then the assignment index (the edge lists' lexicographic order).
inline constexpr const char* kRankOrder = "found DESC, min_length DESC, id";

}  // namespace fcregions
