#pragma once
/// \file
/// \brief Where a run starts.

#include <cmath>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief Where the vehicle starts at t = 0: on the pad, turning with the planet, or, with a
/// relative speed, in flight (an entry, a cruise point).
template <Scalar T>
struct LaunchSite {
  T geocentric_latitude{};  ///< rad
  T longitude{};            ///< rad, east
  T altitude{};             ///< m above the oblate surface, radial
  T azimuth{};              ///< rad, clockwise from north: the downrange axis of the launch frame
  T relative_speed{};       ///< m/s, the speed relative to the rotating planet
  /// rad, the relative velocity's elevation above the local horizontal (negative descending)
  T relative_flight_path_angle{};
  T relative_heading{};  ///< rad, clockwise from north, of the relative velocity's horizontal part

  /// \brief Throws `InputError` for a value that is not finite, a latitude beyond the poles or a
  /// negative speed.
  const LaunchSite& validate() const {
    using std::abs;
    using std::isfinite;
    for (const T* v : {&geocentric_latitude, &longitude, &altitude, &azimuth, &relative_speed,
                       &relative_flight_path_angle, &relative_heading}) {
      if (!isfinite(*v)) {
        throw InputError("the launch site has a value that is not finite", "give finite angles (rad), m and m/s");
      }
    }
    if (!(abs(geocentric_latitude) <= T(1.5707963267948966)) || !(relative_speed >= T(0))) {
      throw InputError("the launch site's latitude is beyond a pole or its relative speed is negative",
                       "give a latitude within [-pi/2, pi/2] rad and a speed >= 0");
    }
    return *this;
  }
};

}  // namespace post
