// cruise_point_performance: the seed's Example 4. The accelerated projected gradient method finds
// the cruise altitude, speed and angle of attack of a hypersonic ramjet aircraft that maximize its
// cruise speed subject to dV_R/dt = 0 and d gamma_R/dt = 0, all at one instant (a zero-length
// phase; examples/cruise_point_performance_case.hpp lists the vehicle and our choices).
//
// Without --json it prints the iteration summary (the seed's Table 14) as it goes and checks the
// optimum against the cruise envelope found by nested bisections; it writes the iterations
// (CSV), the whole search with its detailed trace (JSON), the envelope (CSV) and a plot (PNG)
// into the output folder. With --json it prints one JSON object with the result.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cruise_point_performance_case.hpp"
#include "example_output.hpp"
#include "search_output.hpp"

namespace {

using namespace cruise_point_performance;

void print_iteration(const post::IterationRecord& r) {
  if (r.iteration == 0) {
    std::printf("%4s %-12s %12s %12s %10s %12s %10s %5s\n", "iter", "step", "V_R, ft/s", "P2", "CTHA, deg",
                "altitude, ft", "alpha, deg", "runs");
  }
  const std::string ctha = r.ctha_deg ? std::to_string(*r.ctha_deg).substr(0, 7) : "";
  std::printf("%4zu %-12s %12.3f %12.4g %10s %12.1f %10.4f %5zu\n", r.iteration, post::to_string(r.kind),
              r.objective / kFoot, r.p2, ctha.c_str(), r.controls[0], r.controls[2], r.runs);
}

void print_json(const post::SearchResult& result, const Problem& problem, const CruisePoint& envelope) {
  std::cout << "{\"status\": \"" << post::to_string(result.status)
            << "\", \"iterations\": " << result.iterations.size() - 1
            << ", \"trajectory_runs\": " << result.trajectory_runs
            << ", \"cruise_speed_ft_s\": " << example::shortest(result.evaluation.objective / kFoot)
            << ", \"p2\": " << example::shortest(result.p2)
            << ", \"ctha_deg\": " << example::shortest(result.ctha_deg.value_or(0.0)) << ", \"controls\": {";
  for (std::size_t j = 0; j < problem.control_count(); ++j) {
    std::cout << (j ? ", " : "") << '"' << problem.control_name(j)
              << "\": " << example::shortest(result.controls[static_cast<Eigen::Index>(j)]);
  }
  std::cout << "}, \"constraints\": {\"relative_speed_rate_ft_s2\": "
            << example::shortest(result.evaluation.dependent[0] / kFoot)
            << ", \"relative_flight_path_angle_rate_deg_s\": "
            << example::shortest(result.evaluation.dependent[1] / kDegree)
            << "}, \"envelope_maximum\": {\"altitude_ft\": " << example::shortest(envelope.altitude_ft)
            << ", \"speed_ft_s\": " << example::shortest(envelope.speed_ft_s) << "}}\n";
}

int write_outputs(const post::SearchResult& result, const Problem& problem, const std::filesystem::path& folder) {
  example::write_search(folder, result, problem, "cruise_speed_ft_s", kFoot);
  example::write_reported(folder / "envelope.csv", [&](std::ostream& csv) {
    csv << "altitude_ft,max_cruise_speed_ft_s,alpha_deg\n";
    for (double altitude = 50000.0; altitude <= 90000.0; altitude += 2000.0) {
      const double speed = max_cruise_speed(problem, altitude);
      csv << altitude << ',' << example::shortest(speed) << ','
          << example::shortest(trim(problem, altitude, speed).alpha_deg) << '\n';
    }
  });
  example::write_checked(folder / "cruise_point_performance.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,1000 font ',11'\nset output 'cruise_point_performance.png'\n"
              "set datafile separator ','\nset grid\n"
              "set multiplot layout 2,2 title 'Example 4: maximum cruise speed of a hypersonic aircraft'\n"
              "set xlabel 'speed, ft/s'\nset ylabel 'altitude, ft'\nset key bottom left\n"
              "plot 'envelope.csv' every ::1 using 2:1 with lines lw 2 title 'cruise envelope (bisections)', "
              "'iterations.csv' every ::1 using 3:9 with linespoints pt 7 title 'search'\n"
              "set key off\nset xlabel 'iteration'\nset ylabel 'cruise speed, ft/s'\n"
              "plot 'iterations.csv' every ::1 using 1:3 with linespoints lw 2 pt 7\n"
              "set ylabel 'P2 (constraint error)'\nset logscale y\n"
              "plot 'iterations.csv' every ::1 using 1:($4 > 0 ? $4 : 1e-20) with linespoints lw 2 pt 7\n"
              "unset logscale y\nset ylabel 'CTHA, deg'\n"
              "plot 'iterations.csv' every ::1 using 1:5 with points pt 7 ps 1.5\nunset multiplot\n";
  });
  return example::draw(folder, "cruise_point_performance.gp", "cruise_point_performance.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "cruise_point_performance_output"};
  const auto stop =
      example::parse(argc, argv, "cruise_point_performance",
                     "usage: cruise_point_performance [--output-dir DIR] [--json]\n"
                     "Solves the seed's Example 4 (maximum cruise speed); prints the iteration summary and writes\n"
                     "DIR/iterations.csv, DIR/search.json, DIR/envelope.csv and DIR/cruise_point_performance.png\n"
                     "(DIR defaults to cruise_point_performance_output), or with --json prints the result as one\n"
                     "JSON object.\n",
                     line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const auto flight = simulator();
    const Problem problem(flight, phases(), formulation());
    if (!line.json) {
      std::cout << "Example 4: maximize V_R subject to dV_R/dt = 0 and dgamma_R/dt = 0 at one instant;\n"
                   "controls: altitude, speed and angle of attack, from the deck's guess (90000 ft, 4500 ft/s, "
                   "10 deg).\n\n";
    }
    post::SearchOptions settings = options();
    settings.trace = !line.json;
    const auto result = solve(problem, settings, line.json ? nullptr : &print_iteration);
    const CruisePoint envelope = envelope_maximum(problem);
    if (line.json) {
      print_json(result, problem, envelope);
      return result.status == post::SearchStatus::converged ? 0 : 1;
    }
    std::printf(
        "\n%s: %s\n%zu trajectories; cruise speed %.3f ft/s at %.1f ft, alpha %.4f deg (POST's vehicle: 4536 ft/s)\n"
        "P2 %.3g, CTHA %.4f deg; dV_R/dt = %.2e ft/s^2, dgamma_R/dt = %.2e deg/s\n"
        "the cruise envelope's highest point, by nested bisections: %.3f ft/s at %.1f ft\n",
        post::to_string(result.status), result.message.c_str(), result.trajectory_runs,
        result.evaluation.objective / kFoot, result.controls[0], result.controls[2], result.p2,
        result.ctha_deg.value_or(0.0), result.evaluation.dependent[0] / kFoot, result.evaluation.dependent[1] / kDegree,
        envelope.speed_ft_s, envelope.altitude_ft);
    const int status = write_outputs(result, problem, line.folder);
    return result.status == post::SearchStatus::converged ? status : 1;
  } catch (const std::exception& error) {
    std::cerr << "cruise_point_performance: " << error.what() << '\n';
    return 1;
  }
}
