#pragma once
/// \file
/// \brief The time-to-go iteration that finds an event inside a step (seed eq. 30).

#include <cmath>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"

namespace post {

/// \brief Finds the step `h` in (0, h] at which an event's distance `g` (criterion minus its
/// value) is within `tolerance`, given g0 at 0 and g1 at h of opposite signs. Each iterate is the
/// secant time-to-go of seed eq. 30 across the bracket; the Illinois modification keeps the
/// bracket and its convergence superlinear when the criterion is curved.
/// \param advance `advance(c)` returns the state a time `c` into the step (a retaken step, or
/// the integrator's dense output)
/// \param distance `distance(c, state)` returns g at that state
/// \param at_h the state at `h`
/// \param h in: the step that bracketed the event; out: the step to the event
/// \return the state at the event. Throws `DomainError` after 100 iterations.
template <class State, class Advance, class Distance, Scalar T>
State find_event(const Advance& advance, const Distance& distance, const T& g0, const State& at_h, const T& g1,
                 const T& tolerance, T& h) {
  using std::abs;
  T a = T(0), ga = g0, b = h, gb = g1;
  State at_b = at_h;
  int kept = 0;  // which end stayed last time: -1 for a, +1 for b
  for (int iteration = 0; iteration < 100; ++iteration) {
    if (abs(gb) <= tolerance) {
      h = b;
      return at_b;
    }
    T c = b - gb * (b - a) / (gb - ga);
    if (!(c > a && c < b)) c = T(0.5) * (a + b);
    const State at_c = advance(c);
    const T gc = distance(c, at_c);
    if ((gc < T(0)) == (gb < T(0))) {
      b = c;
      gb = gc;
      at_b = at_c;
      if (kept == -1) ga = ga / T(2);
      kept = -1;
    } else {
      if (abs(gc) <= tolerance) {
        h = c;
        return at_c;
      }
      a = c;
      ga = gc;
      if (kept == 1) gb = gb / T(2);
      kept = 1;
    }
  }
  std::ostringstream problem;
  problem << "the event iteration did not reach |error| <= " << tolerance << " (last error " << gb
          << " after a step of " << b << " s)";
  throw DomainError(problem.str(), "loosen SimulationOptions::event_tolerance, or shorten the phase's step");
}

}  // namespace post
