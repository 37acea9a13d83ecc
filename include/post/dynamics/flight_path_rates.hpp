#pragma once
/// \file
/// \brief The rates of the Earth-relative speed and flight-path angle, from the state and the
/// acceleration: the quantities cruise conditions and rate criteria are written in.

#include <cmath>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/planet_frames.hpp"

namespace post {

/// \brief `dV_R/dt` (m/s^2) and `d gamma_R/dt` (rad/s).
template <Scalar T>
struct FlightPathRates {
  T relative_speed_rate{};
  T relative_flight_path_angle_rate{};
};

/// \brief The rates at ECI position `r`, velocity `v` and acceleration `a` on `planet`.
///
/// With `V_R = v - Omega x r`, its inertial derivative is `dV_R/dt = a - Omega x v` (the
/// rotating frame turns at the constant `Omega`). The speed and the geocentric flight-path angle
/// are scalars, so their rates follow in ECI components:
/// - `d|V_R|/dt = V_R . dV_R/dt / |V_R|`;
/// - `gamma_R = atan2(s, c)` with `s = r . V_R` and `c = |r x V_R|`, so
///   `d gamma_R/dt = (c s' - s c') / (s^2 + c^2)`, where `s' = v . V_R + r . dV_R/dt` and
///   `c' = h . h' / c` for `h = r x V_R`, `h' = v x V_R + r x dV_R/dt`.
///
/// At rest relative to the planet the speed rate is `|dV_R/dt|` and the angle's rate zero; on a
/// vertical path (`c = 0`) `c'` is `|h'|`.
template <Scalar T>
FlightPathRates<T> flight_path_rates(const Planet<T>& planet, const Vector3<Eci, T>& r, const Vector3<Eci, T>& v,
                                     const Vector3<Eci, T>& a) {
  using std::sqrt;
  const Vector3<Eci, T> v_r = earth_relative_velocity(planet, r, v);
  // Omega x v has the form of Omega x r: earth_relative_velocity(planet, v, a) is a - Omega x v.
  const Vector3<Eci, T> v_r_dot = earth_relative_velocity(planet, v, a);
  const T speed = v_r.norm();
  if (!(speed > T(0))) return {v_r_dot.norm(), T(0)};
  const T s = dot(r, v_r);
  const Vector3<Eci, T> h = cross(r, v_r);
  const T c = h.norm();
  const T s_dot = dot(v, v_r) + dot(r, v_r_dot);
  const Vector3<Eci, T> h_dot = cross(v, v_r) + cross(r, v_r_dot);
  const T c_dot = c > T(0) ? dot(h, h_dot) / c : h_dot.norm();
  return {dot(v_r, v_r_dot) / speed, (c * s_dot - s * c_dot) / (s * s + c * c)};
}

}  // namespace post
