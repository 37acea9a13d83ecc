#pragma once
/// \file
/// \brief What a run records: samples, both sides of every event, and the phase starts.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "post/core/scalar.hpp"
#include "post/dynamics/state3.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief One recorded point: the dictionary and the integrated state (`State3` in 3DOF).
template <Scalar T, class State>
struct TrajectorySample {
  FlightVariables<T> variables;
  State state;
};

/// \brief Which input an event applied: the start of phase `phase`, or interrupt `interrupt` of
/// that phase's list at its value number `value`; or, when `depletion`, none: the stage's
/// propellant ran out in phase `phase`, and its engines stopped.
struct EventSource {
  std::size_t phase = 0;
  std::optional<std::size_t> interrupt;
  std::size_t value = 0;
  bool depletion = false;
};

/// \brief An event: its name (the phase it starts, or the interrupt's), what it applied, and
/// the trajectory just before (data in force until then) and just after (the new data).
template <Scalar T, class State>
struct EventRecord {
  std::string name;
  EventSource source;
  TrajectorySample<T, State> before;
  TrajectorySample<T, State> after;
};

/// \brief What a run produced: a sample after every step (or per
/// `SimulationOptions::sample_interval`), both sides of every event in the order
/// they occurred, and the state at the start of every phase (to restart from it).
template <Scalar T, class State>
struct SimulationResult {
  using Sample = TrajectorySample<T, State>;
  using Event = EventRecord<T, State>;

  std::vector<Sample> samples;
  std::vector<Event> events;
  std::vector<Sample> phase_starts;
  std::vector<std::size_t> phase_sample;  ///< the number of samples before each phase's first step
  /// The number of events before each phase's start event (for phase k > 0, `events[phase_event[k]]`
  /// starts it).
  std::vector<std::size_t> phase_event;
  std::vector<std::string> phase_names;
  /// The evaluations of the equations of motion by each phase's integrator (the dictionary's
  /// evaluations at samples and event iterates not counted).
  std::vector<std::size_t> phase_evaluations;
  /// The latest time (s) each phase evaluated its equations at: past its end event by the step
  /// that found it. A change of the equations that acts only after phase k's reach leaves
  /// phases 0 to k as they were, so a run with it may restart at phase k + 1.
  std::vector<double> phase_reach;
  Sample final;
  /// Empty when every phase was flown; otherwise why the run stopped early (an altitude bound).
  std::string termination;
};

}  // namespace post
