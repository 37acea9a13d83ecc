#pragma once
/// \file
/// \brief The dictionary's `OrbitVariables` (seed Table 10: conic variables, radius, geodetic
/// latitude, velocity azimuths) from an inertial position and velocity.

#include <cmath>
#include <limits>
#include <numbers>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/orbit/conic_elements.hpp"
#include "post/planet/ellipsoid.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

namespace detail {

/// `angle` (rad) in [0, 2 pi).
template <Scalar T>
T turn_angle(const T& angle) {
  using std::floor;
  const T turn = T(2.0 * std::numbers::pi);
  return angle - turn * floor(angle / turn);
}

/// The azimuth (rad, [0, 2 pi), clockwise from north) of `velocity`'s horizontal part at `r`.
template <Scalar T>
T azimuth(const Vector3<Eci, T>& r, const Vector3<Eci, T>& velocity) {
  using std::atan2;
  const Vector3<Geographic, T> ned = geographic_from_eci(r) * velocity;
  return turn_angle(atan2(ned.y(), ned.x()));
}

}  // namespace detail

/// \brief Sets the `OrbitVariables` of `f` to NaN: not computed.
template <Scalar T>
void clear_orbit_variables(FlightVariables<T>& f) {
  for (const FlightVariableInfo<T>& info : kFlightVariableInfo<T>)
    if (info.orbit) f.*info.field = T(std::numeric_limits<double>::quiet_NaN());
}

/// \brief Fills the `OrbitVariables` of `f` but the two of the epoch (`greenwich_hour_angle`,
/// `right_ascension_of_node`: FlightEnvironment) at the inertial position `r` (m) and velocity `v`
/// (m/s), with `v_relative` the Earth-relative velocity (ECI components), about a body of
/// gravitational parameter `mu` (m^3/s^2) whose surface is `ellipsoid`. The apsis altitudes are
/// above the surface at the apse's geocentric latitude, sin(phi_p) = sin(i) sin(omega) and
/// phi_a = -phi_p. A rectilinear path (r parallel to v) has no plane: what depends on it is NaN.
template <Scalar T>
void orbit_variables(const Vector3<Eci, T>& r, const Vector3<Eci, T>& v, const Vector3<Eci, T>& v_relative, const T& mu,
                     const Ellipsoid<T>& ellipsoid, FlightVariables<T>& f) {
  using std::asin;
  using std::sin;
  using std::sqrt;
  const T radius = r.norm();
  f.radius = radius;
  f.geodetic_latitude = ellipsoid.geodetic(r).latitude;
  f.inertial_azimuth = detail::azimuth(r, v);
  f.relative_azimuth = detail::azimuth(r, v_relative);
  f.orbital_energy = v.squared_norm() / T(2) - mu / radius;
  f.semi_major_axis = -mu / (T(2) * f.orbital_energy);
  f.circular_speed = sqrt(mu / radius);
  const Vector3<Eci, T> h = cross(r, v);
  f.angular_momentum = h.norm();
  if (!(f.angular_momentum > T(1e-14) * radius * v.norm())) {
    // No plane: keep what the energy and the radius give, the rest is undefined.
    const FlightVariables<T> known = f;
    clear_orbit_variables(f);
    for (const auto field : {&FlightVariables<T>::radius, &FlightVariables<T>::geodetic_latitude,
                             &FlightVariables<T>::inertial_azimuth, &FlightVariables<T>::relative_azimuth,
                             &FlightVariables<T>::orbital_energy, &FlightVariables<T>::semi_major_axis,
                             &FlightVariables<T>::circular_speed, &FlightVariables<T>::angular_momentum})
      f.*field = known.*field;
    return;
  }
  const ConicElements<T> el = conic_elements(ConicState<Eci, T>{r, v}, mu);
  f.eccentricity = el.eccentricity;
  f.inclination = el.inclination;
  f.longitude_of_node = el.ascending_node;
  f.argument_of_periapsis = el.argument_of_periapsis;
  f.true_anomaly = el.true_anomaly;
  f.argument_of_latitude =
      std::fmod(el.argument_of_periapsis + el.true_anomaly + T(2.0 * std::numbers::pi), T(2.0 * std::numbers::pi));
  f.eccentric_anomaly = el.eccentric_anomaly();
  f.mean_anomaly = el.mean_anomaly();
  f.semi_latus_rectum = el.semi_latus_rectum;
  f.apoapsis_radius = el.apoapsis_radius();
  f.periapsis_radius = el.periapsis_radius();
  f.periapsis_latitude = asin(sin(el.inclination) * sin(el.argument_of_periapsis));
  f.periapsis_altitude = f.periapsis_radius - ellipsoid.surface_radius(f.periapsis_latitude);
  f.apoapsis_altitude = f.apoapsis_radius - ellipsoid.surface_radius(-f.periapsis_latitude);
  f.period = el.period(mu);
  f.time_to_periapsis = el.time_to_periapsis(mu);
  f.time_since_periapsis = el.time_since_periapsis(mu);
  f.time_to_apoapsis = el.time_to_apoapsis(mu);
  f.periapsis_speed = f.angular_momentum / f.periapsis_radius;
  f.apoapsis_speed = el.kind() == ConicKind::ellipse ? f.angular_momentum / f.apoapsis_radius
                                                     : T(std::numeric_limits<double>::quiet_NaN());
  // The circular velocity at r in the orbit's plane: sqrt(mu / r) (h x r) / |h x r|.
  const Vector3<Eci, T> along = cross(h, r);
  f.speed_to_circularize = (along * (f.circular_speed / along.norm()) - v).norm();
}

}  // namespace post
