#pragma once
/// \file
/// \brief Newton-Raphson targeting (seed Table 4): solves y(u) = b by linearized constraint
/// corrections, minimum-norm when there are more controls than constraints and Gauss's least
/// squares when there are more active constraints than controls.

#include <cstddef>

#include "post/optimize/search.hpp"

namespace post {

/// \brief Drives the model's constraints to their values (the objective is ignored): each
/// iteration takes the sensitivities and the correction `-A^+ c` of the violated constraints,
/// searched along for the lowest P2 (`Search::correct_constraints`). Converged when P2 <=
/// `p2_tolerance`. Near the solution of a square system with exact derivatives the full step is
/// taken and the convergence is quadratic. `observe(record)` is called after every iteration.
template <class Policy = ForwardDifference, OptimizationModel Model, class Observer>
SearchResult newton_raphson(const Model& model, const SearchOptions& options, Observer&& observe,
                            const Policy& policy = {}) {
  Search<Policy, Model> search(model, options, policy);
  observe(search.result().iterations.back());
  for (std::size_t iteration = 1; !search.finished(); ++iteration) {
    if (search.p2() <= options.p2_tolerance) {
      search.finish(SearchStatus::converged, "P2 is within its tolerance");
      break;
    }
    if (iteration > options.max_iterations) break;
    const auto start = Search<Policy, Model>::cpu_now();
    std::size_t runs = 0;
    const auto d = search.sensitivities(runs);
    if (!d) break;
    double step = 0.0;
    const bool improved = search.correct_constraints(*d, runs, step);
    search.record(StepKind::constraint, step, std::nullopt, runs, search.seconds_since(start));
    observe(search.result().iterations.back());
    if (!improved) {
      search.finish(SearchStatus::no_progress,
                    "no step along the Newton correction lowers P2; the targets may be infeasible, or the start "
                    "too far for the linearization");
    } else if (search.constraint_correction_stalled()) {
      search.finish(SearchStatus::no_progress, search.stalled_message());
    }
  }
  return search.result();
}

/// \brief `newton_raphson` without an observer.
template <class Policy = ForwardDifference, OptimizationModel Model>
SearchResult newton_raphson(const Model& model, const SearchOptions& options = {}, const Policy& policy = {}) {
  return newton_raphson<Policy>(
      model, options, [](const IterationRecord&) {}, policy);
}

}  // namespace post
