#pragma once
/// \file
/// \brief The plug-in point for user guidance (seed: "the user may implement his own guidance
/// algorithm"): a type the simulator is composed with, called at every evaluation of the
/// equations of motion in the phases that turn it on, taking the time, the state and the
/// dictionary and returning steering commands.

#include <concepts>
#include <optional>

#include "post/core/scalar.hpp"
#include "post/dynamics/state3.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief What guidance receives at an evaluation: the phase's guidance mode (POST's guidance
/// option number, nonzero), the time (s), the state (ECI, SI), and the dictionary's variables
/// known before the attitude (the after-attitude fields are not computed yet; the
/// `OrbitVariables` are NaN unless a model of the phase reads one: a law that needs the conic
/// computes it from the state, orbit/conic_elements.hpp).
template <Scalar T>
struct GuidanceInput {
  int mode = 0;
  T time{};
  const State3<T>& state;
  const FlightVariables<T>& variables;
};

/// \brief Guidance's commands. Each one given replaces its channel's steering law for this
/// evaluation: the roll, yaw and pitch angles of the phase's `AttitudeAngles` (rad), and the
/// throttle in [0, 1] (which replaces full throttle within the acceleration limit).
template <Scalar T>
struct GuidanceCommand {
  std::optional<T> roll;
  std::optional<T> yaw;
  std::optional<T> pitch;
  std::optional<T> throttle;
};

/// \brief A guidance law: a const call from `GuidanceInput` to `GuidanceCommand`. It must be a
/// function of its input only (no memory between calls): the integrators evaluate the equations
/// at trial points, and the optimizer's perturbed runs restart from phase starts, which stay
/// exact only so. Guidance with internal states integrates them with the state (6DOF).
template <class G, class T = double>
concept GuidanceLaw = std::copy_constructible<G> && requires(const G& guidance, const GuidanceInput<T>& input) {
  { guidance(input) } -> std::same_as<GuidanceCommand<T>>;
};

/// \brief No guidance (the default): the steering laws steer. A phase that turns guidance on in
/// a simulator without one is an input error.
struct NoGuidance {
  template <Scalar T>
  GuidanceCommand<T> operator()(const GuidanceInput<T>&) const {
    return {};
  }
};

}  // namespace post
