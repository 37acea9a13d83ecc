#pragma once
/// \file
/// \brief POST's trajectory decomposition (seed, "Targeting and Optimization", and Example 5): a
/// mission split into an ordered sequence of targeting subproblems, each solved by Newton-Raphson
/// on its own controls, under a master problem whose controls include the subproblems' target
/// values and whose constraints couple the segments.

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/optimize/newton_raphson.hpp"
#include "post/optimize/nonlinear_program.hpp"
#include "post/optimize/search.hpp"
#include "post/optimize/sensitivities.hpp"

namespace post {

/// \brief A segment's targeting problem: the full problem's controls it moves and the targets it
/// meets, by their indices in the full problem's lists. The targets are equalities (the master
/// differentiates through the segment's solution, which an inactive inequality leaves free).
struct Subproblem {
  std::string name;
  std::vector<std::size_t> controls;
  std::vector<std::size_t> targets;
};

/// \brief A control of the master problem: a control of the full problem (`control`), or the value
/// of one of the subproblems' targets (`target_value`, POST's DEPVL as a master control), by index.
/// Its start is the full problem's initial control or the target's value unless `initial` is given;
/// `perturbation` and `scale` are in its unit (SI for a target value; the scale's default is
/// |start|, or 1000 perturbations for a zero start).
struct MasterControl {
  enum class Kind { control, target_value };
  Kind kind = Kind::control;
  std::size_t index = 0;
  double perturbation = 0.0;
  std::optional<double> initial;
  std::optional<double> scale;
};

/// \brief The decomposition: the subproblems in the order they are flown, the master's controls,
/// and the settings of the subproblems' Newton-Raphson (tight: the master differentiates through
/// their solutions, so their residual error is noise in its sensitivities).
struct DecompositionFormulation {
  std::vector<Subproblem> subproblems;
  std::vector<MasterControl> master;
  SearchOptions subproblem_options = {.max_iterations = 30, .p2_tolerance = 1e-6};
};

/// \brief One subproblem of a `Decomposition` as an `OptimizationModel` of its own controls: the
/// full problem with its other controls held at `base`, its dependent variables the subproblem's
/// targets (their values given, so that a master can move them). Perturbed runs are the full
/// problem's, so they restart where the full problem restarts them.
template <OptimizationModel Full>
class SubproblemModel {
 public:
  struct Nominal {
    Evaluation evaluation;
    typename Full::Nominal full;
  };

  SubproblemModel(const Full& full, Eigen::VectorXd base, const Subproblem& subproblem,
                  std::vector<ConstraintSpec> constraints)
      : full_(full), base_(std::move(base)), subproblem_(subproblem), constraints_(std::move(constraints)) {}

  std::size_t control_count() const { return subproblem_.controls.size(); }
  std::string control_name(std::size_t j) const { return full_.control_name(subproblem_.controls[j]); }
  Eigen::VectorXd initial() const { return base_(indices(subproblem_.controls)); }
  Eigen::VectorXd perturbations() const {
    return Eigen::VectorXd(full_.perturbations())(indices(subproblem_.controls));
  }
  Eigen::VectorXd scales() const { return Eigen::VectorXd(full_.scales())(indices(subproblem_.controls)); }
  Eigen::VectorXd lower_bounds() const { return control_bounds(full_).lower(indices(subproblem_.controls)); }
  Eigen::VectorXd upper_bounds() const { return control_bounds(full_).upper(indices(subproblem_.controls)); }
  double objective_weight() const { return 0.0; }
  const std::vector<ConstraintSpec>& constraints() const { return constraints_; }

  Nominal evaluate(const Eigen::VectorXd& u) const {
    typename Full::Nominal full = full_.evaluate(expanded(u));
    Evaluation evaluation = selected(full.evaluation);
    return {std::move(evaluation), std::move(full)};
  }
  Evaluation evaluate_perturbed(const Nominal& nominal, const Eigen::VectorXd& u, std::size_t j) const {
    return selected(full_.evaluate_perturbed(nominal.full, expanded(u), subproblem_.controls[j]));
  }

  /// The full problem's controls with this subproblem's set to `u`.
  Eigen::VectorXd expanded(const Eigen::VectorXd& u) const {
    Eigen::VectorXd all = base_;
    all(indices(subproblem_.controls)) = u;
    return all;
  }

 private:
  static std::vector<Eigen::Index> indices(const std::vector<std::size_t>& list) { return {list.begin(), list.end()}; }
  Evaluation selected(const Evaluation& e) const { return {e.objective, e.dependent(indices(subproblem_.targets))}; }

  const Full& full_;
  Eigen::VectorXd base_;
  const Subproblem& subproblem_;
  std::vector<ConstraintSpec> constraints_;
};

/// \brief The master problem of a decomposition, an `OptimizationModel` for any search (POST uses
/// the projected gradient method): its controls are the `MasterControl`s, its objective the full
/// problem's, its constraints the full problem's targets that no subproblem meets (the
/// inter-segment constraints, such as a propellant shared by the segments). Every evaluation
/// solves the subproblems in order, each by Newton-Raphson from the last solution, each taking the
/// controls the earlier ones found, then flies the full problem once at the joined solution.
///
/// The subproblems start from the previous `evaluate`'s solution (a search's trials follow one
/// another), or from the nominal's for a perturbed run, which also keeps the subproblems ahead of a
/// perturbed target value as the nominal solved them. A subproblem that does not converge is a
/// `DomainError`: to a search, a trial that failed.
template <OptimizationModel Full, class SubproblemPolicy = ForwardDifference>
class Decomposition {
 public:
  struct Nominal {
    Evaluation evaluation;
    Eigen::VectorXd solution;  ///< the full problem's controls
  };

  /// The master point solved: the full problem's controls, and each subproblem's search.
  struct Solution {
    Eigen::VectorXd controls;
    std::vector<SearchResult> subproblems;
  };

  Decomposition(Full&& full, DecompositionFormulation formulation) = delete;
  /// The full problem must outlive the decomposition. Throws `InputError` for a formulation that
  /// names a control or target the full problem does not have, moves one in two places, gives a
  /// subproblem no control or no target, or moves the value of a target no subproblem meets.
  Decomposition(const Full& full, DecompositionFormulation formulation)
      : full_(full), formulation_(std::move(formulation)), warm_(full.initial()) {
    formulation_.subproblem_options.validate();
    const std::size_t controls = full_.control_count();
    const std::size_t targets = full_.constraints().size();
    if (formulation_.subproblems.empty()) {
      throw InputError("the decomposition has no subproblems", "give at least one segment's controls and targets");
    }
    std::vector<int> control_owner(controls, -1), target_owner(targets, -1);
    for (std::size_t k = 0; k < formulation_.subproblems.size(); ++k) {
      const Subproblem& s = formulation_.subproblems[k];
      if (s.controls.empty() || s.targets.empty()) {
        throw InputError("the subproblem " + s.name + " has " + std::to_string(s.controls.size()) + " controls and " +
                             std::to_string(s.targets.size()) + " targets",
                         "give each subproblem at least one control and one target");
      }
      for (std::size_t j : s.controls)
        claim(control_owner, j, static_cast<int>(k), "control", s.name);
      for (std::size_t i : s.targets) {
        claim(target_owner, i, static_cast<int>(k), "target", s.name);
        if (full_.constraints()[i].relation != Relation::equal) {
          throw InputError("the subproblem " + s.name + " has the inequality " + full_.constraints()[i].name +
                               ": where it is not active the segment's solution is not unique, and the master's "
                               "sensitivities through it are noise",
                           "give the subproblem equality targets, and leave the inequality to the master (a target "
                           "no subproblem meets)");
        }
      }
    }
    for (const MasterControl& c : formulation_.master) {
      if (!(c.perturbation != 0.0 && std::isfinite(c.perturbation)) || (c.initial && !std::isfinite(*c.initial)) ||
          (c.scale && !(*c.scale > 0.0 && std::isfinite(*c.scale)))) {
        throw InputError("the master control " + describe(c) +
                             " needs a non-zero finite perturbation, and a finite "
                             "start and positive scale where given",
                         "give them in the control's unit");
      }
      if (c.kind == MasterControl::Kind::control) {
        claim(control_owner, c.index, static_cast<int>(formulation_.subproblems.size()), "control", "the master");
      } else {
        if (c.index >= targets || target_owner[c.index] < 0) {
          throw InputError("the master control " + describe(c) + " moves the value of a target no subproblem meets",
                           "give the index of a target in a subproblem's list (a master-level constraint keeps its "
                           "value)");
        }
        for (const MasterControl& other : formulation_.master) {
          if (&other != &c && other.kind == c.kind && other.index == c.index) {
            throw InputError("two master controls move " + describe(c), "give each target value once");
          }
        }
      }
    }
    if (formulation_.master.empty()) {
      throw InputError("the master problem has no controls", "give at least one master control");
    }
    for (std::size_t i = 0; i < targets; ++i) {
      if (target_owner[i] < 0) {
        master_targets_.push_back(i);
        master_constraints_.push_back(full_.constraints()[i]);
      }
    }
  }

  std::size_t control_count() const { return formulation_.master.size(); }
  std::string control_name(std::size_t j) const { return describe(formulation_.master[j]); }
  Eigen::VectorXd initial() const {
    return column([&](const MasterControl& c) { return c.initial ? *c.initial : start(c); });
  }
  Eigen::VectorXd perturbations() const {
    return column([](const MasterControl& c) { return c.perturbation; });
  }
  Eigen::VectorXd scales() const {
    return column([&](const MasterControl& c) {
      const double s = c.initial ? *c.initial : start(c);
      return c.scale ? *c.scale : (s != 0.0 ? std::abs(s) : 1000.0 * std::abs(c.perturbation));
    });
  }
  /// A master control that is a control of the full problem has its bounds; a target value none.
  Eigen::VectorXd lower_bounds() const { return bound_column(control_bounds(full_).lower, -1.0); }
  Eigen::VectorXd upper_bounds() const { return bound_column(control_bounds(full_).upper, 1.0); }
  double objective_weight() const { return full_.objective_weight(); }
  const std::vector<ConstraintSpec>& constraints() const { return master_constraints_; }
  const DecompositionFormulation& formulation() const { return formulation_; }

  Nominal evaluate(const Eigen::VectorXd& u) const {
    Eigen::VectorXd warm;
    {
      const std::lock_guard lock(warm_mutex_);
      warm = warm_;
    }
    Nominal nominal = flown(solve(u, std::move(warm), 0).controls);
    const std::lock_guard lock(warm_mutex_);
    warm_ = nominal.solution;
    return nominal;
  }

  Evaluation evaluate_perturbed(const Nominal& nominal, const Eigen::VectorXd& u, std::size_t j) const {
    const MasterControl& c = formulation_.master[j];
    const std::size_t first = c.kind == MasterControl::Kind::target_value ? owner(c.index) : 0;
    return flown(solve(u, nominal.solution, first).controls).evaluation;
  }

  /// The subproblems solved at master controls `u`, from the full problem's controls `warm`,
  /// those before subproblem `first` taken as solved already.
  Solution solve(const Eigen::VectorXd& u, Eigen::VectorXd warm, std::size_t first = 0) const {
    std::vector<ConstraintSpec> specs = full_.constraints();
    for (std::size_t j = 0; j < formulation_.master.size(); ++j) {
      const MasterControl& c = formulation_.master[j];
      const double value = u[static_cast<Eigen::Index>(j)];
      if (c.kind == MasterControl::Kind::control) {
        warm[static_cast<Eigen::Index>(c.index)] = value;
      } else {
        specs[c.index].value = value;
      }
    }
    Solution solution;
    for (std::size_t k = first; k < formulation_.subproblems.size(); ++k) {
      const Subproblem& s = formulation_.subproblems[k];
      std::vector<ConstraintSpec> own;
      for (std::size_t i : s.targets)
        own.push_back(specs[i]);
      const SubproblemModel<Full> model(full_, std::move(warm), s, std::move(own));
      SearchResult result = newton_raphson<SubproblemPolicy>(model, formulation_.subproblem_options);
      runs_ += result.trajectory_runs;
      if (result.status != SearchStatus::converged) {
        std::ostringstream problem;
        problem << "the subproblem " << s.name << " did not converge at the master controls ("
                << u.transpose().format(Eigen::IOFormat(Eigen::FullPrecision, 0, ", ")) << "): " << result.message
                << " (P2 " << result.p2 << ")";
        throw DomainError(problem.str(),
                          "start the master nearer a point where every segment can meet its targets, "
                          "or give the subproblems more iterations");
      }
      warm = model.expanded(result.controls);
      solution.subproblems.push_back(std::move(result));
    }
    solution.controls = std::move(warm);
    return solution;
  }

  /// The trajectories flown so far, the subproblems' included.
  std::size_t trajectory_runs() const { return runs_; }

 private:
  Nominal flown(Eigen::VectorXd controls) const {
    const Evaluation all = full_.evaluate(controls).evaluation;
    ++runs_;
    const std::vector<Eigen::Index> rows(master_targets_.begin(), master_targets_.end());
    return {{all.objective, all.dependent(rows)}, std::move(controls)};
  }

  std::size_t owner(std::size_t target) const {
    for (std::size_t k = 0; k < formulation_.subproblems.size(); ++k) {
      const auto& t = formulation_.subproblems[k].targets;
      if (std::find(t.begin(), t.end(), target) != t.end()) return k;
    }
    return 0;
  }

  double start(const MasterControl& c) const {
    return c.kind == MasterControl::Kind::control ? full_.initial()[static_cast<Eigen::Index>(c.index)]
                                                  : full_.constraints()[c.index].value;
  }

  std::string describe(const MasterControl& c) const {
    if (c.kind == MasterControl::Kind::control) {
      return c.index < full_.control_count() ? full_.control_name(c.index)
                                             : "control " + std::to_string(c.index) + " (out of range)";
    }
    return c.index < full_.constraints().size() ? "the value of " + full_.constraints()[c.index].name
                                                : "target " + std::to_string(c.index) + " (out of range)";
  }

  void claim(std::vector<int>& owners, std::size_t index, int by, const char* what, const std::string& name) const {
    if (index >= owners.size()) {
      throw InputError(name + " names " + what + " " + std::to_string(index) + ", but the full problem has " +
                           std::to_string(owners.size()),
                       std::string("give indices into the full problem's ") + what + "s, from 0");
    }
    if (owners[index] >= 0) {
      const auto other = static_cast<std::size_t>(owners[index]);
      throw InputError(std::string("the ") + what + " " + std::to_string(index) + " is in " + name + " and in " +
                           (other < formulation_.subproblems.size() ? formulation_.subproblems[other].name
                                                                    : std::string("the master")),
                       std::string("give each ") + what + " to one level of the decomposition");
    }
    owners[index] = by;
  }

  template <class F>
  Eigen::VectorXd column(const F& f) const {
    Eigen::VectorXd v(static_cast<Eigen::Index>(formulation_.master.size()));
    for (std::size_t j = 0; j < formulation_.master.size(); ++j)
      v[static_cast<Eigen::Index>(j)] = f(formulation_.master[j]);
    return v;
  }
  Eigen::VectorXd bound_column(const Eigen::VectorXd& full_bounds, double side) const {
    return column([&](const MasterControl& c) {
      return c.kind == MasterControl::Kind::control ? full_bounds[static_cast<Eigen::Index>(c.index)]
                                                    : side * std::numeric_limits<double>::infinity();
    });
  }

  const Full& full_;
  DecompositionFormulation formulation_;
  std::vector<std::size_t> master_targets_;
  std::vector<ConstraintSpec> master_constraints_;
  mutable std::mutex warm_mutex_;
  mutable Eigen::VectorXd warm_;
  mutable std::atomic<std::size_t> runs_{0};
};

}  // namespace post
