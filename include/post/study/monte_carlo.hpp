#pragma once
/// \file
/// \brief A study's runs on the thread pool: run k flies the study's values for k, the threads
/// take the next undone run, and the results come back in run order, the same on any number of
/// threads. A dispersion study and a parameter sweep run alike.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "post/optimize/thread_pool.hpp"
#include "post/study/progress_line.hpp"

namespace post {

/// \brief A study design: `s.draw(k)` gives run k's values of its `s.size()` inputs, a pure
/// function of k; `s.fingerprint()` identifies the design (`DispersionStudy`, `ParameterSweep`).
template <class S>
concept StudyDesign = requires(const S& s, std::uint64_t k) {
  { s.size() } -> std::convertible_to<std::size_t>;
  { s.draw(k) } -> std::same_as<std::vector<double>>;
  { s.fingerprint() } -> std::same_as<std::uint64_t>;
};

/// \brief The results of runs `first` to `first + count - 1` of `study`, in run order:
/// `fly(k, values)` for run k with its `values` (one per input), on `pool`'s threads, each run
/// counted on `progress` when given. `fly` must be callable concurrently (it owns its
/// trajectory); the exception of the lowest run that threw is rethrown after the others finish.
template <StudyDesign Study, class Fly>
auto run_study(const Study& study, std::uint64_t first, std::size_t count, ThreadPool& pool, const Fly& fly,
               ProgressLine* progress = nullptr) {
  using Result = std::invoke_result_t<const Fly&, std::uint64_t, const std::vector<double>&>;
  std::vector<Result> results(count);
  pool.run(count, [&](std::size_t i) {
    const std::uint64_t run = first + i;
    results[i] = fly(run, study.draw(run));
    if (progress) progress->completed();
  });
  return results;
}

}  // namespace post
