#pragma once
/// \file
/// \brief The discrete-parameter problem POST solves (seed eqs. 33-37): minimize F(u) subject to
/// y(u) R b, with each relation R one of =, <=, >=; its normalized constraints and the weighted
/// constraint error P2 (eq. 38).

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "post/core/error.hpp"

namespace post {

/// \brief How a dependent variable relates to its value.
enum class Relation { equal, at_most, at_least };

/// \brief A dependent variable's requirement: `y R value`, satisfied to `tolerance` (the unit of
/// its weighted error; POST's DEPTL).
struct ConstraintSpec {
  std::string name;
  Relation relation = Relation::equal;
  double value = 0.0;
  double tolerance = 1.0;

  void validate() const {
    if (!(tolerance > 0.0) || !std::isfinite(tolerance) || !std::isfinite(value)) {
      throw InputError("the constraint " + name + " needs a finite value and a positive tolerance",
                       "give the tolerance to which " + name + " must be met, in its own unit");
    }
  }
};

/// \brief What one evaluation of the problem (one trajectory) gives: the objective variable and
/// the dependent variables y in the order of the constraints.
struct Evaluation {
  double objective = 0.0;
  Eigen::VectorXd dependent;
};

/// \brief The constraints in normalized form c_i >= 0 (inequalities) or c_i = 0 (equalities),
/// in units of their tolerances: c = (y - b) / tol for = and >=, (b - y) / tol for <=.
inline Eigen::VectorXd normalized_constraints(const std::vector<ConstraintSpec>& specs, const Eigen::VectorXd& y) {
  Eigen::VectorXd c(static_cast<Eigen::Index>(specs.size()));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double sign = specs[i].relation == Relation::at_most ? -1.0 : 1.0;
    c[k] = sign * (y[k] - specs[i].value) / specs[i].tolerance;
  }
  return c;
}

/// \brief The weighted errors: c_i for equalities, min(c_i, 0) for inequalities.
inline Eigen::VectorXd weighted_errors(const std::vector<ConstraintSpec>& specs, const Eigen::VectorXd& c) {
  Eigen::VectorXd e = c;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (specs[i].relation != Relation::equal) e[k] = std::min(c[k], 0.0);
  }
  return e;
}

/// \brief P2 = e'e, the squared norm of the weighted errors (seed eq. 38); P2 <= 1 means every
/// constraint holds to its tolerance.
inline double weighted_error_p2(const std::vector<ConstraintSpec>& specs, const Eigen::VectorXd& y) {
  return weighted_errors(specs, normalized_constraints(specs, y)).squaredNorm();
}

}  // namespace post
