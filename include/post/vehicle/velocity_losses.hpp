#pragma once
/// \file
/// \brief The velocity losses of seed Table 10 (POST's NPC(25)), integrated with the state: the
/// ideal velocity and what thrust misdirection, back pressure, drag and gravity take from it, in
/// the inertial and the Earth-relative frame.
///
/// Along the unit vector u of the velocity (inertial v, or relative v_R = v - w x r), the speed
/// changes at `d|v|/dt = u . a`, with a = (F_T + F_A)/m + g the inertial acceleration (F_T the
/// thrust, F_A the aerodynamic force, g gravity and any ground reaction). Split into
///   ideal velocity      dV_I/dt  = S / m            (S: the engines' thrust magnitudes, vacuum for rockets)
///   pressure loss       dV_P/dt  = P / m            (P: the rockets' thrust back pressure takes, p sum A_e)
///   thrust-vector loss  dV_TV/dt = (S - P - F_T . u) / m
///   drag loss           dV_D/dt  = -F_A . u / m
///   gravity loss        dV_G/dt  = -(a - (F_T + F_A)/m) . u       (inertial)
///                       dV_GR/dt = -(a - (F_T + F_A)/m - w x (w x r)) . u_R  (relative: the centrifugal term;
///                                                                           Coriolis is normal to v_R)
/// so that `V_I - V_P - V_TV - V_D - V_G = |v| - |v_0|` in each frame, to the integration's accuracy.
/// At zero speed u is the direction the acceleration starts the motion in. An impulsive burn of
/// dV adds dV to the ideal velocity and `dV - (|v+| - |v-|)` to each frame's thrust-vector loss.

#include <cmath>
#include <concepts>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief The integrals of the velocity losses (m/s), carried in a 3DOF state whose model set
/// lists `IntegratedOutputs<VelocityLosses>` (vehicle/model_set.hpp), and their rates. The
/// dictionary reads them as `ideal_velocity`, `pressure_loss`, ... (NaN in other simulators).
template <Scalar T>
struct VelocityLosses {
  T ideal_velocity{};               ///< integral of S / m
  T pressure_loss{};                ///< integral of P / m (the same in both frames)
  T thrust_vector_loss{};           ///< inertial
  T drag_loss{};                    ///< inertial
  T gravity_loss{};                 ///< inertial
  T relative_thrust_vector_loss{};  ///< Earth-relative
  T relative_drag_loss{};           ///< Earth-relative
  T relative_gravity_loss{};        ///< Earth-relative

  /// \brief The losses whose every integral is `f` of the same integral of `a` and `more...`
  /// (the integrators' one-pass combinations: integrate/rk4.hpp).
  template <class F, std::same_as<VelocityLosses>... More>
  friend VelocityLosses combine_members(const F& f, const VelocityLosses& a, const More&... more) {
    return {f(a.ideal_velocity, more.ideal_velocity...),
            f(a.pressure_loss, more.pressure_loss...),
            f(a.thrust_vector_loss, more.thrust_vector_loss...),
            f(a.drag_loss, more.drag_loss...),
            f(a.gravity_loss, more.gravity_loss...),
            f(a.relative_thrust_vector_loss, more.relative_thrust_vector_loss...),
            f(a.relative_drag_loss, more.relative_drag_loss...),
            f(a.relative_gravity_loss, more.relative_gravity_loss...)};
  }
  friend VelocityLosses operator+(const VelocityLosses& a, const VelocityLosses& b) {
    return combine_members([](const T& p, const T& q) { return p + q; }, a, b);
  }
  friend VelocityLosses operator-(const VelocityLosses& a, const VelocityLosses& b) {
    return combine_members([](const T& p, const T& q) { return p - q; }, a, b);
  }
  friend VelocityLosses operator*(const VelocityLosses& a, const T& factor) {
    return combine_members([&](const T& p) { return p * factor; }, a);
  }

  bool finite() const {
    using std::isfinite;
    return isfinite(ideal_velocity) && isfinite(pressure_loss) && isfinite(thrust_vector_loss) && isfinite(drag_loss) &&
           isfinite(gravity_loss) && isfinite(relative_thrust_vector_loss) && isfinite(relative_drag_loss) &&
           isfinite(relative_gravity_loss);
  }
};

/// \brief No velocity losses (the default): an empty member of the state, which costs nothing.
struct NoVelocityLosses {
  template <class F, class... More>
  friend NoVelocityLosses combine_members(const F&, NoVelocityLosses, More...) {
    return {};
  }
  friend NoVelocityLosses operator+(NoVelocityLosses, NoVelocityLosses) { return {}; }
  friend NoVelocityLosses operator-(NoVelocityLosses, NoVelocityLosses) { return {}; }
  template <Scalar T>
  friend NoVelocityLosses operator*(NoVelocityLosses, const T&) {
    return {};
  }
  bool finite() const { return true; }
};

/// \brief What the loss rates are computed from, all in ECI and SI.
template <Scalar T>
struct LossRateInputs {
  Vector3<Eci, T> position;
  Vector3<Eci, T> velocity;
  Vector3<Eci, T> acceleration;  ///< the inertial acceleration, ground reaction included
  Vector3<Eci, T> thrust;        ///< F_T, N
  Vector3<Eci, T> aerodynamic;   ///< F_A, N
  T mass{};                      ///< kg
  T ideal_thrust{};              ///< S, N
  T pressure_thrust{};           ///< P, N
  T rotation_rate{};             ///< the planet's, rad/s about z
};

namespace detail {

/// The unit vector of `v`, or at zero speed of `a` (the direction the motion starts in), or zero.
template <Scalar T>
Vector3<Eci, T> direction_of_motion(const Vector3<Eci, T>& v, const Vector3<Eci, T>& a) {
  const T speed = v.norm();
  if (speed > T(0)) return v / speed;
  const T size = a.norm();
  return size > T(0) ? a / size : Vector3<Eci, T>();
}

}  // namespace detail

/// \brief The rates of the velocity losses (m/s^2), the equations of this file's header.
template <Scalar T>
VelocityLosses<T> velocity_loss_rates(const LossRateInputs<T>& in) {
  const Vector3<Eci, T> w{T(0), T(0), in.rotation_rate};
  const Vector3<Eci, T> centrifugal = cross(w, cross(w, in.position));
  const Vector3<Eci, T> other = in.acceleration - (in.thrust + in.aerodynamic) / in.mass;  // gravity, reaction
  const Vector3<Eci, T> u = detail::direction_of_motion(in.velocity, in.acceleration);
  const Vector3<Eci, T> u_r =
      detail::direction_of_motion(in.velocity - cross(w, in.position), in.acceleration - centrifugal);
  const T ideal = in.ideal_thrust / in.mass, pressure = in.pressure_thrust / in.mass;
  const T net = ideal - pressure;
  return {ideal,
          pressure,
          net - dot(in.thrust, u) / in.mass,
          -dot(in.aerodynamic, u) / in.mass,
          -dot(other, u),
          net - dot(in.thrust, u_r) / in.mass,
          -dot(in.aerodynamic, u_r) / in.mass,
          -dot(other - centrifugal, u_r)};
}

/// \brief `losses` after an impulsive burn of `delta_v` (m/s) took the velocity from `before`
/// to `after` at `position`, with the planet turning at `rotation_rate`.
template <Scalar T>
VelocityLosses<T> after_impulse(VelocityLosses<T> losses, const T& delta_v, const Vector3<Eci, T>& position,
                                const Vector3<Eci, T>& before, const Vector3<Eci, T>& after, const T& rotation_rate) {
  const Vector3<Eci, T> w_r = cross(Vector3<Eci, T>{T(0), T(0), rotation_rate}, position);
  losses.ideal_velocity += delta_v;
  losses.thrust_vector_loss += delta_v - (after.norm() - before.norm());
  losses.relative_thrust_vector_loss += delta_v - ((after - w_r).norm() - (before - w_r).norm());
  return losses;
}

}  // namespace post
