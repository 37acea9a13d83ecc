#pragma once
/// \file
/// \brief Where a run starts.

#include <cmath>

#include "post/core/error.hpp"

namespace post {

/// \brief Where the vehicle starts at t = 0: on the pad, turning with the planet, or, with a
/// relative speed, in flight (an entry, a cruise point).
struct LaunchSite {
  double geocentric_latitude = 0;  ///< rad
  double longitude = 0;            ///< rad, east
  double altitude = 0;             ///< m above the oblate surface, radial
  double azimuth = 0;              ///< rad, clockwise from north: the downrange axis of the launch frame
  double relative_speed = 0;       ///< m/s, the speed relative to the rotating planet
  /// rad, the relative velocity's elevation above the local horizontal (negative descending)
  double relative_flight_path_angle = 0;
  double relative_heading = 0;  ///< rad, clockwise from north, of the relative velocity's horizontal part

  /// \brief Throws `InputError` for a value that is not finite, a latitude beyond the poles or a
  /// negative speed.
  const LaunchSite& validate() const {
    const double values[] = {geocentric_latitude,        longitude,       altitude, azimuth, relative_speed,
                             relative_flight_path_angle, relative_heading};
    for (const double v : values) {
      if (!std::isfinite(v)) {
        throw InputError("the launch site has a value that is not finite", "give finite angles (rad), m and m/s");
      }
    }
    if (!(std::abs(geocentric_latitude) <= 1.5707963267948966) || !(relative_speed >= 0.0)) {
      throw InputError("the launch site's latitude is beyond a pole or its relative speed is negative",
                       "give a latitude within [-pi/2, pi/2] rad and a speed >= 0");
    }
    return *this;
  }
};

}  // namespace post
