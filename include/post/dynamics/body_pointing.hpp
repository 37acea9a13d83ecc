#pragma once
/// \file
/// \brief Where a direction lies in the vehicle's body axes: its cone angle from the x axis and
/// its clock angle about it (seed Table 10: the cone and clock angles of the Sun and of a
/// tracking station).

#include <cmath>
#include <numbers>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"

namespace post {

/// \brief A direction's cone and clock angles in the body axes, rad.
template <Scalar T>
struct ConeClock {
  T cone{};   ///< from +x_B, [0, pi]
  T clock{};  ///< about x_B, from +z_B toward +y_B, [0, 2 pi)
};

/// \brief The cone and clock angles of the body-axis direction `u` (any length):
/// `cone = atan2(sqrt(u_y^2 + u_z^2), u_x)`, `clock = atan2(u_y, u_z)` taken into [0, 2 pi);
/// along +-x_B the clock angle is 0.
template <Scalar T>
ConeClock<T> cone_clock(const Vector3<Body, T>& u) {
  using std::atan2;
  using std::sqrt;
  const T clock = atan2(u.y(), u.z());
  return {atan2(sqrt(u.y() * u.y() + u.z() * u.z()), u.x()), clock < T(0) ? clock + T(2.0 * std::numbers::pi) : clock};
}

}  // namespace post
