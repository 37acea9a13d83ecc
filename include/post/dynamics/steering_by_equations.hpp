#pragma once
/// \file
/// \brief Generalized acceleration steering solved at one evaluation (seed eq. 24): Newton's
/// iteration on the steering unknowns until every equation is within its tolerance.

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief The derivative where the equations of `system` hold: Newton's iteration on the
/// unknowns from the channels' angles `angles` (roll, yaw, pitch, rad) and full throttle, with a
/// forward-difference Jacobian. `forces(angles, throttle)` returns the derivative at those angles
/// and throttle (none: full throttle within the acceleration limit) and fills `known`, whose
/// fields `fields` the equations read. The system is held in 4 x 4 fixed-size form (the unused
/// part the identity), so nothing is allocated. Throws `DomainError` at time `t` (s) when no
/// solution is found or the throttle it needs is outside [0, 1].
template <Scalar T, class Forces>
auto steer_by_equations(const AccelerationSteering<T>& system, const std::array<FlightVariable<T>, 4>& fields,
                        std::array<T, 3> angles, const T& t, const FlightVariables<T>& known, const Forces& forces) {
  using Vector4 = Eigen::Matrix<T, 4, 1>;
  const std::size_t n = system.unknowns.size();
  Vector4 theta = Vector4::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const SteeringUnknown u = system.unknowns[i];
    theta[static_cast<Eigen::Index>(i)] = u == SteeringUnknown::throttle ? T(1) : angles[static_cast<std::size_t>(u)];
  }
  std::optional<T> throttle;
  // The derivative at `at`, with the equations' errors in tolerances.
  const auto fly = [&](const Vector4& at, Vector4& error) {
    for (std::size_t i = 0; i < n; ++i) {
      const SteeringUnknown u = system.unknowns[i];
      const T value = at[static_cast<Eigen::Index>(i)];
      if (u == SteeringUnknown::throttle) {
        throttle = value;
      } else {
        angles[static_cast<std::size_t>(u)] = value;
      }
    }
    auto derivative = forces(angles, throttle);
    error.setZero();
    for (std::size_t i = 0; i < n; ++i) {
      const SteeringEquation<T>& e = system.equations[i];
      error[static_cast<Eigen::Index>(i)] = (known.*fields[i] - e.value) / e.tolerance;
    }
    return derivative;
  };
  ErrorLocation where;
  where.time = to_double(t);
  Vector4 error, perturbed, best_theta = theta;
  T best = T(std::numeric_limits<double>::infinity());
  for (std::size_t iteration = 0; iteration <= system.max_iterations; ++iteration) {
    auto derivative = fly(theta, error);
    const T worst = error.template lpNorm<Eigen::Infinity>();
    if (worst <= T(1)) {
      if (!throttle || (*throttle >= T(0) && *throttle <= T(1))) return derivative;
      std::ostringstream problem;
      problem << "generalized acceleration steering needs throttle " << *throttle << ", outside [0, 1]";
      throw DomainError(problem.str(), "ask for accelerations the engines can give", where);
    }
    if (worst < best) {
      best = worst;
      best_theta = theta;
    }
    if (iteration == system.max_iterations) break;
    Eigen::Matrix<T, 4, 4> jacobian = Eigen::Matrix<T, 4, 4>::Identity();
    for (std::size_t j = 0; j < n; ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      Vector4 step = theta;
      step[c] += system.perturbation;
      fly(step, perturbed);
      jacobian.col(c).head(static_cast<Eigen::Index>(n)) =
          (perturbed - error).head(static_cast<Eigen::Index>(n)) / system.perturbation;
    }
    theta -= jacobian.fullPivLu().solve(error);
    if (!theta.allFinite()) break;
  }
  std::ostringstream problem;
  problem << "generalized acceleration steering found no solution of its " << n << " equations: the best residual is "
          << best << " tolerances, at unknowns (";
  for (std::size_t i = 0; i < n; ++i)
    problem << (i ? ", " : "") << best_theta[static_cast<Eigen::Index>(i)];
  problem << ")";
  throw DomainError(problem.str(),
                    "check that the equations depend on the unknowns and ask for values the vehicle can reach", where);
}

}  // namespace post
