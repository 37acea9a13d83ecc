#pragma once
/// \file
/// \brief The concepts of the equations of motion: the state a trajectory integrates and the
/// dynamics the phase engine flies. `Translational3` (3DOF) and `RigidBody6` (6DOF) model them.

#include <concepts>

#include "post/core/scalar.hpp"
#include "post/planet/planet.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief The state of a trajectory `S`:
/// - `typename S::scalar` is its scalar type `T`;
/// - members `position` and `velocity` (`Vector3<Eci, T>`, m and m/s), `mass` (kg), `heat_load`
///   and `heating_indicator` (J/m^2), which the phase engine reads and sets at events;
/// - `x + y`, `x - y` and `x * a` for a scalar `a`, the operations of an explicit integrator
///   (the same type serves as the derivative);
/// - `x.components()`, the indexable components the step-size controllers' error norms weigh;
/// - `x.finite()`, true when every component is finite.
template <class S>
concept FlightState = std::copyable<S> && std::default_initializable<S> &&
    requires(S x, const S& y, const typename S::scalar& a) {
  typename S::scalar;
  x.position;
  x.velocity;
  x.mass;
  x.heat_load;
  x.heating_indicator;
  { y + y } -> std::same_as<S>;
  { y - y } -> std::same_as<S>;
  { y* a } -> std::same_as<S>;
  y.components()[0];
  { y.finite() } -> std::convertible_to<bool>;
};

/// \brief Equations of motion `D` that the phase engine (trajectory/phase_engine.hpp) flies.
///
/// Associated types: `D::scalar`; `D::State`, a `FlightState`; `D::models`, the model set; and
/// `D::Data`, the phase data in force (`PhaseData<scalar, models>`), which the engine fills at
/// each event from the phases' input. `D::steers_attitude` is true when the phases' steering
/// channels give the attitude (3DOF's perfect autopilot follows them, a 6DOF autopilot tracks
/// them) and false when they give nothing (6DOF without an autopilot), and
/// `D::has_guidance` when user guidance may steer.
///
/// Valid expressions, for `d` a `const D`, `data` a `const D::Data`, `t` a scalar (s), `x` a
/// `const D::State` and `f` a `FlightVariables<scalar>`:
/// - `d.initial_state(m)`: the state at the start with mass `m` (kg), at `d.start_time()` (s)
///   where the dynamics has it (an optional member), else at t = 0;
/// - `d.derivative(data, t, x)`: dx/dt, allocating nothing; `d.derivative(data, t, x, &f)` also
///   fills the whole dictionary `f`;
/// - `d.variables_before_attitude(data, t, x, f)`: the dictionary's variables the steering laws
///   may read, as they are resolved at an event;
/// - `d.piece(data, t, x)`: an equality-comparable value naming the smooth piece of the
///   right-hand side, where adaptive integrators end their steps;
/// - `d.at_event(x)`: the state an event starts from (6DOF renormalizes its quaternion);
/// - `d.planet()`: the `Planet`, whose gravitational parameter the conic integrators use.
/// - optionally `d.check_phase(data)`: throws `InputError` for phase data these dynamics cannot
///   fly (6DOF: a stage without mass properties), at each event.
template <class D>
concept Dynamics = FlightState<typename D::State> &&
    requires(const D& d, const typename D::Data& data, const typename D::scalar& t, const typename D::State& x,
             FlightVariables<typename D::scalar>& f) {
  typename D::models;
  { D::steers_attitude } -> std::convertible_to<bool>;
  { D::has_guidance } -> std::convertible_to<bool>;
  { d.initial_state(t) } -> std::same_as<typename D::State>;
  { d.derivative(data, t, x) } -> std::same_as<typename D::State>;
  { d.derivative(data, t, x, &f) } -> std::same_as<typename D::State>;
  d.variables_before_attitude(data, t, x, f);
  { d.piece(data, t, x) == d.piece(data, t, x) } -> std::convertible_to<bool>;
  { d.at_event(x) } -> std::convertible_to<typename D::State>;
  { d.planet() } -> std::convertible_to<const Planet<typename D::scalar>&>;
};

}  // namespace post
