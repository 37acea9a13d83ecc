#pragma once
/// \file
/// \brief The checks of a phase's input that need no flight: the criteria of events, the
/// arguments of steering laws, and what a dynamics or model set cannot do.

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/trajectory/phase.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief True when `field` is the time or the time since the event: criteria that grow at
/// 1 s/s, on which steps can land.
template <Scalar T>
bool is_time(FlightVariable<T> field) {
  return field == &FlightVariables<T>::time || field == &FlightVariables<T>::time_since_event;
}

/// \brief True when the criterion `info` is an angle, whose distance from its value is taken
/// modulo a turn (`criterion_distance`).
template <Scalar T>
bool is_angle(const FlightVariableInfo<T>& info) {
  return info.dimension == Dimension::angle;
}

/// \brief True when an event criterion of `phases` (an end, an interrupt) is an orbit variable,
/// which the samples then compute. Unknown names are left to the phases' checks.
template <Scalar T, class Models>
bool criteria_read_orbit(const std::vector<PhaseInput<T, Models>>& phases) {
  const auto orbit = [](const std::string& name) {
    const FlightVariableInfo<T>* info = lookup_flight_variable<T>(name);
    return info && info->orbit;
  };
  for (const PhaseInput<T, Models>& phase : phases) {
    if (orbit(phase.end.variable)) return true;
    for (const InterruptEvent<T, Models>& event : phase.interrupts)
      if (orbit(event.variable)) return true;
  }
  return false;
}

/// \brief True when `variable` names `sensed_acceleration_rate`, which is computed only where used.
template <Scalar T>
bool is_load_rate(const std::string& variable) {
  return find_flight_variable<T>(variable).field == &FlightVariables<T>::sensed_acceleration_rate;
}

/// \brief The field of a steering law's argument `name`, which must be known before the
/// attitude; `use` says what the law is, for the message.
template <Scalar T>
FlightVariable<T> steering_argument(const std::string& name, const std::string& use) {
  const FlightVariableInfo<T>& info = find_flight_variable<T>(name);
  if (!info.before_attitude) {
    throw InputError(use + " '" + name + "', which depends on the attitude it would set",
                     "use a variable known before the attitude (time, altitude, speeds, Mach, ...)");
  }
  return info.field;
}

/// \brief The criterion of `event` after checking it can be monitored from time `t` (s).
template <Scalar T, class Models>
const FlightVariableInfo<T>& validated_interrupt(const InterruptEvent<T, Models>& event, const T& t) {
  using std::isfinite;
  const std::string what = "the interrupt '" + event.name + "'";
  const PhaseInput<T, Models>& changes = event.changes;
  if (!changes.name.empty() || !changes.end.variable.empty() || !changes.interrupts.empty()) {
    throw InputError(what + "'s changes give a name, an end criterion or interrupts, which an interrupt does not use",
                     "name the interrupt in InterruptEvent::name, and arm further events in a phase");
  }
  const FlightVariableInfo<T>& criterion = find_flight_variable<T>(event.variable);
  if (event.values.empty()) throw InputError(what + " has no value", "give the criterion's value(s)");
  if (event.kind == EventKind::secondary && event.values.size() > 1) {
    throw InputError(what + " is secondary but has " + std::to_string(event.values.size()) + " values",
                     "make it a roving event to repeat it");
  }
  for (std::size_t i = 0; i < event.values.size(); ++i) {
    const T& v = event.values[i];
    const T earliest = criterion.field == &FlightVariables<T>::time ? t : T(0);
    if (!isfinite(v) || (is_time(criterion.field) && (v <= earliest || (i > 0 && v <= event.values[i - 1])))) {
      std::ostringstream problem;
      problem << what << "'s value " << v << " of " << criterion.name << " cannot occur";
      throw InputError(problem.str(), is_time(criterion.field) ? "give finite times that lie ahead, in increasing order"
                                                               : "give finite values");
    }
  }
  return criterion;
}

/// \brief Throws `InputError` when `input` asks for steering that dynamics which integrate the
/// attitude (`steers_attitude` false) or have no user guidance (`has_guidance` false), or a model
/// set without generalized acceleration steering, cannot give.
template <Scalar T, class Models>
void require_steering_supported(const PhaseInput<T, Models>& input, bool steers_attitude, bool has_guidance) {
  const bool steering = input.pitch || input.yaw || input.roll || input.attitude;
  const bool by_equations = input.acceleration_steering && !(input.acceleration_steering->unknowns.empty() &&
                                                             input.acceleration_steering->equations.empty());
  if (!steers_attitude && (steering || by_equations || (input.guidance && *input.guidance != 0))) {
    throw InputError(
        "the phase gives steering, but these dynamics integrate the attitude (rigid body, 6DOF)",
        "give the phase no steering laws, attitude angles, guidance or acceleration steering, or give "
        "the rigid body a flight control (an AttitudeAutopilot, a FlightControlSystem) to track the steering laws");
  }
  if (by_equations && !Models::template has_acceleration_steering<T>) {
    throw InputError("the phase gives generalized acceleration steering, which the simulator's model set leaves out",
                     "add AccelerationSteering to the model set's Steering<...> list");
  }
  if (input.guidance && *input.guidance != 0 && !has_guidance) {
    throw InputError(
        "the phase turns guidance on (mode " + std::to_string(*input.guidance) + "), but the simulator has no guidance",
        "compose the simulator with one: simulator.with_guidance(your_guidance)");
  }
}

/// \brief Throws `InputError` when two phases have the same name: targets, objectives and
/// restarts find phases by name, and would take the first.
template <Scalar T, class Models>
void require_distinct_names(const std::vector<PhaseInput<T, Models>>& phases) {
  for (std::size_t j = 1; j < phases.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (!phases[j].name.empty() && phases[i].name == phases[j].name) {
        throw InputError("phases " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " are both named '" +
                             phases[j].name + "'",
                         "give each phase its own name (targets and restarts find phases by name)");
      }
    }
  }
}

}  // namespace post
