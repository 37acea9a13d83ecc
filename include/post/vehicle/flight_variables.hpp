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
/// attitude error. 3DOF fills the relative Euler angles and the quaternion from its attitude and, where its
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
                           (T, quaternion_0),                       // -, q_body_eci (seed eq. 19), scalar part
                           (T, quaternion_1),                       // -
                           (T, quaternion_2),                       // -
                           (T, quaternion_3),                       // -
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
/// does not claim one), a one-line description, output dimension, field, and whether it is known
/// before the attitude is (steering laws may depend only on such variables), and whether it is
/// one of the `OrbitVariables` or of the `VelocityLossVariables`.
template <Scalar T>
struct FlightVariableInfo {
  std::string_view name;
  std::string_view alias;
  std::string_view description;  ///< one line, for listings (post variables, docs/variables.md)
  Dimension dimension;
  FlightVariable<T> field;
  bool before_attitude = true;
  bool orbit = false;
  bool loss = false;
};

/// \brief The dictionary, in the order of the fields.
template <Scalar T = double>
inline constexpr std::array<FlightVariableInfo<T>, 144> kFlightVariableInfo{{
    {"time", "TIME", "trajectory time", Dimension::time, &FlightVariables<T>::time},
    {"time_since_event", "TDURP", "time since the event that started the phase", Dimension::time,
     &FlightVariables<T>::time_since_event},
    {"reorientation_time_left", "", "time left in a reorientation at a given rate", Dimension::time,
     &FlightVariables<T>::reorientation_time_left},
    {"time_reference_1", "TIMRF1", "reference-time channel 1, reset at events", Dimension::time,
     &FlightVariables<T>::time_reference_1},
    {"time_reference_2", "TIMRF2", "reference-time channel 2", Dimension::time, &FlightVariables<T>::time_reference_2},
    {"time_reference_3", "TIMRF3", "reference-time channel 3", Dimension::time, &FlightVariables<T>::time_reference_3},
    {"mass", "", "vehicle mass", Dimension::mass, &FlightVariables<T>::mass},
    {"weight", "WEIGHT", "vehicle weight, the mass times standard gravity", Dimension::weight,
     &FlightVariables<T>::weight},
    {"propellant_mass", "WPROP", "propellant remaining in the stage", Dimension::mass,
     &FlightVariables<T>::propellant_mass},
    {"propellant_consumed", "", "propellant burned by the counted engines", Dimension::mass,
     &FlightVariables<T>::propellant_consumed},
    {"altitude", "ALTITO", "altitude above the oblate planet's surface", Dimension::length,
     &FlightVariables<T>::altitude},
    {"geocentric_latitude", "GCLAT", "geocentric latitude", Dimension::angle, &FlightVariables<T>::geocentric_latitude},
    {"longitude", "LONG", "planet-fixed longitude, east", Dimension::angle, &FlightVariables<T>::longitude},
    {"downrange", "", "range along the reference great circle", Dimension::length, &FlightVariables<T>::downrange},
    {"crossrange", "GCRRNG", "range off the reference great circle, right of the initial heading", Dimension::length,
     &FlightVariables<T>::crossrange},
    {"inertial_speed", "VELI", "inertial speed", Dimension::speed, &FlightVariables<T>::inertial_speed},
    {"relative_speed", "VELR", "speed relative to the turning planet", Dimension::speed,
     &FlightVariables<T>::relative_speed},
    {"atmosphere_speed", "", "speed relative to the air (winds included)", Dimension::speed,
     &FlightVariables<T>::atmosphere_speed},
    {"inertial_flight_path_angle", "GAMMAI", "inertial flight-path angle above the local horizontal", Dimension::angle,
     &FlightVariables<T>::inertial_flight_path_angle},
    {"relative_flight_path_angle", "GAMMAR", "planet-relative flight-path angle", Dimension::angle,
     &FlightVariables<T>::relative_flight_path_angle},
    {"altitude_rate", "", "radial rate of the altitude", Dimension::speed, &FlightVariables<T>::altitude_rate},
    {"mach", "MACH", "Mach number", Dimension::dimensionless, &FlightVariables<T>::mach},
    {"dynamic_pressure", "DYNP", "dynamic pressure", Dimension::pressure, &FlightVariables<T>::dynamic_pressure},
    {"pressure", "", "atmospheric pressure", Dimension::pressure, &FlightVariables<T>::pressure},
    {"temperature", "", "atmospheric temperature", Dimension::temperature, &FlightVariables<T>::temperature},
    {"density", "", "atmospheric density", Dimension::density, &FlightVariables<T>::density},
    {"heat_rate", "HEATRT", "heat rate of the phase's aeroheating model", Dimension::heat_rate,
     &FlightVariables<T>::heat_rate},
    {"heat_load", "", "integrated heat load", Dimension::heat_load, &FlightVariables<T>::heat_load},
    {"heating_indicator", "", "heating indicator, the integral of q times the air speed", Dimension::heat_load,
     &FlightVariables<T>::heating_indicator},
    {"tps_mass", "", "mass of the thermal-protection panels", Dimension::mass, &FlightVariables<T>::tps_mass},
    {"impulsive_delta_v", "", "sum of the impulsive speed changes so far", Dimension::speed,
     &FlightVariables<T>::impulsive_delta_v},
    {"payload_weight", "WPLD", "payload weight", Dimension::weight, &FlightVariables<T>::payload_weight},
    {"velocity_margin", "", "ideal speed change of the propellant left", Dimension::speed,
     &FlightVariables<T>::velocity_margin},
    {"angle_of_attack", "ALPHA", "angle of attack", Dimension::angle, &FlightVariables<T>::angle_of_attack, false},
    {"sideslip_angle", "BETA", "sideslip angle", Dimension::angle, &FlightVariables<T>::sideslip_angle, false},
    {"bank_angle", "BNKANG", "bank angle about the air-relative velocity", Dimension::angle,
     &FlightVariables<T>::bank_angle, false},
    {"thrust", "", "thrust magnitude", Dimension::weight, &FlightVariables<T>::thrust, false},
    {"mass_flow", "", "propellant mass flow, positive when burning", Dimension::mass_flow_rate,
     &FlightVariables<T>::mass_flow, false},
    {"throttle", "", "throttle setting", Dimension::dimensionless, &FlightVariables<T>::throttle, false},
    {"sensed_acceleration", "", "magnitude of the sensed (thrust and aerodynamic) acceleration",
     Dimension::acceleration, &FlightVariables<T>::sensed_acceleration, false},
    {"sensed_acceleration_x", "", "sensed acceleration along the body x axis", Dimension::acceleration,
     &FlightVariables<T>::sensed_acceleration_x, false},
    {"sensed_acceleration_y", "", "sensed acceleration along the body y axis", Dimension::acceleration,
     &FlightVariables<T>::sensed_acceleration_y, false},
    {"sensed_acceleration_z", "", "sensed acceleration along the body z axis", Dimension::acceleration,
     &FlightVariables<T>::sensed_acceleration_z, false},
    {"sensed_acceleration_rate", "", "rate of the sensed acceleration at the angles held", Dimension::jerk,
     &FlightVariables<T>::sensed_acceleration_rate, false},
    {"relative_speed_rate", "VELAD", "rate of the planet-relative speed", Dimension::acceleration,
     &FlightVariables<T>::relative_speed_rate, false},
    {"relative_flight_path_angle_rate", "GAMAD", "rate of the relative flight-path angle", Dimension::angular_rate,
     &FlightVariables<T>::relative_flight_path_angle_rate, false},
    {"heat_rate_rate", "", "rate of the heat rate", Dimension::heat_rate_rate, &FlightVariables<T>::heat_rate_rate,
     false},
    {"pitch", "", "inertial Euler pitch", Dimension::angle, &FlightVariables<T>::pitch, false},
    {"yaw", "", "inertial Euler yaw", Dimension::angle, &FlightVariables<T>::yaw, false},
    {"roll", "", "inertial Euler roll", Dimension::angle, &FlightVariables<T>::roll, false},
    {"radius", "GCRAD", "distance from the planet's centre", Dimension::length, &FlightVariables<T>::radius, true,
     true},
    {"geodetic_latitude", "GDLAT", "geodetic latitude", Dimension::angle, &FlightVariables<T>::geodetic_latitude, true,
     true},
    {"inertial_azimuth", "AZVELI", "azimuth of the inertial velocity, clockwise from north", Dimension::angle,
     &FlightVariables<T>::inertial_azimuth, true, true},
    {"relative_azimuth", "AZVELR", "azimuth of the planet-relative velocity", Dimension::angle,
     &FlightVariables<T>::relative_azimuth, true, true},
    {"semi_major_axis", "SEMJAX", "semi-major axis of the osculating conic", Dimension::length,
     &FlightVariables<T>::semi_major_axis, true, true},
    {"eccentricity", "ECCEN", "eccentricity of the osculating conic", Dimension::dimensionless,
     &FlightVariables<T>::eccentricity, true, true},
    {"inclination", "INC", "inclination of the orbit plane", Dimension::angle, &FlightVariables<T>::inclination, true,
     true},
    {"longitude_of_node", "LAN", "longitude of the ascending node from the inertial x axis", Dimension::angle,
     &FlightVariables<T>::longitude_of_node, true, true},
    {"argument_of_periapsis", "ARGP", "argument of periapsis", Dimension::angle,
     &FlightVariables<T>::argument_of_periapsis, true, true},
    {"true_anomaly", "TRUAN", "true anomaly", Dimension::angle, &FlightVariables<T>::true_anomaly, true, true},
    {"argument_of_latitude", "", "argument of latitude, from the node to the vehicle", Dimension::angle,
     &FlightVariables<T>::argument_of_latitude, true, true},
    {"eccentric_anomaly", "", "eccentric anomaly (hyperbolic or parabolic on open conics)", Dimension::angle,
     &FlightVariables<T>::eccentric_anomaly, true, true},
    {"mean_anomaly", "", "mean anomaly", Dimension::angle, &FlightVariables<T>::mean_anomaly, true, true},
    {"semi_latus_rectum", "", "semi-latus rectum", Dimension::length, &FlightVariables<T>::semi_latus_rectum, true,
     true},
    {"apoapsis_radius", "", "apoapsis radius", Dimension::length, &FlightVariables<T>::apoapsis_radius, true, true},
    {"periapsis_radius", "", "periapsis radius", Dimension::length, &FlightVariables<T>::periapsis_radius, true, true},
    {"apoapsis_altitude", "HAPO", "apoapsis altitude above the surface under it", Dimension::length,
     &FlightVariables<T>::apoapsis_altitude, true, true},
    {"periapsis_altitude", "HPER", "periapsis altitude above the surface under it", Dimension::length,
     &FlightVariables<T>::periapsis_altitude, true, true},
    {"periapsis_latitude", "", "geocentric latitude of the periapsis", Dimension::angle,
     &FlightVariables<T>::periapsis_latitude, true, true},
    {"periapsis_longitude", "", "planet-fixed longitude under the next periapsis passage", Dimension::angle,
     &FlightVariables<T>::periapsis_longitude, true, true},
    {"orbital_energy", "", "specific orbital energy", Dimension::specific_energy, &FlightVariables<T>::orbital_energy,
     true, true},
    {"angular_momentum", "", "specific angular momentum", Dimension::specific_angular_momentum,
     &FlightVariables<T>::angular_momentum, true, true},
    {"period", "", "orbital period", Dimension::time, &FlightVariables<T>::period, true, true},
    {"time_to_periapsis", "", "time to the next periapsis", Dimension::time, &FlightVariables<T>::time_to_periapsis,
     true, true},
    {"time_since_periapsis", "", "time since the last periapsis", Dimension::time,
     &FlightVariables<T>::time_since_periapsis, true, true},
    {"time_to_apoapsis", "", "time to the next apoapsis", Dimension::time, &FlightVariables<T>::time_to_apoapsis, true,
     true},
    {"circular_speed", "", "circular speed at the current radius", Dimension::speed,
     &FlightVariables<T>::circular_speed, true, true},
    {"periapsis_speed", "", "speed at periapsis", Dimension::speed, &FlightVariables<T>::periapsis_speed, true, true},
    {"apoapsis_speed", "", "speed at apoapsis", Dimension::speed, &FlightVariables<T>::apoapsis_speed, true, true},
    {"speed_to_circularize", "", "speed change that circularizes the orbit here", Dimension::speed,
     &FlightVariables<T>::speed_to_circularize, true, true},
    {"time_to_impact", "", "time to the vacuum impact on the surface", Dimension::time,
     &FlightVariables<T>::time_to_impact, true, true},
    {"impact_latitude", "", "geodetic latitude of the vacuum impact", Dimension::angle,
     &FlightVariables<T>::impact_latitude, true, true},
    {"impact_longitude", "", "planet-fixed longitude of the vacuum impact", Dimension::angle,
     &FlightVariables<T>::impact_longitude, true, true},
    {"impact_speed", "", "inertial speed at the vacuum impact", Dimension::speed, &FlightVariables<T>::impact_speed,
     true, true},
    {"greenwich_hour_angle", "", "Greenwich hour angle from the vernal equinox", Dimension::angle,
     &FlightVariables<T>::greenwich_hour_angle, true, true},
    {"right_ascension_of_node", "", "right ascension of the ascending node", Dimension::angle,
     &FlightVariables<T>::right_ascension_of_node, true, true},
    {"station_elevation", "", "elevation above the tracking station's horizon", Dimension::angle,
     &FlightVariables<T>::station_elevation, true, true},
    {"station_azimuth", "", "azimuth from the tracking station, clockwise from north", Dimension::angle,
     &FlightVariables<T>::station_azimuth, true, true},
    {"station_range", "", "range from the tracking station", Dimension::length, &FlightVariables<T>::station_range,
     true, true},
    {"station_range_rate", "", "range rate from the tracking station, positive receding", Dimension::speed,
     &FlightVariables<T>::station_range_rate, true, true},
    {"station_space_loss", "", "free-space loss of the station's link", Dimension::dimensionless,
     &FlightVariables<T>::station_space_loss, true, true},
    {"shadow_function", "", "fraction of the Sun's disk seen, 1 lit, 0 in the umbra", Dimension::dimensionless,
     &FlightVariables<T>::shadow_function, true, true},
    {"sun_cone_angle", "", "angle of the Sun from the body x axis", Dimension::angle,
     &FlightVariables<T>::sun_cone_angle, false, true},
    {"sun_clock_angle", "", "clock angle of the Sun about the body x axis", Dimension::angle,
     &FlightVariables<T>::sun_clock_angle, false, true},
    {"station_cone_angle", "", "angle of the tracking station from the body x axis", Dimension::angle,
     &FlightVariables<T>::station_cone_angle, false, true},
    {"station_clock_angle", "", "clock angle of the tracking station about the body x axis", Dimension::angle,
     &FlightVariables<T>::station_clock_angle, false, true},
    {"ideal_velocity", "", "ideal velocity, the integral of thrust over mass", Dimension::speed,
     &FlightVariables<T>::ideal_velocity, true, false, true},
    {"pressure_loss", "", "velocity loss to back pressure", Dimension::speed, &FlightVariables<T>::pressure_loss, true,
     false, true},
    {"thrust_vector_loss", "", "velocity loss to thrust off the inertial velocity", Dimension::speed,
     &FlightVariables<T>::thrust_vector_loss, true, false, true},
    {"drag_loss", "", "velocity loss to the aerodynamic force, inertial", Dimension::speed,
     &FlightVariables<T>::drag_loss, true, false, true},
    {"gravity_loss", "", "velocity loss to gravity, inertial", Dimension::speed, &FlightVariables<T>::gravity_loss,
     true, false, true},
    {"relative_thrust_vector_loss", "", "velocity loss to thrust off the relative velocity", Dimension::speed,
     &FlightVariables<T>::relative_thrust_vector_loss, true, false, true},
    {"relative_drag_loss", "", "velocity loss to the aerodynamic force, planet-relative", Dimension::speed,
     &FlightVariables<T>::relative_drag_loss, true, false, true},
    {"relative_gravity_loss", "", "velocity loss to gravity, planet-relative", Dimension::speed,
     &FlightVariables<T>::relative_gravity_loss, true, false, true},
    {"body_roll_rate", "", "body roll rate p relative to inertial space", Dimension::angular_rate,
     &FlightVariables<T>::body_roll_rate, false},
    {"body_pitch_rate", "", "body pitch rate q relative to inertial space", Dimension::angular_rate,
     &FlightVariables<T>::body_pitch_rate, false},
    {"body_yaw_rate", "", "body yaw rate r relative to inertial space", Dimension::angular_rate,
     &FlightVariables<T>::body_yaw_rate, false},
    {"relative_roll_rate", "", "body roll rate relative to the turning planet", Dimension::angular_rate,
     &FlightVariables<T>::relative_roll_rate, false},
    {"relative_pitch_rate", "", "body pitch rate relative to the turning planet", Dimension::angular_rate,
     &FlightVariables<T>::relative_pitch_rate, false},
    {"relative_yaw_rate", "", "body yaw rate relative to the turning planet", Dimension::angular_rate,
     &FlightVariables<T>::relative_yaw_rate, false},
    {"nondimensional_roll_rate", "", "roll rate times the span over twice the air speed", Dimension::dimensionless,
     &FlightVariables<T>::nondimensional_roll_rate, false},
    {"nondimensional_pitch_rate", "", "pitch rate times the chord over twice the air speed", Dimension::dimensionless,
     &FlightVariables<T>::nondimensional_pitch_rate, false},
    {"nondimensional_yaw_rate", "", "yaw rate times the span over twice the air speed", Dimension::dimensionless,
     &FlightVariables<T>::nondimensional_yaw_rate, false},
    {"relative_yaw", "YAWR", "relative Euler yaw from north-east-down", Dimension::angle,
     &FlightVariables<T>::relative_yaw, false},
    {"relative_pitch", "PITR", "relative Euler pitch", Dimension::angle, &FlightVariables<T>::relative_pitch, false},
    {"relative_roll", "ROLR", "relative Euler roll", Dimension::angle, &FlightVariables<T>::relative_roll, false},
    {"quaternion_0", "", "attitude quaternion from ECI to the body axes, scalar part (q0 >= 0)",
     Dimension::dimensionless, &FlightVariables<T>::quaternion_0, false},
    {"quaternion_1", "", "attitude quaternion, x_ECI part", Dimension::dimensionless, &FlightVariables<T>::quaternion_1,
     false},
    {"quaternion_2", "", "attitude quaternion, y_ECI part", Dimension::dimensionless, &FlightVariables<T>::quaternion_2,
     false},
    {"quaternion_3", "", "attitude quaternion, z_ECI part", Dimension::dimensionless, &FlightVariables<T>::quaternion_3,
     false},
    {"roll_moment_coefficient", "", "rolling-moment coefficient about the reference point", Dimension::dimensionless,
     &FlightVariables<T>::roll_moment_coefficient, false},
    {"pitch_moment_coefficient", "", "pitching-moment coefficient", Dimension::dimensionless,
     &FlightVariables<T>::pitch_moment_coefficient, false},
    {"yaw_moment_coefficient", "", "yawing-moment coefficient", Dimension::dimensionless,
     &FlightVariables<T>::yaw_moment_coefficient, false},
    {"roll_moment", "", "rolling moment about the centre of mass", Dimension::moment, &FlightVariables<T>::roll_moment,
     false},
    {"pitch_moment", "", "pitching moment about the centre of mass", Dimension::moment,
     &FlightVariables<T>::pitch_moment, false},
    {"yaw_moment", "", "yawing moment about the centre of mass", Dimension::moment, &FlightVariables<T>::yaw_moment,
     false},
    {"center_of_mass_x", "", "centre of mass x in the vehicle reference frame", Dimension::length,
     &FlightVariables<T>::center_of_mass_x, false},
    {"center_of_mass_y", "", "centre of mass y in the vehicle reference frame", Dimension::length,
     &FlightVariables<T>::center_of_mass_y, false},
    {"center_of_mass_z", "", "centre of mass z in the vehicle reference frame", Dimension::length,
     &FlightVariables<T>::center_of_mass_z, false},
    {"inertia_xx", "", "moment of inertia about the body x axis", Dimension::moment_of_inertia,
     &FlightVariables<T>::inertia_xx, false},
    {"inertia_yy", "", "moment of inertia about the body y axis", Dimension::moment_of_inertia,
     &FlightVariables<T>::inertia_yy, false},
    {"inertia_zz", "", "moment of inertia about the body z axis", Dimension::moment_of_inertia,
     &FlightVariables<T>::inertia_zz, false},
    {"inertia_xy", "", "product of inertia xy", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_xy, false},
    {"inertia_xz", "", "product of inertia xz", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_xz, false},
    {"inertia_yz", "", "product of inertia yz", Dimension::moment_of_inertia, &FlightVariables<T>::inertia_yz, false},
    {"attitude_error", "", "the autopilot's attitude error from the command", Dimension::angle,
     &FlightVariables<T>::attitude_error, false},
    {"aileron_deflection", "", "aileron deflection, positive rolling right", Dimension::angle,
     &FlightVariables<T>::aileron_deflection, false},
    {"elevator_deflection", "", "elevator deflection, positive trailing edge down", Dimension::angle,
     &FlightVariables<T>::elevator_deflection, false},
    {"rudder_deflection", "", "rudder deflection, positive trailing edge left", Dimension::angle,
     &FlightVariables<T>::rudder_deflection, false},
    {"flap_deflection", "", "flap deflection, positive trailing edge down", Dimension::angle,
     &FlightVariables<T>::flap_deflection, false},
    {"roll_command", "", "the autopilot's roll-channel command", Dimension::dimensionless,
     &FlightVariables<T>::roll_command, false},
    {"pitch_command", "", "the autopilot's pitch-channel command", Dimension::dimensionless,
     &FlightVariables<T>::pitch_command, false},
    {"yaw_command", "", "the autopilot's yaw-channel command", Dimension::dimensionless,
     &FlightVariables<T>::yaw_command, false},
    {"reaction_control_thrust", "", "total thrust of the reaction-control jets", Dimension::weight,
     &FlightVariables<T>::reaction_control_thrust, false},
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
