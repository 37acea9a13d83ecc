#pragma once
/// \file
/// \brief A ground tracking station and what it sees of the vehicle (seed Table 10, "Tracking
/// data"): elevation, azimuth, slant range and range rate, and the link's space loss.

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/planet/ellipsoid.hpp"

namespace post {

/// \brief A station fixed to the planet at geodetic latitude, longitude and height over the
/// ellipsoid, with the frequency of its radio link for the space loss.
template <Scalar T>
struct TrackingStation {
  T geodetic_latitude{};  ///< rad
  T longitude{};          ///< rad, east
  T height{};             ///< m along the surface normal, >= 0
  T frequency{};          ///< Hz; 0: no link (the space loss is NaN)

  /// \brief Throws `InputError` for a value that is not finite, a latitude beyond the poles, a
  /// station below the surface or a negative frequency.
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
    if (!(frequency >= T(0) && isfinite(frequency))) {
      std::ostringstream problem;
      problem << "the tracking station's link frequency is " << frequency << " Hz";
      throw InputError(problem.str(), "give a frequency >= 0 Hz (0: no link)");
    }
    return *this;
  }
};

/// \brief The station's planet-fixed position (m) on `ellipsoid`.
template <Scalar T>
Vector3<Ecr, T> station_position(const TrackingStation<T>& station, const Ellipsoid<T>& ellipsoid) {
  return ellipsoid.position(GeodeticPosition<T>{station.geodetic_latitude, station.longitude, station.height});
}

/// \brief What a station sees: the vehicle's elevation above the station's horizon (the plane
/// normal to the ellipsoid there), its azimuth clockwise from north, the slant range and its rate.
template <Scalar T>
struct TrackingData {
  T elevation{};   ///< rad, negative below the horizon
  T azimuth{};     ///< rad, in (-pi, pi]
  T range{};       ///< m
  T range_rate{};  ///< m/s, positive receding
  T space_loss{};  ///< dB, of the link; NaN without a frequency
};

/// \brief `TrackingData` of the vehicle at planet-fixed position `r` (m) moving at `v` (m/s,
/// seen in the rotating frame) from `station` on `ellipsoid`: with `rho = r - r_s` and the
/// station's east, north and up axes, `elevation = atan2(rho . up, |rho - (rho . up) up|)`,
/// `azimuth = atan2(rho . east, rho . north)`, `range = |rho|`, `range rate = rho . v / |rho|`,
/// and the free-space loss of the link at frequency f, `20 log10(4 pi |rho| f / c)` (Friis).
template <Scalar T>
TrackingData<T> track(const TrackingStation<T>& station, const Ellipsoid<T>& ellipsoid, const Vector3<Ecr, T>& r,
                      const Vector3<Ecr, T>& v) {
  using std::atan2;
  using std::cos;
  using std::log10;
  using std::sin;
  using std::sqrt;
  const T cl = cos(station.geodetic_latitude), sl = sin(station.geodetic_latitude);
  const T co = cos(station.longitude), so = sin(station.longitude);
  const Vector3<Ecr, T> up(cl * co, cl * so, sl), east(-so, co, T(0)), north(-sl * co, -sl * so, cl);
  const Vector3<Ecr, T> rho = r - station_position(station, ellipsoid);
  const T range = rho.norm(), rise = dot(rho, up), ahead = dot(rho, north), across = dot(rho, east);
  constexpr double kSpeedOfLight = 299792458.0;  // m/s, exact (SI)
  const T loss = station.frequency > T(0)
                     ? T(20) * log10(T(4.0 * std::numbers::pi) * range * station.frequency / T(kSpeedOfLight))
                     : T(std::numeric_limits<double>::quiet_NaN());
  return {atan2(rise, sqrt(ahead * ahead + across * across)), atan2(across, ahead), range, dot(rho, v) / range, loss};
}

}  // namespace post
