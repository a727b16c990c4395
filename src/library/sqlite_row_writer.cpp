#include "library/sqlite_row_writer.hpp"

#include <algorithm>

namespace fcregions {
namespace {

// A batch is committed after this many rows or this long, whichever comes
// first. Each commit writes every page its rows touched to the WAL (with
// the last, partly filled leaf of each table), so commits stay rare next to
// the rows; an interruption loses at most a batch.
constexpr int kBatchRows = 4096;
constexpr std::chrono::milliseconds kBatchTime{250};
// The texts of the rows handed over and not yet inserted, in bytes: beyond
// this a worker waits for the thread (the memory a slow disk may take).
constexpr std::size_t kWaitingBytes = std::size_t{64} << 20;
// The thread is woken when this many rows wait, or looks every kLook: a
// wake-up per row would cost a switch of threads per row.
constexpr std::size_t kWakeRows = 4096;
constexpr std::chrono::milliseconds kLook{125};

// Rows are inserted kRowsPerInsert at a time, and rows of assignment_edges
// kEdgesPerInsert at a time (the rest one by one): each run of a statement
// opens its table's cursor and seeks the table's end once, which costs more
// than a row (measured: a third of the thread's time with one row a run).
constexpr std::size_t kRowsPerInsert = 16;
constexpr std::size_t kEdgesPerInsert = 64;

// INSERT INTO `table` (`columns`) VALUES with `rows` tuples of `width` parameters.
std::string insert_sql(const std::string& table, const std::string& columns, int width, std::size_t rows) {
  std::string sql = "INSERT INTO " + table + " (" + columns + ") VALUES ";
  for (std::size_t r = 0; r < rows; ++r) {
    sql += r == 0 ? "(" : ", (";
    for (int c = 0; c < width; ++c) sql += c == 0 ? "?" : ", ?";
    sql += ")";
  }
  return sql;
}
std::string insert_rows_sql(bool stores_regions, std::size_t rows) {
  return insert_sql("assignments",
                    std::string("id, edges, status, found, certified, pruned, min_length, method, friction, line") +
                        (stores_regions ? ", regions" : ""),
                    stores_regions ? 11 : 10, rows);
}
std::string insert_edges_sql(std::size_t rows) { return insert_sql("assignment_edges", "edge, id, fingers", 3, rows); }

}  // namespace

void RowBuffer::add(const LibraryRow& row) {
  Row r{row.id, row.min_length, row.found, row.certified, row.pruned, 0, 0, 0, 0, 0, on_edge.size(), 0};
  r.edges = text.size();
  text += row.edges;
  r.status = text.size();
  text += row.status;
  r.line = text.size();
  text += row.line;
  r.regions = text.size();
  text += row.regions;
  r.end = text.size();
  for (const auto& [edge, fingers] : row.on_edge) on_edge.push_back({edge, row.id, fingers});
  r.on_edge_end = on_edge.size();
  rows.push_back(r);
}

// Rows come in about the order of their ids (the workers take assignments
// in that order, and finish them in another); inserted in that order, each
// row is appended to the last leaf of each table, and a full leaf is left
// full (SQLite starts a new one). A row inserted before the last of a full
// leaf splits it instead, spreading the cells over the leaf's neighbours:
// that moves and rewrites three pages, and leaves them partly empty.
void RowBuffer::sort_by_id(std::vector<EdgeRow>& spare) {
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  spare.clear();
  for (Row& r : rows) {
    const std::size_t begin = spare.size();
    spare.insert(spare.end(), on_edge.begin() + static_cast<std::ptrdiff_t>(r.on_edge_begin),
                 on_edge.begin() + static_cast<std::ptrdiff_t>(r.on_edge_end));
    r.on_edge_begin = begin;
    r.on_edge_end = spare.size();
  }
  std::swap(on_edge, spare);
}

SqliteRowWriter::SqliteRowWriter(Database& db, std::string method, double friction, bool stores_regions)
    : db_(db),
      method_(std::move(method)),
      friction_(friction),
      stores_regions_(stores_regions),
      insert_row_(db, insert_rows_sql(stores_regions, 1)),
      insert_rows_(db, insert_rows_sql(stores_regions, kRowsPerInsert)),
      insert_edge_(db, insert_edges_sql(1)),
      insert_edges_(db, insert_edges_sql(kEdgesPerInsert)),
      thread_([this] { run(); }) {}

SqliteRowWriter::~SqliteRowWriter() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    waiting_.clear();
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SqliteRowWriter::push(const LibraryRow& row) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || waiting_.text.size() < kWaitingBytes; });
  if (failure_) std::rethrow_exception(failure_);
  waiting_.add(row);
  const bool wake = waiting_.rows.size() >= kWakeRows;
  lock.unlock();
  if (wake) changed_.notify_all();
}

void SqliteRowWriter::close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (failure_) std::rethrow_exception(failure_);
}

// Takes what waits (swapping buffers: the one it emptied goes back),
// inserts it in the order of the ids (RowBuffer::sort_by_id), and commits a batch when it is full, when its time is up,
// and at the end.
void SqliteRowWriter::run() {
  try {
    RowBuffer taken;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!(closing_ && waiting_.rows.empty())) {
      if (waiting_.rows.size() < kWakeRows && !closing_) {
        changed_.wait_for(lock, kLook, [&] { return closing_ || waiting_.rows.size() >= kWakeRows; });
      }
      taken.clear();
      std::swap(taken, waiting_);
      lock.unlock();
      changed_.notify_all();  // room for the workers
      taken.sort_by_id(sorted_edges_);
      insert(taken);
      if (batch_ > 0 && std::chrono::steady_clock::now() - batch_start_ >= kBatchTime) commit();
      lock.lock();
    }
    lock.unlock();
    commit();
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex_);
    failure_ = std::current_exception();
    waiting_.clear();
    changed_.notify_all();
  }
}

void SqliteRowWriter::insert(const RowBuffer& rows) {
  for (std::size_t begin = 0; begin < rows.rows.size();) {
    if (batch_ == 0) {
      db_.exec("BEGIN");
      batch_start_ = std::chrono::steady_clock::now();
    }
    // As many rows as the batch has room for, by whole statements where they fill one.
    const std::size_t end = std::min(rows.rows.size(), begin + static_cast<std::size_t>(kBatchRows - batch_));
    std::size_t k = begin;
    for (; k + kRowsPerInsert <= end; k += kRowsPerInsert) {
      for (std::size_t r = 0; r < kRowsPerInsert; ++r) bind_row(insert_rows_, static_cast<int>(r), rows, k + r);
      insert_rows_.run();
    }
    for (; k < end; ++k) {
      bind_row(insert_row_, 0, rows, k);
      insert_row_.run();
    }
    insert_edges(rows, rows.rows[begin].on_edge_begin, rows.rows[end - 1].on_edge_end);
    batch_ += static_cast<int>(end - begin);
    begin = end;
    if (batch_ >= kBatchRows) commit();
  }
}

// The texts are not copied by the binding: the buffer outlasts the statement's run.
void SqliteRowWriter::bind_row(Statement& insert, int tuple, const RowBuffer& rows, std::size_t k) {
  const RowBuffer::Row& row = rows.rows[k];
  const int at = tuple * (stores_regions_ ? 11 : 10);
  insert.bind(at + 1, row.id)
      .bind_lasting(at + 2, rows.view(row.edges, row.status))
      .bind_lasting(at + 3, rows.view(row.status, row.line))
      .bind(at + 4, std::int64_t{row.found})
      .bind(at + 5, std::int64_t{row.certified})
      .bind(at + 6, std::int64_t{row.pruned})
      .bind(at + 7, row.min_length)
      .bind_lasting(at + 8, method_)
      .bind(at + 9, friction_)
      .bind_lasting(at + 10, rows.view(row.line, row.regions));
  if (stores_regions_) insert.bind_lasting(at + 11, rows.view(row.regions, row.end));
}

// The rows of assignment_edges of rows.on_edge[begin, end).
void SqliteRowWriter::insert_edges(const RowBuffer& rows, std::size_t begin, std::size_t end) {
  auto bind = [&](Statement& insert, int tuple, const RowBuffer::EdgeRow& e) {
    insert.bind(3 * tuple + 1, e.edge).bind(3 * tuple + 2, e.id).bind(3 * tuple + 3, e.fingers);
  };
  std::size_t k = begin;
  for (; k + kEdgesPerInsert <= end; k += kEdgesPerInsert) {
    for (std::size_t r = 0; r < kEdgesPerInsert; ++r) bind(insert_edges_, static_cast<int>(r), rows.on_edge[k + r]);
    insert_edges_.run();
  }
  for (; k < end; ++k) {
    bind(insert_edge_, 0, rows.on_edge[k]);
    insert_edge_.run();
  }
}

void SqliteRowWriter::commit() {
  if (batch_ == 0) return;
  db_.exec("COMMIT");
  batch_ = 0;
}

}  // namespace fcregions
