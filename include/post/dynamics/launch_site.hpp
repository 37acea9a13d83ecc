#pragma once
/// \file
/// \brief Where a run starts.

#include <cmath>
#include <sstream>
#include <utility>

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

  /// \brief Throws `InputError` naming the field and its value for a value that is not finite,
  /// a latitude beyond the poles or a negative speed.
  const LaunchSite& validate() const {
    using std::abs;
    using std::isfinite;
    const auto refuse = [](const char* field, const T& value, const char* fix) {
      std::ostringstream problem;
      problem << "LaunchSite::" << field << " is " << value;
      throw InputError(problem.str(), fix);
    };
    const std::pair<const char*, const T*> fields[] = {{"geocentric_latitude", &geocentric_latitude},
                                                       {"longitude", &longitude},
                                                       {"altitude", &altitude},
                                                       {"azimuth", &azimuth},
                                                       {"relative_speed", &relative_speed},
                                                       {"relative_flight_path_angle", &relative_flight_path_angle},
                                                       {"relative_heading", &relative_heading}};
    for (const auto& [field, value] : fields) {
      if (!isfinite(*value)) refuse(field, *value, "give a finite value (angles in rad, altitude in m, speed in m/s)");
    }
    if (!(abs(geocentric_latitude) <= T(1.5707963267948966)))
      refuse("geocentric_latitude", geocentric_latitude, "give a latitude within [-pi/2, pi/2] rad");
    if (!(relative_speed >= T(0))) refuse("relative_speed", relative_speed, "give a speed >= 0 m/s");
    return *this;
  }
};

}  // namespace post
