// fcregions library-merge: SQLite shards of one run into one library
// (docs/library.md, "Shards").

#include <filesystem>
#include <iostream>
#include <set>

#include "base/replace_file.hpp"
#include "commands.hpp"
#include "library/library_lock.hpp"
#include "library/library_sqlite.hpp"

namespace fcregions::cli {

using nlohmann::json;

namespace {

// What SQLite writes beside a database it changes: the merge's temporary
// has a rollback journal while it is written.
const std::vector<std::string> kSqliteCompanions = {"-journal", "-wal", "-shm"};

// The empty file the lock created at OUT, removed (while the lock is still
// held: declared after it) unless the merge was committed over it: a
// refused merge leaves no OUT.
class CreatedByLock {
 public:
  CreatedByLock(const std::string& path, bool created) : path_(path), created_(created) {}
  ~CreatedByLock() {
    std::error_code ec;
    if (created_ && !committed_ && std::filesystem::is_regular_file(path_, ec) &&
        std::filesystem::file_size(path_, ec) == 0)
      std::filesystem::remove(path_, ec);
  }
  CreatedByLock(const CreatedByLock&) = delete;
  CreatedByLock& operator=(const CreatedByLock&) = delete;
  void committed() { committed_ = true; }

 private:
  std::string path_;
  bool created_, committed_ = false;
};

}  // namespace

int run_library_merge(const std::string& out, const std::vector<std::string>& shards) {
  // OUT's lock, as `library` takes it (library/library_lock.hpp): a merge
  // into a library a run is writing is refused, and no run starts on OUT
  // while it is merged. The lock creates OUT empty; an empty OUT (a killed
  // merge's, or a run's that wrote nothing) is no library, and is replaced.
  check_replaceable(out);  // before the lock creates it
  const bool existed = std::filesystem::exists(out);
  LibraryLock lock = LibraryLock::of_path(out, "merge into another file");
  CreatedByLock created(out, !existed);
  if (std::filesystem::file_size(out) > 0) throw FileError(out, InputError("", "exists; merge into a new file"));
  // A killed merge's temporary, and its journal: under the lock, no merge is writing them.
  remove_stale_temporaries(out, kSqliteCompanions);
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

  // Written beside, then renamed (base/replace_file.hpp): an interrupted
  // merge leaves no library at OUT, only the lock's empty file and its
  // temporary, which the next merge removes.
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
  // The lock moves to the merged file before it takes OUT's name.
  LibraryLock merged_lock = LibraryLock::of_descriptor(file.fd(), out);
  file.commit();
  created.committed();
  lock = std::move(merged_lock);
  std::cerr << "library-merge: " << shards.size() << " files, " << rows << " assignments, shards "
            << json(covered).dump() << " of " << count << (complete ? " (complete)" : "") << "\n";
  return 0;
}

}  // namespace fcregions::cli
