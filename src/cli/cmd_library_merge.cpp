// fcregions library-merge: SQLite shards of one run into one library
// (docs/library.md, "Shards").

#include <filesystem>
#include <iostream>
#include <set>

#include "base/replace_file.hpp"
#include "commands.hpp"
#include "library/library_sqlite.hpp"

namespace fcregions::cli {

using nlohmann::json;

int run_library_merge(const std::string& out, const std::vector<std::string>& shards) {
  if (std::filesystem::exists(out)) throw FileError(out, InputError("", "exists; merge into a new file"));
  Meta merged;
  std::set<std::size_t> covered;  // 1-based shard numbers
  for (const std::string& shard : shards) {
    Database db(shard, SQLITE_OPEN_READONLY);
    Meta meta = read_meta(db);
    if (meta.empty()) throw FileError(shard, InputError("", "is not an SQLite library (no meta table)"));
    meta.erase("finished");  // each shard's own run's end; the merge has not finished a run
    if (merged.empty()) merged = meta;
    if (const std::string key = differing_key(meta, merged, "shards"); !key.empty())
      throw FileError(shard, InputError("meta." + key, "differs from " + shards.front() +
                                                           "'s: a shard of another run"));
    for (std::size_t i : json::parse(meta.at("shards")).get<std::vector<std::size_t>>())
      if (!covered.insert(i).second)
        throw FileError(shard, InputError("meta.shards", "has shard " + std::to_string(i) + ", as another file does"));
  }
  const std::size_t count = std::stoul(merged.at("shard_count"));
  const bool complete = covered.size() == count;
  merged["shards"] = complete ? "[1]" : json(covered).dump();
  if (complete) merged["shard_count"] = "1";

  // Written beside, then renamed (base/replace_file.hpp): an interrupted merge leaves no OUT.
  Replacement file(out);
  std::int64_t rows = 0;
  {
    Database db(file.temporary(), SQLITE_OPEN_READWRITE);
    create_library(db, merged);
    for (const std::string& shard : shards) {
      Statement attach(db, "ATTACH DATABASE ?1 AS shard");
      attach.bind(1, shard).run();
      // Named columns: `regions` is generated from `line` (stored in the shards of older builds).
      const std::string columns = "id, edges, status, found, certified, pruned, min_length, method, friction, line";
      db.exec("BEGIN; INSERT INTO assignments (" + columns + ") SELECT " + columns +
              " FROM shard.assignments; INSERT INTO assignment_edges (edge, id, fingers) SELECT edge, id, fingers "
              "FROM shard.assignment_edges; COMMIT; DETACH DATABASE shard;");
    }
    complete_schema(db);
    Statement total(db, "SELECT count(*) FROM assignments");
    total.step();
    rows = total.integer(0);
  }
  file.commit();
  std::cerr << "library-merge: " << shards.size() << " files, " << rows << " assignments, shards "
            << json(covered).dump() << " of " << count << (complete ? " (complete)" : "") << "\n";
  return 0;
}

}  // namespace fcregions::cli
