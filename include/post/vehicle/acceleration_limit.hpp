#pragma once
/// \file
/// \brief Throttling to a sensed-acceleration limit (the sample case's 3 g).

#include <algorithm>
#include <cmath>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"

namespace post {

/// \brief The throttle (0 to 1) that keeps the sensed acceleration |eta T + F_aero| / m at or
/// under `limit` (m/s^2) for full thrust `thrust` and aerodynamic force `aero` (N, body axes) and
/// mass `mass` (kg): the positive root of `eta^2 |T|^2 + 2 eta T.A + |A|^2 = (limit m)^2`. It is
/// 1 without a limit (`limit <= 0`) or when full thrust is within it, and 0 when no throttle meets
/// it (the aerodynamic force alone exceeds it).
template <Scalar T>
T throttle_for_acceleration_limit(const T& limit, const Vector3<Body, T>& thrust, const Vector3<Body, T>& aero,
                                  const T& mass) {
  using std::sqrt;
  const T thrust2 = thrust.squared_norm();
  if (!(limit > T(0)) || !(thrust2 > T(0))) return T(1);
  const T allowed = limit * mass;
  if ((thrust + aero).norm() <= allowed) return T(1);
  const T b = dot(thrust, aero);
  const T discriminant = b * b - thrust2 * (aero.squared_norm() - allowed * allowed);
  if (!(discriminant > T(0))) return T(0);
  return std::clamp(T((-b + sqrt(discriminant)) / thrust2), T(0), T(1));
}

}  // namespace post
