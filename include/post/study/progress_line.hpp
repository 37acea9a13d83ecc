#pragma once
/// \file
/// \brief The progress line of a long study: runs done, runs per second and the time left,
/// rewritten in place at most once a second.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <ostream>
#include <string>
#include <utility>

namespace post {

/// \brief Counts finished runs from any thread and rewrites `"\r<label>: 350/1000 runs, 812
/// runs/s, 0.8 s left"` on `out` when `interval` has passed since it last did; `finish()` ends
/// the line with the total time.
class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;

  ProgressLine(std::ostream& out, std::string label, std::size_t total,
               Clock::duration interval = std::chrono::seconds(1))
      : out_(out), label_(std::move(label)), total_(total), interval_(interval), start_(Clock::now()), shown_(start_) {}

  /// One more run is done (callable concurrently).
  void completed() { note(++done_); }

  /// At least `done` runs are done (the runs an MPI study's processes have claimed).
  void reached(std::size_t done) {
    std::size_t seen = done_;
    while (seen < done && !done_.compare_exchange_weak(seen, done)) {
    }
    note(done);
  }

  /// Writes the last line: all runs, their rate and the time they took.
  void finish() {
    const std::lock_guard lock(mutex_);
    show(done_, Clock::now(), true);
  }

  std::size_t done() const { return done_; }

 private:
  void note(std::size_t done) {
    const Clock::time_point now = Clock::now();
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock || now - shown_ < interval_) return;
    shown_ = now;
    show(done, now, false);
  }

  void show(std::size_t done, Clock::time_point now, bool last) {
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    char text[160];
    if (last) {
      std::snprintf(text, sizeof text, "\r%s: %zu/%zu runs, %.1f runs/s, %.1f s\n", label_.c_str(), done, total_, rate,
                    elapsed);
    } else {
      const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
      std::snprintf(text, sizeof text, "\r%s: %zu/%zu runs, %.1f runs/s, %.1f s left  ", label_.c_str(), done, total_,
                    rate, left);
    }
    out_ << text << std::flush;
  }

  std::ostream& out_;
  std::string label_;
  std::size_t total_;
  Clock::duration interval_;
  Clock::time_point start_;
  Clock::time_point shown_;
  std::atomic<std::size_t> done_ = 0;
  std::mutex mutex_;
};

}  // namespace post
