#pragma once
/// \file
/// \brief POST's multiple runs (seed, "Multiple Runs"): a base problem, then runs that add,
/// change or delete phase data and search data, each applied to the problem as the runs before
/// left it; a run may start from the converged result of the one before. One summary table
/// across the runs.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/io/json.hpp"
#include "post/optimize/search.hpp"
#include "post/optimize/trajectory_problem.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief The input of one run: its phases, its search (no controls: the trajectory is only
/// flown) and the simulation options (for simulators of the default model set).
struct RunInput {
  std::vector<PhaseInput<>> phases;
  SearchFormulation search;
  SearchOptions search_options;
  SimulationOptions simulation_options;
};

/// \brief Where a run starts: from the input as the runs before left it, or from that input
/// with the previous run's converged controls applied (its phase data, and the initial values
/// of the controls it shares by name).
enum class RunStart { input, previous_result };

/// \brief One run of a study: its name, where it starts, and `change`, any callable that adds,
/// changes or deletes data: `change(RunInput&)`, or `change(RunInput&, const
/// std::vector<RunRecord>& before)` to read the runs before it (to size the vehicle from the
/// previous run's `tps_mass`, say).
template <class Change>
struct Run {
  std::string name;
  Change change;
  RunStart start = RunStart::input;
};
template <class Change>
Run(std::string, Change, RunStart = RunStart::input) -> Run<Change>;

/// \brief What each run's record keeps.
enum class RunRecording {
  everything,  ///< the run's input and its whole trajectory
  /// Of the input its search formulation only (no phases), of the trajectory all but the samples
  /// (the events, the phase starts and the final sample): a long study's memory stays small.
  summary,
};

/// \brief What a run did: its input, the search's result (none when it had no controls) and
/// the trajectory flown at its final controls.
struct RunRecord {
  std::string name;
  RunInput input;
  std::optional<SearchResult> search;
  SimulationResult<> trajectory;
};

namespace detail {

/// The run's input after the previous run: its converged controls written into this run's
/// phases (as changed, so phases it added stay) and into the initial values of the controls of
/// the same name.
template <class Simulator>
RunInput continued(const Simulator& simulator, const RunRecord& previous, RunInput next) {
  if (!previous.search) return next;
  const SearchFormulation controls_only{previous.input.search.controls, {}, std::nullopt};
  const TrajectoryProblem<Simulator> problem(simulator, next.phases, controls_only, next.simulation_options);
  next.phases = problem.apply(previous.search->controls);
  for (Control& c : next.search.controls) {
    for (std::size_t j = 0; j < previous.input.search.controls.size(); ++j) {
      if (previous.input.search.controls[j].name == c.name)
        c.initial = previous.search->controls[static_cast<Eigen::Index>(j)];
    }
  }
  return next;
}

/// Applies `run`'s change to `input` (as the runs before left it), flies or searches it, and
/// appends its record.
template <class Simulator, class Solve, class Change>
void one_run(const Simulator& simulator, RunInput& input, const Solve& solve, const Run<Change>& run,
             std::vector<RunRecord>& records, RunRecording recording = RunRecording::everything) {
  try {
    if constexpr (requires { run.change(input, records); }) {
      run.change(input, std::as_const(records));
    } else {
      run.change(input);
    }
    RunInput start = run.start == RunStart::previous_result && !records.empty()
                         ? continued(simulator, records.back(), input)
                         : input;
    RunRecord record{run.name, start, std::nullopt, {}};
    if (start.search.controls.empty()) {
      record.trajectory = simulator.run(start.phases, start.simulation_options);
    } else {
      const TrajectoryProblem<Simulator> problem(simulator, start.phases, start.search, start.simulation_options);
      record.search = solve(problem, start.search_options);
      record.trajectory = problem.evaluate(record.search->controls).result;
    }
    if (run.start == RunStart::previous_result) input = std::move(start);
    if (recording == RunRecording::summary) {
      // Moved from empty vectors, which free the memory (assigning `{}` would keep it).
      record.input.phases = decltype(record.input.phases)();
      record.trajectory.samples = decltype(record.trajectory.samples)();
      record.trajectory.events.shrink_to_fit();
      record.trajectory.phase_starts.shrink_to_fit();
    }
    records.push_back(std::move(record));
  } catch (Error& error) {
    ErrorLocation where;
    where.model = "run " + run.name;
    error.locate(where);
    throw;
  }
}

}  // namespace detail

/// \brief Runs `base` with the first run's change, then each later run's change on the input as
/// the run before left it, searching with `solve(problem, options)` (for example
/// `[](const auto& p, const auto& o) { return projected_gradient(p, o); }`) when the run has
/// controls. The simulator must outlive the call. Controls that move the start (`control::Start`)
/// are carried by name like any other, but a later run's phases do not record them: give the
/// later run the same control. A run whose search does not converge is recorded, and the study
/// goes on; an input error stops it, naming the run.
template <class Simulator, class Solve, class... Changes>
std::vector<RunRecord> multiple_runs(const Simulator& simulator, RunInput base, const Solve& solve,
                                     const Run<Changes>&... runs) {
  std::vector<RunRecord> records;
  records.reserve(sizeof...(runs));
  (detail::one_run(simulator, base, solve, runs, records), ...);
  return records;
}

/// \brief The same for runs listed at run time (a sweep, a study of thousands), all with changes
/// of one type. A study's memory is the sum of its records': with `RunRecording::everything` each
/// keeps its input and its whole trajectory (tens of kB for the sample ascent), with `summary`
/// what a table across the runs needs; a run's change then sees the earlier records summarized.
template <class Simulator, class Solve, class Change>
std::vector<RunRecord> multiple_runs(const Simulator& simulator, RunInput base, const Solve& solve,
                                     const std::vector<Run<Change>>& runs,
                                     RunRecording recording = RunRecording::everything) {
  std::vector<RunRecord> records;
  records.reserve(runs.size());
  for (const Run<Change>& run : runs)
    detail::one_run(simulator, base, solve, run, records, recording);
  return records;
}

/// \brief The summary across runs as CSV: run, status (`flown` without a search), iterations,
/// trajectories, objective, P2, then `variables` (dictionary names) at each trajectory's end in
/// SI units.
inline void write_run_summary(std::ostream& out, const std::vector<RunRecord>& records,
                              const std::vector<std::string>& variables) {
  std::vector<FlightVariable<double>> fields;
  for (const std::string& name : variables)
    fields.push_back(find_flight_variable(name).field);
  out << "run,status,iterations,trajectories,objective,p2";
  for (const std::string& name : variables)
    out << ',' << name;
  out << '\n';
  for (const RunRecord& r : records) {
    out << r.name << ',';
    if (r.search) {
      out << to_string(r.search->status) << ',' << r.search->iterations.size() - 1 << ',' << r.search->trajectory_runs
          << ',' << json_number(r.search->evaluation.objective) << ',' << json_number(r.search->p2);
    } else {
      out << "flown,0,1,,";
    }
    for (const auto field : fields)
      out << ',' << json_number(r.trajectory.final.variables.*field);
    out << '\n';
  }
}

}  // namespace post
