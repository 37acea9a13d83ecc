#pragma once
/// \file
/// \brief Fehlberg's 7(8) pair (RKF78).

#include <array>

#include "post/integrate/butcher_tableau.hpp"

namespace post {

/// \brief Fehlberg's 13-stage pair of orders 7 and 8 (E. Fehlberg, Classical fifth-, sixth-,
/// seventh-, and eighth-order Runge-Kutta formulas with stepsize control, NASA TR R-287, 1968),
/// propagating the eighth-order solution (local extrapolation, as boost::odeint's
/// runge_kutta_fehlberg78 does); the error is `y8 - y7 = h 41/840 (k12 + k13 - k1 - k11)`. The
/// pair has no continuous extension: its dense output is the cubic Hermite interpolant of the
/// step's ends and slopes, of third order.
struct Fehlberg78 {
  static constexpr ButcherTableau<13> tableau{
      .c = {0.0, 2.0 / 27.0, 1.0 / 9.0, 1.0 / 6.0, 5.0 / 12.0, 1.0 / 2.0, 5.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0, 1.0 / 3.0,
            1.0, 0.0, 1.0},
      .a = {{{},
             {2.0 / 27.0},
             {1.0 / 36.0, 1.0 / 12.0},
             {1.0 / 24.0, 0.0, 1.0 / 8.0},
             {5.0 / 12.0, 0.0, -25.0 / 16.0, 25.0 / 16.0},
             {1.0 / 20.0, 0.0, 0.0, 1.0 / 4.0, 1.0 / 5.0},
             {-25.0 / 108.0, 0.0, 0.0, 125.0 / 108.0, -65.0 / 27.0, 125.0 / 54.0},
             {31.0 / 300.0, 0.0, 0.0, 0.0, 61.0 / 225.0, -2.0 / 9.0, 13.0 / 900.0},
             {2.0, 0.0, 0.0, -53.0 / 6.0, 704.0 / 45.0, -107.0 / 9.0, 67.0 / 90.0, 3.0},
             {-91.0 / 108.0, 0.0, 0.0, 23.0 / 108.0, -976.0 / 135.0, 311.0 / 54.0, -19.0 / 60.0, 17.0 / 6.0,
              -1.0 / 12.0},
             {2383.0 / 4100.0, 0.0, 0.0, -341.0 / 164.0, 4496.0 / 1025.0, -301.0 / 82.0, 2133.0 / 4100.0, 45.0 / 82.0,
              45.0 / 164.0, 18.0 / 41.0},
             {3.0 / 205.0, 0.0, 0.0, 0.0, 0.0, -6.0 / 41.0, -3.0 / 205.0, -3.0 / 41.0, 3.0 / 41.0, 6.0 / 41.0, 0.0},
             {-1777.0 / 4100.0, 0.0, 0.0, -341.0 / 164.0, 4496.0 / 1025.0, -289.0 / 82.0, 2193.0 / 4100.0, 51.0 / 82.0,
              33.0 / 164.0, 12.0 / 41.0, 0.0, 1.0}}},
      .b = {0.0, 0.0, 0.0, 0.0, 0.0, 34.0 / 105.0, 9.0 / 35.0, 9.0 / 35.0, 9.0 / 280.0, 9.0 / 280.0, 0.0, 41.0 / 840.0,
            41.0 / 840.0},
      .e = {-41.0 / 840.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -41.0 / 840.0, 41.0 / 840.0, 41.0 / 840.0},
      .order = 8,
      .embedded_order = 7};

  static constexpr std::size_t dense_stages = 0;

  /// \brief The cubic Hermite interpolant at t0 + theta h of (x0, k1) and (x1, f1).
  template <class State, class Time>
  static State interpolate(const Time& theta, const Time& h, const State& x0, const State& x1,
                           const std::array<State, 13>& k, const State& f1, const std::array<State, 0>&) {
    const Time s = theta, s2 = s * s, s3 = s2 * s;
    return x0 * Time(Time(2) * s3 - Time(3) * s2 + Time(1)) + k[0] * Time(h * (s3 - Time(2) * s2 + s)) +
           x1 * Time(Time(3) * s2 - Time(2) * s3) + f1 * Time(h * (s3 - s2));
  }
};

}  // namespace post
