#pragma once
/// \file
/// \brief A 6DOF attitude autopilot that tracks the attitude the phase's steering laws command
/// (the 3DOF steering as guidance, navigation perfect), through an ideal moment.

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/flight_control.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/mass_properties.hpp"

namespace post {

/// \brief No autopilot: the rigid body turns under its moments alone, and phases give no
/// steering (the default of `RigidBody6`).
struct NoAutopilot {};

/// \brief The attitude error `phi` (rad, body axes) that turns the body axes `C_body_eci` into
/// the commanded ones `C_command_eci`: the rotation vector of `C_command_body = C_command_eci
/// C_body_eci^T` (a frame rotation, `C ≈ I - [phi x]` when small), exact at any angle below pi.
template <Scalar T>
Vector3<Body, T> attitude_error(const Rotation<Body, Eci, T>& C_command_eci, const Rotation<Body, Eci, T>& C_body_eci) {
  using std::acos;
  using std::sin;
  const Eigen::Matrix<T, 3, 3> C = C_command_eci.matrix() * C_body_eci.matrix().transpose();
  const Eigen::Matrix<T, 3, 1> skew((C(1, 2) - C(2, 1)) / T(2), (C(2, 0) - C(0, 2)) / T(2), (C(0, 1) - C(1, 0)) / T(2));
  const T cosine = (C.trace() - T(1)) / T(2);
  const T angle = acos(cosine < T(-1) ? T(-1) : cosine > T(1) ? T(1) : cosine);
  const T s = sin(angle);
  return Vector3<Body, T>(s > T(1e-12) ? Eigen::Matrix<T, 3, 1>(skew * (angle / s)) : skew);
}

/// \brief A proportional-derivative attitude autopilot with an ideal moment generator (a lag-free,
/// unlimited moment source: reaction control in its simplest model). Each body axis is made the
/// second-order system `phi'' + 2 zeta w_n phi' + w_n^2 phi = 0` about the commanded attitude:
/// the commanded moment is `M_c = I (w_n^2 phi - 2 zeta w_n (omega - omega_c)) + omega x I omega +
/// I' omega - M`, cancelling the gyroscopic and inertia-rate terms and the vehicle's own moment
/// `M`, with `phi` the `attitude_error`, `omega` the body rates relative to the inertial frame and
/// `omega_c` the commanded attitude's rate where `rate` feeds it forward (else zero: a steering
/// law turning at rate `rho` is followed with the steady lag `2 zeta rho / w_n`; fed forward, the
/// lag vanishes). Per axis: roll (x), pitch (y), yaw (z). A `FlightControl`
/// without states or effectors; its channel commands in the dictionary are the commanded moment
/// (N m).
template <Scalar T>
struct AttitudeAutopilot {
  static constexpr std::size_t states = 0;

  Vector3<Body, T> natural_frequency = Vector3<Body, T>(T(10), T(10), T(10));  ///< w_n, rad/s
  Vector3<Body, T> damping_ratio = Vector3<Body, T>(T(0.7), T(0.7), T(0.7));   ///< zeta
  CommandRate rate = CommandRate::ignored;

  CommandRate command_rate() const { return rate; }

  /// \brief Throws `InputError` unless the frequencies are positive and the damping ratios
  /// non-negative, all finite.
  const AttitudeAutopilot& validate() const {
    using std::isfinite;
    for (int i = 0; i < 3; ++i) {
      const T w = natural_frequency.components()[i], z = damping_ratio.components()[i];
      if (!(isfinite(w) && w > T(0) && isfinite(z) && z >= T(0))) {
        std::ostringstream problem;
        problem << "the attitude autopilot's axis " << i << " (roll, pitch, yaw) has natural frequency " << w
                << " rad/s and damping ratio " << z;
        throw InputError(problem.str(), "give a positive natural frequency (rad/s) and a damping ratio >= 0");
      }
    }
    return *this;
  }

  /// \brief The commanded moment (N m, body axes) for attitude error `phi`, body rates `omega`,
  /// the commanded attitude's rate `omega_c`, the mass properties `mass` at the mass rate
  /// `mass_rate` (kg/s) and the vehicle's own moment `moment`.
  Vector3<Body, T> command(const Vector3<Body, T>& phi, const Vector3<Body, T>& omega, const Vector3<Body, T>& omega_c,
                           const MassPropertiesAt<T>& mass, const T& mass_rate, const Vector3<Body, T>& moment) const {
    const auto& w = omega.components();
    const Eigen::Matrix<T, 3, 1> wn = natural_frequency.components();
    const Eigen::Matrix<T, 3, 1> acceleration =
        wn.cwiseProduct(wn).cwiseProduct(phi.components()) -
        (T(2) * damping_ratio.components().cwiseProduct(wn)).cwiseProduct(w - omega_c.components());
    Eigen::Matrix<T, 3, 1> commanded = mass.inertia * acceleration + w.cross(mass.inertia * w) - moment.components();
    if (mass.varies) commanded += (mass.inertia_per_mass * w) * mass_rate;
    return Vector3<Body, T>(commanded);
  }

  std::array<T, 0> initial_controls() const { return {}; }

  /// \brief No effectors: nothing acts before the forces.
  ControlEffect<T> effect(const std::array<T, 0>&, const MassPropertiesAt<T>&, FlightVariables<T>&) const { return {}; }

  /// \brief The commanded moment for `in`, recorded as the channel commands when `full`.
  ControlResponse<T, 0> respond(const ControlInputs<T>& in, const std::array<T, 0>&, FlightVariables<T>& known,
                                bool full) const {
    const Vector3<Body, T> moment =
        command(in.attitude_error, in.body_rates, in.command_rate, in.mass, in.mass_rate, in.moment);
    if (full) {
      known.roll_command = moment.x();
      known.pitch_command = moment.y();
      known.yaw_command = moment.z();
    }
    return {moment, {}};
  }
};

}  // namespace post
