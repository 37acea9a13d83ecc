#pragma once
/// \file
/// \brief The Dormand-Prince 5(4) pair with its dense output (DOPRI5).

#include <array>
#include <cstddef>

#include "post/integrate/butcher_tableau.hpp"

namespace post {

/// \brief Dormand and Prince's 7-stage, first-same-as-last pair of orders 5 and 4 (J. Comput.
/// Appl. Math. 6, 1980), with Shampine's fourth-order continuous extension (Math. Comp. 46, 1986)
/// as Hairer's DOPRI5 evaluates it (Hairer, Norsett and Wanner, Solving ODEs I, 2nd ed., Table
/// II.5.2 and section II.6).
struct DormandPrince54 {
  static constexpr ButcherTableau<7> tableau{
      .c = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0},
      .a = {{{},
             {1.0 / 5.0},
             {3.0 / 40.0, 9.0 / 40.0},
             {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
             {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
             {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
             {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}}},
      .b = {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0},
      .e = {71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0},
      .order = 5,
      .embedded_order = 4,
      .first_same_as_last = true};

  /// The PI step-control exponent Hairer's DOPRI5 uses.
  static constexpr double pi_beta = 0.04;

  /// \brief x(t0 + theta h), 0 <= theta <= 1, from the step's start `x0`, end `x1` and stages `k`:
  /// `x0 + theta (r2 + (1 - theta) (r3 + theta (r4 + (1 - theta) r5)))` with `r2 = x1 - x0`,
  /// `r3 = h k1 - r2`, `r4 = r2 - h k7 - r3`, `r5 = h sum d_i k_i` (Hairer's CONTD5).
  static constexpr std::size_t dense_stages = 0;

  template <class State, class Time>
  static State interpolate(const Time& theta, const Time& h, const State& x0, const State& x1,
                           const std::array<State, 7>& k, const State&, const std::array<State, 0>&) {
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    const State r2 = x1 - x0;
    const State r3 = k[0] * h - r2;
    const State r4 = r2 - k[6] * h - r3;
    const State r5 = (k[0] * d1 + k[2] * d3 + k[3] * d4 + k[4] * d5 + k[5] * d6 + k[6] * d7) * h;
    const Time rest = Time(1) - theta;
    return x0 + (r2 + (r3 + (r4 + r5 * rest) * theta) * rest) * theta;
  }
};

}  // namespace post
