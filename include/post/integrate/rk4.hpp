#pragma once
/// \file
/// \brief The classical fourth-order Runge-Kutta step.

#include "post/core/scalar.hpp"
#include "post/integrate/butcher_tableau.hpp"
#include "post/integrate/state_combination.hpp"

namespace post {

/// \brief One step of the classical Runge-Kutta method (Kutta 1901):
/// `k1 = f(t, x)`, `k2 = f(t + h/2, x + h/2 k1)`, `k3 = f(t + h/2, x + h/2 k2)`,
/// `k4 = f(t + h, x + h k3)`, `x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)`.
/// \param rhs `rhs(t, x)` returns dx/dt, of the type of `x`
/// \param x a state with `x + y` and `x * scalar` (or `combine_members`)
template <Scalar T, class State, class Rhs>
State rk4_step(const Rhs& rhs, const T& t, const State& x, const T& h) {
  const T half = h / T(2);
  const T sixth = h / T(6);
  const auto along = [](const T& a) { return [a](const auto& y, const auto& k) { return y + k * a; }; };
  const State k1 = rhs(t, x);
  const State k2 = rhs(t + half, combine(along(half), x, k1));
  const State k3 = rhs(t + half, combine(along(half), x, k2));
  const State k4 = rhs(t + h, combine(along(h), x, k3));
  return combine([&](const auto& y, const auto& d1, const auto& d2, const auto& d3,
                     const auto& d4) { return y + (d1 + (d2 + d3) * T(2) + d4) * sixth; },
                 x, k1, k2, k3, k4);
}

/// \brief The same method as a tableau, for the generic steppers (`FixedStep<ClassicalRungeKutta4>`).
struct ClassicalRungeKutta4 {
  static constexpr ButcherTableau<4> tableau{.c = {0.0, 0.5, 0.5, 1.0},
                                             .a = {{{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}}},
                                             .b = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
                                             .order = 4};
};

}  // namespace post
