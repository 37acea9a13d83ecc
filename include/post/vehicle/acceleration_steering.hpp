#pragma once
/// \file
/// \brief Generalized acceleration steering (seed option 5, eqs. 24-25): at each instant the
/// steering variables are the solution of n user equations `y_i(theta) = y_d,i` in n of the
/// steering angles and the throttle, found by Newton's iteration.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief A steering variable the equations solve for: a channel's angle (rad) or the throttle.
enum class SteeringUnknown { roll, yaw, pitch, throttle };

/// \brief One steering equation: dictionary variable `variable` (any, including those computed
/// from the forces) equals `value` (SI) within `tolerance`.
template <Scalar T>
struct SteeringEquation {
  std::string variable;
  T value{};
  T tolerance = T(1e-9);
};

/// \brief The equations and the variables they fix. Each evaluation of the equations of motion
/// starts Newton's iteration from the channels' own laws (and full throttle), so that the
/// right-hand side is a function of the time and state alone, as the integrators and restarts
/// need; the Jacobian is by forward differences of `perturbation` (rad, or throttle).
template <Scalar T>
struct AccelerationSteering {
  std::vector<SteeringUnknown> unknowns;
  std::vector<SteeringEquation<T>> equations;
  T perturbation = T(1e-7);
  std::size_t max_iterations = 20;

  /// \brief Throws `InputError` for a system that is not square, an unknown listed twice, a
  /// non-positive tolerance or perturbation, or an unknown variable (the dictionary's message).
  const AccelerationSteering& validate() const {
    if (unknowns.empty() || unknowns.size() != equations.size() || unknowns.size() > 4) {
      throw InputError("generalized acceleration steering has " + std::to_string(equations.size()) + " equations in " +
                           std::to_string(unknowns.size()) + " unknowns",
                       "give as many equations as steering unknowns (1 to 4)");
    }
    for (std::size_t i = 0; i < unknowns.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (unknowns[i] == unknowns[j]) {
          throw InputError("generalized acceleration steering lists a steering unknown twice",
                           "list each of roll, yaw, pitch and throttle at most once");
        }
      }
    }
    using std::isfinite;
    for (const SteeringEquation<T>& e : equations) {
      find_flight_variable<T>(e.variable);
      if (!(e.tolerance > T(0)) || !isfinite(e.value)) {
        throw InputError("the steering equation on " + e.variable + " needs a finite value and a positive tolerance",
                         "give them in SI units");
      }
    }
    if (!(perturbation > T(0)) || max_iterations == 0) {
      throw InputError("generalized acceleration steering needs a positive perturbation and iteration limit",
                       "give perturbation > 0 and max_iterations >= 1");
    }
    return *this;
  }
};

}  // namespace post
