#pragma once
/// \file
/// \brief What the search algorithms share: their options, iteration records and result, the
/// search state in scaled controls, and the linearized constraint correction with its
/// one-dimensional search on P2 (seed, "Linearized Constraint Correction").

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/optimize/least_squares.hpp"
#include "post/optimize/nonlinear_program.hpp"
#include "post/optimize/sensitivities.hpp"

namespace post {

/// \brief Settings of a search (POST's $SEARCH tolerances).
struct SearchOptions {
  std::size_t max_iterations = 50;
  /// Converged when two successive iteration pairs change the objective by less than this (in
  /// its unit, after the weight) and the scaled controls by less than `control_tolerance`.
  double cost_tolerance = 1e-6;
  double control_tolerance = 1e-6;
  /// Targeting converges, and optimization steps may be taken, when P2 <= this (1: every
  /// constraint within its tolerance).
  double p2_tolerance = 1.0;
  /// The longest step in scaled controls (the infinity norm of du / scale).
  double max_step = 1.0;
  /// The first optimization step in scaled controls, before the Davidon metric has learned a scale.
  double first_optimization_step = 0.05;

  std::size_t threads = 1;  ///< threads for the perturbed runs
  /// Keep the detailed trace (`SearchResult::trace`): every trial and every set of sensitivities,
  /// in the order the search made them.
  bool trace = false;

  /// \brief Throws `InputError` naming the field and its value for a tolerance or step that is not
  /// positive and finite (an infinite P2 tolerance would call any point converged), or no threads.
  const SearchOptions& validate() const {
    const std::pair<const char*, double> positive[] = {{"cost_tolerance", cost_tolerance},
                                                       {"control_tolerance", control_tolerance},
                                                       {"p2_tolerance", p2_tolerance},
                                                       {"max_step", max_step},
                                                       {"first_optimization_step", first_optimization_step}};
    for (const auto& [field, value] : positive) {
      if (!(value > 0.0 && std::isfinite(value))) {
        std::ostringstream problem;
        problem << "SearchOptions::" << field << " is " << value;
        throw InputError(problem.str(), "give a positive finite value");
      }
    }
    if (threads == 0) throw InputError("SearchOptions::threads is 0", "give at least one thread");
    return *this;
  }
};

/// \brief How a search ended. Reaching the iteration limit is a status, not an error.
enum class SearchStatus {
  converged,
  iteration_limit,
  no_progress,  ///< a one-dimensional search found no better point (see the message)
  no_effect,    ///< no control moves anything (every sensitivity column zero)
  failed,       ///< a run failed where the search cannot go around it (see the message)
};

inline const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::converged:
      return "converged";
    case SearchStatus::iteration_limit:
      return "iteration_limit";
    case SearchStatus::no_progress:
      return "no_progress";
    case SearchStatus::no_effect:
      return "no_effect";
    case SearchStatus::failed:
      return "failed";
  }
  return "?";
}

/// \brief What kind of step an iteration took.
enum class StepKind { start, constraint, optimization };

inline const char* to_string(StepKind kind) {
  switch (kind) {
    case StepKind::start:
      return "start";
    case StepKind::constraint:
      return "constraint";
    case StepKind::optimization:
      break;
  }
  return "optimization";
}

/// \brief One iteration, as POST's iteration summary prints it.
struct IterationRecord {
  std::size_t iteration = 0;
  StepKind kind = StepKind::start;
  double objective = 0.0;          ///< the objective variable, in its unit (not weighted)
  double p2 = 0.0;                 ///< seed eq. 38, at the new point
  std::optional<double> ctha_deg;  ///< seed eq. 39, for optimization steps
  Eigen::VectorXd controls;
  Eigen::VectorXd errors;  ///< the weighted constraint errors
  /// The controls (by index) frozen at this iteration: their perturbed runs changed nothing, so
  /// the step left them where they were (`SearchResult::warnings` names them).
  std::vector<std::size_t> frozen;
  std::vector<std::size_t> at_bound;  ///< the controls (by index) at one of their bounds
  double step = 0.0;                  ///< the scaled length of the step taken (infinity norm)
  std::size_t runs = 0;               ///< trajectories this iteration cost
  double cpu_seconds = 0.0;           ///< processor time of the iteration, all threads
};

/// \brief An entry of the detailed trace: what the search flew, in the order it flew it.
struct TraceEntry {
  enum class Kind {
    start,          ///< the initial guess
    sensitivities,  ///< the perturbed runs about the current point
    trial,          ///< a point tried by a one-dimensional search
  };
  Kind kind = Kind::start;
  std::size_t iteration = 0;                                    ///< the iteration under way (0: the start)
  std::size_t runs = 0;                                         ///< trajectories flown
  double alpha = 0.0;                                           ///< a trial's fraction of its search direction
  Eigen::VectorXd controls;                                     ///< the start's or trial's controls
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< unweighted; NaN when the run failed
  double p2 = std::numeric_limits<double>::quiet_NaN();         ///< NaN when the run failed
  std::string failure;                                          ///< why a trial's run failed, or empty
  /// The sensitivities d objective / du and d dependent_i / du_j (SI per user unit of u).
  Eigen::VectorXd gradient;
  Eigen::MatrixXd jacobian;
};

inline const char* to_string(TraceEntry::Kind kind) {
  switch (kind) {
    case TraceEntry::Kind::start:
      return "start";
    case TraceEntry::Kind::sensitivities:
      return "sensitivities";
    case TraceEntry::Kind::trial:
      break;
  }
  return "trial";
}

/// \brief The result of a search: the best point found (the last, unless a later failure).
struct SearchResult {
  SearchStatus status = SearchStatus::failed;
  std::string message;
  Eigen::VectorXd controls;
  Evaluation evaluation;
  double p2 = 0.0;
  std::optional<double> ctha_deg;
  std::vector<IterationRecord> iterations;
  /// What the search went around on its way, in order: each control it froze, and at which
  /// iteration (a table node past the end of a phase whose end moved, say).
  std::vector<std::string> warnings;
  std::size_t trajectory_runs = 0;
  std::vector<TraceEntry> trace;  ///< when `SearchOptions::trace`
};

/// \brief The state of a search in scaled controls z = u / scale, with the model's sensitivities,
/// the constraint correction, and the bookkeeping of records and runs.
template <class Policy, OptimizationModel Model>
class Search {
 public:
  using Nominal = typename Model::Nominal;

  Search(const Model& model, const SearchOptions& options, const Policy& policy = {})
      : model_(model),
        options_(options.validate()),
        policy_(policy),
        sign_(model.objective_weight()),
        pool_(options.threads) {
    if (!std::isfinite(sign_)) {
      std::ostringstream problem;
      problem << "the objective's weight is " << sign_;
      throw InputError(problem.str(), "give a finite weight (0 for targeting)");
    }
    scale_ = model.scales();
    perturbation_ = model.perturbations();
    for (const ConstraintSpec& spec : model.constraints())
      spec.validate();
    const auto m = static_cast<Eigen::Index>(model.control_count());
    if (scale_.size() != m || perturbation_.size() != m || model.initial().size() != m) {
      throw InputError("the controls' initial values, perturbations and scales differ in number",
                       "give each control one of each");
    }
    if (!(scale_.array() > 0.0).all() || !scale_.allFinite()) {
      throw InputError("a control's scale is not positive", "give each control a positive scale");
    }
    const ControlBounds bounds = control_bounds(model);
    if (bounds.lower.size() != m || bounds.upper.size() != m) {
      throw InputError("the controls' bounds differ in number from the controls", "give each control its bounds");
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const double lower = bounds.lower[j], upper = bounds.upper[j], initial = model.initial()[j];
      if (!(lower < upper) || !(initial >= lower && initial <= upper)) {
        std::ostringstream problem;
        problem << "control " << model.control_name(static_cast<std::size_t>(j)) << " starts at " << initial
                << " with bounds [" << lower << ", " << upper << "]";
        throw InputError(problem.str(), "give a lower bound below the upper one and a start between them");
      }
    }
    lower_ = bounds.lower.cwiseQuotient(scale_);
    upper_ = bounds.upper.cwiseQuotient(scale_);
    const auto start = cpu_now();
    auto first = try_evaluate(model.initial());
    if (!first) {
      throw DomainError("the initial guess gives no trajectory: " + failure_, "start from controls that fly");
    }
    adopt(*make_trial(model.initial().cwiseQuotient(scale_), std::move(*first)));
    result_.status = SearchStatus::iteration_limit;
    result_.trajectory_runs = 1;
    if (options_.trace) {
      result_.trace.push_back(
          {.runs = 1, .controls = model.initial(), .objective = current_.evaluation.objective, .p2 = p2_});
    }
    record(StepKind::start, 0.0, std::nullopt, 1, seconds_since(start));
  }

  const Eigen::VectorXd& z() const { return z_; }
  /// The controls' bounds in scaled controls (infinite for none).
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  /// The controls at a bound at the current point, by index.
  std::vector<std::size_t> at_bound() const {
    std::vector<std::size_t> held;
    for (Eigen::Index j = 0; j < z_.size(); ++j) {
      if (z_[j] <= lower_[j] || z_[j] >= upper_[j]) held.push_back(static_cast<std::size_t>(j));
    }
    return held;
  }
  double p2() const { return p2_; }
  /// The objective times its weight: what the search minimizes.
  double cost() const { return sign_ * current_.evaluation.objective; }
  const Eigen::VectorXd& constraints() const { return c_; }
  const std::vector<ConstraintSpec>& specs() const { return model_.constraints(); }

  /// The scaled sensitivities at the current point: the gradient of the cost and the Jacobian
  /// of the normalized constraints, both in scaled controls. Empty when a perturbed run failed
  /// or a control moves nothing (the result says which).
  struct Scaled {
    Eigen::VectorXd gradient;
    Eigen::MatrixXd jacobian;
  };
  std::optional<Scaled> sensitivities(std::size_t& runs) {
    Sensitivities s;
    try {
      s = post::sensitivities<Policy>(model_, current_, u(z_), perturbation_, pool_, policy_);
    } catch (const Error& error) {
      finish(SearchStatus::failed, std::string("a perturbed run failed: ") + error.what());
      return std::nullopt;
    }
    runs += s.runs;
    result_.trajectory_runs += s.runs;
    perturbation_ = s.next_perturbations;
    if (options_.trace) {
      result_.trace.push_back({.kind = TraceEntry::Kind::sensitivities,
                               .iteration = result_.iterations.size(),
                               .runs = s.runs,
                               .controls = u(z_),
                               .gradient = s.gradient,
                               .jacobian = s.jacobian});
    }
    Scaled scaled{sign_ * s.gradient.cwiseProduct(scale_), s.jacobian * scale_.asDiagonal()};
    const std::vector<ConstraintSpec>& specs = model_.constraints();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const double factor = (specs[i].relation == Relation::at_most ? -1.0 : 1.0) / specs[i].tolerance;
      scaled.jacobian.row(static_cast<Eigen::Index>(i)) *= factor;
    }
    if (s.unmoved.size() == model_.control_count()) {
      finish(SearchStatus::no_effect,
             "no control changes the objective or any constraint; check that the controls act on the trajectory");
      return std::nullopt;
    }
    for (const std::size_t j : s.unmoved) {
      if (std::find(frozen_.begin(), frozen_.end(), j) != frozen_.end()) continue;
      std::ostringstream warning;
      warning << "iteration " << result_.iterations.size() << ": control " << model_.control_name(j)
              << " changes neither the objective nor any constraint; it stays at "
              << u(z_)[static_cast<Eigen::Index>(j)]
              << " while it does not (remove it, or check that it acts on the trajectory)";
      result_.warnings.push_back(warning.str());
    }
    frozen_ = std::move(s.unmoved);
    return scaled;
  }

  /// The linearized constraint correction from the current point: the minimum-norm step that
  /// zeroes the violated constraints' linearization (least squares when they cannot all be met),
  /// then a one-dimensional minimization of P2 along it; or, that failing (a nearly singular
  /// linearization), the same search along the steepest descent of the linearized P2, `-A' c`,
  /// at its exact linearized minimum. Returns false when no trial lowers P2.
  bool correct_constraints(const Scaled& d, std::size_t& runs, double& step) {
    const double p2_before = p2_;
    const bool improved = correct_constraints_once(d, runs, step);
    const bool restoring = !(p2_before <= options_.p2_tolerance);  // not a feasible point's polish
    stalled_ = restoring && improved && p2_ > (1.0 - kSmallestConstraintProgress) * p2_before ? stalled_ + 1 : 0;
    return improved;
  }

  /// Whether the last `kStalledConstraintSteps` constraint steps each removed less than
  /// `kSmallestConstraintProgress` of P2 and P2 is still above its tolerance: the searches stop
  /// with `no_progress` (`stalled_message`) rather than spend their iterations on it.
  bool constraint_correction_stalled() const {
    return stalled_ >= kStalledConstraintSteps && !(p2_ <= options_.p2_tolerance);
  }
  std::string stalled_message() const {
    std::ostringstream message;
    message << "the last " << kStalledConstraintSteps << " constraint steps each removed less than "
            << 100.0 * kSmallestConstraintProgress << " % of P2 (now " << p2_
            << "); the targets may be infeasible or contradictory (P2 is near its least-squares minimum), or a "
               "control's scale or range keeps it from reaching them";
    return message.str();
  }
  static constexpr double kSmallestConstraintProgress = 0.01;
  static constexpr std::size_t kStalledConstraintSteps = 3;

 private:
  /// The constraints a correction from normalized constraints `c` must zero: the equalities and
  /// the violated inequalities.
  std::vector<Eigen::Index> violated_rows(const Eigen::VectorXd& c) const {
    std::vector<Eigen::Index> violated;
    for (std::size_t i = 0; i < specs().size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      if (specs()[i].relation == Relation::equal || c[k] < 0.0) violated.push_back(k);
    }
    return violated;
  }

  bool correct_constraints_once(const Scaled& d, std::size_t& runs, double& step) {
    const std::vector<Eigen::Index> violated = violated_rows(c_);
    step = 0.0;
    if (violated.empty()) return true;
    Eigen::MatrixXd a = d.jacobian(violated, Eigen::all);
    const Eigen::VectorXd c = c_(violated);
    if (search_p2(limited(bounded_correction(a, c, z_)), runs, step)) return true;
    const Eigen::VectorXd descent = -(a.transpose() * c);
    const double along = (a * descent).squaredNorm();
    return along > 0.0 && search_p2(limited(descent * (descent.squaredNorm() / along)), runs, step);
  }

  /// The minimum-norm correction `-a^+ c` from `z` that keeps the controls at a bound there when
  /// the others can make it as well in the linearization; else the one that holds only those it
  /// would push outward. `a` is left with the held controls' columns zeroed.
  Eigen::VectorXd bounded_correction(Eigen::MatrixXd& a, const Eigen::VectorXd& c, const Eigen::VectorXd& z) const {
    const Eigen::MatrixXd full = a;
    const auto residual = [&](const Eigen::VectorXd& correction) { return (full * correction + c).norm(); };
    Eigen::MatrixXd others = a;
    for (Eigen::Index j = 0; j < z.size(); ++j) {
      if (z[j] <= lower_[j] || z[j] >= upper_[j]) others.col(j).setZero();
    }
    const Eigen::VectorXd by_others = -minimum_norm_solution(others, c, kRankThreshold);
    while (true) {
      Eigen::VectorXd correction = -minimum_norm_solution(a, c, kRankThreshold);
      bool held = false;
      for (Eigen::Index j = 0; j < z.size(); ++j) {
        const bool outward = (z[j] <= lower_[j] && correction[j] < 0.0) || (z[j] >= upper_[j] && correction[j] > 0.0);
        if (outward && a.col(j).any()) {
          a.col(j).setZero();
          held = true;
        }
      }
      if (held) continue;
      if (residual(by_others) <= residual(correction) + kRankThreshold * c.norm()) {
        a = std::move(others);
        return by_others;
      }
      return correction;
    }
  }

 public:
  /// Moves to the lowest P2 found along `direction` (the full step first: accepted when it
  /// removes three quarters of P2, as Newton's step does near a solution); false when none is lower.
  bool search_p2(const Eigen::VectorXd& direction, std::size_t& runs, double& step) {
    const double p2_0 = p2_;
    auto best = trial(direction, 1.0, runs);
    if (!(best && best->p2 <= 0.25 * p2_0)) {
      // P2 along the ray, as if the constraints were linear, is p2_0 (1 - alpha)^2: its curvature
      // from the trial at 1 places the next.
      const double p2_1 = best ? best->p2 : std::numeric_limits<double>::infinity();
      double alpha = std::isfinite(p2_1) ? std::clamp(p2_0 / (p2_1 + p2_0), 0.05, 0.9) : 0.5;
      for (int attempt = 0; attempt < 5; ++attempt, alpha *= 0.5) {
        auto candidate = trial(direction, alpha, runs);
        if (candidate && (!best || candidate->p2 < best->p2)) best = std::move(candidate);
        if (best && best->p2 < p2_0) break;
      }
    }
    if (!best || !(best->p2 < p2_0)) return false;
    step = (best->z - z_).template lpNorm<Eigen::Infinity>();
    adopt(std::move(*best));
    return true;
  }

  /// The evaluated point `z + alpha direction`, or none when its run failed or is not finite.
  struct Trial {
    Eigen::VectorXd z;
    Nominal nominal;
    Eigen::VectorXd c;
    double p2;
    double cost;
  };
  std::optional<Trial> trial(const Eigen::VectorXd& direction, double alpha, std::size_t& runs) {
    return trial_at(z_ + alpha * direction, alpha, runs);
  }

  /// The trial `t` of a search from the current point, corrected back toward the constraints
  /// when it is outside P2 <= `p2_tolerance`: one linearized correction with the current point's
  /// scaled Jacobian `jacobian` (the minimum-norm step that zeroes the linearization of the
  /// equalities and the inequalities `t` violates, a second-order correction). The corrected
  /// point, or `t` when the correction's run fails or is no better in P2.
  Trial restored(Trial t, const Eigen::MatrixXd& jacobian, double alpha, std::size_t& runs) {
    if (t.p2 <= options_.p2_tolerance) return t;
    const std::vector<Eigen::Index> violated = violated_rows(t.c);
    Eigen::MatrixXd a = jacobian(violated, Eigen::all);
    auto corrected = trial_at(t.z + bounded_correction(a, t.c(violated), t.z), alpha, runs);
    if (corrected && corrected->p2 < t.p2) return std::move(*corrected);
    return t;
  }

  /// The evaluated point `unbounded`, moved inside the controls' bounds (`alpha`: its fraction of
  /// the search direction, for the trace).
  std::optional<Trial> trial_at(const Eigen::VectorXd& unbounded, double alpha, std::size_t& runs) {
    const Eigen::VectorXd z = unbounded.cwiseMax(lower_).cwiseMin(upper_);
    ++runs;
    ++result_.trajectory_runs;
    auto nominal = try_evaluate(u(z));
    std::optional<Trial> t;
    if (nominal) t = make_trial(z, std::move(*nominal));
    if (options_.trace) {
      TraceEntry entry{.kind = TraceEntry::Kind::trial,
                       .iteration = result_.iterations.size(),
                       .runs = 1,
                       .alpha = alpha,
                       .controls = u(z)};
      if (t) {
        entry.objective = t->nominal.evaluation.objective;
        entry.p2 = t->p2;
      } else {
        entry.failure = failure_;
      }
      result_.trace.push_back(std::move(entry));
    }
    return t;
  }

  /// Moves the search to `t`.
  void adopt(Trial t) {
    z_ = std::move(t.z);
    current_ = std::move(t.nominal);
    c_ = std::move(t.c);
    p2_ = t.p2;
  }

  /// `step` shortened to the longest step allowed.
  Eigen::VectorXd limited(const Eigen::VectorXd& step) const {
    const double length = step.lpNorm<Eigen::Infinity>();
    return length > options_.max_step ? Eigen::VectorXd(step * (options_.max_step / length)) : step;
  }

  void record(StepKind kind, double step, std::optional<double> ctha, std::size_t runs, double cpu_seconds) {
    IterationRecord r;
    r.iteration = result_.iterations.size();
    r.kind = kind;
    r.objective = current_.evaluation.objective;
    r.p2 = p2_;
    r.ctha_deg = ctha;
    r.controls = u(z_);
    r.errors = weighted_errors(specs(), c_);
    if (kind != StepKind::start) r.frozen = frozen_;
    r.at_bound = at_bound();
    r.step = step;
    r.runs = runs;
    r.cpu_seconds = cpu_seconds;
    result_.iterations.push_back(std::move(r));
    if (ctha) result_.ctha_deg = ctha;
  }

  void finish(SearchStatus status, std::string message) {
    result_.status = status;
    result_.message = std::move(message);
  }
  bool finished() const { return result_.status != SearchStatus::iteration_limit; }

  SearchResult result() const {
    SearchResult r = result_;
    r.controls = u(z_);
    r.evaluation = current_.evaluation;
    r.p2 = p2_;
    if (r.status == SearchStatus::iteration_limit && r.message.empty()) {
      r.message = "reached the iteration limit of " + std::to_string(options_.max_iterations);
    }
    return r;
  }

  /// Singular values below this fraction of the largest count as zero in the corrections and
  /// projections: finite differences are not more accurate than about sqrt(eps).
  static constexpr double kRankThreshold = 1e-8;

  /// The processor time used so far (all threads), and the seconds of it since `start`.
  static std::clock_t cpu_now() { return std::clock(); }
  static double seconds_since(std::clock_t start) { return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC; }

  Eigen::VectorXd u(const Eigen::VectorXd& z) const { return z.cwiseProduct(scale_); }

 private:
  std::optional<Nominal> try_evaluate(const Eigen::VectorXd& u) {
    try {
      Nominal nominal = model_.evaluate(u);
      if (!std::isfinite(nominal.evaluation.objective) || !nominal.evaluation.dependent.allFinite()) {
        failure_ = "the objective or a dependent variable is not finite";
        return std::nullopt;
      }
      return nominal;
    } catch (const Error& error) {
      failure_ = error.what();
      return std::nullopt;
    }
  }

  std::optional<Trial> make_trial(const Eigen::VectorXd& z, Nominal nominal) const {
    Eigen::VectorXd c = normalized_constraints(specs(), nominal.evaluation.dependent);
    const double p2 = weighted_errors(specs(), c).squaredNorm();
    const double cost = sign_ * nominal.evaluation.objective;
    return Trial{z, std::move(nominal), std::move(c), p2, cost};
  }

  const Model& model_;
  SearchOptions options_;
  Policy policy_;
  double sign_;
  Eigen::VectorXd scale_, perturbation_, lower_, upper_, z_, c_;
  Nominal current_;
  double p2_ = 0.0;
  ThreadPool pool_;
  std::string failure_;
  std::size_t stalled_ = 0;          // constraint steps in a row below kSmallestConstraintProgress
  std::vector<std::size_t> frozen_;  // the controls the last sensitivities found unmoved
  SearchResult result_;
};

}  // namespace post
