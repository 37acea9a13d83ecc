#pragma once
/// \file
/// \brief An integrator's linear combination of states, member by member where the state
/// offers it.

namespace post {

/// \brief `f(x, more...)`: member by member where the state offers `combine_members(f, x,
/// more...)` (found by argument-dependent lookup; State3, State6), in one pass without an
/// intermediate state per operation, else on the whole states with their operators.
template <class State, class F, class... More>
State combine(const F& f, const State& x, const More&... more) {
  if constexpr (requires { combine_members(f, x, more...); })
    return combine_members(f, x, more...);
  else
    return f(x, more...);
}

}  // namespace post
