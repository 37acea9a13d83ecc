#pragma once
/// \file
/// \brief Where a run starts and the options that bound it.

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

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

/// \brief Options of a run.
struct SimulationOptions {
  double max_time = 1.0e5;          ///< s; reaching it before the last event is an error
  double event_tolerance = 1.0e-8;  ///< |criterion - value| at an event, in the criterion's SI unit
  /// Altitude bounds, m: a step that ends outside them ends the run (`SimulationResult::termination`).
  double min_altitude = -std::numeric_limits<double>::infinity();
  double max_altitude = std::numeric_limits<double>::infinity();
  std::size_t max_steps = 10'000'000;  ///< per phase; more is an error

  /// \brief Throws `InputError` for a time limit or tolerance that is not positive and finite, or
  /// unordered altitude bounds.
  const SimulationOptions& validate() const {
    if (!(max_time > 0.0 && std::isfinite(max_time) && event_tolerance > 0.0 && std::isfinite(event_tolerance) &&
          min_altitude < max_altitude && max_steps > 0)) {
      throw InputError("the simulation options are not usable (max_time " + std::to_string(max_time) +
                           " s, event_tolerance " + std::to_string(event_tolerance) + ", altitude bounds [" +
                           std::to_string(min_altitude) + ", " + std::to_string(max_altitude) + "] m)",
                       "give a positive finite max_time and event_tolerance, min_altitude < max_altitude, "
                       "and max_steps > 0");
    }
    return *this;
  }
};

}  // namespace post
