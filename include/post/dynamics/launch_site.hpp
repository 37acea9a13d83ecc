#pragma once
/// \file
/// \brief Where a run starts.

#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/dynamics/tracking_station.hpp"
#include "post/fwd.hpp"
#include "post/orbit/conic_elements.hpp"
#include "post/orbit/conic_state.hpp"
#include "post/planet/ellipsoid.hpp"

namespace post {

/// \brief What the start's speed, flight-path angle and heading are measured against (seed
/// Table 8).
enum class StartVelocity {
  planet_relative,      ///< the rotating planet
  atmosphere_relative,  ///< the air: the wind at the start is added
  inertial,             ///< the inertial frame
};

/// \brief Where and when the vehicle starts (seed Table 8): on the pad, turning with the planet;
/// with a speed, in flight (an entry, a cruise point); or from an inertial state or conic
/// elements (an orbit). The latitude, longitude and azimuth also place the inertial launch frame
/// (at the site at t = 0, as the inertial frame's x axis is the Greenwich meridian at t = 0) and
/// the range's great circle (through the site along `relative_heading`), whichever way the state
/// is given.
template <Scalar T>
struct LaunchSite {
  T geocentric_latitude{};  ///< rad
  T longitude{};            ///< rad, east, of the planet-fixed site
  T altitude{};             ///< m above the oblate surface, radial
  T azimuth{};              ///< rad, clockwise from north: the downrange axis of the launch frame
  T relative_speed{};       ///< m/s, the speed against `velocity` (the rotating planet by default)
  /// rad, the velocity's elevation above the local horizontal (negative descending)
  T relative_flight_path_angle{};
  T relative_heading{};  ///< rad, clockwise from north, of the velocity's horizontal part
  StartVelocity velocity = StartVelocity::planet_relative;
  T time{};  ///< s, the trajectory's time at the start (the planet has turned Omega_p t since t = 0)
  /// rad, the Greenwich hour angle at the start: the epoch, which places the vernal equinox
  T greenwich_hour_angle{};
  /// Or the UT1 Julian date at `time`, which sets the hour angle (the Greenwich mean sidereal
  /// time of the date) and places the Sun (`shadow_function`); none: no Sun.
  std::optional<T> julian_date;
  /// The position and velocity in ECI at `time`, instead of the site's fields (an orbital start).
  std::optional<ConicState<Eci, T>> inertial_state;
  /// Or the conic elements of the start about the planet's centre (ECI at `time`).
  std::optional<ConicElements<T>> elements;
  /// The ground station whose view of the vehicle the dictionary gives (`station_elevation`,
  /// `station_azimuth`, `station_range`, `station_range_rate`); none: they are NaN. Any number of
  /// others are seen through `track`.
  std::optional<TrackingStation<T>> tracking_station;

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
                                                       {"relative_heading", &relative_heading},
                                                       {"time", &time},
                                                       {"greenwich_hour_angle", &greenwich_hour_angle}};
    for (const auto& [field, value] : fields) {
      if (!isfinite(*value))
        refuse(field, *value, "give a finite value (angles in rad, altitude in m, speed in m/s, time in s)");
    }
    if (!(abs(geocentric_latitude) <= T(1.5707963267948966)))
      refuse("geocentric_latitude", geocentric_latitude, "give a latitude within [-pi/2, pi/2] rad");
    if (!(relative_speed >= T(0))) refuse("relative_speed", relative_speed, "give a speed >= 0 m/s");
    if (inertial_state && elements) {
      throw InputError("LaunchSite gives both an inertial state and conic elements",
                       "give the start's state one way: inertial_state or elements");
    }
    if (inertial_state &&
        !(inertial_state->position.components().allFinite() && inertial_state->velocity.components().allFinite())) {
      throw InputError("LaunchSite::inertial_state is not finite", "give a finite position (m) and velocity (m/s)");
    }
    if (julian_date && !(isfinite(*julian_date) && greenwich_hour_angle == T(0))) {
      std::ostringstream problem;
      problem << "LaunchSite::julian_date is " << *julian_date << " with a Greenwich hour angle of "
              << greenwich_hour_angle << " rad";
      throw InputError(problem.str(),
                       "give the epoch one way: a finite julian_date (which sets the hour angle) or the hour angle");
    }
    if (tracking_station) tracking_station->validate();
    return *this;
  }
};

/// \brief A site given by its geodetic latitude `geodetic_latitude` (rad), longitude (rad) and
/// height along the normal `height` (m) over `ellipsoid`, as POST's geocentric latitude and
/// radial altitude; its other fields are zero, to be set.
template <Scalar T>
LaunchSite<T> geodetic_site(const Ellipsoid<T>& ellipsoid, const T& geodetic_latitude, const T& longitude,
                            const T& height) {
  const Vector3<Ecr, T> r = ellipsoid.position(GeodeticPosition<T>{geodetic_latitude, longitude, height});
  LaunchSite<T> site;
  site.geocentric_latitude = Ellipsoid<T>::geocentric_latitude(r);
  site.longitude = longitude;
  site.altitude = ellipsoid.radial_altitude(r);
  return site;
}

}  // namespace post
