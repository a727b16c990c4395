// The SQLite library (docs/library.md, "SQLite libraries"): one row per
// assignment, committed in batches, so an interrupted run loses at most the
// batch it was writing and never leaves a torn row. The rank index is built
// once the rows are in, at the end of the run: kept up to date row by row,
// each commit would rewrite as many of its pages as it has rows.

#include <algorithm>
#include <chrono>
#include <optional>

#include "base/nearest_name.hpp"
#include "library/library_sqlite.hpp"

#include "library/library_lock.hpp"
#include "library/library_meta.hpp"
#include "library/sqlite_row_writer.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

// SQLite's largest page: a commit writes each page it touched as one frame
// (two system calls), and a row of a library is about a kilobyte.
constexpr int kPageBytes = 65536;
// WAL pages between checkpoints: 64 MB, as SQLite's default of 1000 pages
// of 4 KiB is 4 MB (a page rewritten by many commits reaches the database
// once per checkpoint, and each checkpoint flushes to the disk).
constexpr int kCheckpointPages = 1024;
// The page cache, in KiB: a thousand pages, for the paths to the last
// leaves that rows are appended to (SQLite's default is 2000 KiB: 31 pages).
constexpr int kCacheKiB = 65536;

// The keys of `meta`, as run_meta writes them, and the finished run's record.
const std::vector<std::string> kMetaKeys = {"format",      "object",  "fingers",     "method", "friction",
                                            "min_quality", "details", "shard_count", "shards", "finished"};

// The message of a library whose meta is another run's.
FileError another_run(const std::string& path, const std::string& key, const Meta& have, const Meta& want) {
  const std::string what = key == "object" ? "another object" : key + " is " + have.at(key) + ", this run's is " + want.at(key);
  return FileError(path, InputError("meta." + key, "was written for another run (" + what + "); use another --out"));
}

// Whether the table holds `regions` itself (libraries written before it
// was a column generated from `line`).
bool stores_regions(Database& db) {
  Statement column(db, "SELECT hidden FROM pragma_table_xinfo('assignments') WHERE name = 'regions'");
  return column.step() && column.integer(0) == 0;
}

class SqliteStore : public LibraryStore {
 public:
  // The lock first, and released last: closing a descriptor of the file
  // drops SQLite's own locks on it, so the lock's closes after SQLite's.
  SqliteStore(const std::string& path, const LibraryRun& run)
      : lock_(LibraryLock::of_path(path)), db_(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE), run_(run) {}

  Resumed resume() override {
    Resumed r;
    r.done.assign(run_.assignments, false);
    Meta have = read_meta(db_);
    const Meta want = run_meta(run_);
    std::optional<Finished> finished;
    const auto record = have.find("finished");
    const bool recorded = record != have.end();
    if (recorded) {
      finished = parse_finished(record->second);
      have.erase(record);
    }
    if (have.empty()) {
      create_library(db_, want);
    } else if (const std::string key = differing_key(have, want); !key.empty()) {
      throw another_run(db_.path(), key, have, want);
    }
    db_.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA wal_autocheckpoint=" +
             std::to_string(kCheckpointPages) + "; PRAGMA cache_size=-" + std::to_string(kCacheKiB) + ";");
    if (finished && finished->covers(run_.top)) {
      // A finished run's library: nothing to solve, and its counts are the
      // run's. (It holds no uncertified rows: a run writes none, and drops
      // those it resumes.)
      r.done.assign(run_.assignments, true);
      r.tally = finished->tally;
      rows_ = finished->top == 0 ? finished->tally.lines : std::min(finished->top, finished->tally.lines);
      finished_ = true;
    } else {
      if (recorded) db_.exec("DELETE FROM meta WHERE key = 'finished'");
      read_rows(r);
    }
    tally_ = r.tally;
    stores_regions_ = stores_regions(db_);
    writer_.emplace(db_, run_.method, run_.friction, stores_regions_);
    return r;
  }

  void add(std::uint64_t index, const json& line, const std::string& text) override {
    LibraryRow row;
    row.id = static_cast<std::int64_t>(index);
    row.edges = line.at("edges").dump();
    row.status = line.at("status").get<std::string>();
    row.certified = line.at("certified") == true;
    row.found = row.status == "found" && row.certified;
    row.pruned = line.at("pruned") == true;
    row.min_length = line.at("min_length").get<double>();
    row.line = text;
    if (stores_regions_) row.regions = line.at("regions").dump();
    const std::vector<std::size_t> edges = line.at("edges").get<std::vector<std::size_t>>();
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && edges[j] == edges[i]) ++j;
      row.on_edge.emplace_back(static_cast<std::int64_t>(edges[i]), static_cast<std::int64_t>(j - i));
      i = j;
    }
    tally_.add(row.pruned, row.status);
    ++rows_;
    writer_->push(std::move(row));
  }

  void finish() override {
    writer_->close();
    writer_.reset();
    const bool drops = run_.top > 0 && run_.top < rows_;
    if (finished_ && !drops) return;  // a finished run does nothing again
    create_indices(db_);
    db_.exec("BEGIN");
    if (drops) {
      const std::string keep = "(SELECT id FROM assignments ORDER BY " + std::string(kRankOrder) + " LIMIT " +
                               std::to_string(run_.top) + ")";
      db_.exec("DELETE FROM assignment_edges WHERE id NOT IN " + keep + "; DELETE FROM assignments WHERE id NOT IN " +
               keep + ";");
    }
    Statement record(db_, "INSERT OR REPLACE INTO meta (key, value) VALUES ('finished', ?1)");
    record.bind(1, finished_text({drops ? run_.top : 0, tally_})).run();
    db_.exec("COMMIT");
  }

 private:
  // The rows there: their assignments are done, but for rows found and not
  // certified (a bug's output), which are deleted to be solved again.
  void read_rows(Resumed& r) {
    {
      Statement rows(db_, "SELECT id, pruned, status, certified FROM assignments ORDER BY id");
      while (rows.step()) {
        const auto id = static_cast<std::uint64_t>(rows.integer(0));
        if (id >= run_.assignments || !run_.in_shard(id))
          throw FileError(db_.path(), InputError("assignments", "has row " + std::to_string(id) +
                                                                     ", not an assignment of this run"));
        const std::string status = rows.text(2);
        if (status == "found" && rows.integer(3) == 0) {
          r.uncertified.push_back("row " + json(assignment_at(id, run_.object.polygon.size(), run_.fingers)).dump());
          continue;
        }
        r.done[id] = true;
        r.tally.add(rows.integer(1) != 0, status);
        ++rows_;
      }
    }
    if (!r.uncertified.empty())
      db_.exec(
          "BEGIN; DELETE FROM assignment_edges WHERE id IN (SELECT id FROM assignments WHERE status = 'found' AND "
          "certified = 0); DELETE FROM assignments WHERE status = 'found' AND certified = 0; COMMIT;");
  }

  LibraryLock lock_;
  Database db_;
  LibraryRun run_;
  std::optional<SqliteRowWriter> writer_;  // from resume to finish
  bool stores_regions_ = false;
  bool finished_ = false;  // the library is its run's, finished: nothing is added
  std::uint64_t rows_ = 0;  // in the table
  Tally tally_;             // of every line answered, kept or not
};

}  // namespace

Meta read_meta(Database& db) {
  Meta meta;
  {
    Statement exists(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
    exists.step();
    if (exists.integer(0) == 0) return meta;
  }
  Statement rows(db, "SELECT key, value FROM meta");
  while (rows.step()) {
    const std::string key = rows.text(0);
    if (std::find(kMetaKeys.begin(), kMetaKeys.end(), key) == kMetaKeys.end())
      throw FileError(db.path(), InputError("meta." + key, unknown_name_message(key, kMetaKeys)));
    meta[key] = rows.text(1);
  }
  if (meta.count("format") == 0 || meta["format"] != kLibraryFormat)
    throw FileError(db.path(), InputError("meta.format", "is not '" + std::string(kLibraryFormat) + "'"));
  // A library written before meta recorded min_quality was solved with its object's, else 0.
  // (A malformed object stays 0 here and differs from every run's object.)
  if (meta.count("min_quality") == 0) {
    const json object = json::parse(meta["object"], nullptr, false);
    const bool has = object.is_object() && object.contains("min_quality") && object["min_quality"].is_number();
    meta["min_quality"] = json(has ? object["min_quality"].get<double>() : 0.0).dump();
  }
  return meta;
}

void create_library(Database& db, const Meta& meta) {
  db.exec("PRAGMA page_size=" + std::to_string(kPageBytes));  // a new database's; no other's changes
  db.exec(R"(BEGIN;
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS assignments (
  id INTEGER PRIMARY KEY,        -- assignment_index(edges): the lexicographic position
  edges TEXT NOT NULL,           -- the sorted edge list, a JSON array
  status TEXT NOT NULL,          -- found, none or refused
  found INTEGER NOT NULL,        -- 1: status found and certified
  certified INTEGER NOT NULL,
  pruned INTEGER NOT NULL,
  min_length REAL NOT NULL,
  method TEXT NOT NULL,
  friction REAL NOT NULL,
  -- the line's regions, a JSON array, read from the line (not stored twice)
  regions TEXT GENERATED ALWAYS AS (json_extract(line, '$.regions')) VIRTUAL,
  line TEXT NOT NULL             -- the whole line, as the JSON Lines file has it
);
CREATE TABLE IF NOT EXISTS assignment_edges (
  edge INTEGER NOT NULL, id INTEGER NOT NULL, fingers INTEGER NOT NULL,  -- `fingers` fingers of row id on edge
  PRIMARY KEY (id, edge)         -- in the order rows come: appended, not inserted
) WITHOUT ROWID;
)");
  Statement put(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  for (const auto& [key, value] : meta) put.bind(1, key).bind(2, value).run();
  db.exec("COMMIT");
}

void create_indices(Database& db) {
  db.exec("BEGIN; CREATE INDEX IF NOT EXISTS assignments_rank ON assignments (" + std::string(kRankOrder) +
          "); CREATE INDEX IF NOT EXISTS assignment_edges_edge ON assignment_edges (edge, fingers, id); COMMIT;");
}

bool is_sqlite_path(const std::string& path) {
  auto ends = [&](const std::string& tail) {
    return path.size() > tail.size() && path.compare(path.size() - tail.size(), tail.size(), tail) == 0;
  };
  return ends(".sqlite") || ends(".db");
}

std::unique_ptr<LibraryStore> sqlite_store(const std::string& path, const LibraryRun& run) {
  return std::make_unique<SqliteStore>(path, run);
}

}  // namespace fcregions
