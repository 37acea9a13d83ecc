// entry_targeting: Newton-Raphson targeting of a lifting entry to a landing site by the entry
// flight-path angle and heading (the seed's Table 4, targeting row;
// examples/entry_targeting_case.hpp).
//
// Without --json it prints the iterations (P2 falls quadratically), the controls found and the
// terminal point, and writes the iterations and the targeted trajectory's profile (CSV) and plots
// (PNG: ground track, altitude against velocity) into the output folder. With --json it prints
// one JSON object with the result.

#include <post/io/print_block.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "entry_targeting_case.hpp"
#include "example_output.hpp"

namespace {

using namespace entry_targeting;

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

post::SearchOptions options() {
  post::SearchOptions options;
  options.p2_tolerance = 1e-2;  // both targets within a tenth of their 0.001 deg tolerance
  options.max_iterations = 20;
  return options;
}

void print_iteration(const post::IterationRecord& r) {
  std::printf("%4zu %12.4g %10.3e %22.9f %18.9f\n", r.iteration, r.p2, r.step, r.controls[0], r.controls[1]);
}

void print_json(const post::SearchResult& result, const Problem& problem) {
  std::cout << "{\"status\": \"" << post::to_string(result.status)
            << "\", \"iterations\": " << result.iterations.size() - 1
            << ", \"trajectory_runs\": " << result.trajectory_runs << ", \"p2\": " << example::shortest(result.p2)
            << ", \"controls\": {";
  for (std::size_t j = 0; j < problem.control_count(); ++j) {
    std::cout << (j ? ", " : "") << '"' << problem.control_name(j)
              << "\": " << example::shortest(result.controls[static_cast<Eigen::Index>(j)]);
  }
  std::cout << "}, \"terminal\": {\"geocentric_latitude_deg\": "
            << example::shortest(result.evaluation.dependent[0] * kDegreesPerRadian)
            << ", \"longitude_deg\": " << example::shortest(result.evaluation.dependent[1] * kDegreesPerRadian)
            << "}}\n";
}

int write_outputs(const post::SearchResult& result, const Problem& problem, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  example::write_reported(folder / "iterations.csv", [&](std::ostream& csv) {
    csv << "iteration,p2,scaled_step,runs";
    for (std::size_t j = 0; j < problem.control_count(); ++j)
      csv << ',' << problem.control_name(j);
    csv << '\n';
    for (const auto& r : result.iterations) {
      csv << r.iteration << ',' << example::shortest(r.p2) << ',' << example::shortest(r.step) << ',' << r.runs;
      for (const double u : r.controls)
        csv << ',' << example::shortest(u);
      csv << '\n';
    }
  });
  example::write_reported(folder / "profile.csv", [&](std::ostream& csv) {
    post::write_profile(csv, problem.evaluate(result.controls).result,
                        {.variables = {"time", "altitude", "relative_speed", "geocentric_latitude", "longitude",
                                       "relative_flight_path_angle", "dynamic_pressure", "sensed_acceleration"},
                         .units = post::UnitSystem::metric});
  });
  example::write_checked(folder / "entry_targeting.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,600 font ',11'\nset output 'entry_targeting.png'\n"
              "set datafile separator ','\nset grid\nset key off\n"
              "set multiplot layout 1,2 title 'Entry targeted to (40 N, 70 W) by flight-path angle and heading'\n"
              "set xlabel 'longitude, deg'\nset ylabel 'geocentric latitude, deg'\n"
              "plot 'profile.csv' every ::1 using 5:4 with lines lw 2, '-' using 1:2 with points pt 7 ps 2\n"
           << kSiteLongitudeDeg << ',' << kSiteLatitudeDeg
           << "\ne\nset xlabel 'relative velocity, m/s'\nset ylabel 'altitude, km'\n"
              "plot 'profile.csv' every ::1 using 3:($2/1000) with lines lw 2\nunset multiplot\n";
  });
  return example::draw(folder, "entry_targeting.gp", "entry_targeting.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "entry_targeting_output"};
  const auto stop =
      example::parse(argc, argv, "entry_targeting",
                     "usage: entry_targeting [--output-dir DIR] [--json]\n"
                     "Targets a lifting entry to a landing site by Newton-Raphson; prints the iterations and writes\n"
                     "DIR/iterations.csv, DIR/profile.csv and DIR/entry_targeting.png (DIR defaults to\n"
                     "entry_targeting_output), or with --json prints the result as one JSON object.\n",
                     line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const auto flight = simulator();
    const Problem problem(flight, phases(), formulation());
    if (!line.json) {
      std::printf("target: geocentric latitude %.1f deg, longitude %.1f deg at 100 000 ft\n", kSiteLatitudeDeg,
                  kSiteLongitudeDeg);
      std::printf("%4s %12s %10s %22s %18s\n", "iter", "P2", "|du|/s", "flight path, deg", "heading, deg");
    }
    const auto result = solve(problem, options(), line.json ? nullptr : &print_iteration);
    if (line.json) {
      print_json(result, problem);
      return result.status == post::SearchStatus::converged ? 0 : 1;
    }
    std::printf("\n%s: %s; %zu trajectories\nterminal point: latitude %.6f deg, longitude %.6f deg\n",
                post::to_string(result.status), result.message.c_str(), result.trajectory_runs,
                result.evaluation.dependent[0] * kDegreesPerRadian, result.evaluation.dependent[1] * kDegreesPerRadian);
    const int status = write_outputs(result, problem, line.folder);
    return result.status == post::SearchStatus::converged ? status : 1;
  } catch (const std::exception& error) {
    std::cerr << "entry_targeting: " << error.what() << '\n';
    return 1;
  }
}
