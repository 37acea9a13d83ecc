#pragma once
/// \file
/// \brief The attitude the steering channels' three angles set, by the angle set a phase names
/// (seed, "Steering"): inertial or relative Euler angles, or aerodynamic angles; or the body
/// rates the channels give instead (POST's first guidance type).

#include "post/core/error.hpp"
#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/steering.hpp"

namespace post {

/// \brief What the three steering channels (roll, yaw, pitch) set.
enum class AttitudeAngles {
  inertial_euler,  ///< from the inertial launch frame: C_body_launch = R2(pitch) R3(yaw) R1(roll)
  relative_euler,  ///< from the geographic (north-east-down) frame: C_body_G = R1(roll) R2(pitch) R3(yaw)
  /// The relative Euler angles with the yaw measured from the azimuth of the inertial velocity
  /// instead of north (POST's inertial velocity yaw reference, IGUID(13) = 3): zero yaw and
  /// pitch point along the velocity's horizontal part, so a yaw turns the thrust out of the plane.
  relative_euler_velocity_yaw,
  /// Bank, sideslip and angle of attack from the velocity relative to the air:
  /// C_body_wind = R2(alpha) R3(-beta) R1(bank), the wind axes with x along the velocity and
  /// z_wind in the vertical plane through it (pointing down) at zero bank.
  aerodynamic,
  inertial_aerodynamic,  ///< the same angles from the inertial velocity
  /// The channels give the body rates (rad/s, body axes, relative to inertial space): roll p
  /// about x_B, yaw r about z_B, pitch q about y_B; the attitude is the quaternion the state
  /// integrates (seed eq. 19, vehicle/body_rate_attitude.hpp), which the model set must list
  /// (`IntegratedOutputs<BodyRateAttitude>`). It starts from `PhaseInput::body_attitude`, else
  /// from the attitude in force at the phase's start event. 3DOF only.
  body_rates,
};

/// \brief An attitude as inertial Euler angles from the launch frame (rad), as
/// `AttitudeAngles::inertial_euler` reads them: C_body_launch = R2(pitch) R3(yaw) R1(roll).
template <Scalar T>
struct InertialAttitude {
  T roll{};
  T yaw{};
  T pitch{};
};

/// \brief `C_body_eci` from the channels' angles (rad) as `angles` says: inertial Euler angles
/// from the launch frame `C_launch_eci`, relative Euler angles from the geographic axes at `r`,
/// the same with the yaw from the inertial velocity's azimuth,
/// or bank, sideslip and angle of attack from the wind axes of the velocity relative to the air
/// (`v_air`) or of the inertial velocity `v` (all ECI). Body rates set no attitude by themselves:
/// an `InputError` (the dynamics integrate theirs).
template <Scalar T>
[[gnu::always_inline]] inline Rotation<Body, Eci, T> steered_attitude(
    AttitudeAngles angles, const T& roll, const T& yaw, const T& pitch, const Rotation<Launch, Eci, T>& C_launch_eci,
    const Vector3<Eci, T>& r, const Vector3<Eci, T>& v, const Vector3<Eci, T>& v_air) {
  switch (angles) {
    case AttitudeAngles::inertial_euler:
      return body_from_eci(roll, yaw, pitch, C_launch_eci);
    case AttitudeAngles::relative_euler:
      return rotation_from_euler<YawPitchRoll, Body>(EulerAngles<T>{yaw, pitch, roll}, geographic_from_eci(r));
    case AttitudeAngles::relative_euler_velocity_yaw: {
      const auto heading = heading_axes(r, v);
      if (!heading) {
        throw DomainError("the inertial velocity is zero or vertical, so it gives no yaw reference",
                          "measure the yaw from north (AttitudeAngles::relative_euler) until the vehicle moves "
                          "off the vertical");
      }
      return rotation_from_euler<YawPitchRoll, Body>(EulerAngles<T>{yaw, pitch, roll}, *heading);
    }
    case AttitudeAngles::aerodynamic:
      return body_from_eci(roll, T(-yaw), pitch, wind_from_eci(v_air, r));
    case AttitudeAngles::inertial_aerodynamic:
      return body_from_eci(roll, T(-yaw), pitch, wind_from_eci(v, r));
    case AttitudeAngles::body_rates:
      throw InputError("body rates give the attitude's rate, not an attitude",
                       "command angles here (inertial or relative Euler, aerodynamic); body rates steer 3DOF phases");
  }
  throw InputError("unknown attitude angles", "use one of AttitudeAngles");
}

}  // namespace post
