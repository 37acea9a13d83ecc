#pragma once
/// \file
/// \brief Explicit Runge-Kutta steps driven by a compile-time Butcher tableau: the stage sums are
/// unrolled and zero coefficients cost nothing.

#include <array>
#include <concepts>
#include <cstddef>
#include <utility>

#include "post/integrate/butcher_tableau.hpp"

namespace post {

/// \brief A method: a type with a `static constexpr ButcherTableau<S> tableau`.
template <class M>
concept RungeKuttaMethod = requires {
  { M::tableau.stages } -> std::convertible_to<std::size_t>;
  M::tableau.a;
  M::tableau.b;
};

namespace detail {

template <class M, std::size_t Row>
struct RowOfA {
  static constexpr double at(std::size_t j) { return M::tableau.a[Row][j]; }
};
template <class M>
struct Weights {
  static constexpr double at(std::size_t j) { return M::tableau.b[j]; }
};
template <class M>
struct ErrorWeights {
  static constexpr double at(std::size_t j) { return M::tableau.e[j]; }
};

/// `partial + sum_{j = J}^{End - 1} W_j k_j`, the zero W_j left out at compile time.
template <class W, std::size_t J, std::size_t End, class State, std::size_t N>
State accumulate(const State& partial, const std::array<State, N>& k) {
  if constexpr (J == End) {
    return partial;
  } else if constexpr (W::at(J) == 0.0) {
    return accumulate<W, J + 1, End>(partial, k);
  } else {
    return accumulate<W, J + 1, End>(State(partial + k[J] * W::at(J)), k);
  }
}

/// `sum_{j = J}^{End - 1} W_j k_j`; at least one W_j must be nonzero.
template <class W, std::size_t J, std::size_t End, class State, std::size_t N>
State weighted_sum(const std::array<State, N>& k) {
  static_assert(J < End, "a tableau row of zeros");
  if constexpr (W::at(J) == 0.0) {
    return weighted_sum<W, J + 1, End>(k);
  } else {
    return accumulate<W, J + 1, End>(State(k[J] * W::at(J)), k);
  }
}

}  // namespace detail

/// \brief The stage derivatives `k_i = f(t + c_i h, x + h sum_j a_ij k_j)` for i >= 1, with
/// `k[0] = f(t, x)` already set; the time `Time` is the scalar of the state (double by default).
template <RungeKuttaMethod M, class Rhs, class State, class Time, std::size_t S = M::tableau.stages>
void runge_kutta_stages(const Rhs& f, const Time& t, const State& x, const Time& h, std::array<State, S>& k) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((k[I + 1] = f(Time(t + Time(M::tableau.c[I + 1]) * h),
                   State(x + detail::weighted_sum<detail::RowOfA<M, I + 1>, 0, I + 1>(k) * h))),
     ...);
  }
  (std::make_index_sequence<S - 1>{});
}

/// \brief `x + h sum_i b_i k_i`.
template <RungeKuttaMethod M, class State, class Time, std::size_t S = M::tableau.stages>
State runge_kutta_solution(const State& x, const Time& h, const std::array<State, S>& k) {
  return x + detail::weighted_sum<detail::Weights<M>, 0, S>(k) * h;
}

/// \brief `h sum_i e_i k_i`, the difference between the solution and the embedded one.
template <RungeKuttaMethod M, class State, class Time, std::size_t S = M::tableau.stages>
State runge_kutta_error(const Time& h, const std::array<State, S>& k) {
  return detail::weighted_sum<detail::ErrorWeights<M>, 0, S>(k) * h;
}

/// \brief A fixed-step stepper of method `M`: `step(f, t, x, h)` returns x(t + h), with `f(t, x)`
/// returning dx/dt of the type of `x` (which needs `x + y` and `x * double`).
template <RungeKuttaMethod M>
struct FixedStep {
  using method = M;
  static constexpr int order = M::tableau.order;
  static constexpr std::size_t evaluations_per_step = M::tableau.stages;

  template <class Rhs, class State, class Time>
  State step(const Rhs& f, const Time& t, const State& x, const Time& h) const {
    std::array<State, M::tableau.stages> k;
    k[0] = f(t, x);
    runge_kutta_stages<M>(f, t, x, h, k);
    return runge_kutta_solution<M>(x, h, k);
  }
};

}  // namespace post
