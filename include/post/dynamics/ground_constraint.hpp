#pragma once
/// \file
/// \brief The constraints that hold a vehicle on the ground (seed Table 9): holddown and
/// horizontal takeoff, as changes of the inertial acceleration.

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/planet_frames.hpp"

namespace post {

/// \brief A constraint that holds the vehicle on the ground (seed Table 9).
enum class GroundConstraint {
  none,
  /// Position and velocity relative to the planet stay constant (`A_I = omega x V_I`): the
  /// vehicle sits on its turning pad, engines running, until a later event releases it.
  vertical_holddown,
  /// The vehicle accelerates only in the local horizontal plane: the vertical acceleration is
  /// replaced by the centripetal `(v_xG^2 + v_yG^2) / r` that keeps the radius constant.
  horizontal_takeoff,
};

/// \brief Applies `constraint` to the inertial acceleration `a` at ECI position `r` and velocity
/// `v` on `planet`: holddown `A_I = omega x V_I`; horizontal takeoff keeps the horizontal part of
/// `a` and sets the radial one to `-(v_xG^2 + v_yG^2) / r`.
template <Scalar T>
inline void constrain(GroundConstraint constraint, const Planet<T>& planet, const Vector3<Eci, T>& r,
                      const Vector3<Eci, T>& v, Vector3<Eci, T>& a) {
  if (constraint == GroundConstraint::none) return;
  if (constraint == GroundConstraint::vertical_holddown) {
    a = cross(planet_angular_velocity(planet), v);
  } else if (constraint == GroundConstraint::horizontal_takeoff) {
    const T radius = r.norm();
    const Vector3<Eci, T> up = r / radius;
    const T climb = dot(v, up);
    const T horizontal2 = v.squared_norm() - climb * climb;
    a -= up * (dot(a, up) + horizontal2 / radius);
  }
}

}  // namespace post
