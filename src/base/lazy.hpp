#pragma once
// Lazy<T>: a value made on its first use, once, by whichever thread asks
// first (the others wait for it), then read without a lock.
//
// Why not std::call_once: glibc's pthread_once, under it, ends every first
// call with a futex wake system call, waiters or not; a solve at twelve
// fingers made three such values and paid about 1.5 us for them (perf,
// `__pthread_once_slow`, 4 % of the solve). An uncontended mutex makes no
// system call.

#include <atomic>
#include <mutex>
#include <optional>
#include <utility>

namespace fcregions {

template <class T>
class Lazy {
 public:
  // The value, made by make() if it is not yet.
  template <class Make>
  const T& get(Make&& make) {
    if (!made_.load(std::memory_order_acquire)) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!made_.load(std::memory_order_relaxed)) {
        value_.emplace(std::forward<Make>(make)());
        made_.store(true, std::memory_order_release);
      }
    }
    return *value_;
  }
  // Whether it has been made; then made_value() reads it.
  bool made() const { return made_.load(std::memory_order_acquire); }
  const T& made_value() const { return *value_; }

 private:
  std::atomic<bool> made_{false};
  std::mutex mutex_;
  std::optional<T> value_;
};

}  // namespace fcregions
