#pragma once
/// \file
/// \brief The local frames the attitude angles are measured from, built from the position and
/// velocity without trigonometry.

#include <cmath>
#include <optional>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief `C_geographic_eci` of the geocentric north-east-down axes at `r`: down = -r/|r|,
/// east = z x r / |z x r|, north = east x down.
template <Scalar T>
Rotation<Geographic, Eci, T> geographic_from_eci(const Vector3<Eci, T>& r) {
  const Vector3<Eci, T> down = -r.normalized();
  const Vector3<Eci, T> east = Vector3<Eci, T>(-r.y(), r.x(), T(0)).normalized();
  const Vector3<Eci, T> north = cross(east, down);
  return Rotation<Geographic, Eci, T>::from_axes(north, east, down);
}

/// \brief `C_geographic_eci` of the geocentric axes at `r` turned about the down axis to the azimuth
/// of the velocity `v` (ECI): x along v's horizontal part, z down, y = z x x (POST's inertial
/// velocity yaw reference); none when `v` is zero or vertical, where no azimuth exists.
template <Scalar T>
std::optional<Rotation<Geographic, Eci, T>> heading_axes(const Vector3<Eci, T>& r, const Vector3<Eci, T>& v) {
  using std::sqrt;
  const Vector3<Eci, T> down = -r.normalized();
  const Vector3<Eci, T> horizontal = v - down * dot(v, down);
  const T horizontal2 = horizontal.squared_norm();
  if (!(horizontal2 > T(1e-24) * v.squared_norm())) return std::nullopt;
  const Vector3<Eci, T> x = horizontal / sqrt(horizontal2);
  return Rotation<Geographic, Eci, T>::from_axes(x, cross(down, x), down);
}

/// \brief `C_wind_eci` of the wind axes of velocity `v` at position `r` (both ECI): x_W = v/|v|,
/// y_W = (down x x_W) / |down x x_W| (horizontal, to the right), z_W = x_W x y_W; none when `v`
/// is zero or vertical, where the aerodynamic angles fix no attitude.
template <Scalar T>
std::optional<Rotation<Wind, Eci, T>> wind_axes(const Vector3<Eci, T>& v, const Vector3<Eci, T>& r) {
  using std::sqrt;
  const T speed2 = v.squared_norm();
  const Vector3<Eci, T> right = cross(v, r);  // down x v, times |r|
  const T right2 = right.squared_norm();
  if (!(right2 > T(1e-24) * speed2 * r.squared_norm())) return std::nullopt;
  const Vector3<Eci, T> x = v / sqrt(speed2);
  const Vector3<Eci, T> y = right / sqrt(right2);
  return Rotation<Wind, Eci, T>::from_axes(x, y, cross(x, y));
}

/// \brief `wind_axes(v, r)`, or `DomainError` where they do not exist.
template <Scalar T>
Rotation<Wind, Eci, T> wind_from_eci(const Vector3<Eci, T>& v, const Vector3<Eci, T>& r) {
  if (auto C = wind_axes(v, r)) return *C;
  throw DomainError("the velocity is zero or vertical, so aerodynamic angles do not fix the attitude",
                    "steer by Euler angles until the vehicle moves off the vertical");
}

}  // namespace post
