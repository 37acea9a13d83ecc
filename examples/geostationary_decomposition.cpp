// geostationary_decomposition: the seed's Example 5. A Titan IIIC-class launch to a geostationary
// drift orbit, the payload maximized twice: by decomposition (the master problem's projected
// gradient over three Newton-Raphson subproblems: the ascent, the apogee-raising burn, the
// circularization and plane change; seed Table 17) and whole (the projected gradient over all
// ten controls and eight constraints; Table 16). examples/geostationary_decomposition_case.hpp says
// what is the seed's and what is assumed.
//
// Without --json it prints both iteration summaries as they go (the master's with each point's
// park orbit and transfer inclination), the optima, and writes the iterations (CSV), the searches
// (JSON), the optimal trajectory's profile (CSV) and a plot (PNG) into the output folder. With
// --json it prints one JSON object with the results.

#include <post/io/print_block.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "example_output.hpp"
#include "geostationary_decomposition_case.hpp"
#include "search_output.hpp"

namespace {

using namespace geostationary_decomposition;
using Decomposition = example::AscentDecomposition;

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

void print_header(const char* extra) {
  std::printf("%4s %-12s %11s %11s %10s %5s%s\n", "iter", "step", "payload, lb", "P2", "CTHA, deg", "runs", extra);
}

std::string ctha_text(const post::IterationRecord& r) {
  return r.ctha_deg ? std::to_string(*r.ctha_deg).substr(0, 9) : "---";
}

/// The master's iterations with its controls: the park orbit's inertial speed and the transfer
/// inclination, as Table 17 shows them.
void print_master(const post::IterationRecord& r) {
  if (r.iteration == 0) print_header("  park speed, ft/s  transfer i, deg");
  std::printf("%4zu %-12s %11.2f %11.3g %10s %5zu  %16.2f  %15.4f\n", r.iteration, post::to_string(r.kind),
              r.objective / kPoundForce, r.p2, ctha_text(r).c_str(), r.runs, r.controls[0] / kFoot,
              r.controls[2] * kDegreesPerRadian);
  std::fflush(stdout);
}

void print_whole(const post::IterationRecord& r) {
  if (r.iteration == 0) print_header("");
  std::printf("%4zu %-12s %11.2f %11.3g %10s %5zu\n", r.iteration, post::to_string(r.kind), r.objective / kPoundForce,
              r.p2, ctha_text(r).c_str(), r.runs);
  std::fflush(stdout);
}

/// What the optimum flies: the park orbit (perigee and apogee altitudes, n mi), the transfer
/// inclination (deg) and the Transtage's propellant left (lb).
struct Mission {
  double park_perigee_nmi, park_apogee_nmi, transfer_inclination_deg, drift_perigee_nmi, final_inclination_deg,
      propellant_left_lb;
};

Mission mission_of(const post::SimulationResult<>& flight) {
  const auto start = [&](const char* phase) -> const post::FlightVariables<double>& {
    for (std::size_t k = 0; k < flight.phase_names.size(); ++k)
      if (flight.phase_names[k] == phase) return flight.phase_starts[k].variables;
    throw post::InputError(std::string("no phase ") + phase, "fly the case's phases");
  };
  const auto& park = start("park_coast");
  const auto& transfer = start("transfer_coast");
  const auto& drift = start("drift");
  return {park.periapsis_altitude / kNauticalMile,  park.apoapsis_altitude / kNauticalMile,
          transfer.inclination * kDegreesPerRadian, drift.periapsis_altitude / kNauticalMile,
          drift.inclination * kDegreesPerRadian,    drift.propellant_mass / kPoundMass};
}

std::string mission_json(const Mission& m) {
  return "{\"park_perigee_nmi\": " + example::shortest(m.park_perigee_nmi) +
         ", \"park_apogee_nmi\": " + example::shortest(m.park_apogee_nmi) +
         ", \"transfer_inclination_deg\": " + example::shortest(m.transfer_inclination_deg) +
         ", \"drift_perigee_nmi\": " + example::shortest(m.drift_perigee_nmi) +
         ", \"final_inclination_deg\": " + example::shortest(m.final_inclination_deg) +
         ", \"propellant_left_lb\": " + example::shortest(m.propellant_left_lb) + "}";
}

/// A solved formulation: the search, the trajectories it flew, and what its optimum flies.
struct Solved {
  post::SearchResult result;
  std::size_t trajectories;
  Mission mission;
  post::SimulationResult<> flight;
};

std::string solved_json(const Solved& s) {
  return "{\"status\": \"" + std::string(post::to_string(s.result.status)) +
         "\", \"iterations\": " + std::to_string(s.result.iterations.size() - 1) +
         ", \"trajectory_runs\": " + std::to_string(s.trajectories) +
         ", \"payload_lb\": " + example::shortest(s.result.evaluation.objective / kPoundForce) +
         ", \"p2\": " + example::shortest(s.result.p2) + ", \"mission\": " + mission_json(s.mission) + "}";
}

void print_optimum(const char* title, const Solved& s) {
  const Mission& m = s.mission;
  std::printf("\n%s: %s, %s\n%zu trajectories; payload %.2f lb, P2 %.3g, CTHA %.4f deg\n", title,
              post::to_string(s.result.status), s.result.message.c_str(), s.trajectories,
              s.result.evaluation.objective / kPoundForce, s.result.p2, s.result.ctha_deg.value_or(0.0));
  std::printf(
      "park orbit %.1f x %.1f n mi, transfer inclination %.3f deg, drift orbit perigee %.1f n mi and "
      "inclination %.4f deg, %.1f lb of Transtage propellant left\n",
      m.park_perigee_nmi, m.park_apogee_nmi, m.transfer_inclination_deg, m.drift_perigee_nmi, m.final_inclination_deg,
      m.propellant_left_lb);
}

int write_outputs(const Solved& decomposed, const Decomposition& master, const Solved& whole,
                  const Problem& whole_problem, const std::filesystem::path& folder) {
  example::write_search(folder, decomposed.result, master, "payload_lb", kPoundForce);
  example::write_search(folder / "whole", whole.result, whole_problem, "payload_lb", kPoundForce);
  example::write_reported(folder / "profile.csv", [&](std::ostream& csv) {
    post::write_profile(
        csv, decomposed.flight,
        {.variables = {"time", "altitude", "inertial_speed", "weight", "geocentric_latitude", "longitude",
                       "apoapsis_altitude", "periapsis_altitude", "inclination", "pitch", "yaw"}});
  });
  example::write_checked(folder / "geostationary_decomposition.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,1000 font ',11'\nset output 'geostationary_decomposition.png'\n"
              "set datafile separator ','\nset grid\n"
              "set multiplot layout 2,2 title 'Example 5: Titan IIIC-class geostationary mission, maximum payload'\n"
              "set xlabel 'iteration'\nset ylabel 'payload, lb'\nset key bottom right\n"
              "plot 'iterations.csv' every ::1 using 1:3 with linespoints lw 2 pt 7 title 'decomposition', "
              "'whole/iterations.csv' every ::1 using 1:3 with linespoints lw 2 pt 6 title 'whole'\n"
              "set ylabel 'P2 (constraint error)'\nset logscale y\nset format y '10^{%L}'\n"
              "plot 'iterations.csv' every ::1 using 1:($4 > 0 ? $4 : 1e-20) with linespoints lw 2 pt 7 "
              "title 'decomposition', 'whole/iterations.csv' every ::1 using 1:($4 > 0 ? $4 : 1e-20) with "
              "linespoints lw 2 pt 6 title 'whole'\n"
              "unset logscale y\nset format y '%g'\nset key off\nset xlabel 'time, h'\n"
              "set ylabel 'altitude, n mi'\n"
              "plot 'profile.csv' every ::1 using ($1/3600):($2/1852) with lines lw 2\n"
              "set ylabel 'inclination, deg'\n"
              "plot 'profile.csv' every ::1 using ($1/3600):($9*180/pi) with lines lw 2\n"
              "unset multiplot\n";
  });
  return example::draw(folder, "geostationary_decomposition.gp", "geostationary_decomposition.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "geostationary_decomposition_output"};
  const auto stop = example::parse(
      argc, argv, "geostationary_decomposition",
      "usage: geostationary_decomposition [--output-dir DIR] [--json]\n"
      "Solves the seed's Example 5 by decomposition and whole; prints the iteration summaries and writes\n"
      "DIR/iterations.csv, DIR/search.json, DIR/whole/..., DIR/profile.csv and\n"
      "DIR/geostationary_decomposition.png (DIR defaults to geostationary_decomposition_output), or with\n"
      "--json prints the results as one JSON object.\n",
      line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const auto simulator = geostationary_decomposition::simulator();
    const Problem full(simulator, phases(), formulation(false), simulation_options());
    const Decomposition master(full, decomposition());
    if (!line.json) {
      std::cout << "Example 5 by decomposition: master (2 constraints x 3 controls) over SP1(3x3) ascent, SP2(3x3) "
                   "apogee raising, "
                   "SP3(3x3) circularization\n\n";
    }
    post::SearchResult decomposed_result = example::optimize(master, options(), line.json ? nullptr : &print_master);
    // Solved again from the search's last subproblem solutions: a fresh start may find SP3's other
    // root (case header, `targets`).
    const Eigen::VectorXd solution = master.evaluate(decomposed_result.controls).solution;
    post::SimulationResult<> decomposed_flight = full.evaluate(solution).result;
    const Solved decomposed{std::move(decomposed_result), master.trajectory_runs(), mission_of(decomposed_flight),
                            std::move(decomposed_flight)};

    if (!line.json)
      std::cout << "\nThe same mission whole: 9 constraints x 10 controls, the projected gradient over all\n\n";
    const Problem whole_problem(simulator, phases(), formulation(true), simulation_options());
    post::SearchResult whole_result =
        example::optimize(whole_problem, whole_options(), line.json ? nullptr : &print_whole);
    post::SimulationResult<> whole_flight = whole_problem.evaluate(whole_result.controls).result;
    const std::size_t whole_runs = whole_result.trajectory_runs;
    const Solved whole{std::move(whole_result), whole_runs, mission_of(whole_flight), std::move(whole_flight)};

    const bool converged = decomposed.result.status == post::SearchStatus::converged &&
                           whole.result.status == post::SearchStatus::converged;
    const double difference =
        std::abs(decomposed.result.evaluation.objective / whole.result.evaluation.objective - 1.0);
    if (line.json) {
      std::cout << "{\"decomposition\": " << solved_json(decomposed) << ",\n \"whole\": " << solved_json(whole)
                << ",\n \"payload_difference\": " << example::shortest(difference) << "}\n";
      return converged ? 0 : 1;
    }
    print_optimum("Decomposition", decomposed);
    print_optimum("Whole", whole);
    std::printf("\nthe payloads differ by %.3g of the whole problem's\n", difference);
    const int status = write_outputs(decomposed, master, whole, whole_problem, line.folder);
    return converged ? status : 1;
  } catch (const std::exception& error) {
    std::cerr << "geostationary_decomposition: " << error.what() << '\n';
    return 1;
  }
}
