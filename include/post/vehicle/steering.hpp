#pragma once
/// \file
/// \brief Steering laws for one attitude channel (seed eqs. 20-23), and the attitude
/// of Euler and aerodynamic angles.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <variant>

#include "post/core/error.hpp"
#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief Polynomial steering (seed eq. 20): `angle(y) = c0 + c1 y + c2 y^2 + c3 y^3` (rad) in
/// the dictionary variable `variable` (`y`, SI; the time since the phase's event by default).
/// When `c0` is not given it is carried from the channel's angle at the end of the previous phase.
template <Scalar T>
struct SteeringPolynomial {
  std::optional<T> c0;              ///< rad
  std::array<T, 3> coefficients{};  ///< c1, c2, c3 in rad per unit of y, y^2, y^3
  std::string variable = "time_since_event";

  /// \brief The angle (rad) at `y` given the resolved constant term `constant` (rad).
  T angle(const T& constant, const T& y) const {
    return constant + y * (coefficients[0] + y * (coefficients[1] + y * coefficients[2]));
  }

  /// \brief Throws `InputError` naming the coefficient that is not finite.
  const SteeringPolynomial& validate() const {
    using std::isfinite;
    for (std::size_t i = 0; i < 4; ++i) {
      const T* c = i == 0 ? (c0 ? &*c0 : nullptr) : &coefficients[i - 1];
      if (c && !isfinite(*c)) {
        std::ostringstream problem;
        problem << "the steering polynomial's coefficient c" << i << " is " << *c;
        throw InputError(problem.str(), "give finite coefficients in rad per unit of " + variable + " to the power");
      }
    }
    return *this;
  }
};

/// \brief Table steering (seed eq. 21): `angle(y) = theta_m T[f(y)]`, a 1-D table of the angle
/// (rad) in the dictionary variable `variable`; the table's multiplier is theta_m and its
/// interpolation linear or cubic.
template <Scalar T>
struct SteeringTable {
  Table<1, T> table;
  std::string variable;
};

/// \brief Piecewise-linear steering (seed eq. 22): the angle goes linearly in the phase's end
/// criterion y from its value at the phase's start (c1, carried) to `target` (c2, rad) at the end
/// event: `angle = c1 + (c2 - c1) / (y2 - y1) (y - y1)`.
template <Scalar T>
struct SteeringToEvent {
  T target{};

  /// \brief Throws `InputError` when the target angle is not finite.
  const SteeringToEvent& validate() const {
    using std::isfinite;
    if (!isfinite(target)) {
      std::ostringstream problem;
      problem << "the piecewise-linear steering's target angle is " << target;
      throw InputError(problem.str(), "give a finite target angle in rad");
    }
    return *this;
  }
};

/// \brief Reorientation at a rate (seed Table 9; Example 3's RCS turns, their kinematics, not their
/// dynamics): the angle turns from its value at the phase's start (c1, carried) toward `target`
/// (c2, rad) at `rate` (rad/s) in the time since the event, and holds c2 once there:
/// `angle = c1 + sign(c2 - c1) min(rate (t - t_event), |c2 - c1|)`. The dictionary's
/// `reorientation_time_left` is the time until the phase's last such channel arrives (negative
/// after), so a phase can end when its turn is done.
template <Scalar T>
struct SteeringAtRate {
  T target{};  ///< rad
  T rate{};    ///< rad/s, positive

  /// \brief Throws `InputError` when the target is not finite or the rate not positive and finite.
  const SteeringAtRate& validate() const {
    using std::isfinite;
    if (!(isfinite(target) && rate > T(0) && isfinite(rate))) {
      std::ostringstream problem;
      problem << "the reorientation to " << target << " rad at " << rate << " rad/s cannot be flown";
      throw InputError(problem.str(), "give a finite target angle in rad and a positive rate in rad/s");
    }
    return *this;
  }
};

/// \brief Linear feedback steering (seed eq. 23):
/// `angle = c1 + K_D (F_a - F_d) + K_R (Fdot_a - Fdot_d)`, limited to [min_angle, max_angle].
/// The nominal profile c1 (rad) is a table in `nominal_variable`; the controlled variable F_a and
/// its rate Fdot_a are any dictionary variables; the desired F_d and Fdot_d are tables in
/// `desired_variable` (e.g. an altitude-rate profile against speed). An F_a or Fdot_a that
/// follows from the attitude (the sensed accelerations, the rates) is read with every channel at
/// its nominal angle, an explicit predictor: exact when the channel does not move the variable,
/// as the bank does not move the sensed acceleration's magnitude. For implicit relations use
/// `AccelerationSteering`.
template <Scalar T>
struct SteeringFeedback {
  Table<1, T> nominal;  ///< c1, rad
  std::string nominal_variable = "time_since_event";
  std::string variable;  ///< F_a
  Table<1, T> desired;   ///< F_d
  std::string desired_variable;
  T displacement_gain{};                              ///< K_D, rad per SI unit of F
  std::string rate_variable;                          ///< Fdot_a; empty: no rate term
  std::optional<Table<1, T>> desired_rate;            ///< Fdot_d; none: 0
  T rate_gain{};                                      ///< K_R, rad per SI unit of Fdot
  T min_angle = -std::numeric_limits<T>::infinity();  ///< rad
  T max_angle = std::numeric_limits<T>::infinity();   ///< rad

  /// \brief The commanded angle (rad) from the nominal argument, F_a, the desired argument and
  /// Fdot_a (0 without a rate variable).
  T angle(const T& nominal_argument, const T& actual, const T& desired_argument, const T& actual_rate) const {
    T command = nominal(nominal_argument) + displacement_gain * (actual - desired(desired_argument));
    if (!rate_variable.empty()) {
      command += rate_gain * (actual_rate - (desired_rate ? (*desired_rate)(desired_argument) : T(0)));
    }
    return std::clamp(command, min_angle, max_angle);
  }

  /// \brief Throws `InputError` for non-finite gains, unordered limits, or a rate gain without
  /// a rate variable.
  const SteeringFeedback& validate() const {
    using std::isfinite;
    if (!(isfinite(displacement_gain) && isfinite(rate_gain) && !(max_angle < min_angle))) {
      throw InputError(
          "the feedback steering on '" + variable + "' has non-finite gains or limits that are not ordered",
          "give finite gains and min_angle <= max_angle");
    }
    if (rate_variable.empty() && (rate_gain != T(0) || desired_rate)) {
      throw InputError(
          "the feedback steering on '" + variable + "' has a rate gain or desired rate but no rate variable",
          "name the dictionary variable of F's rate in rate_variable");
    }
    return *this;
  }
};

/// \brief One attitude channel's law.
template <Scalar T = double>
using SteeringLaw =
    std::variant<SteeringPolynomial<T>, SteeringTable<T>, SteeringToEvent<T>, SteeringAtRate<T>, SteeringFeedback<T>>;

/// \brief The attitude `C_body_eci = R2(theta) R3(psi) R1(phi) C_reference_eci` (roll phi, then
/// yaw psi, then pitch theta, rad): POST's inertial Euler angles from the launch frame, and with
/// the wind axes as reference and (bank, -sideslip, angle of attack) its aerodynamic angles.
template <Frame Reference, Scalar T>
Rotation<Body, Eci, T> body_from_eci(const T& roll, const T& yaw, const T& pitch,
                                     const Rotation<Reference, Eci, T>& C_reference_eci) {
  return rotation_from_euler<RollYawPitch, Body>(EulerAngles<T>{roll, yaw, pitch}, C_reference_eci);
}

}  // namespace post
