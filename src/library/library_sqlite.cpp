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
// The page cache, in KiB: 128 pages, room for a batch's (SqliteRowWriter:
// 4096 rows of about a kilobyte, and their rows of assignment_edges) and the
// paths to the last leaves they are appended to. Rows are appended, so the
// cache is not read again; a larger one only costs memory that each new page
// touches for the first time (measured: with 64 MiB, a thousand pages, the
// row writer took half as long again, bench/RESULTS.md "Library formats").
constexpr int kCacheKiB = 8192;

// The keys of `meta`, as run_meta writes them, and the finished run's record.
const std::vector<std::string> kMetaKeys = {"format",  "object",      "fingers", "method",   "friction", "min_quality",
                                            "details", "shard_count", "shards",  "max_turn", "finished"};

// The message of a library whose meta is another run's.
FileError another_run(const std::string& path, const std::string& key, const Meta& have, const Meta& want) {
  // max_turn is only on runs on faces: one side may lack it.
  auto value = [&](const Meta& m) { return m.count(key) ? m.at(key) : std::string("absent (a library on edges)"); };
  const std::string what = key == "object" ? "another object" : key + " is " + value(have) + ", this run's is " + value(want);
  return FileError(path, InputError("meta." + key, "was written for another run (" + what + "); use another --out"));
}

// What the table's `regions` column is: none (a library being written),
// generated from `line` (a finished one), or stored (libraries written
// before it was generated).
enum class RegionsColumn { none, generated, stored };
RegionsColumn regions_column(Database& db) {
  Statement column(db, "SELECT hidden FROM pragma_table_xinfo('assignments') WHERE name = 'regions'");
  if (!column.step()) return RegionsColumn::none;
  return column.integer(0) == 0 ? RegionsColumn::stored : RegionsColumn::generated;
}

class SqliteStore : public LibraryStore {
 public:
  // The lock first, and released last: closing a descriptor of the file
  // drops SQLite's own locks on it, so the lock's closes after SQLite's.
  // The connection without SQLite's own mutex (NOMUTEX): one thread uses it
  // at a time (this one, and from resume to finish the row writer's), and
  // the mutex would be taken by every call, several per row.
  SqliteStore(const std::string& path, const LibraryRun& run)
      : lock_(LibraryLock::of_path(path)),
        db_(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX),
        run_(run) {}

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
    const RegionsColumn regions = regions_column(db_);
    // A generated column is computed by every insert (SQLite checks each
    // column of a new row), which would parse every line once more: it is
    // dropped while rows are added, and added back at the end (both change
    // the schema only, not the rows).
    if (regions == RegionsColumn::generated && !finished_) db_.exec("ALTER TABLE assignments DROP COLUMN regions");
    stores_regions_ = regions == RegionsColumn::stored;
    writer_.emplace(db_, run_.method, run_.friction, stores_regions_);
    return r;
  }

  // Runs on the workers' side, one at a time: the row is read off the line
  // without converting its fields (no allocation once row_ has grown).
  void add(std::uint64_t index, const json& line, const std::string& text) override {
    const std::string& status = line.at("status").get_ref<const std::string&>();
    row_.id = static_cast<std::int64_t>(index);
    row_.status = status;
    row_.certified = line.at("certified") == true;
    row_.found = status == "found" && row_.certified;
    row_.pruned = line.at("pruned") == true;
    row_.min_length = line.at("min_length").get<double>();
    row_.line = text;
    if (stores_regions_) regions_ = line.at("regions").dump();
    row_.regions = regions_;
    // The edge list as its JSON (sorted numbers: "[3,3,7]"), and its runs
    // of equal edges; with faces, the faces' list and their first edges.
    edges_.clear();
    row_.on_edge.clear();
    auto on = [this](std::int64_t e) {
      if (!row_.on_edge.empty() && row_.on_edge.back().first == e)
        ++row_.on_edge.back().second;
      else
        row_.on_edge.emplace_back(e, 1);
    };
    if (run_.faces.empty()) {
      for (const json& edge : line.at("edges")) {
        const auto e = edge.get<std::int64_t>();
        edges_ += edges_.empty() ? '[' : ',';
        edges_ += std::to_string(e);
        on(e);
      }
      edges_ += edges_.empty() ? "[]" : "]";
    } else {
      edges_ = line.at("assigned_faces").dump();
      for (const json& face : line.at("assigned_faces")) on(face[0].get<std::int64_t>());
    }
    row_.edges = edges_;
    tally_.add(row_.pruned, status);
    ++rows_;
    writer_->push(row_);
  }

  void finish() override {
    writer_->close();
    writer_.reset();
    const bool drops = run_.top > 0 && run_.top < rows_;
    if (finished_ && !drops) return;  // a finished run does nothing again
    complete_schema(db_);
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
          r.uncertified.push_back("row " + assignment_text(run_, id));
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
  LibraryRow row_;                         // add's, kept for the room its parts have grown
  std::string edges_, regions_;            // the texts row_ views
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
  edges TEXT NOT NULL,           -- the sorted edge list, a JSON array (library --faces: of faces [first, last])
  status TEXT NOT NULL,          -- found, none or refused
  found INTEGER NOT NULL,        -- 1: status found and certified
  certified INTEGER NOT NULL,
  pruned INTEGER NOT NULL,
  min_length REAL NOT NULL,
  method TEXT NOT NULL,
  friction REAL NOT NULL,
  line TEXT NOT NULL             -- the whole line, as the JSON Lines file has it
);  -- and regions, once the rows are in (complete_schema)
CREATE TABLE IF NOT EXISTS assignment_edges (
  edge INTEGER NOT NULL, id INTEGER NOT NULL, fingers INTEGER NOT NULL,  -- `fingers` fingers of row id on edge (or on the face it begins)
  PRIMARY KEY (id, edge)         -- in the order rows come: appended, not inserted
) WITHOUT ROWID;
)");
  Statement put(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  for (const auto& [key, value] : meta) put.bind(1, key).bind(2, value).run();
  db.exec("COMMIT");
}

void complete_schema(Database& db) {
  db.exec("BEGIN; CREATE INDEX IF NOT EXISTS assignments_rank ON assignments (" + std::string(kRankOrder) +
          "); CREATE INDEX IF NOT EXISTS assignment_edges_edge ON assignment_edges (edge, fingers, id);");
  // The line's regions, a JSON array, read from the line (not stored twice).
  if (regions_column(db) == RegionsColumn::none)
    db.exec("ALTER TABLE assignments ADD COLUMN regions TEXT GENERATED ALWAYS AS (json_extract(line, '$.regions')) "
            "VIRTUAL");
  db.exec("COMMIT");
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
