#pragma once
/// \file
/// \brief The phase data in force: what the equations of motion read of the vehicle, its
/// steering and the phase's options, as the last event left them. trajectory/phase_setup.hpp
/// fills it from a phase's input; nothing here knows events.

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude.hpp"
#include "post/dynamics/ground_constraint.hpp"
#include "post/dynamics/steering_in_force.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/aeroheating.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/stage.hpp"
#include "post/vehicle/throttle_table.hpp"

namespace post {

/// \brief The groups of the dictionary's variables before the attitude that an evaluation which
/// does not fill the whole dictionary computes only where a model of the phase reads them (a
/// steering law's argument, a coefficient term, an aeroheating table, a steering equation, user
/// guidance). The rest of those variables (the time, the mass, the air data and speeds, the heat
/// rate) the equations need anyway.
struct DictionaryReads {
  bool angles = false;           ///< latitude, longitude, ranges, flight-path angles, altitude rate
  bool time_references = false;  ///< TIMRF1-3
  bool masses = false;  ///< weight, propellant and its consumption, impulsive delta-v, payload, velocity margin
  bool inertial_speed = false;
  bool heat_totals = false;  ///< heat load, heating indicator, TPS mass
  bool orbit = false;        ///< the `OrbitVariables`: conic, radius, geodetic latitude, azimuths
  bool losses = false;       ///< the velocity losses
  bool deflections = false;  ///< the control surfaces' deflections (zero unless a flight control system sets them)
};

/// \brief The data in force between two events.
/// \tparam Models the model set (vehicle/model_set.hpp)
template <Scalar T, class Models>
struct PhaseData {
  using Channel = SteeringInForce<T, typename Models::template channel_law<T>>;

  Stage<T, Models> stage;
  /// The rocket engines' full-throttle thrust is `rocket_vacuum_thrust - p rocket_exit_area`
  /// (the sums of u_e T_vac,e and of u_e A_e,e over the rockets, body axes).
  Vector3<Body, T> rocket_vacuum_thrust;
  Vector3<Body, T> rocket_exit_area;
  T rocket_thrust_sum{};     ///< the sum of |T_vac,e|, N: the rockets' share of the ideal thrust
  T rocket_exit_area_sum{};  ///< the sum of A_e,e, m^2
  T rocket_mass_flow{};      ///< kg/s at full throttle
  std::array<Vector3<Body, T>, 15> thrust_direction{};  ///< of each engine
  /// 6DOF: the same sums' moments about the vehicle reference frame's origin, of u_e T_vac,e and
  /// u_e A_e,e acting at each rocket's gimbal point, and each engine's gimbal point.
  Vector3<Body, T> rocket_vacuum_moment;
  Vector3<Body, T> rocket_exit_area_moment;
  std::array<Vector3<Body, T>, 15> gimbal_point{};
  std::array<std::size_t, 15> air_breathing{};  ///< indices of the turbojets and ramjets
  std::size_t air_breathing_count = 0;
  /// A rocket whose thrust or Isp is a table (outside the sums above but for its exit area): its
  /// index and the tables' arguments (null: the constant).
  struct TabulatedRocket {
    std::size_t engine = 0;
    FlightVariable<T> thrust_argument = nullptr, impulse_argument = nullptr;
  };
  std::array<TabulatedRocket, 15> tabulated_rockets{};
  std::size_t tabulated_rocket_count = 0;
  std::optional<std::vector<std::size_t>> propellant_engines;  ///< counted in propellant_consumed
  /// propellant_consumed = consumed_at_event + (mass_at_event - m) consumed_fraction (seed
  /// eq. 9): every engine burns at the common throttle, so the counted engines' share of the
  /// flow is constant between events.
  T consumed_at_event{};
  T mass_at_event{};
  T consumed_fraction = T(1);
  Channel channel[3]{};  ///< roll, yaw, pitch
  AttitudeAngles attitude = AttitudeAngles::inertial_euler;
  GroundConstraint constraint = GroundConstraint::none;
  T max_acceleration{};                        ///< m/s^2; <= 0: none
  T density_multiplier = T(1);                 ///< of the atmosphere's density
  T wind_multiplier = T(1);                    ///< of the wind's velocity
  std::optional<ThrottleInForce<T>> throttle;  ///< the throttle table, which replaces full throttle
  T impulsive_delta_v{};                       ///< m/s, the sum of the impulsive burns so far
  T payload_mass{};                            ///< kg, W_PLD / g0 (seed eq. 5), included in `stage.structure_mass`
  T event_time{};                              ///< s, the latest event
  /// s since the event: when the last reorientation at a rate arrives (NaN: none in force)
  T reorientation_end = T(std::numeric_limits<double>::quiet_NaN());
  /// The time references: each is base + rate (t - since).
  std::array<T, 3> time_reference_base{}, time_reference_rate{T(1), T(1), T(1)}, time_reference_since{};
  DictionaryReads reads;                       ///< what the phase's models read of the dictionary
  bool aerodynamics_need_wind_angles = false;  ///< a coefficient term uses the sideslip or bank angle
  Aeroheating<T, Models> heating;              ///< the heat rate model and TPS panels
  bool heats = false;                          ///< the heat rate model is not NoHeating
  /// A feedback law's F_a or Fdot_a follows from the attitude: it is read at the nominal angles.
  bool feedback_after_attitude = false;
  std::optional<AccelerationSteering<T>> acceleration_steering;  ///< solves the steering by equations
  std::array<FlightVariable<T>, 4> steering_equation_fields{};
  int guidance_mode = 0;  ///< nonzero: the user guidance steers, in this mode
  /// `sensed_acceleration_rate` is computed: from the first event whose steering, end criterion
  /// or interrupts use it on (NaN before).
  bool computes_load_rate = false;
  /// The samples compute the `OrbitVariables` (SimulationOptions::orbit_variables, or an event
  /// criterion of the run reads one); else they are NaN there.
  bool records_orbit = false;

  /// \brief Time reference `i` (s) at `t`.
  T time_reference(std::size_t i, const T& t) const {
    return time_reference_base[i] + time_reference_rate[i] * (t - time_reference_since[i]);
  }
};

/// \brief The dictionary variables computed only when a model needs them (the latitude,
/// longitude, ranges, flight-path angles and altitude rate).
template <Scalar T>
inline constexpr std::array<FlightVariable<T>, 7> kAngleFields{&FlightVariables<T>::geocentric_latitude,
                                                               &FlightVariables<T>::longitude,
                                                               &FlightVariables<T>::downrange,
                                                               &FlightVariables<T>::crossrange,
                                                               &FlightVariables<T>::inertial_flight_path_angle,
                                                               &FlightVariables<T>::relative_flight_path_angle,
                                                               &FlightVariables<T>::altitude_rate};

/// \brief Adds to `reads` the group of the dictionary's variable `field` (none for a variable the
/// equations compute anyway).
template <Scalar T>
void add_read(DictionaryReads& reads, FlightVariable<T> field) {
  using V = FlightVariables<T>;
  for (const auto angle : kAngleFields<T>)
    if (angle == field) reads.angles = true;
  if (field == &V::time_reference_1 || field == &V::time_reference_2 || field == &V::time_reference_3) {
    reads.time_references = true;
  }
  if (field == &V::weight || field == &V::propellant_mass || field == &V::propellant_consumed ||
      field == &V::impulsive_delta_v || field == &V::payload_weight || field == &V::velocity_margin)
    reads.masses = true;
  if (field == &V::aileron_deflection || field == &V::elevator_deflection || field == &V::rudder_deflection ||
      field == &V::flap_deflection)
    reads.deflections = true;
  if (field == &V::inertial_speed) reads.inertial_speed = true;
  if (field == &V::heat_load || field == &V::heating_indicator || field == &V::tps_mass) reads.heat_totals = true;
  for (const FlightVariableInfo<T>& info : kFlightVariableInfo<T>)
    if (info.loss && info.field == field) reads.losses = true;
  for (const FlightVariableInfo<T>& info : kFlightVariableInfo<T>)
    if (info.orbit && info.field == field) reads.orbit = true;
}

}  // namespace post
