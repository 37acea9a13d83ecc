#pragma once
/// \file
/// \brief The integrated state of a rigid-body (6DOF) trajectory: the 3DOF state, the attitude
/// quaternion, the body rates and the flight control system's states.

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief Position (m) and velocity (m/s) in ECI, mass (kg), the heat load and heating indicator
/// (J/m^2), the attitude quaternion `q_body_eci` (scalar first, seed eq. 19) and the body rates
/// `omega` (rad/s, body axes, of the body relative to the inertial frame), with the vector-space
/// operations of an explicit integrator (the same layout serves as its derivative), and the `K`
/// states of the flight control system (actuator positions and rates: dynamics/actuator.hpp),
/// integrated with the vehicle's so that events and restarts find them exact. The quaternion is
/// kept as its four coefficients: integration moves it off unit norm by the integration error,
/// so `q_body_eci()` normalizes it where it is used.
template <Scalar T, std::size_t K>
struct State6 {
  using scalar = T;
  using Coefficients = typename Quaternion<Body, Eci, T>::Coefficients;

  Vector3<Eci, T> position;
  Vector3<Eci, T> velocity;
  T mass{};
  T heat_load{};
  T heating_indicator{};
  Coefficients attitude = Coefficients(T(1), T(0), T(0), T(0));  ///< q_body_eci (q0, q1, q2, q3)
  Vector3<Body, T> body_rates;                                   ///< p, q, r
  [[no_unique_address]] std::array<T, K> controls{};             ///< the flight control system's

  /// \brief The attitude as a unit quaternion.
  Quaternion<Body, Eci, T> q_body_eci() const { return Quaternion<Body, Eci, T>(attitude).normalized(); }

  /// \brief The state whose every member is `f` of the same member of `a` and of `more...`: the
  /// vectors' components as Eigen objects (so `f` may return an expression), the scalars as
  /// scalars. An integrator's linear combination of states in one pass, with no state per
  /// operation (integrate/rk4.hpp).
  template <class F, std::same_as<State6>... More>
  friend State6 combine_members(const F& f, const State6& a, const More&... more) {
    State6 c;
    c.position.components() = f(a.position.components(), more.position.components()...);
    c.velocity.components() = f(a.velocity.components(), more.velocity.components()...);
    c.mass = f(a.mass, more.mass...);
    c.heat_load = f(a.heat_load, more.heat_load...);
    c.heating_indicator = f(a.heating_indicator, more.heating_indicator...);
    c.attitude = f(a.attitude, more.attitude...);
    c.body_rates.components() = f(a.body_rates.components(), more.body_rates.components()...);
    for (std::size_t i = 0; i < K; ++i)
      c.controls[i] = f(a.controls[i], more.controls[i]...);
    return c;
  }

  friend State6 operator+(const State6& a, const State6& b) {
    return combine_members([](const auto& p, const auto& q) { return p + q; }, a, b);
  }
  friend State6 operator-(const State6& a, const State6& b) {
    return combine_members([](const auto& p, const auto& q) { return p - q; }, a, b);
  }
  friend State6 operator*(const State6& a, const T& factor) {
    return combine_members([&](const auto& p) { return p * factor; }, a);
  }

  /// \brief The components (r, v, m, q, omega and the controls') the error norms control.
  std::array<T, 14 + K> components() const {
    std::array<T, 14 + K> c{position.x(), position.y(),   position.z(),   velocity.x(),  velocity.y(),
                            velocity.z(), mass,           attitude[0],    attitude[1],   attitude[2],
                            attitude[3],  body_rates.x(), body_rates.y(), body_rates.z()};
    for (std::size_t i = 0; i < K; ++i)
      c[14 + i] = controls[i];
    return c;
  }

  /// \brief True when every component is finite.
  bool finite() const {
    using std::isfinite;
    return position.components().allFinite() && velocity.components().allFinite() && isfinite(mass) &&
           isfinite(heat_load) && isfinite(heating_indicator) && attitude.allFinite() &&
           body_rates.components().allFinite() && controls_finite();
  }

 private:
  bool controls_finite() const {
    using std::isfinite;
    for (const T& c : controls)
      if (!isfinite(c)) return false;
    return true;
  }
};

}  // namespace post
