#pragma once
/// \file
/// \brief A fixed set of threads that run batches of independent tasks; each task writes only
/// its own result, so results do not depend on the number of threads.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace post {

/// \brief `threads - 1` workers that, with the calling thread, run `run(n, task)`: task(i) for
/// i in [0, n), each thread taking the next undone index. The threads live as long as the pool,
/// so a batch costs no thread start.
class ThreadPool {
 public:
  explicit ThreadPool(std::size_t threads) {
    for (std::size_t t = 1; t < std::max<std::size_t>(threads, 1); ++t)
      workers_.emplace_back([this](std::stop_token stop) { serve(stop); });
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool() {
    for (auto& worker : workers_)
      worker.request_stop();
    wake_.notify_all();
  }

  std::size_t size() const { return workers_.size() + 1; }

  /// \brief Runs task(i) for every i in [0, n) and returns when all are done. The exception of
  /// the lowest index that threw, if any, is rethrown then.
  template <class Task>
  void run(std::size_t n, const Task& task) {
    if (n == 0) return;
    {
      const std::lock_guard lock(mutex_);
      batch_ = {n, &task, [](const void* f, std::size_t i) { (*static_cast<const Task*>(f))(i); }};
      next_ = 0;
      busy_ = workers_.size();
      failed_at_ = n;
      failure_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    work();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  struct Batch {
    std::size_t n = 0;
    const void* task = nullptr;
    void (*call)(const void*, std::size_t) = nullptr;
  };

  void work() {
    for (std::size_t i = next_++; i < batch_.n; i = next_++) {
      try {
        batch_.call(batch_.task, i);
      } catch (...) {
        const std::lock_guard lock(mutex_);
        if (i < failed_at_) {
          failed_at_ = i;
          failure_ = std::current_exception();
        }
      }
    }
  }

  void serve(std::stop_token stop) {
    std::size_t seen = 0;
    while (true) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop.stop_requested() || generation_ != seen; });
        if (stop.stop_requested()) return;
        seen = generation_;
      }
      work();
      const std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }

  std::vector<std::jthread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Batch batch_;
  std::atomic<std::size_t> next_{0};
  std::size_t busy_ = 0, generation_ = 0, failed_at_ = 0;
  std::exception_ptr failure_;
};

}  // namespace post
