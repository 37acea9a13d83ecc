#pragma once
/// \file
/// \brief The time-to-go iteration that finds an event inside a step (seed eq. 30).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>

#include "post/core/dual.hpp"
#include "post/core/error.hpp"
#include "post/core/scalar.hpp"

namespace post {

/// \brief The largest jump of an event's distance between adjacent times that is taken for
/// rounding in the criterion rather than a discontinuity: 1e-4 of its change across the step
/// (a criterion computed from a rate shows 1e-7 of it: the heat rate's rate in Example 2).
inline constexpr double kEventNoise = 1e-4;

namespace detail {

/// For dual numbers: the derivatives of the event's step `h` (in (0, `step`]) by the
/// implicit-function theorem on its criterion, `g(h, p) = 0`, so `dh/dp = -(dg/dp) / (dg/dh)`,
/// rather than those the iteration's arithmetic carried: `dg/dp` is the distance's derivative at
/// the step held fixed, `dg/dh` the central difference of its value 1e-5 of the step either side
/// (one-sided at an end). Returns the state at `h` so differentiated.
template <class State, class Advance, class Distance, std::size_t N>
State implicit_event(const Advance& advance, const Distance& distance, const Dual<N>& step, Dual<N>& h) {
  const Dual<N> fixed(h.value);
  const Dual<N> g = distance(fixed, advance(fixed));
  const double delta = 1e-5 * step.value;
  const double low = h.value - delta > 0.0 ? h.value - delta : h.value;
  const double high = std::min(step.value, h.value + delta);
  const auto value_at = [&](double c) {
    return c == h.value ? g.value : distance(Dual<N>(c), advance(Dual<N>(c))).value;
  };
  const double slope = (value_at(high) - value_at(low)) / (high - low);
  if (!(std::isfinite(slope) && slope != 0.0)) return advance(h);
  Dual<N> implicit(h.value);
  for (std::size_t i = 0; i < N; ++i)
    implicit.d[i] = -g.d[i] / slope;
  h = implicit;
  return advance(h);
}

}  // namespace detail

/// \brief `find_event`'s iteration, the derivatives of a dual `h` carried through its arithmetic.
template <class State, class Advance, class Distance, Scalar T>
State locate_event(const Advance& advance, const Distance& distance, const T& g0, const State& at_h, const T& g1,
                   const T& tolerance, T& h) {
  using std::abs;
  T a = T(0), b = h;
  T ga = g0, gb = g1;  // the distance at the bracket's ends
  T wa = g0, wb = g1;  // the same, Illinois-weighted, for the secant
  State at_b = at_h;
  int kept = 0;  // which end stayed last time: -1 for a, +1 for b
  for (int iteration = 0; iteration < 200; ++iteration) {
    if (abs(gb) <= tolerance) {
      h = b;
      return at_b;
    }
    T c = b - wb * (b - a) / (wb - wa);
    if (!(c > a && c < b)) c = T(0.5) * (a + b);
    if (!(c > a && c < b)) {
      if (abs(gb - ga) <= T(kEventNoise) * abs(g1 - g0)) {
        h = b;
        return at_b;
      }
      std::ostringstream problem;
      problem << "the event's criterion jumps, its distance to the value going from " << ga << " to " << gb
              << " between adjacent times " << b << " s into a step of " << h
              << " s, so the event cannot be located to within " << tolerance;
      throw DomainError(problem.str(),
                        "shorten the phase's step or give it an adaptive integrator, and look for a discontinuity "
                        "in the model (a table that ends, an angle that wraps, a steering law that spins)");
    }
    const State at_c = advance(c);
    const T gc = distance(c, at_c);
    if ((gc < T(0)) == (gb < T(0))) {
      b = c;
      gb = wb = gc;
      at_b = at_c;
      if (kept == -1) wa = wa / T(2);
      kept = -1;
    } else {
      if (abs(gc) <= tolerance) {
        h = c;
        return at_c;
      }
      a = c;
      ga = wa = gc;
      if (kept == 1) wb = wb / T(2);
      kept = 1;
    }
  }
  std::ostringstream problem;
  problem << "the event iteration did not reach |error| <= " << tolerance << " (last error " << gb
          << " after a step of " << b << " s)";
  throw DomainError(problem.str(), "loosen SimulationOptions::event_tolerance, or shorten the phase's step");
}

/// \brief Finds the step `h` in (0, h] at which an event's distance `g` (criterion minus its
/// value) is within `tolerance`, given g0 at 0 and g1 at h of opposite signs. Each iterate is the
/// secant time-to-go of seed eq. 30 across the bracket; the Illinois modification (halving the
/// weight of an end kept twice) keeps the bracket and its convergence superlinear when the
/// criterion is curved. Convergence is judged on the criterion itself, never on a weight.
///
/// When the bracket closes to adjacent times before the tolerance is met, the criterion jumps
/// there. A jump within `kEventNoise` of |g1 - g0| is rounding, and the end past the crossing is
/// the event. A larger one is a discontinuity in the model or a step too long for the dynamics:
/// the event cannot be located, and that is an error.
/// \param advance `advance(c)` returns the state a time `c` into the step (a retaken step, or
/// the integrator's dense output)
/// \param distance `distance(c, state)` returns g at that state
/// \param at_h the state at `h`
/// \param h in: the step that bracketed the event; out: the step to the event
/// \return the state at the event. Throws `DomainError` at a jump, or after 200 iterations.
/// In dual numbers, `h` and the state then carry the derivatives of `detail::implicit_event`.
template <class State, class Advance, class Distance, Scalar T>
State find_event(const Advance& advance, const Distance& distance, const T& g0, const State& at_h, const T& g1,
                 const T& tolerance, T& h) {
  const T step = h;
  State at_event = locate_event(advance, distance, g0, at_h, g1, tolerance, h);
  if constexpr (is_dual<T>) {
    return detail::implicit_event<State>(advance, distance, step, h);
  } else {
    return at_event;
  }
}

}  // namespace post
