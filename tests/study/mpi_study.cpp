// A study on MPI processes (run under `mpirun -np 2`): the sample ascent's dispersed runs
// bit-identical to 1 and 2 threads; processes that disagree on the study refused on every
// process; the lowest failed run reported on every process.

#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>
#include <mpi.h>

#include <post/study/mpi_study.hpp>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "ascent_dispersions_case.hpp"

namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

}  // namespace

TEST_CASE("a dispersion study flies bit-identical results on 1 thread, 2 threads and 2 processes") {
  const post::DispersionStudy study = ascent_dispersions::study();
  const auto simulator = sample_ascent::simulator();
  const ascent_dispersions::Trajectory trajectory(simulator, sample_ascent::phases(), study,
                                                  ascent_dispersions::options());
  const auto fly = [&](std::uint64_t, const std::vector<double>& v) { return ascent_dispersions::fly(trajectory, v); };
  constexpr std::size_t kRuns = 24;
  const auto shared = post::run_study_mpi(MPI_COMM_WORLD, study, 100, kRuns, fly);
  post::ThreadPool one(1), two(2);
  const auto serial = post::run_study(study, 100, kRuns, one, fly);
  const auto parallel = post::run_study(study, 100, kRuns, two, fly);
  REQUIRE(shared.size() == kRuns);
  CHECK(std::memcmp(shared.data(), serial.data(), kRuns * sizeof(ascent_dispersions::Burnout)) == 0);
  CHECK(std::memcmp(parallel.data(), serial.data(), kRuns * sizeof(ascent_dispersions::Burnout)) == 0);
  for (const auto& b : shared)
    CHECK(!b.failed());
}

TEST_CASE("processes that disagree on the study are refused, every one of them") {
  const post::ParameterSweep sweep({{"x", {1.0, 2.0 + rank()}}});
  const auto fly = [](std::uint64_t, const std::vector<double>& v) { return v[0]; };
  CHECK_THROWS_WITH_AS(post::run_study_mpi(MPI_COMM_WORLD, sweep, 0, 2, fly),
                       doctest::Contains("the MPI processes disagree on the study"), post::InputError);
  const post::ParameterSweep same({{"x", {1.0, 2.0, 3.0}}});
  CHECK_THROWS_WITH_AS(post::run_study_mpi(MPI_COMM_WORLD, same, 0, 2 + static_cast<std::size_t>(rank()), fly),
                       doctest::Contains("disagree on the number of runs"), post::InputError);
}

TEST_CASE("the lowest failed run is reported on every process") {
  const post::ParameterSweep sweep({{"x", {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0}}});
  const auto fly = [](std::uint64_t k, const std::vector<double>& v) {
    if (k == 5 || k == 6) throw std::runtime_error("no burnout in run " + std::to_string(k));
    return v[0];
  };
  CHECK_THROWS_WITH_AS(post::run_study_mpi(MPI_COMM_WORLD, sweep, 0, 8, fly),
                       doctest::Contains("run 5 failed on MPI process"), post::DomainError);
  const auto first_five = post::run_study_mpi(MPI_COMM_WORLD, sweep, 0, 5, fly);
  CHECK(first_five == std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0});
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  doctest::Context context(argc, argv);
  int status = context.run();
  int worst = 0;
  MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}
