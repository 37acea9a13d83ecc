#pragma once
/// \file
/// \brief What a vehicle flies in: the planet, its atmosphere, gravity and winds, and where the
/// run starts; and the dictionary's variables that follow from the state, the time and the phase
/// data before the attitude is known (the first half of every evaluation).

#include <cmath>
#include <concepts>
#include <limits>
#include <sstream>
#include <utility>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/dynamics/body_pointing.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/dynamics/orbit_variables.hpp"
#include "post/dynamics/range_reference.hpp"
#include "post/dynamics/tracking_station.hpp"
#include "post/planet/concepts.hpp"
#include "post/planet/ellipsoid.hpp"
#include "post/planet/geopotential.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/planet_frames.hpp"
#include "post/planet/sidereal_time.hpp"
#include "post/planet/sun.hpp"
#include "post/planet/wind.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/velocity_losses.hpp"

namespace post {

/// \brief The planet (`Planet`), its atmosphere `A`, gravity model `G` and wind model `W`, and
/// the launch site, with the frames that follow from them (the launch frame and the range's
/// great circle), composed at compile time.
template <Scalar T, Atmosphere A, class G, WindModel W>
requires GravityModel<G, T>
class FlightEnvironment {
 public:
  FlightEnvironment(Planet<T> planet, A atmosphere, LaunchSite<T> site, G gravity, W wind)
      : planet_(validated(std::move(planet))),
        gravity_(std::move(gravity)),
        wind_(std::move(wind)),
        ellipsoid_(planet_.ellipsoid()),
        atmosphere_(std::move(atmosphere)),
        site_(site.validate()),
        C_launch_eci_(launch_from_eci(ellipsoid_.geodetic_latitude_on_surface(site.geocentric_latitude), site.longitude,
                                      site.azimuth)),
        range_(RangeReference<T>::through(site.geocentric_latitude, site.longitude, site.relative_heading)) {
    const T surface = ellipsoid_.surface_radius(site_.geocentric_latitude);
    if (!(surface + site_.altitude > T(0))) {
      std::ostringstream problem;
      problem << "the launch site's altitude of " << site_.altitude << " m is deeper than the planet's centre ("
              << surface << " m below the surface there)";
      throw InputError(problem.str(), "give the site's altitude above the surface, in m");
    }
  }

  const Planet<T>& planet() const { return planet_; }
  const A& atmosphere() const { return atmosphere_; }
  const G& gravity() const { return gravity_; }
  const W& wind() const { return wind_; }
  const LaunchSite<T>& site() const { return site_; }
  /// \brief `C_launch_eci` of the inertial launch frame at the site.
  const Rotation<Launch, Eci, T>& launch_frame() const { return C_launch_eci_; }

  /// \brief The same environment with the run starting from `site`.
  FlightEnvironment with_site(const LaunchSite<T>& site) const {
    return FlightEnvironment(planet_, atmosphere_, site, gravity_, wind_);
  }

  /// \brief The position (m) and velocity (m/s) in ECI at the start (`LaunchSite::time`): the
  /// site's inertial state or conic elements when it gives them; else at the planet-fixed site,
  /// turned by Omega_p t from ECI, with the velocity `V (cos(gamma) cos(psi), cos(gamma)
  /// sin(psi), -sin(gamma))` in the geocentric north-east-down axes, plus the planet's turning
  /// (a planet-relative start) and the wind (an atmosphere-relative one).
  std::pair<Vector3<Eci, T>, Vector3<Eci, T>> initial_position_velocity() const {
    using std::cos;
    using std::sin;
    if (site_.inertial_state) return {site_.inertial_state->position, site_.inertial_state->velocity};
    if (site_.elements) {
      const ConicState<Eci, T> start = conic_state<Eci>(*site_.elements, planet_.gravitational_parameter);
      return {start.position, start.velocity};
    }
    const T radius = ellipsoid_.surface_radius(site_.geocentric_latitude) + site_.altitude;
    const T c = cos(site_.geocentric_latitude);
    const Vector3<Ecr, T> r_ecr(radius * c * cos(site_.longitude), radius * c * sin(site_.longitude),
                                radius * sin(site_.geocentric_latitude));
    const Vector3<Eci, T> r = ecr_from_eci(planet_, site_.time).inverse() * r_ecr;
    const T v = site_.relative_speed, gamma = site_.relative_flight_path_angle, psi = site_.relative_heading;
    const Vector3<Geographic, T> v_ned(v * cos(gamma) * cos(psi), v * cos(gamma) * sin(psi), -v * sin(gamma));
    const Vector3<Eci, T> given = geographic_from_eci(r).inverse() * v_ned;
    if (site_.velocity == StartVelocity::inertial) return {r, given};
    const Vector3<Eci, T> turning = cross(planet_angular_velocity(planet_), r);
    if (site_.velocity == StartVelocity::planet_relative) return {r, turning + given};
    return {r, turning + given + geographic_from_eci(r).inverse_times(wind_(ellipsoid_.radial_altitude(r)))};
  }

  /// \brief The Greenwich hour angle at t = 0 (rad): the epoch's, less the turn since.
  T hour_angle_at_zero() const {
    const T at_start =
        site_.julian_date ? greenwich_mean_sidereal_time(*site_.julian_date) : site_.greenwich_hour_angle;
    return at_start - planet_.rotation_rate * site_.time;
  }

  /// \brief Fills into `f` the cone and clock angles of the Sun and of the tracking station in
  /// the body axes `C_body_eci` at time `t` (s) and position `r` (m, ECI) where the phase
  /// computes the orbit variables (`active`, as `variables_before_attitude` with `all`); NaN
  /// without a date or a station.
  template <class Data>
  void pointing_variables(const Data& active, const T& t, const Vector3<Eci, T>& r,
                          const Rotation<Body, Eci, T>& C_body_eci, FlightVariables<T>& f) const {
    if (!(active.reads.orbit || active.records_orbit)) return;
    const T nan = T(std::numeric_limits<double>::quiet_NaN());
    ConeClock<T> sun{nan, nan}, station{nan, nan};
    if (site_.julian_date) sun = cone_clock(Vector3<Body, T>(C_body_eci * Vector3<Eci, T>(sun_position_eci(t) - r)));
    if (site_.tracking_station) {
      const Vector3<Eci, T> at =
          ecr_from_eci(planet_, t).inverse_times(station_position(*site_.tracking_station, ellipsoid_));
      station = cone_clock(Vector3<Body, T>(C_body_eci * Vector3<Eci, T>(at - r)));
    }
    f.sun_cone_angle = sun.cone;
    f.sun_clock_angle = sun.clock;
    f.station_cone_angle = station.cone;
    f.station_clock_angle = station.clock;
  }

  /// \brief Fills into `f` the dictionary's variables that do not depend on the attitude, at
  /// time `t` (s) and state `x` under the phase data `active`, and returns the velocity relative
  /// to the air (ECI): all of them when `all` (the orbit variables where `active.records_orbit`,
  /// else NaN), else those the equations need and the groups the phase's models read
  /// (`active.reads`).
  template <class Data, class State>
  Vector3<Eci, T> variables_before_attitude(const Data& active, const T& t, const State& x, bool all,
                                            FlightVariables<T>& f) const {
    using std::atan2;
    using std::log;
    const Vector3<Eci, T>& r = x.position;
    const Vector3<Eci, T>& v = x.velocity;
    const auto& reads = active.reads;
    f.time = t;
    f.time_since_event = t - active.event_time;
    f.reorientation_time_left = active.reorientation_end - f.time_since_event;
    if (all || reads.time_references) {
      f.time_reference_1 = active.time_reference(0, t);
      f.time_reference_2 = active.time_reference(1, t);
      f.time_reference_3 = active.time_reference(2, t);
    }
    f.mass = x.mass;
    if (all || reads.masses) {
      f.impulsive_delta_v = active.impulsive_delta_v;
      f.payload_weight = active.payload_mass * T(kStandardGravity);
      f.weight = x.mass * T(kStandardGravity);
      f.propellant_mass = x.mass - active.stage.structure_mass;
      // The rocket equation at the rockets' vacuum exhaust speed, sum |T_vac| / sum m_dot; none
      // where a rocket's is a table.
      f.velocity_margin =
          active.tabulated_rocket_count > 0 ? T(std::numeric_limits<double>::quiet_NaN())
          : active.rocket_mass_flow > T(0) && f.propellant_mass > T(0)
              ? active.rocket_thrust_sum / active.rocket_mass_flow * log(x.mass / active.stage.structure_mass)
              : T(0);
      f.propellant_consumed = active.consumed_at_event + (active.mass_at_event - x.mass) * active.consumed_fraction;
    }
    f.altitude = ellipsoid_.radial_altitude(r);
    const AtmosphereState<T> air = atmosphere_(f.altitude);
    f.pressure = air.pressure;
    f.temperature = air.temperature;
    f.density = air.density * active.density_multiplier;
    const Vector3<Eci, T> v_relative = earth_relative_velocity(planet_, r, v);
    const Vector3<Eci, T> v_air = atmosphere_velocity(r, v_relative, f.altitude, active.wind_multiplier);
    f.relative_speed = v_relative.norm();
    f.atmosphere_speed = std::same_as<W, NoWind<T>> ? f.relative_speed : v_air.norm();
    if (all || reads.inertial_speed) f.inertial_speed = v.norm();
    f.mach = air.speed_of_sound > T(0) ? f.atmosphere_speed / air.speed_of_sound : T(0);
    f.dynamic_pressure = T(0.5) * f.density * f.atmosphere_speed * f.atmosphere_speed;
    if (all || reads.angles) {
      const Vector3<Ecr, T> r_ecr = ecr_from_eci(planet_, t) * r;
      f.geocentric_latitude = Ellipsoid<T>::geocentric_latitude(r);
      f.longitude = atan2(r_ecr.y(), r_ecr.x());
      f.downrange = range_.downrange(r_ecr, planet_.equatorial_radius);
      f.crossrange = range_.crossrange(r_ecr, planet_.equatorial_radius);
      // atan2 of the radial and horizontal components: no asin of a ratio rounded past 1.
      f.inertial_flight_path_angle = atan2(dot(r, v), cross(r, v).norm());
      f.relative_flight_path_angle = atan2(dot(r, v_relative), cross(r, v_relative).norm());
      f.altitude_rate = dot(r, v) / r.norm();
    }
    if (reads.orbit || (all && active.records_orbit)) {
      orbit_variables(planet_, ellipsoid_, t, r, v, v_relative, f);
      f.greenwich_hour_angle = detail::turn_angle(hour_angle_at_zero() + planet_.rotation_rate * t);
      f.right_ascension_of_node = detail::turn_angle(f.longitude_of_node + hour_angle_at_zero());
      tracking_variables(t, r, v_relative, f);
      f.shadow_function = site_.julian_date ? shadow_function(r, sun_position_eci(t), planet_.equatorial_radius)
                                            : T(std::numeric_limits<double>::quiet_NaN());
    } else if (all || active.guidance_mode != 0) {
      clear_orbit_variables(f);  // user guidance reads the dictionary whole: it finds them NaN
    }
    if (all || reads.heat_totals) {
      f.heat_load = x.heat_load;
      f.heating_indicator = x.heating_indicator;
      f.tps_mass = active.heats ? active.heating.tps_mass(x.heat_load) : T(0);
    }
    if (all || reads.losses) loss_variables(x, f);
    // Undeflected: a 6DOF flight control system sets them from its actuators after this.
    if (all || reads.deflections)
      f.aileron_deflection = f.elevator_deflection = f.rudder_deflection = f.flap_deflection = T(0);
    if (active.heats) {
      f.heat_rate = active.heating.heat_rate(f);
    } else if (all) {
      f.heat_rate = T(0);
    }
    return v_air;
  }

 private:
  /// The dictionary's velocity losses from a state that integrates them, else NaN.
  template <class State>
  static void loss_variables(const State& x, FlightVariables<T>& f) {
    VelocityLosses<T> l;
    if constexpr (requires {
                    { x.losses } -> std::convertible_to<const VelocityLosses<T>&>;
                  }) {
      l = x.losses;
    } else {
      const T nan = T(std::numeric_limits<double>::quiet_NaN());
      l = {nan, nan, nan, nan, nan, nan, nan, nan};
    }
    f.ideal_velocity = l.ideal_velocity;
    f.pressure_loss = l.pressure_loss;
    f.thrust_vector_loss = l.thrust_vector_loss;
    f.drag_loss = l.drag_loss;
    f.gravity_loss = l.gravity_loss;
    f.relative_thrust_vector_loss = l.relative_thrust_vector_loss;
    f.relative_drag_loss = l.relative_drag_loss;
    f.relative_gravity_loss = l.relative_gravity_loss;
  }

  /// The Sun's position (m, ECI) at time `t`: at the site's date plus `t - time`, turned from the
  /// vernal equinox to the inertial frame's x axis (the Greenwich meridian at t = 0).
  Vector3<Eci, T> sun_position_eci(const T& t) const {
    return eci_from_vernal_equinox(hour_angle_at_zero()) *
           sun_position(T(*site_.julian_date + (t - site_.time) / T(86400.0)));
  }

  /// The dictionary's tracking data from the site's station, or NaN without one.
  void tracking_variables(const T& t, const Vector3<Eci, T>& r, const Vector3<Eci, T>& v_relative,
                          FlightVariables<T>& f) const {
    TrackingData<T> seen{};
    if (site_.tracking_station) {
      const Rotation<Ecr, Eci, T> C = ecr_from_eci(planet_, t);
      seen = track(*site_.tracking_station, ellipsoid_, Vector3<Ecr, T>(C * r), Vector3<Ecr, T>(C * v_relative));
    } else {
      seen.elevation = seen.azimuth = seen.range = seen.range_rate = seen.space_loss =
          T(std::numeric_limits<double>::quiet_NaN());
    }
    f.station_elevation = seen.elevation;
    f.station_azimuth = seen.azimuth;
    f.station_range = seen.range;
    f.station_range_rate = seen.range_rate;
    f.station_space_loss = seen.space_loss;
  }

  /// The velocity relative to the air in ECI, `V_A = V_I - Omega_p x r - k V_W` (seed eq. 4 and
  /// the equation after it, the wind scaled by the phase's `k`), from the Earth-relative
  /// velocity; the wind's north-east-down axes come from the position (geocentric).
  Vector3<Eci, T> atmosphere_velocity(const Vector3<Eci, T>& r, const Vector3<Eci, T>& v_relative, const T& altitude,
                                      const T& k) const {
    if constexpr (std::same_as<W, NoWind<T>>) {
      return v_relative;
    } else {
      const Vector3<Geographic, T> w = wind_(altitude) * k;
      return v_relative - geographic_from_eci(r).inverse_times(w);
    }
  }

  static Planet<T> validated(Planet<T> planet) {
    planet.validate();
    return planet;
  }

  Planet<T> planet_;
  G gravity_;
  W wind_;
  Ellipsoid<T> ellipsoid_;
  A atmosphere_;
  LaunchSite<T> site_;
  Rotation<Launch, Eci, T> C_launch_eci_;
  RangeReference<T> range_;
};

}  // namespace post
