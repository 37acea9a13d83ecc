#pragma once
// `post run` over one simulator type: a problem of a deck flown with its search, printed as POST
// prints a run (iteration summaries as they happen, the optimum, the print block) or as one JSON
// object. Each simulator type is compiled in a file of its own (run_*.cpp).

#include <cstddef>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "post/io/deck_run.hpp"
#include "post/io/json.hpp"
#include "post/io/print_block.hpp"
#include "post/optimize/projected_gradient.hpp"
#include "post/optimize/trajectory_problem.hpp"
#include "profile_plot.hpp"
#include "run_settings.hpp"

namespace post_program {

namespace detail {

inline std::string number(double x) {
  return post::json_number(x);
}

/// The value of an output `quantity` in the run's units.
inline double in_units(double si, post::Dimension dimension, const RunSettings& settings) {
  return post::from_si(si, dimension, settings.units);
}

/// The output file `path` of problem `problem`: the path itself for the first problem, with
/// `_2`, `_3`, ... before its extension for the others.
inline std::string for_problem(const std::string& path, std::size_t problem) {
  if (path.empty() || problem == 0) return path;
  const std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) dot = path.size();
  return path.substr(0, dot) + '_' + std::to_string(problem + 1) + path.substr(dot);
}

/// Prints one iteration as POST's iteration summary does (Table 13's columns).
inline void print_iteration(std::ostream& out, const post::IterationRecord& r, const std::string& objective) {
  if (r.iteration == 0) {
    char header[160];
    std::snprintf(header, sizeof header, "%4s %-12s %16s %12s %10s %9s %5s\n", "iter", "step", objective.c_str(), "P2",
                  "CTHA, deg", "|du|", "runs");
    out << header;
  }
  char line[160];
  const std::string ctha = r.ctha_deg ? number(*r.ctha_deg).substr(0, 9) : "---";
  std::snprintf(line, sizeof line, "%4zu %-12s %16.8g %12.4g %10s %9.2e %5zu\n", r.iteration, post::to_string(r.kind),
                r.objective, r.p2, ctha.c_str(), r.step, r.runs);
  out << line << std::flush;
}

/// Reports a search's result: its status, controls, constraints and objective, in the run's units,
/// as text on `report` and as members of the problem's JSON object on `json`.
template <class Model>
void report_search(const post::SearchResult& result, const Model& model, const post::DeckSearch& search,
                   const RunSettings& settings, std::ostream& report, std::ostream& json) {
  report << "status: " << post::to_string(result.status) << (result.message.empty() ? "" : " (" + result.message + ")")
         << ", " << result.iterations.size() - 1 << " iterations, " << result.trajectory_runs << " trajectories\n";
  json << ", \"status\": \"" << post::to_string(result.status) << "\", \"iterations\": " << result.iterations.size() - 1
       << ", \"trajectory_runs\": " << result.trajectory_runs << ", \"p2\": " << number(result.p2)
       << ", \"ctha_deg\": " << (result.ctha_deg ? number(*result.ctha_deg) : "null");
  report << "controls:\n";
  json << ", \"controls\": [";
  for (std::size_t j = 0; j < model.control_count(); ++j) {
    const double value = result.controls[static_cast<Eigen::Index>(j)];
    report << "  " << model.control_name(j) << " = " << number(value) << '\n';
    json << (j ? ", " : "") << "{\"name\": " << post::json_string(model.control_name(j))
         << ", \"value\": " << number(value) << '}';
  }
  json << "], \"constraints\": [";
  report << "constraints:\n";
  for (std::size_t i = 0; i < search.targets.size(); ++i) {
    const post::DeckQuantity& quantity = search.targets[i];
    const post::Target& target = search.formulation.targets[i];
    const double value =
        in_units(result.evaluation.dependent[static_cast<Eigen::Index>(i)], quantity.dimension, settings);
    const double desired = in_units(target.value, quantity.dimension, settings);
    const double tolerance =
        in_units(target.tolerance, quantity.dimension, settings) - in_units(0.0, quantity.dimension, settings);
    report << "  " << quantity.name << " at " << quantity.event << " = " << number(value) << " (" << number(desired)
           << " +- " << number(tolerance) << ' ' << post::unit_symbol(quantity.dimension, settings.units) << ")\n";
    json << (i ? ", " : "") << "{\"name\": " << post::json_string(quantity.name)
         << ", \"event\": " << post::json_string(quantity.event) << ", \"value\": " << number(value)
         << ", \"desired\": " << number(desired) << ", \"tolerance\": " << number(tolerance) << '}';
  }
  json << ']';
  if (search.objective) {
    const double value = in_units(result.evaluation.objective, search.objective->dimension, settings);
    report << "objective: " << search.objective->name << " at " << search.objective->event << " = " << number(value)
           << ' ' << post::unit_symbol(search.objective->dimension, settings.units) << '\n';
    json << ", \"objective\": {\"name\": " << post::json_string(search.objective->name)
         << ", \"event\": " << post::json_string(search.objective->event) << ", \"value\": " << number(value) << '}';
  }
}

/// Writes the final trajectory's profile (CSV) and, when asked, its plot (PNG).
inline void write_profile_and_plot(const post::SimulationResult<>& flown, post::PrintBlock profile,
                                   const std::string& title, std::size_t problem, const RunSettings& settings,
                                   std::ostream& report) {
  const std::string png_path = for_problem(settings.plot, problem);
  const std::string csv_path = for_problem(
      !settings.profile.empty() || settings.plot.empty() ? settings.profile : settings.plot + ".csv", problem);
  if (csv_path.empty()) return;
  if (profile.variables.empty()) profile.variables = {"time", "altitude", "inertial_speed", "weight"};
  if (profile.variables.front() != "time" && profile.variables.front() != "TIME")
    profile.variables.insert(profile.variables.begin(), "time");
  {
    std::ofstream csv(csv_path);
    if (!csv) throw post::InputError("cannot write the profile " + csv_path, "give a writable path");
    post::write_profile(csv, flown, profile);
  }
  report << "wrote " << csv_path << '\n';
  if (png_path.empty()) return;
  std::vector<std::string> columns;
  for (const std::string& name : profile.variables) {
    const auto& info = post::find_flight_variable<double>(name);
    columns.push_back(std::string(info.name) + ", " + std::string(post::unit_symbol(info.dimension, settings.units)));
  }
  plot_profile(csv_path, columns, png_path, title.empty() ? "problem " + std::to_string(problem + 1) : title);
  report << "wrote " << png_path << '\n';
}

}  // namespace detail

/// `post run` of problem `problem` (0-based), `run`, flown by `simulator`: the iteration summary
/// as it goes, the optimum, the phase summary and the print block on standard output (with
/// `settings.json` the progress on standard error and the result as the returned JSON object).
template <class Simulator>
RunOutcome run_problem(const post::DeckRun& run, std::size_t problem, const Simulator& simulator,
                       const RunSettings& settings) {
  std::ostream& report = settings.json ? std::cerr : std::cout;  // progress goes beside the JSON
  const post::DeckTrajectory& trajectory = run.trajectory;
  const post::DeckSearch& search = run.search;
  report << "problem " << problem + 1 << (trajectory.title.empty() ? "" : ": " + trajectory.title) << '\n'
         << "  " << trajectory.phases.size() << (trajectory.phases.size() == 1 ? " phase, " : " phases, ")
         << (search.mode == post::DeckSearchMode::nominal
                 ? std::string("the nominal trajectory")
                 : "the accelerated projected gradient over " + std::to_string(search.formulation.controls.size()) +
                       " controls and " + std::to_string(search.formulation.targets.size()) + " constraints")
         << '\n';

  std::ostringstream json;
  json << "{\"problem\": " << problem + 1 << ", \"title\": " << post::json_string(trajectory.title);
  post::SimulationResult<> flown;
  if (search.mode == post::DeckSearchMode::nominal) {
    flown = simulator.run(trajectory.phases, trajectory.options);
  } else {
    const post::TrajectoryProblem<Simulator> model(simulator, trajectory.phases, search.formulation,
                                                   trajectory.options);
    post::SearchOptions options = search.options;
    options.threads = settings.threads;
    const post::Dimension dimension = search.objective ? search.objective->dimension : post::Dimension::dimensionless;
    const std::string label =
        search.objective ? search.objective->name + ", " + std::string(post::unit_symbol(dimension, settings.units))
                         : "objective";
    const post::SearchResult result = post::projected_gradient(model, options, [&](post::IterationRecord record) {
      record.objective = detail::in_units(record.objective, dimension, settings);
      detail::print_iteration(report, record, label);
    });
    detail::report_search(result, model, search, settings, report, json);
    flown = model.evaluate(result.controls).result;
  }

  post::PrintBlock block = trajectory.print;
  block.units = settings.units;
  if (!settings.json) post::write_phase_summary(std::cout, flown, settings.units);
  if (!block.variables.empty()) {
    if (!settings.json) post::write_print_block(std::cout, flown, block);
    const auto& last = flown.samples.back().variables;
    json << ", \"final\": {";
    for (std::size_t k = 0; k < block.variables.size(); ++k) {
      const auto& info = post::find_flight_variable<double>(block.variables[k]);
      json << (k ? ", " : "") << post::json_string(block.variables[k]) << ": "
           << detail::number(post::from_si(last.*info.field, info.dimension, settings.units));
    }
    json << '}';
  }
  detail::write_profile_and_plot(flown, block, trajectory.title, problem, settings, report);
  json << '}';
  return {json.str()};
}

}  // namespace post_program
