#pragma once
/// \file
/// \brief Monte Carlo runs of a dispersion study on the thread pool: run k flies the study's
/// draws for k, the threads take the next undone run, and the results come back in run order,
/// the same on any number of threads.

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "post/optimize/thread_pool.hpp"
#include "post/study/dispersion_study.hpp"

namespace post {

/// \brief The results of runs `first` to `first + count - 1` of `study`, in run order:
/// `fly(k, values)` for run k with its drawn `values` (one per dispersed input), on `pool`'s
/// threads. `fly` must be callable concurrently (it owns its trajectory); the exception of the
/// lowest run that threw is rethrown after the others have finished.
template <class Fly>
auto run_dispersed(const DispersionStudy& study, std::uint64_t first, std::size_t count, ThreadPool& pool,
                   const Fly& fly) {
  using Result = std::invoke_result_t<const Fly&, std::uint64_t, const std::vector<double>&>;
  std::vector<Result> results(count);
  pool.run(count, [&](std::size_t i) {
    const std::uint64_t run = first + i;
    results[i] = fly(run, study.draw(run));
  });
  return results;
}

}  // namespace post
