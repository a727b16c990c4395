#pragma once
// The rows of an SQLite library (docs/library.md, "SQLite libraries"),
// inserted on the side of the worker that solved them, as a JSON Lines file
// appends its lines (the library's workers call push() one at a time). A
// row's values are copied into a buffer (RowBuffer), and the buffer is
// inserted kInsertRows rows at a time, by statements of many rows each;
// the rows are committed in batches, after kBatchRows rows or kBatchTime,
// whichever comes first, so an interruption loses at most a batch, never a
// torn row. Once the buffer has grown to its size a row costs no
// allocation.
//
// (An earlier version inserted on a thread of its own, so that workers never
// waited for the database: on two cores busy with two workers that third
// thread made the run slower, not faster; bench/RESULTS.md, "Library
// formats".)

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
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
  SqliteRowWriter(const SqliteRowWriter&) = delete;
  SqliteRowWriter& operator=(const SqliteRowWriter&) = delete;

  // Copies a row in; inserts the rows waiting once kInsertRows wait, and
  // commits the batch when it is full or its time is up. Throws FileError
  // (the disk is full, say).
  void push(const LibraryRow& row);
  // Inserts the rows waiting and commits. (Rows not committed when the
  // writer is destroyed without close() are lost, as at an interruption.)
  void close();

 private:
  void insert(const RowBuffer& rows);
  void bind_row(Statement& insert, int tuple, const RowBuffer& rows, std::size_t k);
  void insert_edges(const RowBuffer& rows, std::size_t begin, std::size_t end);
  void commit();

  Database& db_;
  std::string method_;
  double friction_;
  bool stores_regions_;
  Statement insert_row_, insert_rows_, insert_edge_, insert_edges_;  // one row, or many, a run
  RowBuffer waiting_;  // rows copied in, not yet inserted
  int batch_ = 0;      // rows in the open transaction
  std::chrono::steady_clock::time_point batch_start_;
};

}  // namespace fcregions
