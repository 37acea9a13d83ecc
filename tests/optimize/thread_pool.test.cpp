// The thread pool runs every task of a batch once, batch after batch, and rethrows the failure
// of the lowest index.

#include <post/optimize/thread_pool.hpp>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

TEST_CASE("every task of every batch runs exactly once, on 1, 2 and 4 threads") {
  for (const std::size_t threads : {1u, 2u, 4u}) {
    post::ThreadPool pool(threads);
    CHECK(pool.size() == threads);
    for (int batch = 0; batch < 50; ++batch) {
      std::vector<std::atomic<int>> hits(37);
      pool.run(hits.size(), [&](std::size_t i) { ++hits[i]; });
      for (const auto& h : hits)
        CHECK(h == 1);
    }
  }
}

TEST_CASE("a failing task does not stop the others; the lowest index's exception is rethrown") {
  post::ThreadPool pool(2);
  std::vector<std::atomic<int>> hits(20);
  const auto batch = [&] {
    pool.run(hits.size(), [&](std::size_t i) {
      ++hits[i];
      if (i == 7 || i == 13) throw std::runtime_error("task " + std::to_string(i));
    });
  };
  CHECK_THROWS_WITH_AS(batch(), "task 7", std::runtime_error);
  for (const auto& h : hits)
    CHECK(h == 1);
  // The pool is usable after a failure.
  std::atomic<int> total{0};
  pool.run(10, [&](std::size_t) { ++total; });
  CHECK(total == 10);
}
