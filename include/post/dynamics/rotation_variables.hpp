#pragma once
/// \file
/// \brief The dictionary's `RotationVariables` that 3DOF and 6DOF compute alike: the quaternion
/// and relative Euler angles of an attitude, a stage's mass properties and moment coefficients.

#include <limits>
#include <optional>

#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/mass_properties.hpp"

namespace post {

/// \brief Sets the variables of the attitude `C_body_eci` at position `r` (ECI): its quaternion
/// `q_body_eci` (with q0 >= 0), and the relative Euler angles yaw, pitch and roll (3-2-1) of the
/// body from the geocentric north-east-down axes, POST's YAWR, PITR, ROLR.
template <Scalar T>
void attitude_variables(const Rotation<Body, Eci, T>& C_body_eci, const Vector3<Eci, T>& r, FlightVariables<T>& f) {
  const EulerAngles<T> e = euler_from_rotation<YawPitchRoll>(C_body_eci * geographic_from_eci(r).inverse());
  f.relative_yaw = e.first;
  f.relative_pitch = e.second;
  f.relative_roll = e.third;
  const auto q = Quaternion<Body, Eci, T>::from_rotation(C_body_eci).coefficients();
  f.quaternion_0 = q[0];
  f.quaternion_1 = q[1];
  f.quaternion_2 = q[2];
  f.quaternion_3 = q[3];
}

/// \brief Sets the dictionary's roll, yaw and pitch to the inertial Euler angles of `C_body_eci`
/// from the launch frame `C_launch_eci`: C_body_launch = R2(pitch) R3(yaw) R1(roll).
template <Scalar T>
void inertial_euler_variables(const Rotation<Body, Eci, T>& C_body_eci, const Rotation<Launch, Eci, T>& C_launch_eci,
                              FlightVariables<T>& f) {
  const EulerAngles<T> e = euler_from_rotation<RollYawPitch>(C_body_eci * C_launch_eci.inverse());
  f.roll = e.first;
  f.yaw = e.second;
  f.pitch = e.third;
}

/// \brief Sets the centre of mass and the moments and products of inertia (seed eq. 11: the
/// products are the integrals, the tensor's off-diagonal elements negated).
template <Scalar T>
void mass_property_variables(const MassPropertiesAt<T>& at, FlightVariables<T>& f) {
  f.center_of_mass_x = at.center_of_mass.x();
  f.center_of_mass_y = at.center_of_mass.y();
  f.center_of_mass_z = at.center_of_mass.z();
  f.inertia_xx = at.inertia(0, 0);
  f.inertia_yy = at.inertia(1, 1);
  f.inertia_zz = at.inertia(2, 2);
  f.inertia_xy = -at.inertia(0, 1);
  f.inertia_xz = -at.inertia(0, 2);
  f.inertia_yz = -at.inertia(1, 2);
}

/// \brief Sets every rotation variable and the flight control system's commands and jet thrust
/// to NaN: what an evaluation that does not compute them leaves.
template <Scalar T>
void clear_rotation_variables(FlightVariables<T>& f) {
  const T nan = T(std::numeric_limits<double>::quiet_NaN());
  f.body_roll_rate = f.body_pitch_rate = f.body_yaw_rate = nan;
  f.relative_roll_rate = f.relative_pitch_rate = f.relative_yaw_rate = nan;
  f.nondimensional_roll_rate = f.nondimensional_pitch_rate = f.nondimensional_yaw_rate = nan;
  f.relative_yaw = f.relative_pitch = f.relative_roll = nan;
  f.quaternion_0 = f.quaternion_1 = f.quaternion_2 = f.quaternion_3 = nan;
  f.roll_moment_coefficient = f.pitch_moment_coefficient = f.yaw_moment_coefficient = nan;
  f.roll_moment = f.pitch_moment = f.yaw_moment = nan;
  f.center_of_mass_x = f.center_of_mass_y = f.center_of_mass_z = nan;
  f.inertia_xx = f.inertia_yy = f.inertia_zz = f.inertia_xy = f.inertia_xz = f.inertia_yz = nan;
  f.attitude_error = nan;
  f.roll_command = f.pitch_command = f.yaw_command = f.reaction_control_thrust = nan;
}

/// \brief 3DOF's rotation variables in a full evaluation: the quaternion and relative Euler
/// angles of its attitude, the body rates where it steers by them (else NaN) and, where the stage
/// gives them, its mass properties at the mass `mass` and its moment coefficients (whose rate
/// terms read the body rates); the rest NaN.
template <Scalar T, class Stage>
void steered_rotation_variables(const Stage& stage, const T& mass, const Rotation<Body, Eci, T>& C_body_eci,
                                const Vector3<Eci, T>& r, const std::optional<Vector3<Body, T>>& body_rates,
                                FlightVariables<T>& f) {
  clear_rotation_variables(f);
  attitude_variables(C_body_eci, r, f);
  if (body_rates) {
    f.body_roll_rate = body_rates->x();
    f.body_pitch_rate = body_rates->y();
    f.body_yaw_rate = body_rates->z();
  }
  if (stage.mass_properties) mass_property_variables(stage.mass_properties->at(mass), f);
  if (stage.moments) {
    const auto c = stage.moments->coefficients(f);
    f.roll_moment_coefficient = c[0];
    f.pitch_moment_coefficient = c[1];
    f.yaw_moment_coefficient = c[2];
  }
}

}  // namespace post
