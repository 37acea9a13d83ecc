#pragma once
/// \file
/// \brief POST's accelerated projected gradient algorithm (seed, "Algorithm macrologic" and
/// Figure 20): Rosen's gradient projection with Davidon's variable metric over the constraint
/// manifold, in iteration pairs of an optimization step and a constraint step.

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "post/optimize/davidon.hpp"
#include "post/optimize/least_squares.hpp"
#include "post/optimize/line_search.hpp"
#include "post/optimize/search.hpp"

namespace post {

namespace detail {

/// The active set of an optimization step: the equalities and the inequalities within one
/// tolerance of their bound (or past it), less those `relaxed`.
inline std::vector<Eigen::Index> active_set(const std::vector<ConstraintSpec>& specs, const Eigen::VectorXd& c,
                                            const std::vector<Eigen::Index>& relaxed) {
  std::vector<Eigen::Index> active;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const bool tight = specs[i].relation == Relation::equal || c[k] <= 1.0;
    if (tight && std::find(relaxed.begin(), relaxed.end(), k) == relaxed.end()) active.push_back(k);
  }
  return active;
}

}  // namespace detail

/// \brief Minimizes the model's weighted objective subject to its constraints by the accelerated
/// projected gradient method, as the seed describes it:
/// - an infeasible point (P2 > `p2_tolerance`) takes constraint steps (`Search::correct_constraints`)
///   until it is feasible, and every optimization step is followed by one (the iteration pairs);
/// - an optimization step projects the gradient g onto the tangent plane of the active
///   constraints, `P = I - A^+ A`; an active inequality whose multiplier (`A'^+ g`) says the
///   cost falls into the interior is relaxed;
/// - the direction is `-P H P g` with Davidon's (DFP) inverse-Hessian estimate H over the
///   manifold, updated from successive projected gradients and reset when the active set changes;
/// - the one-dimensional search (`line_minimum`) minimizes the estimated net cost
///   `h = F - lambda' c_A`: the cost less the linearized cost of correcting back to the
///   constraints; it stops short of the linearized boundary of an inactive inequality;
/// - CTHA (eq. 39), the angle between g and P g, tends to 90 deg at a constrained optimum;
/// - it stops when two successive iteration pairs change the cost by less than `cost_tolerance`
///   and the scaled controls by less than `control_tolerance` at a feasible point, or when a
///   feasible point's projected gradient promises less than `cost_tolerance`, or at the
///   iteration limit.
/// `observe(record)` is called after every iteration.
template <class Policy = ForwardDifference, OptimizationModel Model, class Observer>
SearchResult projected_gradient(const Model& model, const SearchOptions& options, Observer&& observe,
                                const Policy& policy = {}) {
  Search<Policy, Model> search(model, options, policy);
  observe(search.result().iterations.back());
  const auto m = static_cast<Eigen::Index>(model.control_count());
  Eigen::MatrixXd metric = Eigen::MatrixXd::Identity(m, m);
  bool metric_learned = false;
  std::vector<Eigen::Index> previous_active;
  Eigen::VectorXd previous_z, previous_projected;
  std::optional<std::pair<double, Eigen::VectorXd>> previous_pair_end;  // (cost, z)
  StepKind last = StepKind::start;
  for (std::size_t iteration = 1; iteration <= options.max_iterations && !search.finished(); ++iteration) {
    const auto start = Search<Policy, Model>::cpu_now();
    std::size_t runs = 0;
    const auto d = search.sensitivities(runs);
    if (!d) break;
    const bool feasible = search.p2() <= options.p2_tolerance;
    if (last == StepKind::optimization || !feasible) {
      double step = 0.0;
      const bool improved = search.correct_constraints(*d, runs, step);
      search.record(StepKind::constraint, step, std::nullopt, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      if (!improved && !(search.p2() <= options.p2_tolerance)) {
        search.finish(SearchStatus::no_progress,
                      "the constraint correction found no point with a lower P2; the targets may be infeasible "
                      "or contradictory, or the controls cannot reach them");
        break;
      }
      if (last == StepKind::optimization && search.p2() <= options.p2_tolerance) {
        // The end of an iteration pair: compare it with the previous pair's end.
        if (previous_pair_end && std::abs(search.cost() - previous_pair_end->first) < options.cost_tolerance &&
            (search.z() - previous_pair_end->second).template lpNorm<Eigen::Infinity>() < options.control_tolerance) {
          search.finish(SearchStatus::converged,
                        "the last two iteration pairs changed the cost and the "
                        "controls by less than their tolerances");
        }
        previous_pair_end = {search.cost(), search.z()};
      }
      last = StepKind::constraint;
      continue;
    }
    // The optimization step: the active set, with inequalities relaxed where the multipliers say so.
    const std::vector<ConstraintSpec>& specs = search.specs();
    std::vector<Eigen::Index> relaxed, active;
    Eigen::MatrixXd a, projection;
    Eigen::VectorXd multipliers;
    while (true) {
      active = detail::active_set(specs, search.constraints(), relaxed);
      a = d->jacobian(active, Eigen::all);
      if (active.empty()) {
        projection = Eigen::MatrixXd::Identity(m, m);
        multipliers.resize(0);
        break;
      }
      // The multipliers of the gradient on the active constraints, a^T lambda = g in least squares.
      multipliers = minimum_norm_solution<double>(a.transpose(), d->gradient);
      projection = null_space_projector<double>(a);
      Eigen::Index most_negative = -1;
      for (std::size_t i = 0; i < active.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        if (specs[static_cast<std::size_t>(active[i])].relation != Relation::equal && multipliers[k] < 0.0 &&
            (most_negative < 0 || multipliers[k] < multipliers[most_negative])) {
          most_negative = k;
        }
      }
      if (most_negative < 0) break;
      relaxed.push_back(active[static_cast<std::size_t>(most_negative)]);
    }
    const Eigen::VectorXd projected = projection * d->gradient;
    const double g_norm = d->gradient.norm(), p_norm = projected.norm();
    const double ctha = g_norm > 0.0 && p_norm > 0.0
                            ? std::acos(std::clamp(d->gradient.dot(projected) / (g_norm * p_norm), -1.0, 1.0)) * 180.0 /
                                  std::numbers::pi
                            : 90.0;
    // Davidon's update over the manifold, from the last optimization point.
    if (active != previous_active || previous_z.size() == 0) {
      metric.setIdentity();
      metric_learned = false;
    } else {
      metric_learned |=
          davidon_update(metric, projection * (search.z() - previous_z), projection * (projected - previous_projected));
    }
    previous_active = active;
    previous_z = search.z();
    previous_projected = projected;
    const Eigen::VectorXd direction = -(projection * metric * projected);
    const double slope = projected.dot(direction);  // dh/dalpha at 0
    if (!(slope < 0.0) || -slope < options.cost_tolerance) {
      search.record(StepKind::optimization, 0.0, ctha, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      search.finish(SearchStatus::converged, "the projected gradient promises less than the cost tolerance (CTHA " +
                                                 std::to_string(ctha) + " deg)");
      break;
    }
    // The estimated net cost h = F - lambda' c_A, minimized along the ray.
    const auto net_cost_of = [&](double cost, const Eigen::VectorXd& c) {
      for (std::size_t i = 0; i < active.size(); ++i)
        cost -= multipliers[static_cast<Eigen::Index>(i)] * c[active[i]];
      return cost;
    };
    const double h0 = net_cost_of(search.cost(), search.constraints());
    const double length = direction.lpNorm<Eigen::Infinity>();
    // No longer than the step limit, nor past the linearized boundary of an inactive inequality.
    double longest = options.max_step / length;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double rate = d->jacobian.row(k).dot(direction);
      const bool inactive = std::find(active.begin(), active.end(), k) == active.end();
      if (inactive && specs[i].relation != Relation::equal && rate < 0.0 && search.constraints()[k] > 0.0) {
        longest = std::min(longest, -search.constraints()[k] / rate);
      }
    }
    const double alpha_1 = std::min(metric_learned ? 1.0 : options.first_optimization_step / length, longest);
    auto line = line_minimum(
        h0, slope, alpha_1, longest, [&](double alpha) { return search.trial(direction, alpha, runs); },
        [&](const auto& trial) { return net_cost_of(trial.cost, trial.c); });
    if (!line.point) {
      search.record(StepKind::optimization, 0.0, ctha, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      search.finish(
          SearchStatus::converged,
          "no step along the projected gradient lowers the estimated net cost (CTHA " + std::to_string(ctha) + " deg)");
      break;
    }
    search.adopt(std::move(*line.point));
    search.record(StepKind::optimization, line.alpha * length, ctha, runs, search.seconds_since(start));
    observe(search.result().iterations.back());
    last = StepKind::optimization;
  }
  return search.result();
}

/// \brief `projected_gradient` without an observer.
template <class Policy = ForwardDifference, OptimizationModel Model>
SearchResult projected_gradient(const Model& model, const SearchOptions& options = {}, const Policy& policy = {}) {
  return projected_gradient<Policy>(
      model, options, [](const IterationRecord&) {}, policy);
}

}  // namespace post
