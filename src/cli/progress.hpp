#pragma once
// A one-line progress bar on stderr (count, rate, ETA), drawn only when
// stderr is a terminal and at most ten times a second; silent otherwise.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace fcregions::cli {

class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), shown_(::isatty(2) == 1) {}
  ~Progress() {
    if (shown_ && drawn_) std::fputs("\r\033[K", stderr);
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void step() {
    ++done_;
    if (!shown_) return;
    const auto now = Clock::now();
    if (drawn_ && done_ < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    drawn_ = true;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
    const int eta = rate > 0 ? static_cast<int>((total_ - done_) / rate + 0.5) : 0;
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu  %.1f/s  ETA %d:%02d \033[K", bar.c_str(), done_, total_, rate,
                 eta / 60, eta % 60);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  std::size_t done_ = 0;
  bool shown_;
  bool drawn_ = false;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

}  // namespace fcregions::cli
