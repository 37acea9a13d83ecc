#pragma once
/// \file
/// \brief Downrange and crossrange (seed Table 10, range calculations): great-circle arcs from
/// the trajectory's start, measured against the planet-fixed great circle through the start
/// along the initial relative heading.

#include <cmath>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"

namespace post {

/// \brief The reference great circle of the range calculations, fixed in the rotating planet:
/// its start `origin`, the initial `direction` of flight along it, and `right`, the unit normal
/// of its plane to the right of that direction (`direction x origin`).
template <Scalar T>
struct RangeReference {
  Vector3<Ecr, T> origin;
  Vector3<Ecr, T> direction;
  Vector3<Ecr, T> right;

  /// \brief The great circle through geocentric latitude `latitude` and longitude `longitude`
  /// (rad) along heading `heading` (rad, clockwise from north): `direction = cos(heading) north +
  /// sin(heading) east` in the geocentric horizontal there.
  static RangeReference through(const T& latitude, const T& longitude, const T& heading) {
    using std::cos;
    using std::sin;
    const T sl = sin(latitude), cl = cos(latitude), so = sin(longitude), co = cos(longitude);
    const Vector3<Ecr, T> origin(cl * co, cl * so, sl);
    const Vector3<Ecr, T> north(-sl * co, -sl * so, cl);
    const Vector3<Ecr, T> east(-so, co, T(0));
    const Vector3<Ecr, T> direction = cos(heading) * north + sin(heading) * east;
    return {origin, direction, cross(direction, origin)};
  }

  /// \brief The downrange (m) of planet-fixed position `r` on a sphere of radius `radius`: the
  /// arc along the great circle from the start to the foot of `r`'s perpendicular on it, in
  /// (-pi radius, pi radius].
  T downrange(const Vector3<Ecr, T>& r, const T& radius) const {
    using std::atan2;
    return radius * atan2(dot(r, direction), dot(r, origin));
  }

  /// \brief The crossrange (m) of `r` on a sphere of radius `radius`: the arc from the great
  /// circle to `r`, positive to the right of the initial heading (POST's sign: the seed's
  /// left-banked entry targets a negative crossrange).
  T crossrange(const Vector3<Ecr, T>& r, const T& radius) const {
    using std::atan2;
    using std::hypot;
    return radius * atan2(dot(r, right), hypot(dot(r, origin), dot(r, direction)));
  }
};

}  // namespace post
