#pragma once
/// \file
/// \brief Runs independent tasks on a few threads; each task writes only its own result, so
/// results do not depend on the number of threads.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace post {

/// \brief Calls `task(i)` for i in [0, n) on `threads` threads (the caller's among them), each
/// taking the next undone index. The first exception a task throws (the lowest index among
/// those thrown) is rethrown once all have finished.
template <class Task>
void parallel_for(std::size_t n, std::size_t threads, const Task& task) {
  std::atomic<std::size_t> next{0};
  std::mutex guard;
  std::exception_ptr failure;
  std::size_t failed_at = n;
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(guard);
        if (i < failed_at) {
          failed_at = i;
          failure = std::current_exception();
        }
      }
    }
  };
  const std::size_t helpers = threads > 1 ? std::min(threads, n) - 1 : 0;
  {
    std::vector<std::jthread> pool;
    pool.reserve(helpers);
    for (std::size_t t = 0; t < helpers; ++t)
      pool.emplace_back(work);
    work();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace post
