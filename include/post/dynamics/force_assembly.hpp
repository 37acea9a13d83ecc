#pragma once
/// \file
/// \brief The translational equations' right-hand side once the attitude is known (seed eq. 26):
/// the aerodynamic angles, the aerodynamic force, the engines' thrust at the throttle, and the
/// inertial acceleration and mass flow, with the dictionary's variables that follow from them.
/// 3DOF (attitude steered) and 6DOF (attitude integrated) dynamics share it.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>

#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/one_of.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/dynamics/flight_path_rates.hpp"
#include "post/dynamics/ground_constraint.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/vehicle/acceleration_limit.hpp"
#include "post/vehicle/air_breathing_engine.hpp"
#include "post/vehicle/coefficient_aerodynamics.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"
#include "post/vehicle/rocket_engine.hpp"

namespace post {

/// \brief What the forces give the translational equations: the inertial acceleration (ECI,
/// m/s^2) and the mass flow (kg/s, positive when burning), and the terms the velocity losses
/// split it into (vehicle/velocity_losses.hpp).
template <Scalar T>
struct TranslationalRates {
  Vector3<Eci, T> acceleration;
  T mass_flow{};
  Vector3<Body, T> thrust;       ///< F_T at the throttle, N
  Vector3<Body, T> aerodynamic;  ///< F_A, N
  T ideal_thrust{};              ///< S: the engines' thrust magnitudes at the throttle, vacuum for rockets, N
  T pressure_thrust{};           ///< P: what back pressure takes of the rockets' thrust, N
  /// 6DOF: the thrust's moment about the vehicle reference frame's origin (N m, body axes; zero
  /// unless asked for)
  Vector3<Body, T> thrust_moment;
};

/// \brief The forces at state `x` with attitude `C_body_eci` under `active`, in `environment`
/// (a `FlightEnvironment`): `dv/dt = C_eci_body (F_thrust + F_aero) / m + g(r)` within the
/// ground constraint, at the throttle `throttle_given` or, when none is given, the phase's
/// throttle table's or full throttle within the acceleration limit. `known` holds the variables before the attitude
/// (and `v_air` the velocity relative to the air); this fills in the angle of attack, the throttle, and, when `full`,
/// every other after-attitude variable but the attitude angles and the rates along the motion. The sideslip and bank
/// are computed where a coefficient term needs them. With `ThrustMoment` (6DOF) the result also
/// carries the thrust's moment about the reference frame's origin, each engine's thrust acting
/// at its gimbal point.
template <Scalar T, bool ThrustMoment = false, class Environment, class Models, class State>
[[gnu::always_inline]] inline TranslationalRates<T> assemble_forces(const Environment& environment,
                                                                    const PhaseData<T, Models>& active, const State& x,
                                                                    const Vector3<Eci, T>& v_air,
                                                                    const Rotation<Body, Eci, T>& C_body_eci,
                                                                    const std::optional<T>& throttle_given,
                                                                    FlightVariables<T>& known, bool full) {
  using std::abs;
  using std::atan2;
  using std::hypot;
  const Vector3<Body, T> v_body = C_body_eci * v_air;
  const T alpha = known.atmosphere_speed > T(0) ? atan2(v_body.z(), v_body.x()) : T(0);
  known.angle_of_attack = alpha;
  if (full || active.aerodynamics_need_wind_angles) {
    known.sideslip_angle = known.atmosphere_speed > T(0) ? atan2(v_body.y(), hypot(v_body.x(), v_body.z())) : T(0);
    const auto C_wind_eci = wind_axes(v_air, x.position);
    known.bank_angle = C_wind_eci ? euler_from_rotation<RollYawPitch>(C_body_eci * C_wind_eci->inverse()).first : T(0);
  }
  Vector3<Body, T> aero;
  if constexpr (Models::has_aerodynamics) {
    if (active.stage.aerodynamics) {
      if (const auto* tables = model_if<LiftDragAerodynamics<T>>(*active.stage.aerodynamics)) {
        aero = tables->force(known.dynamic_pressure, alpha, known.mach);
      } else if (const auto* sums = model_if<CoefficientAerodynamics<T>>(*active.stage.aerodynamics)) {
        aero = sums->force(known);
      }
    }
  }
  Vector3<Body, T> full_thrust = active.rocket_vacuum_thrust - active.rocket_exit_area * known.pressure;
  Vector3<Body, T> full_moment;
  if constexpr (ThrustMoment)
    full_moment = active.rocket_vacuum_moment - active.rocket_exit_area_moment * known.pressure;
  T full_flow = active.rocket_mass_flow;
  T full_ideal = active.rocket_thrust_sum;
  if constexpr (Models::template has_engine<RocketEngine<T>, T>) {
    for (std::size_t i = 0; i < active.tabulated_rocket_count; ++i) {
      const auto& tabulated = active.tabulated_rockets[i];
      const RocketPerformance<T> rocket =
          model_if<RocketEngine<T>>(active.stage.engines[tabulated.engine])
              ->performance(known, tabulated.thrust_argument, tabulated.impulse_argument);
      full_thrust += active.thrust_direction[tabulated.engine] * rocket.vacuum_thrust;
      if constexpr (ThrustMoment) {
        full_moment += cross(active.gimbal_point[tabulated.engine], active.thrust_direction[tabulated.engine]) *
                       rocket.vacuum_thrust;
      }
      full_ideal += rocket.vacuum_thrust;
      full_flow += rocket.mass_flow;
    }
  }
  if constexpr (Models::template has_engine<Turbojet<T>, T> || Models::template has_engine<Ramjet<T>, T>) {
    if (active.air_breathing_count > 0) {
      const EngineConditions<T> air{known.pressure, known.temperature, known.mach, known.dynamic_pressure};
      for (std::size_t i = 0; i < active.air_breathing_count; ++i) {
        const std::size_t e = active.air_breathing[i];
        visit_model(
            [&](const auto& engine) {
              if constexpr (!std::same_as<std::decay_t<decltype(engine)>, RocketEngine<T>>) {
                const T thrust = engine.thrust(air, T(1));
                full_thrust += active.thrust_direction[e] * thrust;
                if constexpr (ThrustMoment)
                  full_moment += cross(active.gimbal_point[e], active.thrust_direction[e]) * thrust;
                full_ideal += abs(thrust);
                full_flow += engine.mass_flow(air, T(1));
              }
            },
            active.stage.engines[e]);
      }
    }
  }
  const T throttle = throttle_given                 ? *throttle_given
                     : active.stage.engines.empty() ? T(0)
                     : active.throttle
                         ? (*active.throttle)(known)
                         : throttle_for_acceleration_limit(active.max_acceleration, full_thrust, aero, x.mass);
  const Vector3<Body, T> force = full_thrust * throttle + aero;
  const T mass_flow = throttle * full_flow;
  Vector3<Eci, T> acceleration =
      C_body_eci.inverse_times(force) / x.mass + environment.gravity().acceleration(x.position);
  constrain(active.constraint, environment.planet(), x.position, x.velocity, acceleration);
  known.throttle = throttle;
  if (full || active.computes_load_rate) known.sensed_acceleration = force.norm() / x.mass;
  if (full) {
    known.thrust = throttle * full_thrust.norm();
    known.mass_flow = mass_flow;
    known.sensed_acceleration_x = force.x() / x.mass;
    known.sensed_acceleration_y = force.y() / x.mass;
    known.sensed_acceleration_z = force.z() / x.mass;
    const FlightPathRates<T> rates = flight_path_rates(environment.planet(), x.position, x.velocity, acceleration);
    known.relative_speed_rate = rates.relative_speed_rate;
    known.relative_flight_path_angle_rate = rates.relative_flight_path_angle_rate;
  }
  return {acceleration,           mass_flow,
          full_thrust * throttle, aero,
          full_ideal * throttle,  active.rocket_exit_area_sum * known.pressure * throttle,
          full_moment * throttle};
}

}  // namespace post
