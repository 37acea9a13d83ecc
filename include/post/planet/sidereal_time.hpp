#pragma once
/// \file
/// \brief The Greenwich mean sidereal time of a date: the Earth's hour angle of the vernal
/// equinox, which places a run's inertial frame among the stars (seed Table 10).

#include <cmath>
#include <numbers>

#include "post/core/scalar.hpp"

namespace post {

/// The Julian date of the epoch J2000.0, 2000 January 1, 12:00.
inline constexpr double kJulianDateJ2000 = 2451545.0;

/// \brief The Greenwich mean sidereal time (rad, in [0, 2 pi)) at UT1 Julian date `julian_date`:
/// IAU 1982, `GMST = 67310.54841 s + (876600 h + 8640184.812866 s) T + 0.093104 s T^2
/// - 6.2e-6 s T^3` with T the Julian centuries of UT1 from J2000.0 (Vallado, Fundamentals of
/// Astrodynamics and Applications, eq. 3-45).
template <Scalar T>
T greenwich_mean_sidereal_time(const T& julian_date) {
  using std::floor;
  const T c = (julian_date - T(kJulianDateJ2000)) / T(36525.0);
  const T seconds =
      T(67310.54841) + (T(876600.0 * 3600.0) + T(8640184.812866)) * c + T(0.093104) * c * c - T(6.2e-6) * c * c * c;
  const T day = T(86400.0);
  return (seconds - day * floor(seconds / day)) * T(2.0 * std::numbers::pi) / day;
}

}  // namespace post
