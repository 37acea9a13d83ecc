#pragma once
/// \file
/// \brief An `OptimizationModel` from a plain function of the controls, for problems that are
/// not trajectories (and the tests on published nonlinear programs).

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "post/optimize/nonlinear_program.hpp"

namespace post {

/// \brief `function(u)` returns the `Evaluation` (objective and dependent variables); every
/// perturbed run is a full evaluation.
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
        scales_(Eigen::VectorXd::Ones(initial_.size())) {}

  FunctionModel& with_perturbations(Eigen::VectorXd perturbations) {
    perturbations_ = std::move(perturbations);
    return *this;
  }
  FunctionModel& with_scales(Eigen::VectorXd scales) {
    scales_ = std::move(scales);
    return *this;
  }

  std::size_t control_count() const { return static_cast<std::size_t>(initial_.size()); }
  std::string control_name(std::size_t j) const { return std::to_string(j + 1); }
  const Eigen::VectorXd& initial() const { return initial_; }
  const Eigen::VectorXd& perturbations() const { return perturbations_; }
  const Eigen::VectorXd& scales() const { return scales_; }
  double objective_weight() const { return weight_; }
  const std::vector<ConstraintSpec>& constraints() const { return constraints_; }

  Nominal evaluate(const Eigen::VectorXd& u) const { return {function_(u)}; }
  Evaluation evaluate_perturbed(const Nominal&, const Eigen::VectorXd& u, std::size_t) const { return function_(u); }

 private:
  Function function_;
  Eigen::VectorXd initial_;
  std::vector<ConstraintSpec> constraints_;
  double weight_;
  Eigen::VectorXd perturbations_, scales_;
};

}  // namespace post
