#pragma once
/// \file
/// \brief The input of one trajectory phase and of the events that interrupt it. Only what an
/// event gives changes there; everything else carries over from before (POST's rule).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/dynamics/attitude.hpp"
#include "post/dynamics/ground_constraint.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/aeroheating.hpp"
#include "post/vehicle/impulsive_burn.hpp"
#include "post/vehicle/model_set.hpp"
#include "post/vehicle/stage.hpp"
#include "post/vehicle/throttle_table.hpp"

namespace post {

/// \brief How a phase's new `stage` sets the vehicle's mass.
enum class Staging {
  /// The old stage is dropped whole: the mass becomes the new stage's structure plus propellant.
  replace,
  /// POST's staging by jettison: the vehicle keeps its mass, less the phase's jettison; the new
  /// stage's `propellant_mass` is loaded from it and the rest is its structure (the stage's
  /// `structure_mass` is not used). A change of the launch mass then carries through to burnout.
  keep_mass,
};

/// \brief The event that ends a phase: dictionary variable `variable` (a name or POST short
/// name of flight_variables.hpp) reaches `value` (SI).
template <Scalar T>
struct EndCriterion {
  std::string variable;
  T value{};
};

/// \brief A change of one of POST's time references (TIMRF1-3): `value(t) = v_e + rate (t - t_e)`
/// from the event at t_e where it was last changed. A reference not changed at an event runs on.
/// Each starts at 0 with rate 1.
template <Scalar T>
struct TimeReference {
  std::optional<T> value;  ///< the value at this event, s; none: the value it has run to
  std::optional<T> rate;   ///< s/s; none: the rate in force
};

/// \brief How an interrupting event is monitored (seed, "Events and phases").
enum class EventKind {
  /// Monitored only until the phase's end (its primary event). When one occurs it cancels the
  /// phase's secondary events listed before it.
  secondary,
  /// Monitored from the start of the phase that lists it until it occurs, across later phases. An
  /// event with several values is a repeating event: it occurs at each value, in the order given.
  roving,
};

/// \brief What changes at the start of a phase, the event that ends it, and the events that
/// may interrupt it.
/// \tparam Models the model set (vehicle/model_set.hpp) its stage, engines, steering laws,
/// heat-rate model and integrator are drawn from
template <Scalar T, class Models>
struct PhaseInput {
  using scalar = T;
  using Law = typename Models::template steering_law<T>;

  std::string name;
  std::optional<Stage<T, Models>> stage;                                    ///< a new stage (jettisons the old one)
  Staging staging = Staging::replace;                                       ///< how the new stage sets the mass
  std::optional<std::vector<typename Models::template engine<T>>> engines;  ///< new engines for the current stage
  std::optional<AttitudeAngles> attitude;                                   ///< which angles the channels set
  std::optional<Law> pitch;  ///< pitch angle or angle of attack, rad; or the body pitch rate q, rad/s
  std::optional<Law> yaw;    ///< yaw angle or sideslip, rad; or the body yaw rate r, rad/s
  std::optional<Law> roll;   ///< roll angle or bank, rad; or the body roll rate p, rad/s
  /// The attitude a phase that steers by body rates starts from (`AttitudeAngles::body_rates`);
  /// without it, the attitude in force at the start event (required in the first phase).
  std::optional<InertialAttitude<T>> body_attitude;
  /// Generalized acceleration steering: the channels' laws give Newton's starting guess; an
  /// empty system returns to the laws.
  std::optional<AccelerationSteering<T>> acceleration_steering;
  /// User guidance (`Simulator::with_guidance`): a nonzero mode turns it on and is passed to it
  /// (POST's guidance option number); 0 turns it off. Its commands replace the channels' laws.
  std::optional<int> guidance;
  /// The payload from the start event on, kg (seed eq. 5: W_G = W_STG + W_PLD; POST's WPLD,
  /// the dictionary's `payload_weight`): it rides through later stagings, and a later value
  /// (0: deployed) changes the mass by the difference. It counts with the structure, never as
  /// propellant.
  std::optional<T> payload_mass;
  std::optional<T> jettison_mass;  ///< structure dropped at the start event, kg
  /// Or the jettison of seed eq. 10, `W_jett = W_p^1 (1/lambda - 1)`, with the stage mass
  /// fraction lambda from this table of the stage's initial propellant mass W_p^1 (kg).
  std::optional<Table<1, T>> jettison_mass_fraction;
  /// Propellant dumped from the stage at the start event, kg (seed Table 9's propellant
  /// jettison): the mass drops by it, the structure stays, and `propellant_consumed` (the
  /// engines' consumption) does not count it.
  std::optional<T> propellant_jettison;
  /// The engines (indices into the stage's) whose flow `propellant_consumed` integrates (seed
  /// eq. 9); all by default.
  std::optional<std::vector<std::size_t>> propellant_engines;
  std::optional<T> propellant_consumed;  ///< W_PC^i at the start event, kg; else carried
  /// An instantaneous velocity change at the start event, after the stage, engine and jettison
  /// changes (seed Table 9); its propellant counts in `propellant_consumed`.
  std::optional<ImpulsiveBurn<T>> impulse;
  std::optional<GroundConstraint> constraint;  ///< holddown or horizontal takeoff
  /// RK4 (the default), adaptive, Adams, Encke, Laplace
  std::optional<typename Models::integrator> integrator;
  std::optional<T> step;              ///< integration step, s
  std::optional<T> max_acceleration;  ///< sensed-acceleration limit, m/s^2; <= 0: none
  /// The throttle as a table of a dictionary variable (Table 9); an empty variable: none.
  std::optional<ThrottleTable<T>> throttle;
  std::optional<Aeroheating<T, Models>> heating;  ///< the heat rate model and TPS panels
  /// Multipliers of the atmosphere's density and of the wind's velocity from the start event on
  /// (1 until given, then carried over; the density multiplier positive): a dispersed or
  /// swept atmosphere (study/, `control::Air`). Not a POST input. The start's air-relative
  /// velocity (StartVelocity::atmosphere_relative) takes the wind model as given.
  std::optional<T> density_multiplier;
  std::optional<T> wind_multiplier;
  /// Changes of the time references `time_reference_1` to `_3` (TIMRF1-3) at the start event.
  std::array<std::optional<TimeReference<T>>, 3> time_references{};
  EndCriterion<T> end;
  std::vector<InterruptEvent<T, Models>> interrupts;  ///< secondary and roving events armed here
};

/// \brief An event that interrupts the phases without ending the sequence of primary events:
/// when `variable` reaches its next value, `changes` apply (as a phase's input does, except that
/// its name, end and interrupts are not used and must be empty) and the trajectory goes on to
/// the current phase's end event.
template <Scalar T, class Models>
struct InterruptEvent {
  std::string name;
  EventKind kind = EventKind::roving;
  std::string variable;
  std::vector<T> values;  ///< one value, or (roving) the values of a repeating event in order
  PhaseInput<T, Models> changes;
};

/// \brief The values `first, first + increment, ...` (`count` of them) of a repeating event
/// (POST's option 1).
template <Scalar T>
std::vector<T> repeating_values(const T& first, const T& increment, std::size_t count) {
  std::vector<T> values;
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    values.push_back(first + T(static_cast<double>(i)) * increment);
  return values;
}

}  // namespace post
