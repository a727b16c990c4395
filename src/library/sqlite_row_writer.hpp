#pragma once
// The rows of an SQLite library, inserted by a thread of their own
// (docs/library.md, "SQLite libraries"): the workers that solve assignments
// hand a row over and go on, instead of waiting, one at a time, while the
// database takes it. The thread commits in batches: after kBatchRows rows or
// kBatchTime, whichever comes first, so an interruption loses at most a
// batch (and the rows handed over and not yet inserted), never a torn row.
//
// Rows are handed over by copying their values into one buffer (RowBuffer),
// which the thread swaps for the one it has emptied: once both have grown
// to the size a batch needs, a row costs no allocation, and no memory one
// thread allocates is freed by another (which glibc's malloc serialises
// with the allocating thread's own allocations).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "library/sqlite.hpp"

namespace fcregions {

// One row of `assignments` and its rows of `assignment_edges`, as views:
// push() copies them.
struct LibraryRow {
  std::int64_t id = 0;
  std::string_view edges, status, line;
  std::string_view regions;  // only for a table that stores them (older libraries)
  bool found = false, certified = false, pruned = false;
  double min_length = 0.0;
  std::vector<std::pair<std::int64_t, std::int64_t>> on_edge;  // (edge, fingers on it)
};

// Rows handed over and not yet inserted: their texts one after the other in
// `text`, the rest in `rows` and `on_edge`.
struct RowBuffer {
  struct Row {
    std::int64_t id;
    double min_length;
    bool found, certified, pruned;
    std::size_t edges, status, line, regions, end;  // where each text begins in `text`; `end`: where the last ends
    std::size_t on_edge_begin, on_edge_end;
  };
  struct EdgeRow {
    std::int64_t edge, id, fingers;
  };
  std::string text;
  std::vector<Row> rows;
  std::vector<EdgeRow> on_edge;

  void add(const LibraryRow& row);
  // Puts the rows in the order of their ids, and their rows of `on_edge`
  // with them (`spare` is room for it, kept between calls).
  void sort_by_id(std::vector<EdgeRow>& spare);
  void clear() {
    text.clear();
    rows.clear();
    on_edge.clear();
  }
  std::string_view view(std::size_t begin, std::size_t end) const { return {text.data() + begin, end - begin}; }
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

  // Copies a row in; waits while too many wait already. Throws what the
  // thread failed with (FileError: the disk is full, say).
  void push(const LibraryRow& row);
  // Returns once every row handed over is committed; throws what the thread failed with.
  void close();

 private:
  void run();
  void insert(const RowBuffer& rows);
  void bind_row(Statement& insert, int tuple, const RowBuffer& rows, std::size_t k);
  void insert_edges(const RowBuffer& rows, std::size_t begin, std::size_t end);
  void commit();

  Database& db_;
  std::string method_;
  double friction_;
  bool stores_regions_;
  Statement insert_row_, insert_rows_, insert_edge_, insert_edges_;  // one row, or many, a run
  std::mutex mutex_;
  std::condition_variable changed_;
  RowBuffer waiting_;  // guarded by mutex_
  std::vector<RowBuffer::EdgeRow> sorted_edges_;  // the thread's, for RowBuffer::sort_by_id
  bool closing_ = false;
  std::exception_ptr failure_;
  int batch_ = 0;  // rows in the open transaction (the thread's own)
  std::chrono::steady_clock::time_point batch_start_;
  std::thread thread_;  // last: started once the rest is ready
};

}  // namespace fcregions
