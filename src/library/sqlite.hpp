#pragma once
// A thin RAII layer over SQLite's C API for the library commands. Every
// SQLite error is thrown as FileError naming the database's file (bad input:
// not a database, another run's, cannot be written).

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "base/file_error.hpp"

namespace fcregions {

class Database {
 public:
  // SQLITE_OPEN_READONLY, or READWRITE | CREATE.
  Database(const std::string& path, int flags) : path_(path) {
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      // A handle that failed to open is still SQLite's to release, and a
      // throwing constructor runs no destructor.
      try {
        fail("cannot be opened");
      } catch (...) {
        sqlite3_close_v2(db_);
        db_ = nullptr;
        throw;
      }
    }
    sqlite3_busy_timeout(db_, kBusyMilliseconds);
  }
  ~Database() { sqlite3_close_v2(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql) {
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) fail("");
  }
  [[noreturn]] void fail(const std::string& what) const {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    throw FileError(path_, InputError("", what.empty() ? message : what + ": " + message));
  }
  sqlite3* get() const { return db_; }
  const std::string& path() const { return path_; }

 private:
  // Another process holding a lock (a reader of a running library) is waited for this long.
  static constexpr int kBusyMilliseconds = 10'000;
  std::string path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) db.fail("");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based, as in SQL's ?1.
  Statement& bind(int i, std::int64_t value) { return check(sqlite3_bind_int64(stmt_, i, value)); }
  Statement& bind(int i, double value) { return check(sqlite3_bind_double(stmt_, i, value)); }
  // The text is copied: `value` may end before the statement runs.
  Statement& bind(int i, const std::string& value) {
    return check(sqlite3_bind_text(stmt_, i, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT));
  }
  // The text is not copied: `value` must last until the statement has run (run()).
  Statement& bind_lasting(int i, std::string_view value) {
    return check(sqlite3_bind_text(stmt_, i, value.data(), static_cast<int>(value.size()), SQLITE_STATIC));
  }
  // True when a row is ready; false when done.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) db_.fail("");
    return false;
  }
  // Runs a statement that returns no rows, and makes it ready to run again.
  void run() {
    while (step()) {
    }
    sqlite3_reset(stmt_);
  }
  void reset() { sqlite3_reset(stmt_); }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  std::string text(int column) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column))) : std::string();
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) db_.fail("");
    return *this;
  }
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace fcregions
