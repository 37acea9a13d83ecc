// transtage_transfer: the seed's Example 3. The accelerated projected gradient method maximizes
// the final weight of a Transtage-class stage flown from a park orbit to a near-geostationary
// orbit by two finite burns (nine controls, five orbital targets at the fourth equatorial
// crossing), then solves the same transfer with two impulsive burns and reports the finite burns'
// loss (examples/transtage_transfer_case.hpp says what is the seed's and what is assumed).
//
// Without --json it prints both iteration summaries as they go, the optima and the loss, and
// writes the iterations (CSV), the searches with their traces (JSON), the optimal finite-burn
// trajectory's profile (CSV) and a plot (PNG) into the output folder. With --json it prints one
// JSON object with the results.

#include <post/io/print_block.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "example_output.hpp"
#include "search_output.hpp"
#include "transtage_transfer_case.hpp"

namespace {

using namespace transtage_transfer;

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

void print_iteration(const post::IterationRecord& r) {
  if (r.iteration == 0) {
    std::printf("%4s %-12s %12s %12s %10s %9s %5s\n", "iter", "step", "W_f, lb", "P2", "CTHA, deg", "|du|/s", "runs");
  }
  const std::string ctha = r.ctha_deg ? std::to_string(*r.ctha_deg).substr(0, 9) : "---";
  std::printf("%4zu %-12s %12.2f %12.4g %10s %9.2e %5zu\n", r.iteration, post::to_string(r.kind),
              r.objective / kPoundForce, r.p2, ctha.c_str(), r.step, r.runs);
  std::fflush(stdout);
}

/// A solved variant: its problem, the search's result and the final weight (lb).
struct Solved {
  post::SearchResult result;
  double final_weight_lb;
};

Solved solve(const Problem& problem, bool report) {
  post::SearchOptions settings = options();
  settings.trace = report;
  post::SearchResult result = example::optimize(problem, settings, report ? &print_iteration : nullptr);
  const double weight = result.evaluation.objective / kPoundForce;
  return {std::move(result), weight};
}

/// The final orbit's elements in the deck's units: a (ft), e, i (deg), argument of periapsis
/// (deg), longitude of the crossing (deg).
std::string orbit_json(const post::Evaluation& e) {
  return "{\"semi_major_axis_ft\": " + example::shortest(e.dependent[0] / kFoot) +
         ", \"eccentricity\": " + example::shortest(e.dependent[1]) +
         ", \"inclination_deg\": " + example::shortest(e.dependent[2] * kDegreesPerRadian) +
         ", \"argument_of_periapsis_deg\": " + example::shortest(e.dependent[3] * kDegreesPerRadian) +
         ", \"node_longitude_deg\": " + example::shortest(e.dependent[4] * kDegreesPerRadian) + "}";
}

std::string variant_json(const Solved& s, const Problem& problem) {
  std::string json = "{\"status\": \"" + std::string(post::to_string(s.result.status)) +
                     "\", \"iterations\": " + std::to_string(s.result.iterations.size() - 1) +
                     ", \"trajectory_runs\": " + std::to_string(s.result.trajectory_runs) +
                     ", \"final_weight_lb\": " + example::shortest(s.final_weight_lb) +
                     ", \"p2\": " + example::shortest(s.result.p2) + ", \"controls\": {";
  for (std::size_t j = 0; j < problem.control_count(); ++j) {
    json += (j ? ", \"" : "\"") + problem.control_name(j) +
            "\": " + example::shortest(s.result.controls[static_cast<Eigen::Index>(j)]);
  }
  return json + "}, \"orbit\": " + orbit_json(s.result.evaluation) + "}";
}

void print_optimum(const char* title, const Solved& s, const Problem& problem) {
  const post::Evaluation& e = s.result.evaluation;
  std::printf("\n%s: %s, %s\n%zu trajectories; final weight %.2f lb, P2 %.3g, CTHA %.4f deg\n", title,
              post::to_string(s.result.status), s.result.message.c_str(), s.result.trajectory_runs, s.final_weight_lb,
              s.result.p2, s.result.ctha_deg.value_or(0.0));
  std::printf("orbit: a %.0f ft, e %.6f, i %.4f deg, argument of perigee %.4f deg, node longitude %.4f deg\n",
              e.dependent[0] / kFoot, e.dependent[1], e.dependent[2] * kDegreesPerRadian,
              e.dependent[3] * kDegreesPerRadian, e.dependent[4] * kDegreesPerRadian);
  for (std::size_t j = 0; j < problem.control_count(); ++j) {
    std::printf("  %-24s %.9g\n", problem.control_name(j).c_str(), s.result.controls[static_cast<Eigen::Index>(j)]);
  }
}

int write_outputs(const Solved& finite, const Problem& finite_problem, const Solved& impulsive,
                  const Problem& impulsive_problem, const std::filesystem::path& folder) {
  example::write_search(folder, finite.result, finite_problem, "final_weight_lb", kPoundForce);
  example::write_search(folder / "impulsive", impulsive.result, impulsive_problem, "final_weight_lb", kPoundForce);
  const post::SimulationResult<> optimal = finite_problem.evaluate(finite.result.controls).result;
  example::write_reported(folder / "profile.csv", [&](std::ostream& csv) {
    post::write_profile(csv, optimal,
                        {.variables = {"time", "altitude", "inertial_speed", "weight", "geocentric_latitude",
                                       "longitude", "semi_major_axis", "eccentricity", "inclination", "pitch", "yaw"}});
  });
  example::write_checked(folder / "transtage_transfer.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,1000 font ',11'\nset output 'transtage_transfer.png'\n"
              "set datafile separator ','\nset grid\nset key off\n"
              "set multiplot layout 2,2 title 'Example 3: park orbit to near-geostationary, maximum final weight'\n"
              "set xlabel 'iteration'\nset ylabel 'final weight, lb'\n"
              "plot 'iterations.csv' every ::1 using 1:3 with linespoints lw 2 pt 7\n"
              "set ylabel 'P2 (constraint error)'\nset logscale y\nset format y '10^{%L}'\n"
              "plot 'iterations.csv' every ::1 using 1:($4 > 0 ? $4 : 1e-20) with linespoints lw 2 pt 7\n"
              "unset logscale y\nset format y '%g'\nset xlabel 'time, h'\nset ylabel 'altitude, n mi'\n"
              "plot 'profile.csv' every ::1 using ($1/3600):($2/6076.12) with lines lw 2\n"
              "set ylabel 'inclination, deg'\n"
              "plot 'profile.csv' every ::1 using ($1/3600):9 with lines lw 2\n"
              "unset multiplot\n";
  });
  return example::draw(folder, "transtage_transfer.gp", "transtage_transfer.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "transtage_transfer_output"};
  const auto stop =
      example::parse(argc, argv, "transtage_transfer",
                     "usage: transtage_transfer [--output-dir DIR] [--json]\n"
                     "Solves the seed's Example 3 with finite burns and with impulsive burns; prints the iteration\n"
                     "summaries and writes DIR/iterations.csv, DIR/search.json, DIR/impulsive/..., DIR/profile.csv\n"
                     "and DIR/transtage_transfer.png (DIR defaults to transtage_transfer_output), or with --json\n"
                     "prints the results as one JSON object.\n",
                     line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const auto simulator = transtage_transfer::simulator();
    const Problem finite_problem(simulator, phases(), formulation(), simulation_options());
    const Problem impulsive_problem(simulator, impulsive_phases(), impulsive_formulation(), simulation_options());
    if (!line.json) {
      std::cout << "Example 3: maximize the final weight; a = 138936480 ft, e = 0.03, i = 5 deg, argument of "
                   "perigee 180 deg,\nnode longitude 58.96 deg at the fourth equatorial crossing; nine controls.\n\n";
    }
    const Solved finite = solve(finite_problem, !line.json);
    if (!line.json) std::cout << "\nThe same transfer with two impulsive burns (eight controls):\n\n";
    const Solved impulsive = solve(impulsive_problem, !line.json);
    const bool converged = finite.result.status == post::SearchStatus::converged &&
                           impulsive.result.status == post::SearchStatus::converged;
    const double loss = impulsive.final_weight_lb - finite.final_weight_lb;
    if (line.json) {
      std::cout << "{\"finite\": " << variant_json(finite, finite_problem)
                << ",\n \"impulsive\": " << variant_json(impulsive, impulsive_problem)
                << ",\n \"finite_burn_loss_lb\": " << example::shortest(loss) << "}\n";
      return converged ? 0 : 1;
    }
    print_optimum("Finite burns", finite, finite_problem);
    print_optimum("Impulsive burns", impulsive, impulsive_problem);
    std::printf(
        "\nfinite-burn loss: %.2f lb of final weight (the burns' gravity and steering losses and the "
        "settling propellant)\n",
        loss);
    const int status = write_outputs(finite, finite_problem, impulsive, impulsive_problem, line.folder);
    return converged ? status : 1;
  } catch (const std::exception& error) {
    std::cerr << "transtage_transfer: " << error.what() << '\n';
    return 1;
  }
}
