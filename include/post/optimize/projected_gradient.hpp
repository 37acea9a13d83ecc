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
#include <string>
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

/// \brief Minimizes the model's weighted objective subject to its constraints and the controls'
/// bounds by the accelerated projected gradient method, as the seed describes it:
/// - an infeasible point (P2 > `p2_tolerance`) takes constraint steps (`Search::correct_constraints`)
///   until it is feasible, and so does an optimization step that ends infeasible (an iteration
///   pair; one that ends feasible is followed by the next optimization step, as in Table 13);
/// - an optimization step projects the gradient g onto the tangent plane of the active
///   constraints and bounds, `P = I - A^+ A`; an active inequality or bound whose multiplier
///   (`A'^+ g`) says the cost falls into the interior is relaxed;
/// - the direction is `-P H P g` with Davidon's (DFP) inverse-Hessian estimate H over the
///   manifold, updated from successive projected gradients and reset when the active set changes;
/// - the one-dimensional search (`line_minimum`) minimizes the estimated net cost
///   `h = F - lambda' c_A`: the cost less the linearized cost of correcting back to the
///   constraints, each trial first corrected toward them (`Search::restored`, our addition: a
///   second-order correction); it stops short of the linearized boundary of an inactive
///   inequality and of the bounds;
/// - CTHA (eq. 39), the angle between g and P g, tends to 90 deg at a constrained optimum;
/// - it stops when two successive iteration pairs change the cost by less than `cost_tolerance`
///   and the scaled controls by less than `control_tolerance` at a feasible point, or when a
///   feasible point's projected gradient promises less than `cost_tolerance`, after a last
///   constraint step that polishes the point (and goes on if that moved the cost by more than
///   its tolerance); or with `no_progress` when the constraint steps stall; or at the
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
  // Convergence at the end of an optimization step: the search ends on the constraints, by a
  // last correction with the latest sensitivities `d` where the step used some of their
  // tolerance (POST's Table 13 ends so). Converged unless that correction moved the cost by more
  // than its tolerance (it found another branch of the constraints: the search goes on).
  const auto converge_after_optimization = [&](std::string message, const auto& d) {
    if (search.p2() > 0.0) {
      const auto start = Search<Policy, Model>::cpu_now();
      const double cost = search.cost();
      std::size_t runs = 0;
      double step = 0.0;
      search.correct_constraints(d, runs, step);
      search.record(StepKind::constraint, step, std::nullopt, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      if (!(std::abs(search.cost() - cost) <= options.cost_tolerance)) return false;
    }
    search.finish(SearchStatus::converged, std::move(message));
    return true;
  };
  // The end of an iteration pair, a feasible point after an optimization step (and after the
  // constraint steps that followed it, if it needed them): compared with the previous pair's end.
  const auto pair_converged = [&] {
    const bool converged =
        previous_pair_end && std::abs(search.cost() - previous_pair_end->first) < options.cost_tolerance &&
        (search.z() - previous_pair_end->second).template lpNorm<Eigen::Infinity>() < options.control_tolerance;
    previous_pair_end = {search.cost(), search.z()};
    return converged;
  };
  const std::string pair_message =
      "the last two iteration pairs changed the cost and the controls by less than their tolerances";
  StepKind last = StepKind::start;
  for (std::size_t iteration = 1; iteration <= options.max_iterations && !search.finished(); ++iteration) {
    const auto start = Search<Policy, Model>::cpu_now();
    std::size_t runs = 0;
    const auto d = search.sensitivities(runs);
    if (!d) break;
    if (!(search.p2() <= options.p2_tolerance)) {
      double step = 0.0;
      const bool improved = search.correct_constraints(*d, runs, step);
      search.record(StepKind::constraint, step, std::nullopt, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      if (!improved) {
        search.finish(SearchStatus::no_progress,
                      "the constraint correction found no point with a lower P2; the targets may be infeasible "
                      "or contradictory, or the controls cannot reach them");
        break;
      }
      if (search.constraint_correction_stalled()) {
        search.finish(SearchStatus::no_progress, search.stalled_message());
        break;
      }
      if (last == StepKind::optimization && search.p2() <= options.p2_tolerance && pair_converged()) {
        search.finish(SearchStatus::converged, pair_message);
      }
      last = StepKind::constraint;
      continue;
    }
    // The optimization step: the active set, with inequalities relaxed where the multipliers say so.
    const std::vector<ConstraintSpec>& specs = search.specs();
    std::vector<Eigen::Index> relaxed, active;
    Eigen::MatrixXd a, projection;
    Eigen::VectorXd multipliers;
    // Rows of the active set: the model's constraints (0 to n - 1), then the controls held at
    // their lower bound (n + j, normal +e_j) or upper bound (n + m + j, normal -e_j).
    const auto n = static_cast<Eigen::Index>(specs.size());
    const auto is_inequality = [&](Eigen::Index row) {
      return row >= n || specs[static_cast<std::size_t>(row)].relation != Relation::equal;
    };
    const auto value_of = [&](Eigen::Index row, const Eigen::VectorXd& c, const Eigen::VectorXd& z) {
      if (row < n) return c[row];
      const Eigen::Index j = (row - n) % m;
      return row < n + m ? z[j] - search.lower()[j] : search.upper()[j] - z[j];
    };
    while (true) {
      active = detail::active_set(specs, search.constraints(), relaxed);
      for (const std::size_t held : search.at_bound()) {
        const auto j = static_cast<Eigen::Index>(held);
        const Eigen::Index row = search.z()[j] <= search.lower()[j] ? n + j : n + m + j;
        if (std::find(relaxed.begin(), relaxed.end(), row) == relaxed.end()) active.push_back(row);
      }
      a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(active.size()), m);
      for (std::size_t i = 0; i < active.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        if (active[i] < n) {
          a.row(k) = d->jacobian.row(active[i]);
        } else {
          a(k, (active[i] - n) % m) = active[i] < n + m ? 1.0 : -1.0;
        }
      }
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
        if (is_inequality(active[i]) && multipliers[k] < 0.0 &&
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
      if (converge_after_optimization(
              "the projected gradient promises less than the cost tolerance (CTHA " + std::to_string(ctha) + " deg)",
              *d)) {
        break;
      }
      last = StepKind::constraint;
      continue;
    }
    // The estimated net cost h = F - lambda' c_A, minimized along the ray.
    const auto net_cost_of = [&](double cost, const Eigen::VectorXd& c, const Eigen::VectorXd& z) {
      for (std::size_t i = 0; i < active.size(); ++i)
        cost -= multipliers[static_cast<Eigen::Index>(i)] * value_of(active[i], c, z);
      return cost;
    };
    const double h0 = net_cost_of(search.cost(), search.constraints(), search.z());
    const double length = direction.lpNorm<Eigen::Infinity>();
    // No longer than the step limit, nor past the linearized boundary of an inactive inequality
    // or a bound.
    double longest = options.max_step / length;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double rate = d->jacobian.row(k).dot(direction);
      const bool inactive = std::find(active.begin(), active.end(), k) == active.end();
      if (inactive && specs[i].relation != Relation::equal && rate < 0.0 && search.constraints()[k] > 0.0) {
        longest = std::min(longest, -search.constraints()[k] / rate);
      }
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const double z = search.z()[j];
      if (direction[j] < 0.0 && z > search.lower()[j])
        longest = std::min(longest, (z - search.lower()[j]) / -direction[j]);
      if (direction[j] > 0.0 && z < search.upper()[j])
        longest = std::min(longest, (search.upper()[j] - z) / direction[j]);
    }
    const double alpha_1 = std::min(metric_learned ? 1.0 : options.first_optimization_step / length, longest);
    // Each trial is corrected back toward the constraints before it is judged, so that the net
    // cost's linearization applies only to what the correction leaves.
    const auto restored_trial = [&](double alpha) {
      auto trial = search.trial(direction, alpha, runs);
      if (trial) trial = search.restored(std::move(*trial), d->jacobian, alpha, runs);
      return trial;
    };
    auto line = line_minimum(h0, slope, alpha_1, longest, restored_trial,
                             [&](const auto& trial) { return net_cost_of(trial.cost, trial.c, trial.z); });
    if (!line.point) {
      search.record(StepKind::optimization, 0.0, ctha, runs, search.seconds_since(start));
      observe(search.result().iterations.back());
      if (converge_after_optimization("no step along the projected gradient lowers the estimated net cost (CTHA " +
                                          std::to_string(ctha) + " deg)",
                                      *d)) {
        break;
      }
      last = StepKind::constraint;
      continue;
    }
    search.adopt(std::move(*line.point));
    search.record(StepKind::optimization, line.alpha * length, ctha, runs, search.seconds_since(start));
    observe(search.result().iterations.back());
    last = StepKind::optimization;
    if (search.p2() <= options.p2_tolerance && pair_converged() && !converge_after_optimization(pair_message, *d)) {
      last = StepKind::constraint;
    }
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
