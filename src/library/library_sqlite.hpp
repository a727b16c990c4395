#pragma once
// The SQLite library's schema and run record (docs/library.md, "SQLite
// libraries"), shared by `library --out LIB.sqlite`, `library-merge` and
// `query`.

#include <map>
#include <string>

#include "library/library_store.hpp"
#include "library/sqlite.hpp"

namespace fcregions {

// The `meta` table: what run the rows belong to. Keys: format, object (the
// object's JSON), fingers, method, friction, details, shard_count and shards
// (the 1-based shards the rows cover, a JSON array).
using Meta = std::map<std::string, std::string>;
Meta run_meta(const LibraryRun& run);
// Empty when the database has no library in it yet; throws FileError when
// it is not an SQLite file, or another format's. A library written before
// meta held min_quality gets its object's min_quality, else 0.
Meta read_meta(Database& db);
// The tables and indices, created if missing, and `meta` written, in one transaction.
void create_library(Database& db, const Meta& meta);
// The first key (in key order) whose value differs, or "" when none does, ignoring `ignored`.
std::string differing_key(const Meta& a, const Meta& b, const std::string& ignored = "");

// The rank order of rows, as ranks_before: found first, longer min_length,
// then the assignment index (the edge lists' lexicographic order).
inline constexpr const char* kRankOrder = "found DESC, min_length DESC, id";

}  // namespace fcregions
