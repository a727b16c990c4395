// The SQLite library (docs/library.md, "SQLite libraries"): one row per
// assignment, committed in batches, so an interrupted run loses at most the
// batch it was writing and never leaves a torn row.

#include <algorithm>
#include <chrono>
#include <optional>

#include "base/nearest_name.hpp"
#include "model/problem_json.hpp"
#include "library/library_sqlite.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "fcregions library 1";

// The keys of `meta`, as run_meta writes them.
const std::vector<std::string> kMetaKeys = {"format",  "object",      "fingers",     "method", "friction",
                                            "min_quality", "details", "shard_count", "shards"};

// A batch is committed after this many rows or this long, whichever comes
// first: an interruption loses at most that, and commits stay rare next to
// the rows (a commit per row would cost a journal write per row).
constexpr int kBatchRows = 256;
constexpr std::chrono::milliseconds kBatchTime{250};

class SqliteStore : public LibraryStore {
 public:
  SqliteStore(const std::string& path, const LibraryRun& run)
      : db_(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE), run_(run) {}

  Resumed resume() override {
    Resumed r;
    r.done.assign(run_.assignments, false);
    const Meta want = run_meta(run_), have = read_meta(db_);
    if (have.empty()) {
      create_library(db_, want);
    } else if (const std::string key = differing_key(have, want); !key.empty()) {
      throw FileError(db_.path(), InputError("meta." + key, "was written for another run (" +
                                                                (key == "object" ? "another object"
                                                                                 : key + " is " + have.at(key) +
                                                                                       ", this run's is " + want.at(key)) +
                                                                "); use another --out"));
    }
    db_.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    {
      Statement bad(db_, "SELECT id, edges FROM assignments WHERE status = 'found' AND certified = 0 ORDER BY id");
      while (bad.step()) r.uncertified.push_back("row " + bad.text(1));
    }
    if (!r.uncertified.empty())
      db_.exec(
          "BEGIN; DELETE FROM assignment_edges WHERE id IN (SELECT id FROM assignments WHERE status = 'found' AND "
          "certified = 0); DELETE FROM assignments WHERE status = 'found' AND certified = 0; COMMIT;");
    Statement rows(db_, "SELECT id, pruned, status FROM assignments");
    while (rows.step()) {
      const auto id = static_cast<std::uint64_t>(rows.integer(0));
      if (id >= run_.assignments || !run_.in_shard(id))
        throw FileError(db_.path(), InputError("assignments", "has row " + std::to_string(id) +
                                                                   ", not an assignment of this run"));
      r.done[id] = true;
      r.tally.add(rows.integer(1) != 0, rows.text(2));
    }
    insert_.emplace(db_,
                    "INSERT INTO assignments (id, edges, status, found, certified, pruned, min_length, method, "
                    "friction, regions, line) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
    insert_edge_.emplace(db_, "INSERT INTO assignment_edges (edge, id, fingers) VALUES (?1, ?2, ?3)");
    return r;
  }

  void add(std::uint64_t index, const json& line, const std::string& text) override {
    if (batch_ == 0) {
      db_.exec("BEGIN");
      batch_start_ = std::chrono::steady_clock::now();
    }
    const auto id = static_cast<std::int64_t>(index);
    const bool found = line.at("status") == "found", certified = line.at("certified") == true;
    insert_->bind(1, id)
        .bind(2, line.at("edges").dump())
        .bind(3, line.at("status").get<std::string>())
        .bind(4, std::int64_t{found && certified})
        .bind(5, std::int64_t{certified})
        .bind(6, std::int64_t{line.at("pruned") == true})
        .bind(7, line.at("min_length").get<double>())
        .bind(8, run_.method)
        .bind(9, run_.friction)
        .bind(10, line.at("regions").dump())
        .bind(11, text)
        .run();
    const std::vector<std::size_t> edges = line.at("edges").get<std::vector<std::size_t>>();
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && edges[j] == edges[i]) ++j;
      insert_edge_->bind(1, static_cast<std::int64_t>(edges[i]))
          .bind(2, id)
          .bind(3, static_cast<std::int64_t>(j - i))
          .run();
      i = j;
    }
    if (++batch_ >= kBatchRows || std::chrono::steady_clock::now() - batch_start_ >= kBatchTime) commit();
  }

  void finish(std::uint64_t top) override {
    commit();
    if (top == 0) return;
    const std::string keep =
        "(SELECT id FROM assignments ORDER BY " + std::string(kRankOrder) + " LIMIT " + std::to_string(top) + ")";
    db_.exec("BEGIN; DELETE FROM assignment_edges WHERE id NOT IN " + keep +
             "; DELETE FROM assignments WHERE id NOT IN " + keep + "; COMMIT;");
  }

 private:
  void commit() {
    if (batch_ == 0) return;
    db_.exec("COMMIT");
    batch_ = 0;
  }

  Database db_;
  LibraryRun run_;
  std::optional<Statement> insert_, insert_edge_;
  int batch_ = 0;  // rows in the open transaction
  std::chrono::steady_clock::time_point batch_start_;
};

}  // namespace

Meta run_meta(const LibraryRun& run) {
  return {{"format", kFormat},
          {"object", to_json(run.object).dump()},
          {"fingers", std::to_string(run.fingers)},
          {"method", run.method},
          {"friction", json(run.friction).dump()},
          {"min_quality", json(run.min_quality).dump()},
          {"details", to_string(run.details)},
          {"shard_count", std::to_string(run.shard.count)},
          {"shards", json::array({run.shard.index + 1}).dump()}};
}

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
  if (meta.count("format") == 0 || meta["format"] != kFormat)
    throw FileError(db.path(), InputError("meta.format", "is not '" + std::string(kFormat) + "'"));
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
  regions TEXT NOT NULL,         -- the line's regions, a JSON array
  line TEXT NOT NULL             -- the whole line, as the JSON Lines file has it
);
CREATE INDEX IF NOT EXISTS assignments_rank ON assignments (found DESC, min_length DESC, id);
CREATE INDEX IF NOT EXISTS assignments_status ON assignments (status);
CREATE INDEX IF NOT EXISTS assignments_run ON assignments (method, friction);
CREATE TABLE IF NOT EXISTS assignment_edges (
  edge INTEGER NOT NULL, id INTEGER NOT NULL, fingers INTEGER NOT NULL,  -- `fingers` fingers of row id on edge
  PRIMARY KEY (edge, id)
) WITHOUT ROWID;
CREATE INDEX IF NOT EXISTS assignment_edges_id ON assignment_edges (id);
)");
  Statement put(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  for (const auto& [key, value] : meta) put.bind(1, key).bind(2, value).run();
  db.exec("COMMIT");
}

std::string differing_key(const Meta& a, const Meta& b, const std::string& ignored) {
  for (const auto& [key, value] : b)
    if (key != ignored && (a.count(key) == 0 || a.at(key) != value)) return key;
  for (const auto& [key, value] : a)
    if (key != ignored && b.count(key) == 0) return key;
  return "";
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
