#pragma once
/// \file
/// \brief POST's backup single-penalty-function methods (seed Table 4): minimize
/// `F + K P2` (the weighted cost plus K times the weighted constraint error of eq. 38) with
/// steepest descent, conjugate gradients or Davidon's method, chosen statically.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "post/optimize/davidon.hpp"
#include "post/optimize/line_search.hpp"
#include "post/optimize/search.hpp"

namespace post {

/// \brief The direction of search: the negative gradient.
struct SteepestDescent {};
/// \brief Fletcher and Reeves' conjugate gradients, restarted every n iterations.
struct ConjugateGradients {};
/// \brief Davidon's variable metric, its inverse-Hessian estimate updated in the
/// Broyden-Fletcher-Goldfarb-Shanno form: with the penalty's ill-conditioning and these
/// parabolic searches the Davidon-Fletcher-Powell form stalls (measured: min x1 + x2 on the
/// circle of radius sqrt 2 with K = 1e4 does not converge in 500 iterations; BFGS takes 224).
struct DavidonMethod {};

/// \brief Minimizes `F + penalty_weight P2` without constraints: each iteration takes the
/// sensitivities, a direction of `Direction` and a one-dimensional search fitted by a parabola.
/// It converges when an iteration changes the penalized cost by less than `cost_tolerance` and
/// the scaled controls by less than `control_tolerance`, or the slope along the direction is
/// below `cost_tolerance`. The constraints hold only as well as the weight makes them (the
/// minimizer is off the constrained optimum by about 1 / weight): a backup, as in POST, for
/// problems the projected gradient cannot start on. `observe(record)` is called every iteration.
template <class Direction, class Policy = ForwardDifference, OptimizationModel Model, class Observer>
SearchResult penalty_method(const Model& model, double penalty_weight, const SearchOptions& options, Observer&& observe,
                            const Policy& policy = {}) {
  if (!(penalty_weight > 0.0) || !std::isfinite(penalty_weight)) {
    throw InputError("the penalty weight is not positive", "give K > 0: the price of one unit of P2");
  }
  Search<Policy, Model> search(model, options, policy);
  observe(search.result().iterations.back());
  const auto m = static_cast<Eigen::Index>(model.control_count());
  const auto penalized = [&](double cost, double p2) { return cost + penalty_weight * p2; };
  Eigen::MatrixXd metric = Eigen::MatrixXd::Identity(m, m);
  Eigen::VectorXd previous_gradient, previous_direction, previous_z;
  for (std::size_t iteration = 1; iteration <= options.max_iterations && !search.finished(); ++iteration) {
    const auto start = Search<Policy, Model>::cpu_now();
    std::size_t runs = 0;
    const auto d = search.sensitivities(runs);
    if (!d) break;
    // The gradient of F + K e'e, with e the weighted errors (inequalities only where violated).
    const Eigen::VectorXd e = weighted_errors(search.specs(), search.constraints());
    Eigen::VectorXd gradient = d->gradient;
    if (e.size() > 0) gradient += 2.0 * penalty_weight * d->jacobian.transpose() * e;
    Eigen::VectorXd direction = -gradient;
    if constexpr (std::same_as<Direction, ConjugateGradients>) {
      if (previous_gradient.size() > 0 && (iteration - 1) % static_cast<std::size_t>(m) != 0) {
        direction += (gradient.squaredNorm() / previous_gradient.squaredNorm()) * previous_direction;
      }
    } else if constexpr (std::same_as<Direction, DavidonMethod>) {
      if (previous_gradient.size() > 0) {
        const Eigen::VectorXd dz = search.z() - previous_z, dg = gradient - previous_gradient;
        bfgs_update(metric, dz, dg);
      }
      direction = -(metric * gradient);
    }
    double slope = gradient.dot(direction);
    if (!(slope < 0.0)) {  // not a descent direction: fall back to the gradient
      direction = -gradient;
      slope = -gradient.squaredNorm();
    }
    previous_gradient = gradient;
    previous_direction = direction;
    previous_z = search.z();
    if (-slope < options.cost_tolerance) {
      search.record(StepKind::optimization, 0.0, std::nullopt, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      search.finish(SearchStatus::converged, "the penalized cost's slope is below the cost tolerance");
      break;
    }
    const double phi_0 = penalized(search.cost(), search.p2());
    const double length = direction.template lpNorm<Eigen::Infinity>();
    const double longest = options.max_step / length;
    const bool scaled = !std::same_as<Direction, SteepestDescent> && !std::same_as<Direction, ConjugateGradients>;
    const double alpha_1 = std::min(scaled && iteration > 1 ? 1.0 : options.first_optimization_step / length, longest);
    auto line = line_minimum(
        phi_0, slope, alpha_1, longest, [&](double alpha) { return search.trial(direction, alpha, runs); },
        [&](const auto& t) { return penalized(t.cost, t.p2); });
    const double best_phi = line.value, best_alpha = line.alpha;
    if (!line.point) {
      search.record(StepKind::optimization, 0.0, std::nullopt, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      search.finish(SearchStatus::converged, "no step along the direction lowers the penalized cost");
      break;
    }
    const Eigen::VectorXd z_before = search.z();
    search.adopt(std::move(*line.point));
    search.record(StepKind::optimization, best_alpha * length, std::nullopt, runs, search.seconds_since(start));
    observe(search.result().iterations.back());
    if (phi_0 - best_phi < options.cost_tolerance &&
        (search.z() - z_before).template lpNorm<Eigen::Infinity>() < options.control_tolerance) {
      search.finish(SearchStatus::converged,
                    "an iteration changed the penalized cost and the controls by less than their tolerances");
    }
  }
  return search.result();
}

/// \brief `penalty_method` without an observer.
template <class Direction, class Policy = ForwardDifference, OptimizationModel Model>
SearchResult penalty_method(const Model& model, double penalty_weight, const SearchOptions& options = {},
                            const Policy& policy = {}) {
  return penalty_method<Direction, Policy>(
      model, penalty_weight, options, [](const IterationRecord&) {}, policy);
}

}  // namespace post
