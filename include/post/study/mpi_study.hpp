#pragma once
/// \file
/// \brief A study's runs across MPI processes (and machines): each process takes the next
/// undone run from a counter that process 0 holds (one-sided `MPI_Fetch_and_op`, so the load
/// balances itself), and every process gets all results back in run order. Include it only in a
/// program built with MPI; the rest of the library does not need it.

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "post/core/error.hpp"
#include "post/study/monte_carlo.hpp"
#include "post/study/progress_line.hpp"

namespace post {

namespace detail {

/// Throws `InputError` on every process unless all give the same values `mine` (the study's
/// fingerprint, its run range and the result's size).
inline void require_same_study(MPI_Comm comm, const std::uint64_t (&mine)[4]) {
  std::uint64_t low[4], high[4];
  MPI_Allreduce(mine, low, 4, MPI_UINT64_T, MPI_MIN, comm);
  MPI_Allreduce(mine, high, 4, MPI_UINT64_T, MPI_MAX, comm);
  static const char* const what[4] = {"study (its seed, inputs or distributions)", "first run", "number of runs",
                                      "result's size"};
  for (int i = 0; i < 4; ++i) {
    if (low[i] != high[i]) {
      throw InputError("the MPI processes disagree on the " + std::string(what[i]) + " (values from " +
                           std::to_string(low[i]) + " to " + std::to_string(high[i]) + ")",
                       "give every process the same study and run range (build them from the same input)");
    }
  }
}

/// Throws on every process the error of the lowest run that failed on any (`failed` is this
/// process's lowest, or the largest index for none; `message` its text).
inline void rethrow_lowest_failure(MPI_Comm comm, std::uint64_t failed, const std::string& message) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  struct {
    long index;
    int rank;
  } mine{failed == std::numeric_limits<std::uint64_t>::max() ? std::numeric_limits<long>::max()
                                                             : static_cast<long>(failed),
         rank},
      lowest{};
  MPI_Allreduce(&mine, &lowest, 1, MPI_LONG_INT, MPI_MINLOC, comm);
  if (lowest.index == std::numeric_limits<long>::max()) return;
  unsigned long length = message.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG, lowest.rank, comm);
  std::string text(length, '\0');
  if (rank == lowest.rank) text = message;
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, lowest.rank, comm);
  throw DomainError(
      "run " + std::to_string(lowest.index) + " failed on MPI process " + std::to_string(lowest.rank) + ": " + text,
      "replay that run alone (its values are the study's draw for it) to see where it fails");
}

}  // namespace detail

/// \brief The results of runs `first` to `first + count - 1` of `study` on the processes of
/// `comm`, in run order on every process: `fly(k, values)` as `run_study`'s, one run at a time
/// per process. `Result` must be trivially copyable (a struct or `std::array` of the outputs).
/// Collective: every process calls it with the same study and range (checked: `InputError`
/// otherwise); the error of the lowest run that failed is thrown on every process. `progress`,
/// when given, counts the runs claimed by all processes as this process sees them, and all of
/// them once gathered.
template <StudyDesign Study, class Fly>
auto run_study_mpi(MPI_Comm comm, const Study& study, std::uint64_t first, std::size_t count, const Fly& fly,
                   ProgressLine* progress = nullptr) {
  using Result = std::invoke_result_t<const Fly&, std::uint64_t, const std::vector<double>&>;
  static_assert(std::is_trivially_copyable_v<Result>, "an MPI study's result is sent as bytes");
  const std::uint64_t agreed[4] = {study.fingerprint(), first, count, sizeof(Result)};
  detail::require_same_study(comm, agreed);
  int rank = 0, processes = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &processes);

  // The shared counter of claimed runs, on process 0.
  std::uint64_t* counter = nullptr;
  MPI_Win window;
  MPI_Win_allocate(rank == 0 ? sizeof(std::uint64_t) : 0, sizeof(std::uint64_t), MPI_INFO_NULL, comm, &counter,
                   &window);
  if (rank == 0) *counter = 0;
  MPI_Barrier(comm);

  std::vector<std::uint64_t> mine;
  std::vector<Result> results;
  std::uint64_t failed = std::numeric_limits<std::uint64_t>::max();
  std::string failure;
  const std::uint64_t one = 1;
  MPI_Win_lock_all(0, window);
  while (true) {
    std::uint64_t next = 0;
    MPI_Fetch_and_op(&one, &next, MPI_UINT64_T, 0, 0, MPI_SUM, window);
    MPI_Win_flush(0, window);
    if (next >= count) break;
    if (progress) progress->reached(static_cast<std::size_t>(next) + 1);
    const std::uint64_t run = first + next;
    try {
      results.push_back(fly(run, study.draw(run)));
      mine.push_back(next);
    } catch (const std::exception& e) {
      if (next < failed) {
        failed = next;
        failure = e.what();
      }
    }
  }
  MPI_Win_unlock_all(window);
  MPI_Win_free(&window);
  detail::rethrow_lowest_failure(comm, failed == std::numeric_limits<std::uint64_t>::max() ? failed : first + failed,
                                 failure);

  // Every process's runs and results, to every process, placed in run order.
  const int local = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(processes)), offsets(counts.size());
  MPI_Allgather(&local, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (std::size_t p = 1; p < counts.size(); ++p)
    offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<std::uint64_t> runs(count);
  MPI_Allgatherv(mine.data(), local, MPI_UINT64_T, runs.data(), counts.data(), offsets.data(), MPI_UINT64_T, comm);
  std::vector<Result> gathered(count);
  MPI_Datatype bytes;
  MPI_Type_contiguous(static_cast<int>(sizeof(Result)), MPI_BYTE, &bytes);
  MPI_Type_commit(&bytes);
  MPI_Allgatherv(results.data(), local, bytes, gathered.data(), counts.data(), offsets.data(), bytes, comm);
  MPI_Type_free(&bytes);
  std::vector<Result> ordered(count);
  for (std::size_t i = 0; i < count; ++i)
    ordered[runs[i]] = gathered[i];
  if (progress) progress->reached(count);
  return ordered;
}

}  // namespace post
