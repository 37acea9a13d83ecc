#pragma once
/// \file
/// \brief A leg: the integration between two events, for any dynamics. It watches criteria
/// (dictionary fields and their target values), lands steps on criteria in time, locates the
/// earliest crossing in a step by the secant time-to-go iteration (seed eq. 30), records a sample
/// after every step (or every `sample_interval`) and at the first event, and stops there.
/// The integrators' loops (leg_integrators.hpp) are written over this.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/dynamics/concepts.hpp"
#include "post/trajectory/find_event.hpp"
#include "post/trajectory/phase_validation.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief The distance of a criterion's `value` from its `target`: their difference or, for an
/// angle (`angle`), the difference wrapped into [-pi, pi), so that an angle that wraps (a
/// longitude, a true anomaly) meets its value on every turn. The wrap's jump from pi to -pi, half
/// a turn away from the value, is not a crossing (`finish_step`).
template <Scalar T>
T criterion_distance(const T& value, const T& target, bool angle) {
  using std::floor;
  const T difference = value - target;
  if (!angle) return difference;
  const T turn = T(2.0 * std::numbers::pi);
  return difference - turn * floor((difference + T(std::numbers::pi)) / turn);
}

/// \brief A criterion a leg watches: the dictionary field, its target value, its distance
/// (`criterion_distance`) at the leg's current point, whether it is an angle, and whether it
/// leaves its value in the next step (a repeating event's next value equal to the one that has
/// just occurred: only a later crossing is the next occurrence).
template <Scalar T>
struct Crossing {
  FlightVariable<T> field = nullptr;
  T target{};
  T distance{};
  bool angle = false;
  bool departing = false;
};

/// \brief What a leg flies: the dynamics and the data in force, the criteria (the phase's end
/// first, then the armed interrupts), the options, where the samples go, the phase's counts of
/// evaluations and steps, and the latest time its equations were evaluated at (`reach`: a step's
/// trial points, the step past an event and how far the dynamics look ahead of an evaluation's
/// time (`D::evaluation_lookahead`, s, where they have one) included). `t` and `x` are the leg's
/// current point, which it moves.
template <Dynamics D>
struct Leg {
  using T = typename D::scalar;
  using State = typename D::State;

  const D& dynamics;
  const typename D::Data& active;
  std::vector<Crossing<T>>& criteria;
  const SimulationOptions& options;
  std::vector<TrajectorySample<T, State>>& samples;
  std::size_t& evaluations;
  std::size_t& steps;
  double& reach;
  T& t;
  State& x;

  /// \brief The right-hand side in force, counting its evaluations.
  auto derivative() const {
    return [this](const T& time, const State& state) {
      ++evaluations;
      reached(time);
      return dynamics.derivative(active, time, state);
    };
  }

  /// \brief The dictionary at (time, state).
  FlightVariables<T> variables(const T& time, const State& state) const {
    reached(time);
    FlightVariables<T> v;
    dynamics.derivative(active, time, state, &v);
    return v;
  }

  /// \brief Which smooth piece of the equations (time, state) lies in.
  auto piece(const T& time, const State& state) const {
    reached(time);
    return dynamics.piece(active, time, state);
  }

 private:
  /// The dynamics' look-ahead: how far past its time an evaluation reads the steering.
  static constexpr double kLookahead = [] {
    if constexpr (requires { D::evaluation_lookahead; })
      return D::evaluation_lookahead;
    else
      return 0.0;
  }();
  void reached(const T& time) const { reach = std::max(reach, to_double(time) + kLookahead); }
};

/// \brief How a leg ended: at which criterion (0: the phase's end).
using LegEnd = std::size_t;

namespace detail {

/// Counts a step of `leg`, and throws `DomainError` at the time limit (a step from it would
/// pass it; the adaptive steps end on it) or past the step limit.
template <class Leg>
void count_step(const Leg& leg) {
  if (!(to_double(leg.t) < leg.options.max_time) || ++leg.steps > leg.options.max_steps) {
    const auto& end = leg.criteria.front();
    std::ostringstream problem;
    problem << "the event " << flight_variable_name(end.field) << " = " << end.target
            << " did not occur within t = " << leg.options.max_time << " s and " << leg.options.max_steps << " steps";
    throw DomainError(problem.str(), "check the criterion's value, or raise SimulationOptions::max_time");
  }
}

/// The step (at most `h`) and, when it lands on one, the criterion in time due first: criteria
/// in time grow at 1 s/s, so the step that reaches one is made to end on it, leaving no sliver
/// step to rounding (within the event tolerance).
template <class Leg, Scalar T>
std::pair<T, std::optional<std::size_t>> landing_step(const Leg& leg, T h) {
  std::optional<std::size_t> landing;
  const T tolerance = T(leg.options.event_tolerance);
  for (std::size_t i = 0; i < leg.criteria.size(); ++i) {
    const Crossing<T>& c = leg.criteria[i];
    const T due = -c.distance;
    if (is_time(c.field) && due <= h + tolerance && (!landing || due < h)) {
      h = due;
      landing = i;
    }
  }
  return {h, landing};
}

template <class State>
void require_finite(const State& x, double t) {
  if (!x.finite()) {
    ErrorLocation where;
    where.time = t;
    throw DomainError("the state became non-finite", "check the vehicle data and the step size", where);
  }
}

}  // namespace detail

/// \brief Ends a step of `h` from the leg's point to `next`: finds the earliest event in it (the
/// `landing` criterion, or a sign change located by the secant iteration on `state_at(c)`, the
/// state a time `c` into the step from a retaken step or the dense output), records the sample at
/// the step's end or at the event, and moves the leg there. Returns the leg's end when the step
/// ends on an event, else nothing.
template <class Leg, class StateAt>
std::optional<LegEnd> finish_step(Leg& leg, const typename Leg::T& h, std::optional<std::size_t> landing,
                                  const typename Leg::State& next, const StateAt& state_at) {
  using T = typename Leg::T;
  using State = typename Leg::State;
  using std::abs;
  using std::isnan;
  detail::require_finite(next, to_double(leg.t + h));
  TrajectorySample<T, State> end_sample{leg.variables(leg.t + h, next), next};
  struct {
    std::optional<std::size_t> which;
    T h = T(std::numeric_limits<double>::infinity());
    State at;
  } first;
  const T t = leg.t;
  const T tolerance = T(leg.options.event_tolerance);
  // Whether criterion `c` changes sign from its distance `g0` at the step's start to `g1`.
  const auto crosses = [](const Crossing<T>& c, const T& g0, const T& g1) {
    return (g1 == T(0) || (g0 < T(0)) != (g1 < T(0))) && !(c.angle && !(abs(g1 - g0) < T(std::numbers::pi)));
  };
  // The crossing of criterion `i` within the first `into` of the step, the distance there `g1`.
  const auto locate = [&](std::size_t i, const T& g1, const State& at_into, T& into) {
    const Crossing<T>& c = leg.criteria[i];
    const auto distance = [&](const T& c_into, const State& state) {
      return criterion_distance(leg.variables(T(t + c_into), state).*c.field, c.target, c.angle);
    };
    return find_event(state_at, distance, c.distance, at_into, g1, tolerance, into);
  };
  for (std::size_t i = 0; i < leg.criteria.size(); ++i) {
    Crossing<T>& c = leg.criteria[i];
    const T g1 = criterion_distance(end_sample.variables.*c.field, c.target, c.angle);
    if (isnan(g1)) {
      throw DomainError("the event criterion " + std::string(flight_variable_name(c.field)) + " became NaN",
                        "check the state and the criterion");
    }
    if (std::exchange(c.departing, false)) continue;  // at its own event: not watched across this step
    T event_h = h;
    State at = next;
    if (landing != i) {
      if (is_time(c.field) || !crosses(c, c.distance, g1)) continue;
      at = locate(i, g1, next, event_h);
    }
    if (event_h < first.h) first = {i, event_h, at};
  }
  // A criterion that crossed and crossed back within the step shows no sign change at its end,
  // but it stands crossed at an event found inside that excursion: there it came first.
  if (first.which) {
    const auto found = first;
    const FlightVariables<T> at_event = leg.variables(T(t + found.h), found.at);
    for (std::size_t i = 0; i < leg.criteria.size(); ++i) {
      const Crossing<T>& c = leg.criteria[i];
      if (i == *found.which || is_time(c.field) || !(abs(c.distance) > tolerance)) continue;
      const T g = criterion_distance(at_event.*c.field, c.target, c.angle);
      if (g == T(0) || !crosses(c, c.distance, g)) continue;
      T event_h = found.h;
      const State at = locate(i, g, found.at, event_h);
      if (event_h < first.h) first = {i, event_h, at};
    }
  }
  for (Crossing<T>& c : leg.criteria)
    c.distance = criterion_distance(end_sample.variables.*c.field, c.target, c.angle);
  if (landing) leg.criteria[*landing].distance = T(0);
  if (first.which) end_sample = {leg.variables(leg.t + first.h, first.at), first.at};
  leg.t += first.which ? first.h : h;
  leg.x = first.which ? first.at : next;
  const double interval = leg.options.sample_interval;
  if (!first.which && interval > 0.0 && to_double(leg.t - leg.samples.back().variables.time) < interval)
    return std::nullopt;
  if (leg.samples.size() >= leg.options.max_samples) {
    std::ostringstream problem;
    problem << "the run has stored " << leg.samples.size() << " samples, one per step (the last of " << h
            << " s) or per sample_interval, reaching SimulationOptions::max_samples";
    throw DomainError(problem.str(),
                      "give the phase a longer step or a looser tolerance, set SimulationOptions::sample_interval, or "
                      "raise max_samples");
  }
  leg.samples.push_back(std::move(end_sample));
  return first.which;
}

}  // namespace post
