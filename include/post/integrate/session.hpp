#pragma once
/// \file
/// \brief What the resumable integrators (`AdaptiveRungeKutta`, `AdamsPredictorCorrector`) share:
/// the piece function of a smooth right-hand side, locating a change of piece on a step's dense
/// output, and the loop that integrates by one session.

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

#include "post/integrate/step_control.hpp"

namespace post {

/// \brief The piece function of a right-hand side that is smooth throughout: one piece.
struct NoPieces {
  struct One {
    friend bool operator==(One, One) { return true; }
  };
  template <class Time, class State>
  One operator()(const Time&, const State&) const {
    return {};
  }
};

/// \brief The last time in `step` at which its dense output `step.at(t)` is still in piece
/// `start`, and the first after it (the next double), by bisection between the step's start and
/// its end, which lies in another piece: a jump in the right-hand side costs its size times the
/// time it is missed by, so it is found to rounding.
template <class Step, class Piece, class Key>
auto change_of_piece(const Step& step, const Piece& piece, const Key& start) {
  using Time = std::decay_t<decltype(step.t0)>;
  Time inside = step.t0, outside = step.t1;
  while (true) {
    const Time middle = Time(0.5) * (inside + outside);
    if (middle == inside || middle == outside) break;
    (piece(middle, step.at(middle)) == start ? inside : outside) = middle;
  }
  return std::pair<Time, Time>{inside, outside};
}

/// \brief x(t1) from x(t0) = x0 by `integrator`'s session (`begin`, `advance`, `last_step`),
/// calling `observe(step)` after each step; at most `control.max_steps` steps.
template <class Integrator, class Rhs, class State, class Time, class Observer, class Piece>
State integrate_by_session(Integrator& integrator, const StepControl& control, const Rhs& f, const Time& t0,
                           const State& x0, const Time& t1, Observer&& observe, const Piece& piece) {
  if (t1 == t0) return x0;
  auto s = integrator.begin(f, t0, x0, t1, piece);
  for (std::size_t steps = 0;; ++steps) {
    if (steps >= control.max_steps) {
      throw_integration_failure("the integration", "took more than " + std::to_string(control.max_steps) + " steps",
                                static_cast<double>(s.t));
    }
    const bool done = integrator.advance(f, s, t1, piece);
    observe(integrator.last_step(f, s));
    if (done) return s.x;
  }
}

}  // namespace post
