// long_runs: the memory of long and many runs, and the repeatability of one run many times.
// - RATIO peak_rss_<case>_vs_bound: a case's peak resident set (VmHWM, reset before the case
//   through /proc/self/clear_refs) over its stated bound: a 1000-phase run (64 MB), a run of
//   10^6 steps that stores a sample every 10 s (64 MB), a study of 10 000 runs of the sample
//   ascent through multiple_runs with summary records (the 35 samples a run keeps at their size,
//   1192 bytes today, with 10 % for the vectors' slack and 20 MB for the process itself). SKIP where the peak cannot be reset or read.
// - COUNT samples_<case>: the samples each long run stored, against what its sample interval
//   allows; COUNT runs_study: the runs recorded.
// - COUNT example1_distinct_answers: Example 1's optimization (the seed's sample ascent from
//   POST's far guess) run 1000 times in one process (50 under --quick): the distinct answers
//   (controls, objective, iterations and trajectories, compared bit for bit) must be 1, since
//   nothing may leak from one run to the next.
// - RATIO sixdof_entry_wall_vs_6d_post: the seed's Example 6 (examples/sixdof_entry_case.hpp), the
//   6DOF Shuttle entry, its wall time (the best of 5) over 6D POST's, which ran at about three
//   times real time (limit 1); the real-time factor in the details.
// --quick runs shorter cases; --check makes a FAIL exit non-zero.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "../examples/ascent_optimization_case.hpp"
#include "../examples/entry_targeting_case.hpp"
#include "../examples/sixdof_entry_case.hpp"
#include "ratio.hpp"

namespace {

/// The resident-set peak since the last reset, MB (VmHWM of /proc/self/status), if readable.
std::optional<double> peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  double kb = 0.0;
  while (status >> key) {
    if (key == "VmHWM:" && status >> kb) return kb / 1024.0;
    status.ignore(256, '\n');
  }
  return std::nullopt;
}

/// Resets the resident-set peak to the current resident set (Linux: "5" to clear_refs).
bool reset_peak_rss() {
  std::ofstream clear("/proc/self/clear_refs");
  return static_cast<bool>(clear << "5" << std::flush);
}

/// Runs `work` and reports its peak resident set against `bound_mb`.
template <class Work>
void memory_check(post::bench::Report& report, const std::string& name, double bound_mb, const Work& work) {
  const bool reset = reset_peak_rss();
  const auto start = std::chrono::steady_clock::now();
  work();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::optional<double> peak = peak_rss_mb();
  if (!reset || !peak) return report.skip("peak_rss_" + name + "_vs_bound", "VmHWM cannot be reset or read");
  char details[96];
  std::snprintf(details, sizeof details, "peak_mb=%.1f bound_mb=%.0f seconds=%.1f", *peak, bound_mb, seconds);
  report.reported_ratio("peak_rss_" + name + "_vs_bound", *peak / bound_mb, 1.0, details);
}

/// A coast in low orbit (vacuum above the 1962 atmosphere's range), `phases` phases of `duration`
/// seconds with RK4 steps of `step`.
std::vector<post::PhaseInput<>> coast(std::size_t phases, double duration, double step) {
  std::vector<post::PhaseInput<>> list;
  for (std::size_t k = 0; k < phases; ++k) {
    list.push_back({.name = "coast " + std::to_string(k + 1), .step = step, .end = {"time_since_event", duration}});
  }
  list.front().stage = post::Stage<>{1000.0, 0.0, {}, std::nullopt};
  return list;
}

example::EntrySimulator orbit() {
  // 800 km up, at the circular speed of the spherical Earth (relative to its rotation, roughly).
  const post::LaunchSite<> site{.altitude = 8.0e5, .azimuth = 1.5, .relative_speed = 7.0e3, .relative_heading = 1.5};
  return entry_targeting::simulator().with_site(site);
}

void long_runs(post::bench::Report& report) {
  const example::EntrySimulator simulator = orbit();
  const std::size_t phases = 1000;
  std::size_t stored = 0;
  memory_check(report, "1000_phases", 64.0, [&] { stored = simulator.run(coast(phases, 2.0, 1.0)).samples.size(); });
  // The start and one sample a step.
  report.count("samples_1000_phases", static_cast<long>(stored), static_cast<long>(1 + 2 * phases));

  const double steps = report.quick() ? 1.0e5 : 1.0e6, step = 0.01;
  post::SimulationOptions thinned;
  thinned.sample_interval = 10.0;
  memory_check(report, "million_steps", 64.0,
               [&] { stored = simulator.run(coast(1, steps * step, step), thinned).samples.size(); });
  // The start, one every 10 s and a step, the end.
  report.count("samples_million_steps", static_cast<long>(stored),
               static_cast<long>(2 + steps * step / thinned.sample_interval));
}

void study(post::bench::Report& report) {
  const auto simulator = sample_ascent::simulator();
  const std::size_t count = report.quick() ? 1000 : 10000;
  const post::RunInput base{.phases = sample_ascent::phases()};
  // Each run lightens the first stage by 1 kg more than the run before.
  const auto lighter = [](post::RunInput& input) { input.phases.front().stage->structure_mass -= 1.0; };
  std::vector<post::Run<decltype(lighter)>> runs;
  for (std::size_t k = 0; k < count; ++k)
    runs.push_back({"run " + std::to_string(k + 1), lighter});
  std::size_t recorded = 0;
  // (No run has controls: each is flown, and the search is never called.)
  const auto search = [](const auto& problem, const auto& settings) {
    return example::optimize(problem, settings, nullptr);
  };
  const double kept_mb = static_cast<double>(count) * 35.0 *
                         static_cast<double>(sizeof(post::TrajectorySample<double, post::State3<>>)) / (1024.0 * 1024.0);
  memory_check(report, "10000_runs", 1.1 * kept_mb + 20.0, [&] {
    recorded = post::multiple_runs(simulator, base, search, runs, post::RunRecording::summary).size();
  });
  report.count("runs_study", static_cast<long>(recorded), static_cast<long>(count));
}

void repeated_example_1(post::bench::Report& report) {
  using namespace ascent_optimization;
  const auto simulator = sample_ascent::simulator();
  const int repeats = report.quick() ? 50 : 1000;
  std::optional<post::SearchResult> first;
  long distinct = 1;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    const Problem problem(simulator, ascent_optimization::phases(), formulation());
    const post::SearchResult result = solve(problem, options());
    if (!first) {
      first = result;
    } else if (result.controls != first->controls || result.evaluation.objective != first->evaluation.objective ||
               result.iterations.size() != first->iterations.size() ||
               result.trajectory_runs != first->trajectory_runs) {
      ++distinct;
    }
    if ((i + 1) % 100 == 0) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("example 1: %d of %d runs, %.1f runs/s\n", i + 1, repeats, (i + 1) / elapsed);
      std::fflush(stdout);
    }
  }
  report.count("example1_distinct_answers", distinct, 1);
}

void sixdof_entry(post::bench::Report& report) {
  double best = 1e300, flown = 0.0;
  for (int k = 0; k < 5; ++k) {
    const auto begin = std::chrono::steady_clock::now();
    const auto flight = example::sixdof_entry::fly();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
    flown = flight.points.back().time_s - flight.points.front().time_s;
  }
  char details[160];
  std::snprintf(details, sizeof details, "real_time_factor=%.0f flight_s=%.1f wall_s=%.4f", flown / best, flown, best);
  report.reported_ratio("sixdof_entry_wall_vs_6d_post", best / (flown / 3.0), 1.0, details);
}

}  // namespace

int main(int argc, char** argv) {
  post::bench::Report report(argc, argv);
  long_runs(report);
  study(report);
  repeated_example_1(report);
  sixdof_entry(report);
  return report.exit_code();
}
