#pragma once
/// \file
/// \brief An `OptimizationModel` from a plain function of the controls, for problems that are
/// not trajectories (and the tests on published nonlinear programs).

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/optimize/nonlinear_program.hpp"

namespace post {

/// \brief `function(u)` returns the `Evaluation` (objective and dependent variables, one per
/// constraint); every perturbed run is a full evaluation. The shapes are checked: at least one
/// control, perturbations and scales (positive) for each, and as many dependent values as there
/// are constraints, else `InputError`.
template <class Function>
class FunctionModel {
 public:
  struct Nominal {
    Evaluation evaluation;
  };

  FunctionModel(Function function, Eigen::VectorXd initial, std::vector<ConstraintSpec> constraints,
                double objective_weight = 1.0)
      : function_(std::move(function)),
        initial_(std::move(initial)),
        constraints_(std::move(constraints)),
        weight_(objective_weight),
        perturbations_(Eigen::VectorXd::Constant(initial_.size(), 1e-7)),
        scales_(Eigen::VectorXd::Ones(initial_.size())),
        lower_(Eigen::VectorXd::Constant(initial_.size(), -std::numeric_limits<double>::infinity())),
        upper_(Eigen::VectorXd::Constant(initial_.size(), std::numeric_limits<double>::infinity())) {
    if (initial_.size() == 0 || !initial_.allFinite()) {
      throw InputError("the function model has " + std::to_string(initial_.size()) +
                           " controls, or an initial value that is not finite",
                       "give at least one control, with a finite initial value");
    }
    for (const ConstraintSpec& c : constraints_)
      c.validate();
  }

  FunctionModel& with_perturbations(Eigen::VectorXd perturbations) {
    perturbations_ = per_control(std::move(perturbations), "perturbations");
    return *this;
  }
  FunctionModel& with_scales(Eigen::VectorXd scales) {
    scales_ = per_control(std::move(scales), "scales");
    return *this;
  }

  /// Simple bounds on the controls (infinite for none; the searches check them against the start).
  FunctionModel& with_bounds(Eigen::VectorXd lower, Eigen::VectorXd upper) {
    if (lower.size() != initial_.size() || upper.size() != initial_.size() || lower.hasNaN() || upper.hasNaN()) {
      throw InputError("the function model's bounds are not one lower and one upper value per control",
                       "give " + std::to_string(initial_.size()) + " of each (infinite for none)");
    }
    lower_ = std::move(lower);
    upper_ = std::move(upper);
    return *this;
  }

  std::size_t control_count() const { return static_cast<std::size_t>(initial_.size()); }
  std::string control_name(std::size_t j) const { return std::to_string(j + 1); }
  const Eigen::VectorXd& initial() const { return initial_; }
  const Eigen::VectorXd& perturbations() const { return perturbations_; }
  const Eigen::VectorXd& scales() const { return scales_; }
  const Eigen::VectorXd& lower_bounds() const { return lower_; }
  const Eigen::VectorXd& upper_bounds() const { return upper_; }
  double objective_weight() const { return weight_; }
  const std::vector<ConstraintSpec>& constraints() const { return constraints_; }

  Nominal evaluate(const Eigen::VectorXd& u) const { return {checked(u)}; }
  Evaluation evaluate_perturbed(const Nominal&, const Eigen::VectorXd& u, std::size_t) const { return checked(u); }

 private:
  Evaluation checked(const Eigen::VectorXd& u) const {
    Evaluation e = function_(u);
    if (e.dependent.size() != static_cast<Eigen::Index>(constraints_.size())) {
      throw InputError("the function returned " + std::to_string(e.dependent.size()) + " dependent values for " +
                           std::to_string(constraints_.size()) + " constraints",
                       "return one dependent value per constraint, in the constraints' order");
    }
    return e;
  }

  Eigen::VectorXd per_control(Eigen::VectorXd values, const std::string& what) const {
    if (values.size() != initial_.size() || !values.allFinite() || !(values.array() > 0.0).all()) {
      throw InputError("the function model's " + what + " are " + std::to_string(values.size()) +
                           " values, not a positive finite one for each of its " + std::to_string(initial_.size()) +
                           " controls",
                       "give one positive " + what.substr(0, what.size() - 1) + " per control");
    }
    return values;
  }

  Function function_;
  Eigen::VectorXd initial_;
  std::vector<ConstraintSpec> constraints_;
  double weight_;
  Eigen::VectorXd perturbations_, scales_, lower_, upper_;
};

}  // namespace post
