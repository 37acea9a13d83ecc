#pragma once
/// \file
/// \brief The interface between a rigid body and its flight control: what the control is given
/// at an evaluation and what it gives back, and the `FlightControl` concept that
/// `AttitudeAutopilot` and `FlightControlSystem` model and a user's own autopilot may.

#include <array>
#include <concepts>
#include <cstddef>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/mass_properties.hpp"

namespace post {

/// \brief Whether a flight control is given the commanded attitude's own rate, to feed forward.
enum class CommandRate {
  ignored,      ///< the rate loop damps the body rates toward zero: a turning command is followed with a lag
  fed_forward,  ///< the rate loop damps the rates relative to the command's
};

/// \brief What a flight control is given after the forces: the guidance's attitude error `phi`
/// (rad, body axes: the rotation vector from the body axes to the commanded ones), the true
/// body rates (rad/s, inertial), the commanded attitude's angular velocity (rad/s, in its own
/// axes; zero unless the control feeds it forward), the mass properties at the vehicle's mass
/// and its mass rate (kg/s), and the moment about the centre of mass of everything but the
/// control's own commanded moment (N m, body axes).
template <Scalar T>
struct ControlInputs {
  T time{};
  Vector3<Body, T> attitude_error;
  Vector3<Body, T> body_rates;
  Vector3<Body, T> command_rate;
  const MassPropertiesAt<T>& mass;
  T mass_rate{};
  Vector3<Body, T> moment;
};

/// \brief What the effectors in their present positions do before the forces are summed: a
/// force (N, body axes), a moment about the centre of mass (N m, body axes) and a propellant
/// flow (kg/s); their surfaces' deflections the control writes into the dictionary itself.
template <Scalar T>
struct ControlEffect {
  Vector3<Body, T> force;
  Vector3<Body, T> moment;
  T mass_flow{};
};

/// \brief What a flight control answers after the forces: a moment it commands directly (an
/// ideal moment source; zero for one acting through effectors) and the rates of its `K` states.
template <Scalar T, std::size_t K>
struct ControlResponse {
  Vector3<Body, T> moment;
  std::array<T, K> state_rates{};
};

/// \brief The deflections (rad) a flight control adds to one engine's pitch and yaw incidences.
template <Scalar T>
struct GimbalDeflection {
  T pitch{};
  T yaw{};
};

/// \brief A rigid body's flight control `C` (dynamics/rigid_body6.hpp), for scalar `T`:
/// - `C::states`, the number of states it integrates with the vehicle's (actuators, filters);
/// - `c.validate()` throws `InputError` for unusable parameters;
/// - `c.command_rate()`, whether it is given the commanded attitude's rate (`CommandRate`);
/// - `c.initial_controls()`, its states at the start;
/// - `c.effect(s, mass, f)`: before the forces, with its states `s`, the mass properties `mass`
///   and the dictionary `f` of the variables before the attitude, writes into `f` the surface
///   deflections the aerodynamic terms read and returns the effectors' `ControlEffect`;
/// - `c.respond(in, s, f, full)`: after the forces, its `ControlResponse` to `in`; with `full`
///   it records its channel commands into the dictionary `f`.
/// Optionally, to gimbal engines, `c.gimbals(e)` (true when it drives engine `e`, counted from 0)
/// and `c.gimbal(s, e)`, that engine's `GimbalDeflection`: the rigid
/// body turns the engine's thrust by it after the forces. All of these are evaluated at every
/// stage of every integration step: they are pure functions of their arguments (time included),
/// allocate nothing and keep no state of their own.
template <class C, class T>
concept FlightControl = requires(const C& c, const std::array<T, C::states>& s, const MassPropertiesAt<T>& mass,
                                 const ControlInputs<T>& in, FlightVariables<T>& f, bool full) {
  { C::states } -> std::convertible_to<std::size_t>;
  c.validate();
  { c.command_rate() } -> std::same_as<CommandRate>;
  { c.initial_controls() } -> std::same_as<std::array<T, C::states>>;
  { c.effect(s, mass, f) } -> std::same_as<ControlEffect<T>>;
  { c.respond(in, s, f, full) } -> std::same_as<ControlResponse<T, C::states>>;
};

}  // namespace post
