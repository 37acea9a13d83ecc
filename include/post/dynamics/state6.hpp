#pragma once
/// \file
/// \brief The integrated state of a rigid-body (6DOF) trajectory: the 3DOF state, the attitude
/// quaternion and the body rates.

#include <array>
#include <cmath>

#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief Position (m) and velocity (m/s) in ECI, mass (kg), the heat load and heating indicator
/// (J/m^2), the attitude quaternion `q_body_eci` (scalar first, seed eq. 19) and the body rates
/// `omega` (rad/s, body axes, of the body relative to the inertial frame), with the vector-space
/// operations of an explicit integrator (the same layout serves as its derivative). The
/// quaternion is kept as its four coefficients: integration moves it off unit norm by the
/// integration error, so `q_body_eci()` normalizes it where it is used.
template <Scalar T>
struct State6 {
  using scalar = T;
  using Coefficients = typename Quaternion<Body, Eci, T>::Coefficients;

  Vector3<Eci, T> position;
  Vector3<Eci, T> velocity;
  T mass{};
  T heat_load{};
  T heating_indicator{};
  Coefficients attitude = Coefficients(T(1), T(0), T(0), T(0));  ///< q_body_eci (q0, q1, q2, q3)
  Vector3<Body, T> body_rates;                                   ///< p, q, r

  /// \brief The attitude as a unit quaternion.
  Quaternion<Body, Eci, T> q_body_eci() const { return Quaternion<Body, Eci, T>(attitude).normalized(); }

  friend State6 operator+(const State6& a, const State6& b) {
    return {a.position + b.position,
            a.velocity + b.velocity,
            a.mass + b.mass,
            a.heat_load + b.heat_load,
            a.heating_indicator + b.heating_indicator,
            Coefficients(a.attitude + b.attitude),
            a.body_rates + b.body_rates};
  }
  friend State6 operator-(const State6& a, const State6& b) {
    return {a.position - b.position,
            a.velocity - b.velocity,
            a.mass - b.mass,
            a.heat_load - b.heat_load,
            a.heating_indicator - b.heating_indicator,
            Coefficients(a.attitude - b.attitude),
            a.body_rates - b.body_rates};
  }
  friend State6 operator*(const State6& a, const T& factor) {
    return {a.position * factor,  a.velocity * factor,          a.mass * factor,
            a.heat_load * factor, a.heating_indicator * factor, Coefficients(a.attitude * factor),
            a.body_rates * factor};
  }

  /// \brief The fourteen components (r, v, m, q, omega) the error norms control.
  std::array<T, 14> components() const {
    return {position.x(), position.y(), position.z(), velocity.x(), velocity.y(),   velocity.z(),   mass,
            attitude[0],  attitude[1],  attitude[2],  attitude[3],  body_rates.x(), body_rates.y(), body_rates.z()};
  }

  /// \brief True when every component is finite.
  bool finite() const {
    using std::isfinite;
    return position.components().allFinite() && velocity.components().allFinite() && isfinite(mass) &&
           isfinite(heat_load) && isfinite(heating_indicator) && attitude.allFinite() &&
           body_rates.components().allFinite();
  }
};

}  // namespace post
