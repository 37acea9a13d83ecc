// ascent_dispersions: a Monte Carlo study of POST's sample ascent at its optimum (the seed's
// Example 1 pitch rates): 1000 runs with dispersed thrust, Isp, propellant, drag and launch
// azimuth (examples/ascent_dispersions_case.hpp), drawn from a counter-based generator keyed by
// (seed, run), so that run k is the same on any number of threads or MPI processes.
//
// It prints the burnout distributions and the fraction of runs meeting the ascent's targets,
// writes DIR/runs.csv (every run's inputs and burnout), DIR/summary.json and two plots (the
// burnout histograms, altitude against speed), and times the study on 1 and 2 threads as RATIO
// lines. Under `mpirun -np 2` (when built with MPI) the runs go to both processes instead, and
// the timing compares 2 processes with 1. --json prints the summary only.

#include <post/core/units.hpp>
#include <post/study.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#ifdef POST_HAVE_MPI
#include <mpi.h>

#include <post/study/mpi_study.hpp>
#endif

#include "ascent_dispersions_case.hpp"
#include "example_output.hpp"

namespace {

using ascent_dispersions::Burnout;
using Runs = std::vector<Burnout>;

constexpr double kFoot = 0.3048;
/// The ascent's targets (examples/ascent_optimization_case.hpp): 303 805 ft, 25 853 ft/s, 0 deg.
constexpr double kTargetAltitude = 303805.0 * kFoot;
constexpr double kTargetSpeed = 25853.0 * kFoot;
/// The alternating rounds of a timing.
constexpr int kRounds = 7;

/// The processes of the run: one, or those of `mpirun`.
struct Processes {
  int rank = 0;
  int count = 1;
  bool root() const { return rank == 0; }
};

/// The burnout values of `runs` as columns: of every run (a failed run's are NaN), or with
/// `flown_only` of the runs that did not fail.
std::vector<post::StudyColumn> output_columns(const Runs& runs, bool flown_only) {
  std::vector<post::StudyColumn> columns;
  for (const char* name : Burnout::names)
    columns.push_back({name, {}});
  for (const Burnout& b : runs) {
    if (flown_only && b.failed()) continue;
    const auto values = b.values();
    for (std::size_t k = 0; k < values.size(); ++k)
      columns[k].values.push_back(values[k]);
  }
  return columns;
}

/// The fraction of flown runs within each band about the targets.
std::vector<post::ConstraintFraction> constraint_fractions(const std::vector<post::StudyColumn>& c) {
  return {
      {"altitude within 1000 ft of 303805 ft",
       post::fraction_meeting(c[1].values, [](double h) { return std::abs(h - kTargetAltitude) <= 1000.0 * kFoot; })},
      {"inertial speed within 50 ft/s of 25853 ft/s",
       post::fraction_meeting(c[2].values, [](double v) { return std::abs(v - kTargetSpeed) <= 50.0 * kFoot; })},
      {"flight path within 0.1 deg of 0",
       post::fraction_meeting(c[3].values, [](double g) { return std::abs(g) <= 0.1; })},
  };
}

bool same_bits(const Runs& a, const Runs& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Burnout)) == 0;
}

double seconds_of(const auto& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Times `candidate` against `baseline` in `kRounds` alternating pairs; prints the median ratio
/// as a RATIO line (NOISY when only the best round is within the limit) and both rates.
void report_ratio(const std::string& name, double limit, std::size_t runs, const auto& candidate,
                  const auto& baseline) {
  std::vector<double> ratios;
  double best_candidate = 1e300, best_baseline = 1e300;
  for (int r = 0; r < kRounds; ++r) {
    const double c = seconds_of(candidate), b = seconds_of(baseline);
    best_candidate = std::min(best_candidate, c);
    best_baseline = std::min(best_baseline, b);
    ratios.push_back(c / b);
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[kRounds / 2];
  const char* status = median <= limit ? "PASS" : (ratios.front() <= limit ? "NOISY" : "FAIL");
  std::printf("RATIO %s value=%.3f limit=%.2f status=%s candidate_runs_per_s=%.0f baseline_runs_per_s=%.0f\n",
              name.c_str(), median, limit, status, static_cast<double>(runs) / best_candidate,
              static_cast<double>(runs) / best_baseline);
}

void print_summary(const std::vector<post::StudyColumn>& columns, std::size_t failed,
                   const std::vector<post::ConstraintFraction>& fractions) {
  std::printf("%zu runs flown to burnout, %zu failed\n\n", columns[0].values.size(), failed);
  std::printf("%-22s %14s %12s %14s %14s %14s %14s %14s\n", "burnout", "mean", "deviation", "minimum", "1 %", "50 %",
              "99 %", "99.87 %");
  for (const post::StudyColumn& c : columns) {
    const post::Summary s = post::summarize(c.values, c.name);
    std::printf("%-22s %14.3f %12.4f %14.3f %14.3f %14.3f %14.3f %14.3f\n", c.name.c_str(), s.mean, s.deviation,
                s.minimum, s.percentiles[0], s.percentiles[1], s.percentiles[2], s.percentiles[3]);
  }
  std::printf("\n");
  for (const auto& f : fractions)
    std::printf("%-46s %6.1f %% of the runs\n", f.name.c_str(), 100.0 * f.fraction);
}

int write_outputs(const post::DispersionStudy& study, const Runs& runs, const std::vector<post::StudyColumn>& columns,
                  std::size_t failed, const std::vector<post::ConstraintFraction>& fractions,
                  const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const std::vector<post::StudyColumn> all = output_columns(runs, false);
  example::write_reported(folder / "runs.csv", [&](std::ostream& out) { post::write_study_csv(out, study, 0, all); });
  example::write_reported(folder / "summary.json",
                          [&](std::ostream& out) { post::write_study_summary(out, columns, failed, fractions); });
  // runs.csv: run, 9 inputs, then time (11), altitude (12), speed (13), flight path (14), mass (15).
  example::write_checked(folder / "histograms.gp", [](std::ostream& s) {
    s << "set terminal pngcairo size 1400,1000 font ',11'\nset output 'histograms.png'\n"
         "set datafile separator ','\nset datafile missing ''\nset grid\nset key off\nset style fill solid 0.6\n"
         "set ylabel 'runs'\nset multiplot layout 2,2 title 'sample ascent: burnout of the dispersed runs'\n"
         "bin(x, w) = w * floor(x / w + 0.5)\n"
         "set xlabel 'altitude, km'\nplot 'runs.csv' every ::1 using (bin($12 / 1000, 1)):(1) smooth freq with "
         "boxes\n"
         "set xlabel 'inertial speed, m/s'\nplot 'runs.csv' every ::1 using (bin($13, 2)):(1) smooth freq with boxes\n"
         "set xlabel 'flight path angle, deg'\nplot 'runs.csv' every ::1 using (bin($14, 0.025)):(1) smooth freq with "
         "boxes\n"
         "set xlabel 'mass, t'\nplot 'runs.csv' every ::1 using (bin($15 / 1000, 0.1)):(1) smooth freq with boxes\n"
         "unset multiplot\n";
  });
  example::write_checked(folder / "scatter.gp", [](std::ostream& s) {
    s << "set terminal pngcairo size 1000,750 font ',11'\nset output 'scatter.png'\n"
         "set datafile separator ','\nset datafile missing ''\nset grid\nset key off\n"
         "set title 'sample ascent: burnout altitude and speed of each dispersed run'\n"
         "set xlabel 'inertial speed, m/s'\nset ylabel 'altitude, km'\n"
         "plot 'runs.csv' every ::1 using 13:($12 / 1000) with points pt 7 ps 0.5\n";
  });
  const int histograms = example::draw(folder, "histograms.gp", "histograms.png");
  return histograms != 0 ? histograms : example::draw(folder, "scatter.gp", "scatter.png");
}

int run(int argc, char** argv, const Processes& processes) {
  example::CommandLine line{.folder = "ascent_dispersions_output"};
  std::size_t runs = 1000;
  std::uint64_t seed = ascent_dispersions::kSeed;
  bool timing = true;
  const auto whole = [](const std::string& text, auto& value) {
    std::size_t used = 0;
    try {
      const unsigned long long v = std::stoull(text, &used);
      if (used == text.size() && text.find('-') == std::string::npos && v > 0) {
        value = static_cast<std::remove_reference_t<decltype(value)>>(v);
        return true;
      }
    } catch (const std::exception&) {
    }
    return false;
  };
  std::string bad;
  const auto stop = example::parse(
      argc, argv, "ascent_dispersions",
      "usage: ascent_dispersions [--runs N] [--seed S] [--no-timing] [--output-dir DIR] | --json\n"
      "Flies N (default 1000) dispersed runs of POST's sample ascent at its optimum; prints the burnout\n"
      "distributions, writes DIR/runs.csv, DIR/summary.json, DIR/histograms.png and DIR/scatter.png (DIR\n"
      "defaults to ascent_dispersions_output) and times 2 workers against 1 (RATIO lines; --no-timing skips\n"
      "it). Under mpirun (when built with MPI) the runs are shared by the processes. --json prints the\n"
      "summary as one JSON object.\n",
      line, [&](const std::string& a, const auto& next) {
        if (a != "--runs" && a != "--seed" && a != "--no-timing") return false;
        if (a == "--no-timing") {
          timing = false;
          return true;
        }
        const auto value = next();
        if (!value || !(a == "--runs" ? whole(*value, runs) : whole(*value, seed))) bad = a;
        return true;
      });
  if (stop) return *stop;
  if (!bad.empty()) {
    if (processes.root()) std::cerr << "ascent_dispersions: " << bad << " needs a positive whole number\n";
    return 2;
  }

  const post::DispersionStudy study = ascent_dispersions::study(seed);
  const auto simulator = sample_ascent::simulator();
  const ascent_dispersions::Trajectory trajectory(simulator, sample_ascent::phases(), study,
                                                  ascent_dispersions::options());
  const auto fly = [&](std::uint64_t, const std::vector<double>& values) {
    return ascent_dispersions::fly(trajectory, values);
  };
  post::ThreadPool one(1), two(2);
  const auto on_threads = [&](post::ThreadPool& pool, post::ProgressLine* progress = nullptr) {
    return post::run_study(study, 0, runs, pool, fly, progress);
  };
  post::ProgressLine progress(std::cerr, "ascent_dispersions", runs);
  Runs results;
#ifdef POST_HAVE_MPI
  const auto on_processes = [&](post::ProgressLine* shown = nullptr) {
    return post::run_study_mpi(MPI_COMM_WORLD, study, 0, runs, fly, shown);
  };
  if (processes.count > 1) results = on_processes(processes.root() ? &progress : nullptr);
#endif
  if (processes.count == 1) results = on_threads(two, line.json ? nullptr : &progress);
  if (processes.root() && !line.json) progress.finish();

  if (timing && !line.json) {
    if (processes.count == 1) {
      Runs serial, parallel;
      report_ratio(
          "ascent_dispersions_2_threads_vs_1", 0.6, runs, [&] { parallel = on_threads(two); },
          [&] { serial = on_threads(one); });
      if (!same_bits(serial, results) || !same_bits(parallel, results)) {
        std::cerr << "ascent_dispersions: the runs differ between 1 and 2 threads\n";
        return 1;
      }
      std::printf("the runs are bit-identical on 1 and 2 threads\n");
    }
#ifdef POST_HAVE_MPI
    if (processes.count == 2) {
      Runs serial, shared;
      const auto alone = [&] {
        if (processes.root()) serial = on_threads(one);
        MPI_Barrier(MPI_COMM_WORLD);
      };
      if (processes.root()) {
        report_ratio(
            "ascent_dispersions_2_processes_vs_1", 0.6, runs, [&] { shared = on_processes(); }, alone);
      } else {
        for (int r = 0; r < kRounds; ++r) {
          shared = on_processes();
          alone();
        }
      }
      if (processes.root() && (!same_bits(serial, results) || !same_bits(shared, results))) {
        std::cerr << "ascent_dispersions: the runs differ between 1 thread and 2 MPI processes\n";
        return 1;
      }
      if (processes.root()) std::printf("the runs are bit-identical on 1 thread and 2 MPI processes\n");
    }
#endif
  }
  if (!processes.root()) return 0;

  const auto failed = static_cast<std::size_t>(
      std::count_if(results.begin(), results.end(), [](const Burnout& b) { return b.failed(); }));
  const auto columns = output_columns(results, true);
  if (columns[0].values.empty()) {
    std::cerr << "ascent_dispersions: every run failed to reach burnout\n";
    return 1;
  }
  const auto fractions = constraint_fractions(columns);
  if (line.json) {
    post::write_study_summary(std::cout, columns, failed, fractions);
    return 0;
  }
  std::printf("\n");
  print_summary(columns, failed, fractions);
  std::printf("\n");
  return write_outputs(study, results, columns, failed, fractions, line.folder);
}

}  // namespace

int main(int argc, char** argv) {
  Processes processes;
#ifdef POST_HAVE_MPI
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &processes.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &processes.count);
#endif
  int status = 1;
  try {
    status = run(argc, argv, processes);
  } catch (const std::exception& error) {
    std::cerr << "ascent_dispersions: " << error.what() << '\n';
  }
#ifdef POST_HAVE_MPI
  MPI_Finalize();
#endif
  return status;
}
