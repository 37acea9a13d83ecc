#pragma once
/// \file
/// \brief The attitude quaternion a 3DOF state integrates for body-rate steering (seed eq. 19:
/// `de/dt = 1/2 [E] omega`), POST's strapdown option: the channels give the body rates and the
/// attitude follows from them.

#include <concepts>

#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief The coefficients of `q_body_eci` (scalar first), carried in a 3DOF state whose model set
/// lists `IntegratedOutputs<BodyRateAttitude>` (vehicle/model_set.hpp). They are zero until a
/// phase that steers by body rates (`AttitudeAngles::body_rates`) starts them, and move only in
/// such phases; integration moves them off unit norm by its error, so `q_body_eci()` normalizes.
template <Scalar T>
struct BodyRateAttitude {
  typename Quaternion<Body, Eci, T>::Coefficients coefficients = Quaternion<Body, Eci, T>::Coefficients::Zero();

  /// \brief The attitude as a unit quaternion.
  Quaternion<Body, Eci, T> q_body_eci() const {
    return Quaternion<Body, Eci, T>(
        typename Quaternion<Body, Eci, T>::Coefficients(coefficients / coefficients.norm()));
  }

  /// \brief The attitude whose coefficients are `f` of those of `a` and `more...` (the
  /// integrators' one-pass combinations: integrate/rk4.hpp).
  template <class F, std::same_as<BodyRateAttitude>... More>
  friend BodyRateAttitude combine_members(const F& f, const BodyRateAttitude& a, const More&... more) {
    return {f(a.coefficients, more.coefficients...)};
  }
  friend BodyRateAttitude operator+(const BodyRateAttitude& a, const BodyRateAttitude& b) {
    return {a.coefficients + b.coefficients};
  }
  friend BodyRateAttitude operator-(const BodyRateAttitude& a, const BodyRateAttitude& b) {
    return {a.coefficients - b.coefficients};
  }
  friend BodyRateAttitude operator*(const BodyRateAttitude& a, const T& factor) { return {a.coefficients * factor}; }

  bool finite() const { return coefficients.allFinite(); }
};

/// \brief No integrated attitude (the default): an empty member of the state, which costs nothing.
struct NoBodyRateAttitude {
  template <class F, class... More>
  friend NoBodyRateAttitude combine_members(const F&, NoBodyRateAttitude, More...) {
    return {};
  }
  friend NoBodyRateAttitude operator+(NoBodyRateAttitude, NoBodyRateAttitude) { return {}; }
  friend NoBodyRateAttitude operator-(NoBodyRateAttitude, NoBodyRateAttitude) { return {}; }
  template <Scalar T>
  friend NoBodyRateAttitude operator*(NoBodyRateAttitude, const T&) {
    return {};
  }
  bool finite() const { return true; }
};

}  // namespace post
