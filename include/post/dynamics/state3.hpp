#pragma once
/// \file
/// \brief The integrated state of a 3DOF trajectory: ECI position, ECI velocity and mass.

#include <array>
#include <cmath>
#include <concepts>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/body_rate_attitude.hpp"
#include "post/vehicle/velocity_losses.hpp"

namespace post {

/// \brief Position (m) and velocity (m/s) in ECI and mass (kg), with the heat load and heating
/// indicator integrated alongside (J/m^2; they do not act on the motion) and, when `Losses` is
/// `VelocityLosses<T>`, the velocity losses (vehicle/velocity_losses.hpp; `NoVelocityLosses`
/// takes no space), when `Attitude` is `BodyRateAttitude<T>` the attitude quaternion of body-rate
/// steering (vehicle/body_rate_attitude.hpp; `NoBodyRateAttitude` takes no space), and the
/// vector-space operations an explicit integrator needs (the same layout serves as its derivative).
template <Scalar T, class Losses, class Attitude>
struct State3 {
  using scalar = T;

  Vector3<Eci, T> position;
  Vector3<Eci, T> velocity;
  T mass{};
  T heat_load{};          ///< integral of the heat rate
  T heating_indicator{};  ///< integral of q V_A (times the angle-of-attack factor)
  [[no_unique_address]] Losses losses{};
  [[no_unique_address]] Attitude attitude{};

  /// \brief The state whose every member is `f` of the same member of `a` and of `more...`: the
  /// vectors' components as Eigen objects (so `f` may return an expression), the scalars as
  /// scalars. An integrator's linear combination of states in one pass, with no state per
  /// operation (integrate/rk4.hpp).
  template <class F, std::same_as<State3>... More>
  friend State3 combine_members(const F& f, const State3& a, const More&... more) {
    State3 c;
    c.position.components() = f(a.position.components(), more.position.components()...);
    c.velocity.components() = f(a.velocity.components(), more.velocity.components()...);
    c.mass = f(a.mass, more.mass...);
    c.heat_load = f(a.heat_load, more.heat_load...);
    c.heating_indicator = f(a.heating_indicator, more.heating_indicator...);
    c.losses = combine_members(f, a.losses, more.losses...);
    c.attitude = combine_members(f, a.attitude, more.attitude...);
    return c;
  }

  friend State3 operator+(const State3& a, const State3& b) {
    return combine_members([](const auto& p, const auto& q) { return p + q; }, a, b);
  }
  friend State3 operator-(const State3& a, const State3& b) {
    return combine_members([](const auto& p, const auto& q) { return p - q; }, a, b);
  }
  friend State3 operator*(const State3& a, const T& factor) {
    return combine_members([&](const auto& p) { return p * factor; }, a);
  }

  /// \brief The components the error norms control: r, v, m, and the attitude's four
  /// coefficients where the state carries them (a coast turning by body rates feels no force, so
  /// the motion alone would not limit its steps). The heating and loss integrals follow the
  /// motion's accuracy and do not steer the step.
  auto components() const {
    if constexpr (std::same_as<Attitude, NoBodyRateAttitude>) {
      return std::array<T, 7>{position.x(), position.y(), position.z(), velocity.x(), velocity.y(), velocity.z(), mass};
    } else {
      const auto& q = attitude.coefficients;
      return std::array<T, 11>{position.x(), position.y(), position.z(), velocity.x(), velocity.y(), velocity.z(),
                               mass,         q[0],         q[1],         q[2],         q[3]};
    }
  }

  /// \brief True when every component is finite.
  bool finite() const {
    using std::isfinite;
    return position.components().allFinite() && velocity.components().allFinite() && isfinite(mass) &&
           isfinite(heat_load) && isfinite(heating_indicator) && losses.finite() && attitude.finite();
  }
};

}  // namespace post
