#pragma once
// The rows of an SQLite library, inserted by a thread of their own
// (docs/library.md, "SQLite libraries"): the workers that solve assignments
// hand a row over and go on, instead of waiting, one at a time, while the
// database takes it. The thread commits in batches: after kBatchRows rows or
// kBatchTime, whichever comes first, so an interruption loses at most a
// batch (and the rows handed over and not yet inserted), never a torn row.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "library/sqlite.hpp"

namespace fcregions {

// One row of `assignments` and its rows of `assignment_edges`.
struct LibraryRow {
  std::int64_t id = 0;
  std::string edges, status, line;
  bool found = false, certified = false, pruned = false;
  double min_length = 0.0;
  std::optional<std::string> regions;                         // for a table that stores them (older libraries)
  std::vector<std::pair<std::int64_t, std::int64_t>> on_edge;  // (edge, fingers on it)
};

class SqliteRowWriter {
 public:
  // Inserts into `db`, which no one else uses until close(); `method` and
  // `friction` are every row's.
  SqliteRowWriter(Database& db, std::string method, double friction, bool stores_regions);
  // Stops the thread: rows not committed are lost, as at an interruption.
  ~SqliteRowWriter();
  SqliteRowWriter(const SqliteRowWriter&) = delete;
  SqliteRowWriter& operator=(const SqliteRowWriter&) = delete;

  // Hands a row over; waits while too many wait already. Throws what the
  // thread failed with (FileError: the disk is full, say).
  void push(LibraryRow&& row);
  // Returns once every row handed over is committed; throws what the thread failed with.
  void close();

 private:
  void run();
  void insert(const LibraryRow& row);
  void commit();

  Database& db_;
  std::string method_;
  double friction_;
  Statement insert_, insert_edge_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<LibraryRow> waiting_;
  std::size_t waiting_bytes_ = 0;
  bool closing_ = false;
  std::exception_ptr failure_;
  int batch_ = 0;  // rows in the open transaction (the thread's own)
  std::chrono::steady_clock::time_point batch_start_;
  std::thread thread_;  // last: started once the rest is ready
};

}  // namespace fcregions
