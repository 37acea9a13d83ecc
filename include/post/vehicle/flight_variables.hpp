#pragma once
/// \file
/// \brief The variable dictionary: every computed flight quantity as a named field, with POST's
/// short names as aliases and the dimension used for English or metric output.

#include <array>
#include <string>
#include <string_view>

#include <boost/hana/accessors.hpp>
#include <boost/hana/define_struct.hpp>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/core/units.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief The flight quantities known before the attitude is: from the state, the time, the
/// atmosphere and the phase data (SI, angles in rad). Steering laws may depend on these only.
template <Scalar T>
struct VariablesBeforeAttitude {
  BOOST_HANA_DEFINE_STRUCT(VariablesBeforeAttitude, (T, time),  // s
                           (T, time_since_event),               // s, since the phase's start event
                           (T, reorientation_time_left),        // s, to the turns at a rate (SteeringAtRate)
                           (T, time_reference_1),               // s, POST's TIMRF1 (phase.hpp, TimeReference)
                           (T, time_reference_2),               // s, TIMRF2
                           (T, time_reference_3),               // s, TIMRF3
                           (T, mass),                           // kg
                           (T, weight),                         // N, mass times g0
                           (T, propellant_mass),                // kg remaining in the stage
                           (T, propellant_consumed),            // kg by the counted engines (seed eq. 9)
                           (T, altitude),                       // m above the oblate surface, radial
                           (T, geocentric_latitude),            // rad
                           (T, longitude),                      // rad, planet-fixed, east
                           (T, downrange),                      // m, range_reference.hpp
                           (T, crossrange),                     // m, positive right of the initial heading
                           (T, inertial_speed),                 // m/s
                           (T, relative_speed),                 // m/s, Earth-relative
                           (T, atmosphere_speed),               // m/s, relative to the air (winds)
                           (T, inertial_flight_path_angle),     // rad, above the local horizontal
                           (T, relative_flight_path_angle),     // rad
                           (T, altitude_rate),                  // m/s, radial
                           (T, mach),                           // -
                           (T, dynamic_pressure),               // Pa
                           (T, pressure),                       // Pa
                           (T, temperature),                    // K
                           (T, density),                        // kg/m^3
                           (T, heat_rate),                      // W/m^2, of the phase's aeroheating model
                           (T, heat_load),                      // J/m^2, integral of the heat rate
                           (T, heating_indicator),              // J/m^2, integral of q V_A (seed's Q_I)
                           (T, tps_mass),                       // kg, of the thermal-protection panels
                           (T, impulsive_delta_v),              // m/s, the sum of the impulsive burns so far
                           (T, payload_weight),                 // N, W_PLD of seed eq. 5 (PhaseInput::payload_mass)
                           (T, velocity_margin));  // m/s, the rockets' ideal velocity from the propellant left
};

/// \brief The flight quantities that follow from the attitude: the aerodynamic angles, the
/// Euler angles, the forces and the rates computed from the acceleration.
template <Scalar T>
struct VariablesAfterAttitude {
  BOOST_HANA_DEFINE_STRUCT(VariablesAfterAttitude, (T, angle_of_attack),  // rad
                           (T, sideslip_angle),                           // rad
                           (T, bank_angle),                               // rad, about the air-relative velocity
                           (T, thrust),                                   // N, magnitude
                           (T, mass_flow),                                // kg/s, positive when burning
                           (T, throttle),                                 // -
                           (T, sensed_acceleration),                      // m/s^2, magnitude of (thrust + aero)/m
                           (T, sensed_acceleration_x),                    // m/s^2, along the body x axis (A_xB)
                           (T, sensed_acceleration_y),                    // m/s^2, body y (A_yB)
                           (T, sensed_acceleration_z),                    // m/s^2, body z (A_zB)
                           (T, sensed_acceleration_rate),                 // m/s^3, at the angles held; NaN where unused
                           (T, relative_speed_rate),                      // m/s^2, d|V_R|/dt
                           (T, relative_flight_path_angle_rate),          // rad/s, d gamma_R/dt
                           (T, heat_rate_rate),                           // W/(m^2 s), d(heat rate)/dt
                           (T, pitch),                                    // rad, inertial Euler pitch
                           (T, yaw),                                      // rad, inertial Euler yaw
                           (T, roll));                                    // rad, inertial Euler roll
};

/// \brief The auxiliary calculations of the position and velocity (seed Table 10): the radius
/// and geodetic latitude, the velocity's azimuths and the conic through the state about the
/// planet's centre (orbit/conic_elements.hpp, Vallado's conventions at circular and equatorial
/// orbits; the angles in the inertial frame, whose x axis is the Greenwich meridian at t = 0).
/// Computed at the samples and where a phase reads them (dynamics/orbit_variables.hpp). On an
/// open conic the apoapsis radius and altitude, the period and the time to apoapsis are infinite
/// and the apoapsis speed is NaN; on a rectilinear path (no plane) the plane's angles are NaN; a
/// conic that does not descend through the surface ahead has NaN impact variables.
template <Scalar T>
struct ConicVariables {
  BOOST_HANA_DEFINE_STRUCT(ConicVariables, (T, radius),  // m, from the planet's centre
                           (T, geodetic_latitude),       // rad, of the surface normal through the vehicle
                           (T, inertial_azimuth),        // rad, of the inertial velocity, clockwise from north
                           (T, relative_azimuth),        // rad, of the Earth-relative velocity
                           (T, semi_major_axis),         // m, negative on a hyperbola
                           (T, eccentricity),            // -
                           (T, inclination),             // rad
                           (T, longitude_of_node),       // rad, of the ascending node from the inertial x axis
                           (T, argument_of_periapsis),   // rad
                           (T, true_anomaly),            // rad
                           (T, argument_of_latitude),    // rad, from the node to the vehicle (omega + nu)
                           (T, eccentric_anomaly),       // rad (E; H on a hyperbola, D on a parabola)
                           (T, mean_anomaly),            // rad
                           (T, semi_latus_rectum),       // m
                           (T, apoapsis_radius),         // m
                           (T, periapsis_radius),        // m
                           (T, apoapsis_altitude),       // m above the oblate surface under the apoapsis
                           (T, periapsis_altitude),      // m above the oblate surface under the periapsis
                           (T, periapsis_latitude),      // rad, geocentric
                           (T, periapsis_longitude),     // rad, planet-fixed, below the next periapsis passage
                           (T, orbital_energy),          // J/kg, v^2/2 - mu/r
                           (T, angular_momentum),        // m^2/s
                           (T, period),                  // s
                           (T, time_to_periapsis),       // s
                           (T, time_since_periapsis),    // s
                           (T, time_to_apoapsis),        // s
                           (T, circular_speed),          // m/s, sqrt(mu / r)
                           (T, periapsis_speed),         // m/s
                           (T, apoapsis_speed),          // m/s
                           (T, speed_to_circularize),    // m/s, |circular velocity - velocity|
                           (T, time_to_impact),          // s, to the vacuum impact on the surface (orbit/impact.hpp)
                           (T, impact_latitude),         // rad, geodetic, of the vacuum impact
                           (T, impact_longitude),        // rad, planet-fixed, at the impact's time
                           (T, impact_speed));           // m/s, inertial, at the vacuum impact
};

/// \brief What depends on the epoch and the ground (seed Table 10): the hour angle and the
/// node's right ascension, a tracking station's view (dynamics/tracking_station.hpp; NaN without
/// a station) and the planet's shadow (planet/sun.hpp; NaN without a date).
template <Scalar T>
struct SkyVariables {
  BOOST_HANA_DEFINE_STRUCT(SkyVariables,
                           (T, greenwich_hour_angle),     // rad, from the vernal equinox (the epoch's, turning)
                           (T, right_ascension_of_node),  // rad, of the ascending node from the vernal equinox
                           (T, station_elevation),        // rad, above the tracking station's horizon
                           (T, station_azimuth),          // rad, from the station, clockwise from north
                           (T, station_range),            // m, from the station
                           (T, station_range_rate),       // m/s, from the station, positive receding
                           (T, station_space_loss),       // dB, 20 log10(4 pi range f / c) at the station's frequency
                           (T, shadow_function));         // -, the Sun's disk seen: 1 lit, 0 in the umbra
};

/// \brief Where the Sun and the tracking station lie in the body axes (seed Table 10;
/// dynamics/body_pointing.hpp): cone angles from +x_B, clock angles about it from +z_B toward
/// +y_B. They follow from the attitude; NaN without a date or a station.
template <Scalar T>
struct PointingVariables {
  BOOST_HANA_DEFINE_STRUCT(PointingVariables, (T, sun_cone_angle),  // rad, [0, pi]
                           (T, sun_clock_angle),                    // rad, [0, 2 pi)
                           (T, station_cone_angle),                 // rad, of the line of sight to the station
                           (T, station_clock_angle));               // rad
};

/// \brief The variables computed on demand (dynamics/orbit_variables.hpp): at the samples and
/// where a phase reads one.
template <Scalar T>
struct OrbitVariables : ConicVariables<T>, SkyVariables<T>, PointingVariables<T> {};

/// \brief The velocity losses of seed Table 10 (vehicle/velocity_losses.hpp), m/s: integrated
/// with the state where the model set lists `IntegratedOutputs<VelocityLosses>`, else NaN.
template <Scalar T>
struct VelocityLossVariables {
  BOOST_HANA_DEFINE_STRUCT(VelocityLossVariables, (T, ideal_velocity),  // the thrust magnitudes' integral of S/m
                           (T, pressure_loss),                          // to back pressure, both frames
                           (T, thrust_vector_loss),                     // to thrust off the inertial velocity
                           (T, drag_loss),                              // to the aerodynamic force, inertial
                           (T, gravity_loss),                           // to gravity (and ground reaction), inertial
                           (T, relative_thrust_vector_loss),            // Earth-relative
                           (T, relative_drag_loss),                     // Earth-relative
                           (T, relative_gravity_loss));                 // Earth-relative, centrifugal included
};

/// \brief The rotation of the body (6DOF, dynamics/rigid_body6.hpp): its rates, the relative
/// Euler angles, the moment coefficients and moments, the mass properties and the autopilot's
/// attitude error. 3DOF fills the relative Euler angles from its steered attitude and, where its
/// stage gives them, the mass properties and the moment coefficients; its rates, moments and
/// attitude error are NaN.
template <Scalar T>
struct RotationVariables {
  BOOST_HANA_DEFINE_STRUCT(RotationVariables, (T, body_roll_rate),  // rad/s, p: body rates relative to ECI
                           (T, body_pitch_rate),                    // rad/s, q
                           (T, body_yaw_rate),                      // rad/s, r
                           (T, relative_roll_rate),                 // rad/s, relative to the turning planet
                           (T, relative_pitch_rate),                // rad/s
                           (T, relative_yaw_rate),                  // rad/s
                           (T, nondimensional_roll_rate),           // -, p_R b / (2 V_A)
                           (T, nondimensional_pitch_rate),          // -, q_R c / (2 V_A)
                           (T, nondimensional_yaw_rate),            // -, r_R b / (2 V_A)
                           (T, relative_yaw),                       // rad, 3-2-1 from north-east-down
                           (T, relative_pitch),                     // rad
                           (T, relative_roll),                      // rad
                           (T, roll_moment_coefficient),            // -, C_l about the reference point
                           (T, pitch_moment_coefficient),           // -, C_m
                           (T, yaw_moment_coefficient),             // -, C_n
                           (T, roll_moment),                        // N m, total about the centre of mass
                           (T, pitch_moment),                       // N m
                           (T, yaw_moment),                         // N m
                           (T, center_of_mass_x),                   // m, vehicle reference frame
                           (T, center_of_mass_y),                   // m
                           (T, center_of_mass_z),                   // m
                           (T, inertia_xx),                         // kg m^2 (seed eq. 11)
                           (T, inertia_yy),                         // kg m^2
                           (T, inertia_zz),                         // kg m^2
                           (T, inertia_xy),                         // kg m^2, integral of x y dm
                           (T, inertia_xz),                         // kg m^2
                           (T, inertia_yz),                         // kg m^2
                           (T, attitude_error));                    // rad, the autopilot's from the command
};

/// \brief The flight control system's (dynamics/flight_control_system.hpp): the control surfaces'
/// deflections, which aerodynamic coefficient terms read as arguments or multipliers (zero
/// where no flight control system deflects them), the autopilot's channel commands and the
/// reaction-control jets' thrust (NaN without a flight control system).
template <Scalar T>
struct ControlVariables {
  BOOST_HANA_DEFINE_STRUCT(ControlVariables, (T, aileron_deflection),  // rad, positive rolls right
                           (T, elevator_deflection),                   // rad, positive trailing edge down
                           (T, rudder_deflection),                     // rad, positive trailing edge left
                           (T, flap_deflection),                       // rad, positive trailing edge down
                           (T, roll_command),                          // the autopilot's roll channel
                           (T, pitch_command),                         // pitch channel
                           (T, yaw_command),                           // yaw channel
                           (T, reaction_control_thrust));              // N, the jets' thrust magnitudes
};

/// \brief The dictionary: every flight quantity computed at an evaluation of the equations of
/// motion. Its parts are reflected (Boost.Hana, at most 39 fields each), so the names are checked
/// against `kFlightVariableInfo`.
template <Scalar T>
struct FlightVariables : VariablesBeforeAttitude<T>,
                         VariablesAfterAttitude<T>,
                         OrbitVariables<T>,
                         VelocityLossVariables<T>,
                         RotationVariables<T>,
                         ControlVariables<T> {};

/// \brief A dictionary variable as a handle: its field.
template <Scalar T>
using FlightVariable = T FlightVariables<T>::*;

/// \brief A dictionary entry: descriptive name, POST's short name (empty where this dictionary
/// does not claim one), output dimension, field, and whether it is known before the attitude is
/// (steering laws may depend only on such variables), and whether it is one of the
/// `OrbitVariables` or of the `VelocityLossVariables`.
template <Scalar T>
struct FlightVariableInfo {
  std::string_view name;
  std::string_view alias;
  Dimension dimension;
  FlightVariable<T> field;
  bool before_attitude = true;
  bool orbit = false;
  bool loss = false;
};

/// \brief The dictionary, in the order of the fields.
template <Scalar T = double>
inline constexpr std::array<FlightVariableInfo<T>, 140> kFlightVariableInfo{{
    {"time", "TIME", Dimension::time, &FlightVariables<T>::time},
    {"time_since_event", "TDURP", Dimension::time, &FlightVariables<T>::time_since_event},
    {"reorientation_time_left", "", Dimension::time, &FlightVariables<T>::reorientation_time_left},
    {"time_reference_1", "TIMRF1", Dimension::time, &FlightVariables<T>::time_reference_1},
    {"time_reference_2", "TIMRF2", Dimension::time, &FlightVariables<T>::time_reference_2},
    {"time_reference_3", "TIMRF3", Dimension::time, &FlightVariables<T>::time_reference_3},
    {"mass", "", Dimension::mass, &FlightVariables<T>::mass},
    {"weight", "WEIGHT", Dimension::weight, &FlightVariables<T>::weight},
    {"propellant_mass", "WPROP", Dimension::mass, &FlightVariables<T>::propellant_mass},
    {"propellant_consumed", "", Dimension::mass, &FlightVariables<T>::propellant_consumed},
    {"altitude", "ALTITO", Dimension::length, &FlightVariables<T>::altitude},
    {"geocentric_latitude", "GCLAT", Dimension::angle, &FlightVariables<T>::geocentric_latitude},
    {"longitude", "LONG", Dimension::angle, &FlightVariables<T>::longitude},
    {"downrange", "", Dimension::length, &FlightVariables<T>::downrange},
    {"crossrange", "GCRRNG", Dimension::length, &FlightVariables<T>::crossrange},
    {"inertial_speed", "VELI", Dimension::speed, &FlightVariables<T>::inertial_speed},
    {"relative_speed", "VELR", Dimension::speed, &FlightVariables<T>::relative_speed},
    {"atmosphere_speed", "", Dimension::speed, &FlightVariables<T>::atmosphere_speed},
    {"inertial_flight_path_angle", "GAMMAI", Dimension::angle, &FlightVariables<T>::inertial_flight_path_angle},
    {"relative_flight_path_angle", "GAMMAR", Dimension::angle, &FlightVariables<T>::relative_flight_path_angle},
    {"altitude_rate", "", Dimension::speed, &FlightVariables<T>::altitude_rate},
    {"mach", "MACH", Dimension::dimensionless, &FlightVariables<T>::mach},
    {"dynamic_pressure", "DYNP", Dimension::pressure, &FlightVariables<T>::dynamic_pressure},
    {"pressure", "", Dimension::pressure, &FlightVariables<T>::pressure},
    {"temperature", "", Dimension::temperature, &FlightVariables<T>::temperature},
    {"density", "", Dimension::density, &FlightVariables<T>::density},
    {"heat_rate", "", Dimension::heat_rate, &FlightVariables<T>::heat_rate},
    {"heat_load", "", Dimension::heat_load, &FlightVariables<T>::heat_load},
    {"heating_indicator", "", Dimension::heat_load, &FlightVariables<T>::heating_indicator},
    {"tps_mass", "", Dimension::mass, &FlightVariables<T>::tps_mass},
    {"impulsive_delta_v", "", Dimension::speed, &FlightVariables<T>::impulsive_delta_v},
    {"payload_weight", "WPLD", Dimension::weight, &FlightVariables<T>::payload_weight},
    {"velocity_margin", "", Dimension::speed, &FlightVariables<T>::velocity_margin},
    {"angle_of_attack", "ALPHA", Dimension::angle, &FlightVariables<T>::angle_of_attack, false},
    {"sideslip_angle", "BETA", Dimension::angle, &FlightVariables<T>::sideslip_angle, false},
    {"bank_angle", "BNKANG", Dimension::angle, &FlightVariables<T>::bank_angle, false},
    {"thrust", "", Dimension::weight, &FlightVariables<T>::thrust, false},
    {"mass_flow", "", Dimension::mass_flow_rate, &FlightVariables<T>::mass_flow, false},
    {"throttle", "", Dimension::dimensionless, &FlightVariables<T>::throttle, false},
    {"sensed_acceleration", "", Dimension::acceleration, &FlightVariables<T>::sensed_acceleration, false},
    {"sensed_acceleration_x", "", Dimension::acceleration, &FlightVariables<T>::sensed_acceleration_x, false},
    {"sensed_acceleration_y", "", Dimension::acceleration, &FlightVariables<T>::sensed_acceleration_y, false},
    {"sensed_acceleration_z", "", Dimension::acceleration, &FlightVariables<T>::sensed_acceleration_z, false},
    {"sensed_acceleration_rate", "", Dimension::jerk, &FlightVariables<T>::sensed_acceleration_rate, false},
    {"relative_speed_rate", "", Dimension::acceleration, &FlightVariables<T>::relative_speed_rate, false},
    {"relative_flight_path_angle_rate", "", Dimension::angular_rate,
     &FlightVariables<T>::relative_flight_path_angle_rate, false},
    {"heat_rate_rate", "", Dimension::heat_rate_rate, &FlightVariables<T>::heat_rate_rate, false},
    {"pitch", "", Dimension::angle, &FlightVariables<T>::pitch, false},
    {"yaw", "", Dimension::angle, &FlightVariables<T>::yaw, false},
    {"roll", "", Dimension::angle, &FlightVariables<T>::roll, false},
    {"radius", "GCRAD", Dimension::length, &FlightVariables<T>::radius, true, true},
    {"geodetic_latitude", "GDLAT", Dimension::angle, &FlightVariables<T>::geodetic_latitude, true, true},
    {"inertial_azimuth", "", Dimension::angle, &FlightVariables<T>::inertial_azimuth, true, true},
    {"relative_azimuth", "", Dimension::angle, &FlightVariables<T>::relative_azimuth, true, true},
    {"semi_major_axis", "SEMIMJ", Dimension::length, &FlightVariables<T>::semi_major_axis, true, true},
    {"eccentricity", "ECCEN", Dimension::dimensionless, &FlightVariables<T>::eccentricity, true, true},
    {"inclination", "INC", Dimension::angle, &FlightVariables<T>::inclination, true, true},
    {"longitude_of_node", "LAN", Dimension::angle, &FlightVariables<T>::longitude_of_node, true, true},
    {"argument_of_periapsis", "ARGP", Dimension::angle, &FlightVariables<T>::argument_of_periapsis, true, true},
    {"true_anomaly", "TA", Dimension::angle, &FlightVariables<T>::true_anomaly, true, true},
    {"argument_of_latitude", "", Dimension::angle, &FlightVariables<T>::argument_of_latitude, true, true},
    {"eccentric_anomaly", "", Dimension::angle, &FlightVariables<T>::eccentric_anomaly, true, true},
    {"mean_anomaly", "", Dimension::angle, &FlightVariables<T>::mean_anomaly, true, true},
    {"semi_latus_rectum", "", Dimension::length, &FlightVariables<T>::semi_latus_rectum, true, true},
    {"apoapsis_radius", "", Dimension::length, &FlightVariables<T>::apoapsis_radius, true, true},
    {"periapsis_radius", "", Dimension::length, &FlightVariables<T>::periapsis_radius, true, true},
    {"apoapsis_altitude", "HAPO", Dimension::length, &FlightVariables<T>::apoapsis_altitude, true, true},
    {"periapsis_altitude", "HPER", Dimension::length, &FlightVariables<T>::periapsis_altitude, true, true},
    {"periapsis_latitude", "", Dimension::angle, &FlightVariables<T>::periapsis_latitude, true, true},
    {"periapsis_longitude", "", Dimension::angle, &FlightVariables<T>::periapsis_longitude, true, true},
    {"orbital_energy", "", Dimension::specific_energy, &FlightVariables<T>::orbital_energy, true, true},
    {"angular_momentum", "", Dimension::specific_angular_momentum, &FlightVariables<T>::angular_momentum, true, true},
    {"period", "", Dimension::time, &FlightVariables<T>::period, true, true},
    {"time_to_periapsis", "", Dimension::time, &FlightVariables<T>::time_to_periapsis, true, true},
    {"time_since_periapsis", "", Dimension::time, &FlightVariables<T>::time_since_periapsis, true, true},
    {"time_to_apoapsis", "", Dimension::time, &FlightVariables<T>::time_to_apoapsis, true, true},
    {"circular_speed", "", Dimension::speed, &FlightVariables<T>::circular_speed, true, true},
    {"periapsis_speed", "", Dimension::speed, &FlightVariables<T>::periapsis_speed, true, true},
    {"apoapsis_speed", "", Dimension::speed, &FlightVariables<T>::apoapsis_speed, true, true},
    {"speed_to_circularize", "", Dimension::speed, &FlightVariables<T>::speed_to_circularize, true, true},
    {"time_to_impact", "", Dimension::time, &FlightVariables<T>::time_to_impact, true, true},
    {"impact_latitude", "", Dimension::angle, &FlightVariables<T>::impact_latitude, true, true},
    {"impact_longitude", "", Dimension::angle, &FlightVariables<T>::impact_longitude, true, true},
    {"impact_speed", "", Dimension::speed, &FlightVariables<T>::impact_speed, true, true},
    {"greenwich_hour_angle", "", Dimension::angle, &FlightVariables<T>::greenwich_hour_angle, true, true},
    {"right_ascension_of_node", "", Dimension::angle, &FlightVariables<T>::right_ascension_of_node, true, true},
    {"station_elevation", "", Dimension::angle, &FlightVariables<T>::station_elevation, true, true},
    {"station_azimuth", "", Dimension::angle, &FlightVariables<T>::station_azimuth, true, true},
    {"station_range", "", Dimension::length, &FlightVariables<T>::station_range, true, true},
    {"station_range_rate", "", Dimension::speed, &FlightVariables<T>::station_range_rate, true, true},
    {"station_space_loss", "", Dimension::dimensionless, &FlightVariables<T>::station_space_loss, true, true},
    {"shadow_function", "", Dimension::dimensionless, &FlightVariables<T>::shadow_function, true, true},
    {"sun_cone_angle", "", Dimension::angle, &FlightVariables<T>::sun_cone_angle, false, true},
    {"sun_clock_angle", "", Dimension::angle, &FlightVariables<T>::sun_clock_angle, false, true},
    {"station_cone_angle", "", Dimension::angle, &FlightVariables<T>::station_cone_angle, false, true},
    {"station_clock_angle", "", Dimension::angle, &FlightVariables<T>::station_clock_angle, false, true},
    {"ideal_velocity", "", Dimension::speed, &FlightVariables<T>::ideal_velocity, true, false, true},
    {"pressure_loss", "", Dimension::speed, &FlightVariables<T>::pressure_loss, true, false, true},
    {"thrust_vector_loss", "", Dimension::speed, &FlightVariables<T>::thrust_vector_loss, true, false, true},
    {"drag_loss", "", Dimension::speed, &FlightVariables<T>::drag_loss, true, false, true},
    {"gravity_loss", "", Dimension::speed, &FlightVariables<T>::gravity_loss, true, false, true},
    {"relative_thrust_vector_loss", "", Dimension::speed, &FlightVariables<T>::relative_thrust_vector_loss, true, false,
     true},
    {"relative_drag_loss", "", Dimension::speed, &FlightVariables<T>::relative_drag_loss, true, false, true},
    {"relative_gravity_loss", "", Dimension::speed, &FlightVariables<T>::relative_gravity_loss, true, false, true},
    {"body_roll_rate", "", Dimension::angular_rate, &FlightVariables<T>::body_roll_rate, false},
    {"body_pitch_rate", "", Dimension::angular_rate, &FlightVariables<T>::body_pitch_rate, false},
    {"body_yaw_rate", "", Dimension::angular_rate, &FlightVariables<T>::body_yaw_rate, false},
    {"relative_roll_rate", "", Dimension::angular_rate, &FlightVariables<T>::relative_roll_rate, false},
    {"relative_pitch_rate", "", Dimension::angular_rate, &FlightVariables<T>::relative_pitch_rate, false},
    {"relative_yaw_rate", "", Dimension::angular_rate, &FlightVariables<T>::relative_yaw_rate, false},
    {"nondimensional_roll_rate", "", Dimension::dimensionless, &FlightVariables<T>::nondimensional_roll_rate, false},
    {"nondimensional_pitch_rate", "", Dimension::dimensionless, &FlightVariables<T>::nondimensional_pitch_rate, false},
    {"nondimensional_yaw_rate", "", Dimension::dimensionless, &FlightVariables<T>::nondimensional_yaw_rate, false},
    {"relative_yaw", "YAWR", Dimension::angle, &FlightVariables<T>::relative_yaw, false},
    {"relative_pitch", "PITR", Dimension::angle, &FlightVariables<T>::relative_pitch, false},
    {"relative_roll", "ROLR", Dimension::angle, &FlightVariables<T>::relative_roll, false},
    {"roll_moment_coefficient", "", Dimension::dimensionless, &FlightVariables<T>::roll_moment_coefficient, false},
    {"pitch_moment_coefficient", "", Dimension::dimensionless, &FlightVariables<T>::pitch_moment_coefficient, false},
    {"yaw_moment_coefficient", "", Dimension::dimensionless, &FlightVariables<T>::yaw_moment_coefficient, false},
    {"roll_moment", "", Dimension::moment, &FlightVariables<T>::roll_moment, false},
    {"pitch_moment", "", Dimension::moment, &FlightVariables<T>::pitch_moment, false},
    {"yaw_moment", "", Dimension::moment, &FlightVariables<T>::yaw_moment, false},
    {"center_of_mass_x", "", Dimension::length, &FlightVariables<T>::center_of_mass_x, false},
    {"center_of_mass_y", "", Dimension::length, &FlightVariables<T>::center_of_mass_y, false},
    {"center_of_mass_z", "", Dimension::length, &FlightVariables<T>::center_of_mass_z, false},
    {"inertia_xx", "", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_xx, false},
    {"inertia_yy", "", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_yy, false},
    {"inertia_zz", "", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_zz, false},
    {"inertia_xy", "", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_xy, false},
    {"inertia_xz", "", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_xz, false},
    {"inertia_yz", "", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_yz, false},
    {"attitude_error", "", Dimension::angle, &FlightVariables<T>::attitude_error, false},
    {"aileron_deflection", "", Dimension::angle, &FlightVariables<T>::aileron_deflection, false},
    {"elevator_deflection", "", Dimension::angle, &FlightVariables<T>::elevator_deflection, false},
    {"rudder_deflection", "", Dimension::angle, &FlightVariables<T>::rudder_deflection, false},
    {"flap_deflection", "", Dimension::angle, &FlightVariables<T>::flap_deflection, false},
    {"roll_command", "", Dimension::dimensionless, &FlightVariables<T>::roll_command, false},
    {"pitch_command", "", Dimension::dimensionless, &FlightVariables<T>::pitch_command, false},
    {"yaw_command", "", Dimension::dimensionless, &FlightVariables<T>::yaw_command, false},
    {"reaction_control_thrust", "", Dimension::weight, &FlightVariables<T>::reaction_control_thrust, false},
}};

/// \brief The name of the dictionary variable `field`, for messages.
template <Scalar T>
std::string_view flight_variable_name(FlightVariable<T> field) {
  for (const auto& info : kFlightVariableInfo<T>)
    if (info.field == field) return info.name;
  return "?";
}

/// \brief The dictionary entry for `name`, a descriptive name or POST's short name, or null.
template <Scalar T = double>
const FlightVariableInfo<T>* lookup_flight_variable(std::string_view name) {
  for (const auto& info : kFlightVariableInfo<T>) {
    if (info.name == name || (!info.alias.empty() && info.alias == name)) return &info;
  }
  return nullptr;
}

/// \brief The dictionary entry for `name`, a descriptive name or POST's short name; resolved once
/// at setup. Throws `InputError` listing the names for an unknown one.
template <Scalar T = double>
const FlightVariableInfo<T>& find_flight_variable(std::string_view name) {
  if (const FlightVariableInfo<T>* info = lookup_flight_variable<T>(name)) return *info;
  std::string known;
  for (const auto& info : kFlightVariableInfo<T>)
    known += (known.empty() ? "" : ", ") + std::string(info.name);
  throw InputError("unknown variable '" + std::string(name) + "'", "use one of: " + known);
}

}  // namespace post
