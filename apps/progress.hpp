#pragma once
// One status line on a terminal's stderr for long runs: the stage, items done of those planned, and the
// time left at the stage's rate so far. Thread-safe (stages report from worker threads) and throttled.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace pcsd::cli {

class ProgressLine {
 public:
  explicit ProgressLine(std::FILE* out) : out_(out) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { clear(); }

  void update(const std::string& stage, std::size_t done, std::size_t total) {
    const auto now = Clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    const bool new_stage = stage != stage_;
    if (new_stage) stage_ = stage, stage_start_ = now, done_at_start_ = done;
    if (!new_stage && now - last_print_ < std::chrono::milliseconds(250) && done != total) return;
    last_print_ = now;
    std::string line = stage;
    if (total > 0) {
      line += fmt::format(": {} of {} ({:.0f}%)", done, total, 100.0 * static_cast<double>(done) / static_cast<double>(total));
      const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
      const std::size_t progressed = done - done_at_start_;
      if (progressed > 0 && done < total && elapsed > 1.0)
        line += ", " + left(elapsed * static_cast<double>(total - done) / static_cast<double>(progressed));
    } else {
      line += "...";
    }
    fmt::print(out_, "\r\033[K{}", line);
    std::fflush(out_);
    shown_ = true;
  }

  /// Erases the line (before the summary or an error message is printed).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!shown_) return;
    fmt::print(out_, "\r\033[K");
    std::fflush(out_);
    shown_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static std::string left(double seconds) {
    const long s = static_cast<long>(seconds + 0.5);
    return s < 60 ? fmt::format("about {} s left", s) : fmt::format("about {} min {:02} s left", s / 60, s % 60);
  }

  std::FILE* out_;
  std::mutex mutex_;
  std::string stage_;
  Clock::time_point stage_start_{}, last_print_{};
  std::size_t done_at_start_ = 0;
  bool shown_ = false;
};

}  // namespace pcsd::cli
