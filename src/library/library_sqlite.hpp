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
// `assignments` has no `regions` column yet: complete_schema adds it.
void create_library(Database& db, const Meta& meta);
// When the rows are in (a run's end, a merge's): the rank and edge indices,
// and the `regions` column generated from `line`. Both would cost every
// insert before (an index rewrites its pages; a generated column is
// computed by every insert, parsing the line).
void complete_schema(Database& db);

// The rank order of rows, as ranks_before: found first, longer min_length,
// then the assignment index (the edge lists' lexicographic order).
inline constexpr const char* kRankOrder = "found DESC, min_length DESC, id";

}  // namespace fcregions
