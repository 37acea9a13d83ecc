// The study of examples/ssto_entry.cpp (Newton-Raphson and the projected gradient over the two
// runs), in a file of its own to keep each file's compile time short.

#include "ssto_entry_case.hpp"

namespace ssto_entry {
namespace {

/// Newton-Raphson for a targeting run, the projected gradient for an optimization run.
struct Solve {
  post::SearchResult operator()(const example::EntryProblem& problem, const post::SearchOptions& options) const {
    return problem.objective_weight() == 0.0 ? example::target(problem, options, nullptr)
                                             : example::optimize(problem, options, nullptr);
  }
};

}  // namespace

std::vector<post::RunRecord> study(const Simulator& flight, const post::SearchOptions& settings) {
  post::RunInput base{.phases = pull_out_phases(), .search = pull_out_search(), .search_options = settings};
  return post::multiple_runs(flight, base, Solve{}, post::Run{"pull_out", [](post::RunInput&) {}},
                             post::Run{"departure",
                                       [](post::RunInput& input) {
                                         const auto more = closed_loop_phases();
                                         input.phases.insert(input.phases.end(), more.begin(), more.end());
                                         input.search = departure_search();
                                       },
                                       post::RunStart::previous_result});
}

}  // namespace ssto_entry
