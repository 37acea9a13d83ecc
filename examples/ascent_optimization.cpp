// ascent_optimization: the seed's Example 1. From a far guess, the accelerated projected
// gradient method maximizes the burnout weight of POST's sample ascent subject to the burnout
// altitude, inertial velocity and flight-path angle, with the eight pitch rates and the launch
// weight as controls (examples/ascent_optimization_case.hpp).
//
// Without --json it prints POST's iteration summary as it goes, then the optimum, and writes the
// iterations (CSV), the whole search with its detailed trace (JSON), the optimal trajectory's
// profile (CSV) and plots (PNG) into the output folder. With --json it prints one JSON object
// with the result.

#include <post/core/units.hpp>
#include <post/io/print_block.hpp>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <system_error>

#include "ascent_optimization_case.hpp"
#include "example_output.hpp"
#include "search_output.hpp"

namespace {

using namespace ascent_optimization;

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

void print_iteration(const post::IterationRecord& r) {
  if (r.iteration == 0) {
    std::printf("%4s %-12s %14s %12s %10s %9s %5s %9s\n", "iter", "step", "W_BO, lb", "P2", "CTHA, deg", "|du|/s",
                "runs", "cpu, ms");
  }
  const std::string ctha = r.ctha_deg ? std::to_string(*r.ctha_deg).substr(0, 9) : "---";
  std::printf("%4zu %-12s %14.1f %12.4g %10s %9.2e %5zu %9.2f\n", r.iteration, post::to_string(r.kind),
              r.objective / kPoundForce, r.p2, ctha.c_str(), r.step, r.runs, r.cpu_seconds * 1e3);
  std::fflush(stdout);
}

/// The achieved value of each target, in the deck's units (ft, ft/s, deg).
struct Achieved {
  double altitude_ft, inertial_speed_fps, flight_path_deg;
};
Achieved achieved(const post::Evaluation& e) {
  return {e.dependent[0] / kFoot, e.dependent[1] / kFoot, e.dependent[2] * kDegreesPerRadian};
}

void print_json(const post::SearchResult& result, const Problem& problem) {
  const Achieved a = achieved(result.evaluation);
  std::cout << "{\"status\": \"" << post::to_string(result.status)
            << "\", \"iterations\": " << result.iterations.size() - 1
            << ", \"trajectory_runs\": " << result.trajectory_runs
            << ", \"burnout_weight_lb\": " << example::shortest(result.evaluation.objective / kPoundForce)
            << ", \"p2\": " << example::shortest(result.p2)
            << ", \"ctha_deg\": " << (result.ctha_deg ? example::shortest(*result.ctha_deg) : "null")
            << ",\n \"controls\": {";
  for (std::size_t j = 0; j < problem.control_count(); ++j) {
    std::cout << (j ? ", " : "") << '"' << problem.control_name(j)
              << "\": " << example::shortest(result.controls[static_cast<Eigen::Index>(j)]);
  }
  std::cout << "},\n \"constraints\": {\"altitude_ft\": " << example::shortest(a.altitude_ft)
            << ", \"inertial_speed_fps\": " << example::shortest(a.inertial_speed_fps)
            << ", \"inertial_flight_path_deg\": " << example::shortest(a.flight_path_deg) << "}}\n";
}

int write_outputs(const post::SearchResult& result, const Problem& problem, const std::filesystem::path& folder) {
  example::write_search(folder, result, problem, "burnout_weight_lb", kPoundForce);
  const post::SimulationResult<> optimal = problem.evaluate(result.controls).result;
  example::write_reported(folder / "profile.csv", [&](std::ostream& csv) {
    post::write_profile(csv, optimal,
                        {.variables = {"time", "altitude", "inertial_speed", "inertial_flight_path_angle", "mach",
                                       "dynamic_pressure", "throttle", "weight", "pitch", "angle_of_attack"}});
  });
  example::write_checked(folder / "ascent_optimization.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,1000 font ',11'\nset output 'ascent_optimization.png'\n"
              "set datafile separator ','\nset grid\nset key off\n"
              "set multiplot layout 2,2 title 'Example 1: maximum burnout weight (projected gradient)'\n"
              "set xlabel 'iteration'\nset ylabel 'burnout weight, lb'\n"
              "plot 'iterations.csv' every ::1 using 1:3 with linespoints lw 2 pt 7\n"
              "set ylabel 'P2 (constraint error)'\nset logscale y\n"
              "plot 'iterations.csv' every ::1 using 1:($4 > 0 ? $4 : 1e-20) with linespoints lw 2 pt 7\n"
              "unset logscale y\nset xlabel 'time, s'\nset ylabel 'altitude, ft'\n"
              "plot 'profile.csv' every ::1 using 1:2 with lines lw 2\n"
              "set ylabel 'pitch angle, deg'\nplot 'profile.csv' every ::1 using 1:9 with lines lw 2\n"
              "unset multiplot\n";
  });
  return example::draw(folder, "ascent_optimization.gp", "ascent_optimization.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "ascent_optimization_output"};
  std::size_t threads = 1;
  bool bad_threads = false;
  const auto stop = example::parse(
      argc, argv, "ascent_optimization",
      "usage: ascent_optimization [--output-dir DIR] [--threads N] [--json]\n"
      "Solves the seed's Example 1 from a far guess; prints the iteration summary and writes\n"
      "DIR/iterations.csv, DIR/search.json (the search with its detailed trace), DIR/profile.csv\n"
      "and DIR/ascent_optimization.png (DIR defaults to ascent_optimization_output), or with\n"
      "--json prints the result as one JSON object.\n",
      line, [&](const std::string& argument, const auto& next) {
        if (argument != "--threads") return false;
        const auto n = next();
        threads = 0;
        if (n) {
          const auto [end, error] = std::from_chars(n->data(), n->data() + n->size(), threads);
          if (error != std::errc() || end != n->data() + n->size()) threads = 0;
        }
        if (threads == 0) {
          std::cerr << "ascent_optimization: --threads needs a positive whole number, not '" << n.value_or("") << "'\n";
          bad_threads = true;
        }
        return true;
      });
  if (stop) return *stop;
  if (bad_threads) return 2;
  try {
    const auto simulator = sample_ascent::simulator();
    const Problem problem(simulator, phases(), formulation());
    if (!line.json) {
      std::cout << "Example 1: maximize the burnout weight; h = 303805 ft, V_I = 25853 ft/s, gamma_I = 0 at "
                   "burnout;\ncontrols: 8 pitch rates and the launch weight, from a far guess.\n\n";
    }
    post::SearchOptions settings = options(threads);
    settings.trace = !line.json;
    const auto result = solve(problem, settings, line.json ? nullptr : &print_iteration);
    if (line.json) {
      print_json(result, problem);
      return result.status == post::SearchStatus::converged ? 0 : 1;
    }
    const Achieved a = achieved(result.evaluation);
    std::printf("\n%s: %s\n%zu trajectories; burnout weight %.1f lb (POST: 310300 lb), P2 %.3g, CTHA %.4f deg\n",
                post::to_string(result.status), result.message.c_str(), result.trajectory_runs,
                result.evaluation.objective / kPoundForce, result.p2, result.ctha_deg.value_or(0.0));
    std::printf("burnout: altitude %.1f ft, inertial velocity %.2f ft/s, flight path %.5f deg\ncontrols:\n",
                a.altitude_ft, a.inertial_speed_fps, a.flight_path_deg);
    for (std::size_t j = 0; j < problem.control_count(); ++j) {
      std::printf("  %-22s %.9g\n", problem.control_name(j).c_str(), result.controls[static_cast<Eigen::Index>(j)]);
    }
    const int status = write_outputs(result, problem, line.folder);
    return result.status == post::SearchStatus::converged ? status : 1;
  } catch (const std::exception& error) {
    std::cerr << "ascent_optimization: " << error.what() << '\n';
    return 1;
  }
}
