#pragma once
/// \file
/// \brief A ground tracking station and what it sees of the vehicle (seed Table 10, "Tracking
/// data"): elevation, azimuth, slant range and range rate.

#include <cmath>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/planet/ellipsoid.hpp"

namespace post {

/// \brief A station fixed to the planet at geodetic latitude, longitude and height over the
/// ellipsoid.
template <Scalar T>
struct TrackingStation {
  T geodetic_latitude{};  ///< rad
  T longitude{};          ///< rad, east
  T height{};             ///< m along the surface normal, >= 0

  /// \brief Throws `InputError` for a value that is not finite, a latitude beyond the poles or a
  /// station below the surface.
  const TrackingStation& validate() const {
    using std::abs;
    using std::isfinite;
    if (!(isfinite(geodetic_latitude) && isfinite(longitude) && isfinite(height) &&
          abs(geodetic_latitude) <= T(1.5707963267948966) && height >= T(0))) {
      std::ostringstream problem;
      problem << "the tracking station at geodetic latitude " << geodetic_latitude << " rad, longitude " << longitude
              << " rad and height " << height << " m is not on or above the surface";
      throw InputError(problem.str(),
                       "give a finite latitude within [-pi/2, pi/2] rad, a finite longitude and a height >= 0 m");
    }
    return *this;
  }
};

/// \brief What a station sees: the vehicle's elevation above the station's horizon (the plane
/// normal to the ellipsoid there), its azimuth clockwise from north, the slant range and its rate.
template <Scalar T>
struct TrackingData {
  T elevation{};   ///< rad, negative below the horizon
  T azimuth{};     ///< rad, in (-pi, pi]
  T range{};       ///< m
  T range_rate{};  ///< m/s, positive receding
};

/// \brief `TrackingData` of the vehicle at planet-fixed position `r` (m) moving at `v` (m/s,
/// seen in the rotating frame) from `station` on `ellipsoid`: with `rho = r - r_s` and the
/// station's east, north and up axes, `elevation = atan2(rho . up, |rho - (rho . up) up|)`,
/// `azimuth = atan2(rho . east, rho . north)`, `range = |rho|`, `range rate = rho . v / |rho|`.
template <Scalar T>
TrackingData<T> track(const TrackingStation<T>& station, const Ellipsoid<T>& ellipsoid, const Vector3<Ecr, T>& r,
                      const Vector3<Ecr, T>& v) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T cl = cos(station.geodetic_latitude), sl = sin(station.geodetic_latitude);
  const T co = cos(station.longitude), so = sin(station.longitude);
  const Vector3<Ecr, T> up(cl * co, cl * so, sl), east(-so, co, T(0)), north(-sl * co, -sl * so, cl);
  const Vector3<Ecr, T> rho =
      r - ellipsoid.position(GeodeticPosition<T>{station.geodetic_latitude, station.longitude, station.height});
  const T range = rho.norm(), rise = dot(rho, up), ahead = dot(rho, north), across = dot(rho, east);
  return {atan2(rise, sqrt(ahead * ahead + across * across)), atan2(across, ahead), range, dot(rho, v) / range};
}

}  // namespace post
