// ssto_entry: the seed's Example 2, a single-stage-to-orbit vehicle's entry from 400 000 ft to
// 50 000 ft, solved as POST solves it, in two runs (examples/ssto_entry_case.hpp): run 1 iterates
// the pull-out bank angle (Newton-Raphson) so that the heat rate peaks at 100 BTU/(ft^2 s); run 2
// starts from it, flies the heat-rate and 1.4 g feedback boundaries, and maximizes the time on the
// g-boundary subject to the crossrange (projected gradient).
//
// Without --json it prints each run's iterations and the result, and writes the run summary, each
// run's iterations and search (CSV, JSON), the final trajectory's profile (CSV) and a plot (PNG:
// altitude-velocity, heat rate, sensed acceleration, bank angle, ground track) into the output
// folder. With --json it prints one JSON object with the result.

#include <post/optimize/search_json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "example_output.hpp"
#include "search_output.hpp"
#include "ssto_entry_case.hpp"

namespace {

using namespace ssto_entry;

/// What the final trajectory reached.
struct Summary {
  double crossrange_nmi = 0.0;
  double max_heat_rate_btu = 0.0;
  double total_heat_btu = 0.0;
  double max_sensed_accel_g = 0.0;
  double final_time_s = 0.0;
  double tps_weight_lb = 0.0;
};

Summary summarize(const post::SimulationResult<>& flight) {
  Summary s;
  for (const post::TrajectorySample<>& sample : flight.samples) {
    s.max_heat_rate_btu = std::max(s.max_heat_rate_btu, sample.variables.heat_rate / kBtuPerFt2S);
    s.max_sensed_accel_g = std::max(s.max_sensed_accel_g, sample.variables.sensed_acceleration / kG0);
  }
  const post::FlightVariables<>& end = flight.final.variables;
  s.crossrange_nmi = end.crossrange / kNauticalMile;
  s.total_heat_btu = end.heat_load / kBtuPerFt2;
  s.final_time_s = end.time;
  s.tps_weight_lb = end.tps_mass / kPoundMass;
  return s;
}

bool converged(const post::RunRecord& run) {
  return run.search && run.search->status == post::SearchStatus::converged;
}

void print_json(const std::vector<post::RunRecord>& runs, const Summary& s) {
  const bool all = std::all_of(runs.begin(), runs.end(), converged);
  std::cout << "{\"status\": \"" << (all ? "converged" : "not_converged") << "\", \"runs\": [";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const post::SearchResult& r = *runs[k].search;
    std::cout << (k ? ", " : "") << "{\"name\": \"" << runs[k].name << "\", \"status\": \"" << post::to_string(r.status)
              << "\", \"iterations\": " << r.iterations.size() - 1 << ", \"trajectory_runs\": " << r.trajectory_runs
              << ", \"controls\": {";
    for (std::size_t j = 0; j < runs[k].input.search.controls.size(); ++j) {
      std::cout << (j ? ", " : "") << '"' << runs[k].input.search.controls[j].name
                << "\": " << example::shortest(r.controls[static_cast<Eigen::Index>(j)]);
    }
    std::cout << "}}";
  }
  std::cout << "], \"crossrange_nmi\": " << example::shortest(s.crossrange_nmi)
            << ", \"max_heat_rate_btu_ft2_s\": " << example::shortest(s.max_heat_rate_btu)
            << ", \"total_heat_btu_ft2\": " << example::shortest(s.total_heat_btu)
            << ", \"max_sensed_accel_g\": " << example::shortest(s.max_sensed_accel_g)
            << ", \"final_time_s\": " << example::shortest(s.final_time_s)
            << ", \"tps_weight_lb\": " << example::shortest(s.tps_weight_lb) << "}\n";
}

void print_run(const post::RunRecord& run) {
  const post::SearchResult& r = *run.search;
  std::printf("\nrun %s: %s (%s), %zu iterations, %zu trajectories\n", run.name.c_str(), post::to_string(r.status),
              r.message.c_str(), r.iterations.size() - 1, r.trajectory_runs);
  std::printf("%4s %-12s %12s %10s", "iter", "step", "objective", "P2");
  for (const post::Control& c : run.input.search.controls)
    std::printf(" %18s", c.name.c_str());
  std::printf("\n");
  for (const post::IterationRecord& it : r.iterations) {
    std::printf("%4zu %-12s %12.4f %10.3g", it.iteration, post::to_string(it.kind), it.objective, it.p2);
    for (const double u : it.controls)
      std::printf(" %18.7f", u);
    std::printf("\n");
  }
}

void write_profile(const post::SimulationResult<>& flight, std::ostream& csv) {
  csv << "phase,time_s,altitude_ft,relative_speed_ft_s,mach,heat_rate_btu_ft2_s,heat_load_btu_ft2,sensed_accel_g,"
         "bank_deg,alpha_deg,latitude_deg,longitude_deg,downrange_nmi,crossrange_nmi\n";
  std::size_t phase = 0;
  for (std::size_t i = 0; i < flight.samples.size(); ++i) {
    while (phase + 1 < flight.phase_sample.size() && i >= flight.phase_sample[phase + 1])
      ++phase;
    const post::FlightVariables<>& v = flight.samples[i].variables;
    csv << flight.phase_names[phase] << ',' << example::shortest(v.time) << ',' << example::shortest(v.altitude / kFoot)
        << ',' << example::shortest(v.relative_speed / kFoot) << ',' << example::shortest(v.mach) << ','
        << example::shortest(v.heat_rate / kBtuPerFt2S) << ',' << example::shortest(v.heat_load / kBtuPerFt2) << ','
        << example::shortest(v.sensed_acceleration / kG0) << ',' << example::shortest(v.bank_angle / kDegree) << ','
        << example::shortest(v.angle_of_attack / kDegree) << ',' << example::shortest(v.geocentric_latitude / kDegree)
        << ',' << example::shortest(v.longitude / kDegree) << ',' << example::shortest(v.downrange / kNauticalMile)
        << ',' << example::shortest(v.crossrange / kNauticalMile) << '\n';
  }
}

int write_outputs(const Simulator& flight, const std::vector<post::RunRecord>& runs,
                  const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  example::write_reported(
      folder / "runs.csv",
      [&](std::ostream& csv) {
        post::write_run_summary(csv, runs, {"time", "crossrange", "heat_load", "tps_mass"});
      },
      " (SI units)");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const post::TrajectoryProblem<Simulator> problem(flight, runs[k].input.phases, runs[k].input.search,
                                                     runs[k].input.simulation_options);
    example::write_search(folder / ("run_" + std::to_string(k + 1) + "_" + runs[k].name), *runs[k].search, problem,
                          "objective", 1.0);
  }
  example::write_reported(folder / "profile.csv",
                          [&](std::ostream& csv) { write_profile(runs.back().trajectory, csv); });
  example::write_checked(folder / "ssto_entry.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1500,900 font ',10'\nset output 'ssto_entry.png'\n"
              "set datafile separator ','\nset grid\nset key off\n"
              "set multiplot layout 2,3 title 'Example 2: SSTO entry, heat-rate then 1.4 g boundary, then the "
              "departure (run 2)'\n"
              "set xlabel 'relative speed, ft/s'\nset ylabel 'altitude, ft'\n"
              "plot 'profile.csv' every ::1 using 4:3 with lines lw 2\n"
              "set xlabel 'time, s'\nset ylabel 'heat rate, BTU/(ft^2 s)'\n"
              "plot 'profile.csv' every ::1 using 2:6 with lines lw 2, 100 with lines dt 2\n"
              "set ylabel 'sensed acceleration, g'\n"
              "plot 'profile.csv' every ::1 using 2:8 with lines lw 2, 1.4 with lines dt 2\n"
              "set ylabel 'bank angle, deg'\n"
              "plot 'profile.csv' every ::1 using 2:9 with lines lw 2\n"
              "set xlabel 'longitude, deg'\nset ylabel 'geocentric latitude, deg'\n"
              "plot 'profile.csv' every ::1 using 12:11 with lines lw 2\n"
              "set xlabel 'downrange, nmi'\nset ylabel 'crossrange, nmi'\n"
              "plot 'profile.csv' every ::1 using 13:14 with lines lw 2\nunset multiplot\n";
  });
  return example::draw(folder, "ssto_entry.gp", "ssto_entry.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "ssto_entry_output"};
  const auto stop =
      example::parse(argc, argv, "ssto_entry",
                     "usage: ssto_entry [--output-dir DIR] [--json]\n"
                     "Solves the seed's Example 2 (SSTO entry) in two runs: the pull-out bank angle, then the\n"
                     "longest time on the 1.4 g boundary that still reaches 1100 nmi of crossrange. Prints the\n"
                     "runs and writes DIR/runs.csv, DIR/run_*/iterations.csv and search.json, DIR/profile.csv and\n"
                     "DIR/ssto_entry.png (DIR defaults to ssto_entry_output), or with --json prints the result as\n"
                     "one JSON object.\n",
                     line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const Simulator flight = simulator();
    if (!line.json) {
      std::cout << "Example 2: run 1 finds the pull-out bank angle (peak heat rate 100 BTU/(ft^2 s)); run 2\n"
                   "maximizes the time on the 1.4 g boundary subject to a crossrange of "
                << -kCrossrangeNmi << " nmi at 50 000 ft.\n";
    }
    post::SearchOptions settings = options();
    settings.trace = !line.json;
    const std::vector<post::RunRecord> runs = study(flight, settings);
    const Summary s = summarize(runs.back().trajectory);
    const bool all = std::all_of(runs.begin(), runs.end(), converged);
    if (line.json) {
      print_json(runs, s);
      return all ? 0 : 1;
    }
    for (const post::RunRecord& run : runs)
      print_run(run);
    std::printf(
        "\npull-out bank angle %.4f deg (the deck's converged DBANK: %.4f deg)\n"
        "time on the g-boundary %.2f s; crossrange %.2f nmi; final time %.1f s\n"
        "peak heat rate %.2f BTU/(ft^2 s), total heat %.0f BTU/ft^2, peak sensed acceleration %.3f g, "
        "TPS weight %.0f lb\n",
        runs[0].search->controls[0], kPullOutBankDeg, runs[1].search->controls[3], s.crossrange_nmi, s.final_time_s,
        s.max_heat_rate_btu, s.total_heat_btu, s.max_sensed_accel_g, s.tps_weight_lb);
    const int status = write_outputs(flight, runs, line.folder);
    return all ? status : 1;
  } catch (const std::exception& error) {
    std::cerr << "ssto_entry: " << error.what() << '\n';
    return 1;
  }
}
