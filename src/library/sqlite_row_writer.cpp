#include "library/sqlite_row_writer.hpp"

namespace fcregions {
namespace {

// A batch is committed after this many rows or this long, whichever comes
// first. Each commit writes every page its rows touched to the WAL (with
// the last, partly filled leaf of each table), so commits stay rare next to
// the rows; an interruption loses at most a batch.
constexpr int kBatchRows = 4096;
constexpr std::chrono::milliseconds kBatchTime{250};
// The lines of the rows handed over and not yet inserted, in bytes: beyond
// this a worker waits for the thread (the memory a slow disk may take).
constexpr std::size_t kWaitingBytes = std::size_t{64} << 20;
// The thread is woken when this many rows wait, or looks every kLook: a
// wake-up per row would cost a switch of threads per row.
constexpr std::size_t kWakeRows = 4096;
constexpr std::chrono::milliseconds kLook{125};

std::string insert_sql(bool stores_regions) {
  return std::string("INSERT INTO assignments (id, edges, status, found, certified, pruned, min_length, method, "
                     "friction, line") +
         (stores_regions ? ", regions" : "") + ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10" +
         (stores_regions ? ", ?11" : "") + ")";
}

}  // namespace

SqliteRowWriter::SqliteRowWriter(Database& db, std::string method, double friction, bool stores_regions)
    : db_(db),
      method_(std::move(method)),
      friction_(friction),
      insert_(db, insert_sql(stores_regions)),
      insert_edge_(db, "INSERT INTO assignment_edges (edge, id, fingers) VALUES (?1, ?2, ?3)"),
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

void SqliteRowWriter::push(LibraryRow&& row) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || waiting_bytes_ < kWaitingBytes; });
  if (failure_) std::rethrow_exception(failure_);
  waiting_bytes_ += row.line.size();
  waiting_.push_back(std::move(row));
  const bool wake = waiting_.size() >= kWakeRows;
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

// Takes what waits, inserts it, and commits a batch when it is full, when
// its time is up, and at the end.
void SqliteRowWriter::run() {
  try {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!(closing_ && waiting_.empty())) {
      if (waiting_.size() < kWakeRows && !closing_) {
        changed_.wait_for(lock, kLook, [&] { return closing_ || waiting_.size() >= kWakeRows; });
      }
      std::deque<LibraryRow> taken;
      taken.swap(waiting_);
      waiting_bytes_ = 0;
      lock.unlock();
      changed_.notify_all();  // room for the workers
      for (const LibraryRow& row : taken) insert(row);
      if (batch_ > 0 && std::chrono::steady_clock::now() - batch_start_ >= kBatchTime) commit();
      lock.lock();
    }
    lock.unlock();
    commit();
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex_);
    failure_ = std::current_exception();
    waiting_.clear();
    waiting_bytes_ = 0;
    changed_.notify_all();
  }
}

void SqliteRowWriter::insert(const LibraryRow& row) {
  if (batch_ == 0) {
    db_.exec("BEGIN");
    batch_start_ = std::chrono::steady_clock::now();
  }
  insert_.bind(1, row.id)
      .bind(2, row.edges)
      .bind(3, row.status)
      .bind(4, std::int64_t{row.found})
      .bind(5, std::int64_t{row.certified})
      .bind(6, std::int64_t{row.pruned})
      .bind(7, row.min_length)
      .bind(8, method_)
      .bind(9, friction_)
      .bind_lasting(10, row.line);
  if (row.regions) insert_.bind(11, *row.regions);
  insert_.run();
  for (const auto& [edge, fingers] : row.on_edge) insert_edge_.bind(1, edge).bind(2, row.id).bind(3, fingers).run();
  if (++batch_ >= kBatchRows) commit();
}

void SqliteRowWriter::commit() {
  if (batch_ == 0) return;
  db_.exec("COMMIT");
  batch_ = 0;
}

}  // namespace fcregions
