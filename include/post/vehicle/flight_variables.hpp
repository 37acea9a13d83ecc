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

namespace post {

/// \brief The flight quantities known before the attitude is: from the state, the time, the
/// atmosphere and the phase data (SI, angles in rad). Steering laws may depend on these only.
struct VariablesBeforeAttitude {
  BOOST_HANA_DEFINE_STRUCT(VariablesBeforeAttitude, (double, time),  // s
                           (double, time_since_event),               // s, since the phase's start event
                           (double, time_reference_1),               // s, POST's TIMRF1 (phase.hpp, TimeReference)
                           (double, time_reference_2),               // s, TIMRF2
                           (double, time_reference_3),               // s, TIMRF3
                           (double, mass),                           // kg
                           (double, weight),                         // N, mass times g0
                           (double, propellant_mass),                // kg remaining in the stage
                           (double, propellant_consumed),            // kg by the counted engines (seed eq. 9)
                           (double, altitude),                       // m above the oblate surface, radial
                           (double, geocentric_latitude),            // rad
                           (double, longitude),                      // rad, planet-fixed, east
                           (double, downrange),                      // m, range_reference.hpp
                           (double, crossrange),                     // m, positive right of the initial heading
                           (double, inertial_speed),                 // m/s
                           (double, relative_speed),                 // m/s, Earth-relative
                           (double, atmosphere_speed),               // m/s, relative to the air (winds)
                           (double, inertial_flight_path_angle),     // rad, above the local horizontal
                           (double, relative_flight_path_angle),     // rad
                           (double, altitude_rate),                  // m/s, radial
                           (double, mach),                           // -
                           (double, dynamic_pressure),               // Pa
                           (double, pressure),                       // Pa
                           (double, temperature),                    // K
                           (double, density),                        // kg/m^3
                           (double, heat_rate),                      // W/m^2, of the phase's aeroheating model
                           (double, heat_load),                      // J/m^2, integral of the heat rate
                           (double, heating_indicator),              // J/m^2, integral of q V_A (seed's Q_I)
                           (double, tps_mass));                      // kg, of the thermal-protection panels
};

/// \brief The flight quantities that follow from the attitude: the aerodynamic angles, the
/// Euler angles, the forces and the rates computed from the acceleration.
struct VariablesAfterAttitude {
  BOOST_HANA_DEFINE_STRUCT(VariablesAfterAttitude, (double, angle_of_attack),  // rad
                           (double, sideslip_angle),                           // rad
                           (double, bank_angle),                               // rad, about the air-relative velocity
                           (double, thrust),                                   // N, magnitude
                           (double, mass_flow),                                // kg/s, positive when burning
                           (double, throttle),                                 // -
                           (double, sensed_acceleration),                      // m/s^2, magnitude of (thrust + aero)/m
                           (double, sensed_acceleration_x),                    // m/s^2, along the body x axis (A_xB)
                           (double, sensed_acceleration_y),                    // m/s^2, body y (A_yB)
                           (double, sensed_acceleration_z),                    // m/s^2, body z (A_zB)
                           (double, sensed_acceleration_rate),         // m/s^3, at the angles held; NaN where unused
                           (double, relative_speed_rate),              // m/s^2, d|V_R|/dt
                           (double, relative_flight_path_angle_rate),  // rad/s, d gamma_R/dt
                           (double, heat_rate_rate),                   // W/(m^2 s), d(heat rate)/dt
                           (double, pitch),                            // rad, inertial Euler pitch
                           (double, yaw),                              // rad, inertial Euler yaw
                           (double, roll));                            // rad, inertial Euler roll
};

/// \brief The dictionary: every flight quantity computed at an evaluation of the equations of
/// motion. Its two parts are reflected (Boost.Hana, at most 40 fields each), so the names are
/// checked against `kFlightVariableInfo`.
struct FlightVariables : VariablesBeforeAttitude, VariablesAfterAttitude {};

/// \brief A dictionary entry: descriptive name, POST's short name (empty where this dictionary
/// does not claim one), output dimension, field, and whether it is known before the attitude is
/// (steering laws may depend only on such variables).
struct FlightVariableInfo {
  std::string_view name;
  std::string_view alias;
  Dimension dimension;
  double FlightVariables::*field;
  bool before_attitude = true;
};

/// \brief The dictionary, in the order of the fields.
inline constexpr std::array<FlightVariableInfo, 46> kFlightVariableInfo{{
    {"time", "TIME", Dimension::time, &FlightVariables::time},
    {"time_since_event", "TDURP", Dimension::time, &FlightVariables::time_since_event},
    {"time_reference_1", "TIMRF1", Dimension::time, &FlightVariables::time_reference_1},
    {"time_reference_2", "TIMRF2", Dimension::time, &FlightVariables::time_reference_2},
    {"time_reference_3", "TIMRF3", Dimension::time, &FlightVariables::time_reference_3},
    {"mass", "", Dimension::mass, &FlightVariables::mass},
    {"weight", "WEIGHT", Dimension::weight, &FlightVariables::weight},
    {"propellant_mass", "WPROP", Dimension::mass, &FlightVariables::propellant_mass},
    {"propellant_consumed", "", Dimension::mass, &FlightVariables::propellant_consumed},
    {"altitude", "ALTITO", Dimension::length, &FlightVariables::altitude},
    {"geocentric_latitude", "GCLAT", Dimension::angle, &FlightVariables::geocentric_latitude},
    {"longitude", "LONG", Dimension::angle, &FlightVariables::longitude},
    {"downrange", "", Dimension::length, &FlightVariables::downrange},
    {"crossrange", "GCRRNG", Dimension::length, &FlightVariables::crossrange},
    {"inertial_speed", "VELI", Dimension::speed, &FlightVariables::inertial_speed},
    {"relative_speed", "VELR", Dimension::speed, &FlightVariables::relative_speed},
    {"atmosphere_speed", "", Dimension::speed, &FlightVariables::atmosphere_speed},
    {"inertial_flight_path_angle", "GAMMAI", Dimension::angle, &FlightVariables::inertial_flight_path_angle},
    {"relative_flight_path_angle", "GAMMAR", Dimension::angle, &FlightVariables::relative_flight_path_angle},
    {"altitude_rate", "", Dimension::speed, &FlightVariables::altitude_rate},
    {"mach", "MACH", Dimension::dimensionless, &FlightVariables::mach},
    {"dynamic_pressure", "DYNP", Dimension::pressure, &FlightVariables::dynamic_pressure},
    {"pressure", "", Dimension::pressure, &FlightVariables::pressure},
    {"temperature", "", Dimension::temperature, &FlightVariables::temperature},
    {"density", "", Dimension::density, &FlightVariables::density},
    {"heat_rate", "", Dimension::heat_rate, &FlightVariables::heat_rate},
    {"heat_load", "", Dimension::heat_load, &FlightVariables::heat_load},
    {"heating_indicator", "", Dimension::heat_load, &FlightVariables::heating_indicator},
    {"tps_mass", "", Dimension::mass, &FlightVariables::tps_mass},
    {"angle_of_attack", "ALPHA", Dimension::angle, &FlightVariables::angle_of_attack, false},
    {"sideslip_angle", "BETA", Dimension::angle, &FlightVariables::sideslip_angle, false},
    {"bank_angle", "BNKANG", Dimension::angle, &FlightVariables::bank_angle, false},
    {"thrust", "", Dimension::weight, &FlightVariables::thrust, false},
    {"mass_flow", "", Dimension::mass_flow_rate, &FlightVariables::mass_flow, false},
    {"throttle", "", Dimension::dimensionless, &FlightVariables::throttle, false},
    {"sensed_acceleration", "", Dimension::acceleration, &FlightVariables::sensed_acceleration, false},
    {"sensed_acceleration_x", "", Dimension::acceleration, &FlightVariables::sensed_acceleration_x, false},
    {"sensed_acceleration_y", "", Dimension::acceleration, &FlightVariables::sensed_acceleration_y, false},
    {"sensed_acceleration_z", "", Dimension::acceleration, &FlightVariables::sensed_acceleration_z, false},
    {"sensed_acceleration_rate", "", Dimension::jerk, &FlightVariables::sensed_acceleration_rate, false},
    {"relative_speed_rate", "", Dimension::acceleration, &FlightVariables::relative_speed_rate, false},
    {"relative_flight_path_angle_rate", "", Dimension::angular_rate, &FlightVariables::relative_flight_path_angle_rate,
     false},
    {"heat_rate_rate", "", Dimension::heat_rate_rate, &FlightVariables::heat_rate_rate, false},
    {"pitch", "", Dimension::angle, &FlightVariables::pitch, false},
    {"yaw", "", Dimension::angle, &FlightVariables::yaw, false},
    {"roll", "", Dimension::angle, &FlightVariables::roll, false},
}};

/// \brief The dictionary entry for `name`, a descriptive name or POST's short name; resolved once
/// at setup. Throws `InputError` listing the names for an unknown one.
inline const FlightVariableInfo& find_flight_variable(std::string_view name) {
  for (const auto& info : kFlightVariableInfo) {
    if (info.name == name || (!info.alias.empty() && info.alias == name)) return info;
  }
  std::string known;
  for (const auto& info : kFlightVariableInfo)
    known += (known.empty() ? "" : ", ") + std::string(info.name);
  throw InputError("unknown variable '" + std::string(name) + "'", "use one of: " + known);
}

}  // namespace post
