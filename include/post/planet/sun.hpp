#pragma once
/// \file
/// \brief The Sun: its position at a date, and the shadow a planet casts on a vehicle (seed
/// Table 10, "Sun-shadow calculations").

#include <algorithm>
#include <cmath>
#include <numbers>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/planet/sidereal_time.hpp"

namespace post {

inline constexpr double kAstronomicalUnit = 149597870700.0;  ///< m (IAU 2012, resolution B2)
inline constexpr double kSunRadius = 6.96e8;                 ///< m (Montenbruck and Gill, Satellite Orbits, 3.4)

/// \brief The Sun's position (m) from the Earth's centre in the mean equator and equinox of date
/// at UT1 Julian date `julian_date`, by the Astronomical Almanac's low-precision formulas
/// (Vallado, Algorithm 29: 0.01 deg from 1950 to 2050): with T the Julian centuries from J2000.0,
/// mean longitude `280.460 + 36000.771 T` deg, mean anomaly `M = 357.5291092 + 35999.05034 T`
/// deg, ecliptic longitude `lambda = mean longitude + 1.914666471 sin M + 0.019994643 sin 2M`,
/// obliquity `eps = 23.439291 - 0.0130042 T` deg and distance `1.000140612 - 0.016708617 cos M -
/// 0.000139589 cos 2M` AU; `r = d (cos lambda, cos eps sin lambda, sin eps sin lambda)`.
template <Scalar T>
Vector3<VernalEquinox, T> sun_position(const T& julian_date) {
  using std::cos;
  using std::sin;
  const T degree = T(std::numbers::pi / 180.0);
  const T c = (julian_date - T(kJulianDateJ2000)) / T(36525.0);
  const T mean_anomaly = (T(357.5291092) + T(35999.05034) * c) * degree;
  const T longitude = (T(280.460) + T(36000.771) * c) * degree + T(1.914666471) * degree * sin(mean_anomaly) +
                      T(0.019994643) * degree * sin(T(2) * mean_anomaly);
  const T obliquity = (T(23.439291) - T(0.0130042) * c) * degree;
  const T distance = (T(1.000140612) - T(0.016708617) * cos(mean_anomaly) - T(0.000139589) * cos(T(2) * mean_anomaly)) *
                     T(kAstronomicalUnit);
  return Vector3<VernalEquinox, T>(distance * cos(longitude), distance * cos(obliquity) * sin(longitude),
                                   distance * sin(obliquity) * sin(longitude));
}

/// \brief The fraction of the Sun's disk a vehicle at `r` sees past a spherical planet of radius
/// `planet_radius` centred at the origin, with the Sun at `sun` (same frame, m): 1 in sunlight,
/// 0 in the umbra, the uncovered fraction of the disk in the penumbra (Montenbruck and Gill,
/// Satellite Orbits, eqs. 3.85-3.87: apparent radii `a = asin(R_sun / |s - r|)` and
/// `b = asin(R / |r|)`, separation `c` of the directions to the Sun and to the planet's centre,
/// overlap `A = a^2 acos(x / a) + b^2 acos((c - x) / b) - c y`, `x = (c^2 + a^2 - b^2) / (2c)`,
/// `y = sqrt(a^2 - x^2)`; the function is `1 - A / (pi a^2)`). Continuous, so an eclipse's entry
/// and exit are events.
template <Frame F, Scalar T>
T shadow_function(const Vector3<F, T>& r, const Vector3<F, T>& sun, const T& planet_radius) {
  using std::acos;
  using std::asin;
  using std::sqrt;
  const Vector3<F, T> to_sun = sun - r;
  const T a = asin(T(kSunRadius) / to_sun.norm()), b = asin(planet_radius / r.norm());
  const T c = acos(std::clamp(T(-dot(r, to_sun) / (r.norm() * to_sun.norm())), T(-1), T(1)));
  if (!(c < a + b)) return T(1);
  if (c <= b - a) return T(0);
  if (c <= a - b) return T(1) - (b * b) / (a * a);  // the planet's disk inside the Sun's
  const T x = (c * c + a * a - b * b) / (T(2) * c);
  const T y = sqrt(std::max(T(0), a * a - x * x));
  const T overlap =
      a * a * acos(std::clamp(T(x / a), T(-1), T(1))) + b * b * acos(std::clamp(T((c - x) / b), T(-1), T(1))) - c * y;
  return T(1) - overlap / (T(std::numbers::pi) * a * a);
}

}  // namespace post
