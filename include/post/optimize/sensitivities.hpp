#pragma once
/// \file
/// \brief Finite-difference sensitivities of the objective and dependent variables to the
/// controls (seed, "Computer Precision"): forward or symmetric differences as a static policy,
/// and automatic perturbation sizing. Perturbed runs go through the model's
/// `evaluate_perturbed`, which may restart from where the control first acts.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "post/core/error.hpp"
#include "post/optimize/nonlinear_program.hpp"
#include "post/optimize/thread_pool.hpp"

namespace post {

/// \brief What the optimizers evaluate. The controls: their number, names, initial values,
/// perturbations and scales (the search works in u / scale). The objective's weight: the search
/// minimizes weight times the objective (negative to maximize). The constraints. `evaluate(u)`
/// gives a nominal (its `evaluation` and whatever it caches for perturbed runs), and
/// `evaluate_perturbed(nominal, u, j)` the evaluation at `u`, which differs from the nominal's
/// controls in control `j` only. Both are const and safe to call from several threads. A model
/// may also give its controls simple bounds, `lower_bounds()` and `upper_bounds()` (in the
/// controls' units, infinite for none; `control_bounds`): no search evaluates it outside them.
template <class M>
concept OptimizationModel = requires(const M& model, const Eigen::VectorXd& u, const typename M::Nominal& nominal) {
  { model.control_count() } -> std::convertible_to<std::size_t>;
  { model.control_name(std::size_t{}) } -> std::convertible_to<std::string>;
  { model.initial() } -> std::convertible_to<Eigen::VectorXd>;
  { model.perturbations() } -> std::convertible_to<Eigen::VectorXd>;
  { model.scales() } -> std::convertible_to<Eigen::VectorXd>;
  { model.objective_weight() } -> std::convertible_to<double>;
  { model.constraints() } -> std::convertible_to<const std::vector<ConstraintSpec>&>;
  { model.evaluate(u) } -> std::same_as<typename M::Nominal>;
  { nominal.evaluation } -> std::convertible_to<const Evaluation&>;
  { model.evaluate_perturbed(nominal, u, std::size_t{}) } -> std::same_as<Evaluation>;
};

/// \brief The simple bounds of a model's controls, in their units.
struct ControlBounds {
  Eigen::VectorXd lower, upper;
};

/// \brief `model.lower_bounds()` and `model.upper_bounds()` where the model has them, else none.
template <OptimizationModel Model>
ControlBounds control_bounds(const Model& model) {
  if constexpr (requires {
                  { model.lower_bounds() } -> std::convertible_to<Eigen::VectorXd>;
                  { model.upper_bounds() } -> std::convertible_to<Eigen::VectorXd>;
                }) {
    return {model.lower_bounds(), model.upper_bounds()};
  } else {
    const auto m = static_cast<Eigen::Index>(model.control_count());
    constexpr double kNone = std::numeric_limits<double>::infinity();
    return {Eigen::VectorXd::Constant(m, -kNone), Eigen::VectorXd::Constant(m, kNone)};
  }
}

/// \brief dF/du and dy/du at a point, the perturbations to use next time, and the runs spent.
struct Sensitivities {
  Eigen::VectorXd gradient;  ///< of the objective (in the sense minimized)
  Eigen::MatrixXd jacobian;  ///< of the dependent variables, one row per constraint
  Eigen::VectorXd next_perturbations;
  std::vector<std::size_t> unmoved;  ///< the controls whose perturbed runs changed nothing at all
  std::size_t runs = 0;
};

/// \brief (f(u + du) - f(u)) / du: one perturbed run per control, first-order accurate.
struct ForwardDifference {
  static constexpr std::size_t runs_per_control = 1;
};

/// \brief (f(u + du) - f(u - du)) / (2 du): two perturbed runs per control, second-order accurate.
struct SymmetricDifference {
  static constexpr std::size_t runs_per_control = 2;
};

/// \brief Exact sensitivities, from the model's `exact_sensitivities(nominal, u)` (one run in
/// dual numbers for all the controls: `DifferentiatedProblem`); no perturbed runs.
struct ExactDifference {
  static constexpr std::size_t runs_per_control = 0;
};

/// \brief A model that gives exact sensitivities at a nominal.
template <class M>
concept ExactlyDifferentiable = OptimizationModel<M> &&
    requires(const M& model, const typename M::Nominal& nominal, const Eigen::VectorXd& u) {
  { model.exact_sensitivities(nominal, u) } -> std::same_as<Sensitivities>;
};

/// \brief Forward differences with the perturbation sized automatically. A perturbation's move
/// is the largest change it makes in a dependent variable, in that variable's tolerances, or in
/// the objective, in units of `objective_unit` times the objective. A column whose move is below
/// `too_small` (rounding dominates) or above `too_large` (curvature dominates) looks inaccurate:
/// its run is repeated with the sign changed and the column becomes a symmetric difference. The
/// perturbation for the next evaluation is scaled toward a move of `target` (within a factor of
/// 10 per evaluation).
struct AutomaticDifference {
  static constexpr std::size_t runs_per_control = 1;
  double too_small = 1e-3;
  double too_large = 10.0;
  double target = 0.1;
  double objective_unit = 1e-6;
};

namespace detail {

/// The move of a perturbed evaluation from the nominal (see `AutomaticDifference`).
inline double move_of(const std::vector<ConstraintSpec>& specs, const Evaluation& nominal, const Evaluation& perturbed,
                      double objective_unit) {
  double move = std::abs(perturbed.objective - nominal.objective) /
                (objective_unit * std::max(std::abs(nominal.objective), std::numeric_limits<double>::min()));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    move = std::max(move, std::abs(perturbed.dependent[k] - nominal.dependent[k]) / specs[i].tolerance);
  }
  return move;
}

inline void require_finite(const Evaluation& e, std::size_t control) {
  if (!std::isfinite(e.objective) || !e.dependent.allFinite()) {
    throw DomainError("a perturbed run of control " + std::to_string(control + 1) +
                          " gave a non-finite objective or dependent variable",
                      "shorten that control's perturbation");
  }
}

/// The controls in the order to run their perturbations: for a model that restarts them
/// (`restart_phase(nominal, j)`), those that restart earliest, and so cost most, first, so that
/// the threads finish together; else in order. The results do not depend on it.
template <class Model, class Nominal>
std::vector<std::size_t> longest_first(const Model& model, const Nominal& nominal) {
  std::vector<std::size_t> order(model.control_count());
  for (std::size_t j = 0; j < order.size(); ++j)
    order[j] = j;
  if constexpr (requires { model.restart_phase(nominal.result, std::size_t{}); }) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return model.restart_phase(nominal.result, a) < model.restart_phase(nominal.result, b);
    });
  }
  return order;
}

/// `sensitivities` by finite differences.
template <class Policy, OptimizationModel Model>
Sensitivities difference_sensitivities(const Model& model, const typename Model::Nominal& nominal,
                                       const Eigen::VectorXd& u, const Eigen::VectorXd& du, ThreadPool& pool,
                                       const Policy& policy) {
  const std::size_t m = model.control_count();
  const std::vector<ConstraintSpec>& specs = model.constraints();
  const auto n = static_cast<Eigen::Index>(specs.size());
  for (std::size_t j = 0; j < m; ++j) {
    if (!(du[static_cast<Eigen::Index>(j)] != 0.0) || !std::isfinite(du[static_cast<Eigen::Index>(j)])) {
      throw InputError("the perturbation of control " + std::to_string(j + 1) + " is zero or not finite",
                       "give each control a non-zero perturbation");
    }
  }
  constexpr std::size_t per = Policy::runs_per_control;
  // Every perturbed run stays within the controls' bounds: a forward difference that would
  // cross one is taken backward; a symmetric one that would becomes the one-sided second-order
  // difference (4 f(u + h) - f(u + 2h) - 3 f(u)) / (2h), h pointing away from the bound.
  const ControlBounds bounds = control_bounds(model);
  Eigen::VectorXd h = du;
  std::vector<bool> one_sided(m, false);
  for (std::size_t j = 0; j < m; ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    const auto inside = [&](double shift) {
      return u[k] + shift >= bounds.lower[k] && u[k] + shift <= bounds.upper[k];
    };
    const bool both = inside(du[k]) && inside(-du[k]);
    if (per == 1 ? inside(du[k]) : both) continue;
    const int reach = per == 1 ? 1 : 2;  // the farthest run, in perturbations
    if (inside(-reach * du[k])) {
      h[k] = -du[k];
    } else if (!inside(reach * du[k])) {
      throw InputError("control " + model.control_name(j) + " lies within " + std::to_string(reach) +
                           " perturbations of both its bounds",
                       "shorten its perturbation, or widen its bounds");
    }
    one_sided[j] = per == 2;
  }
  const std::vector<std::size_t> order = detail::longest_first(model, nominal);
  std::vector<Evaluation> runs(m * per);
  pool.run(m * per, [&](std::size_t slot) {
    const std::size_t task = order[slot / per] * per + slot % per;
    const std::size_t j = task / per;
    const auto k = static_cast<Eigen::Index>(j);
    Eigen::VectorXd shifted = u;
    shifted[k] += (task % per == 0 ? 1.0 : (one_sided[j] ? 2.0 : -1.0)) * h[k];
    runs[task] = model.evaluate_perturbed(nominal, shifted, j);
    detail::require_finite(runs[task], j);
  });
  Sensitivities s;
  s.gradient.resize(static_cast<Eigen::Index>(m));
  s.jacobian.resize(n, static_cast<Eigen::Index>(m));
  s.next_perturbations = du;
  s.runs = m * per;
  const Evaluation& base = nominal.evaluation;
  for (std::size_t j = 0; j < m; ++j) {
    bool moved = false;
    for (std::size_t r = 0; r < per; ++r) {
      const Evaluation& e = runs[j * per + r];
      moved = moved || e.objective != base.objective || e.dependent != base.dependent;
    }
    if (!moved) s.unmoved.push_back(j);
  }
  const auto set_column = [&](std::size_t j, const Evaluation& plus, const Evaluation* minus) {
    const auto k = static_cast<Eigen::Index>(j);
    if (minus && one_sided[j]) {
      s.gradient[k] = (4.0 * plus.objective - minus->objective - 3.0 * base.objective) / (2.0 * h[k]);
      s.jacobian.col(k) = (4.0 * plus.dependent - minus->dependent - 3.0 * base.dependent) / (2.0 * h[k]);
    } else if (minus) {
      s.gradient[k] = (plus.objective - minus->objective) / (2.0 * h[k]);
      s.jacobian.col(k) = (plus.dependent - minus->dependent) / (2.0 * h[k]);
    } else {
      s.gradient[k] = (plus.objective - base.objective) / h[k];
      s.jacobian.col(k) = (plus.dependent - base.dependent) / h[k];
    }
  };
  if constexpr (std::same_as<Policy, AutomaticDifference>) {
    std::vector<double> moves(m);
    std::vector<std::size_t> inaccurate;
    for (std::size_t j = 0; j < m; ++j) {
      moves[j] = detail::move_of(specs, base, runs[j], policy.objective_unit);
      const auto k = static_cast<Eigen::Index>(j);
      const bool reversible = u[k] - h[k] >= bounds.lower[k] && u[k] - h[k] <= bounds.upper[k];
      if ((moves[j] < policy.too_small || moves[j] > policy.too_large) && reversible) inaccurate.push_back(j);
    }
    std::vector<Evaluation> reversed(inaccurate.size());
    pool.run(inaccurate.size(), [&](std::size_t task) {
      const std::size_t j = inaccurate[task];
      Eigen::VectorXd shifted = u;
      shifted[static_cast<Eigen::Index>(j)] -= h[static_cast<Eigen::Index>(j)];
      reversed[task] = model.evaluate_perturbed(nominal, shifted, j);
      detail::require_finite(reversed[task], j);
    });
    s.runs += inaccurate.size();
    for (std::size_t j = 0, r = 0; j < m; ++j) {
      const bool reverse = r < inaccurate.size() && inaccurate[r] == j;
      set_column(j, runs[j], reverse ? &reversed[r++] : nullptr);
      if (moves[j] > 0.0) {
        s.next_perturbations[static_cast<Eigen::Index>(j)] *= std::clamp(policy.target / moves[j], 0.1, 10.0);
      }
    }
  } else {
    for (std::size_t j = 0; j < m; ++j)
      set_column(j, runs[j * per], per == 2 ? &runs[j * per + 1] : nullptr);
  }
  return s;
}

}  // namespace detail

/// \brief The sensitivities at `nominal` (the model's evaluation at `u`) by the difference
/// policy `Policy`, with perturbations `du` (in the controls' units), on the threads of `pool`;
/// or, for `ExactDifference`, the model's exact ones.
template <class Policy = ForwardDifference, OptimizationModel Model>
Sensitivities sensitivities(const Model& model, const typename Model::Nominal& nominal, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& du, ThreadPool& pool, const Policy& policy = {}) {
  if constexpr (std::same_as<Policy, ExactDifference>) {
    static_assert(ExactlyDifferentiable<Model>,
                  "ExactDifference needs a model with exact_sensitivities(nominal, u), such as DifferentiatedProblem");
    Sensitivities s = model.exact_sensitivities(nominal, u);
    s.next_perturbations = du;
    return s;
  } else {
    return detail::difference_sensitivities(model, nominal, u, du, pool, policy);
  }
}

/// \brief The same on `threads` threads started for this call.
template <class Policy = ForwardDifference, OptimizationModel Model>
Sensitivities sensitivities(const Model& model, const typename Model::Nominal& nominal, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& du, std::size_t threads = 1, const Policy& policy = {}) {
  ThreadPool pool(threads);
  return sensitivities<Policy>(model, nominal, u, du, pool, policy);
}

}  // namespace post
