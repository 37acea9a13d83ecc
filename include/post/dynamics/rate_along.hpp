#pragma once
/// \file
/// \brief The rate of a quantity along the motion, for the dictionary's rates that have no
/// closed form (the heat rate's and the sensed acceleration's).

#include "post/core/scalar.hpp"

namespace post {

/// \brief The rate along the motion `f` (the state's derivative) at (t, x) of `value(t, x)`: the
/// central difference at (t +- d, x +- d f) with d = 1 ms, whose error d^2 value''' / 6 is far
/// below the models'.
template <Scalar T, class State, class Value>
T rate_along(const T& t, const State& x, const State& f, const Value& value) {
  const T d = T(1e-3);
  return (value(T(t + d), State(x + f * d)) - value(T(t - d), State(x - f * d))) / (T(2) * d);
}

}  // namespace post
