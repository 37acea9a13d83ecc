#pragma once
// The cases of simulator_ratios, and the two sides of each comparison. The composed simulators
// (composed.cpp) and the hand-written loops (hand_written.cpp) are compiled in their own
// translation units, so that neither side's inlining budget moves the other's instruction count.

#include <post/planet/post_standard_1962.hpp>
#include <post/vehicle/lift_drag_aerodynamics.hpp>

#include <array>

namespace sim_bench {

constexpr int kSteps = 2000;
constexpr double kStep3 = 0.05;  // s, the ascent's RK4 step
constexpr double kStep6 = 0.01;  // s, the rigid body's

using Ascent = std::array<double, 7>;  // r, v (ECI), m
using Rigid = std::array<double, 14>;  // r, v, m, q_body_eci, body rates

/// The sample ascent's first stage as the hand-written loop takes it: planet constants, the
/// launch frame, the pitch rate, the atmosphere and aerodynamic tables, the engine's numbers.
struct AscentData {
  double mu, a, b, omega;
  double launch[3][3];  // C_launch_eci
  double pitch_rate;    // rad/s, roll and yaw zero
  const post::PostStandard1962<>* atmosphere;
  const post::LiftDragAerodynamics<>* aerodynamics;
  double vacuum_thrust, exit_area, mass_flow;
};

/// A torque-free rigid body in point-mass gravity: mu, the inertia tensor and its inverse.
struct RigidData {
  double mu;
  double inertia[3][3];
  double inverse[3][3];
};

// composed.cpp: the cases' data and starts, and the simulators' RK4 loops (2000 steps).
AscentData ascent_data();
Ascent ascent_start();
Ascent composed_ascent();          // the simulator of the case's model set
Ascent composed_general_ascent();  // the simulator of every model
Ascent odeint_ascent();            // odeint's runge_kutta4 over the static simulator's right-hand side
RigidData rigid_data();
Rigid rigid_start();
Rigid composed_rigid();

// hand_written.cpp: the same physics over plain arrays.
Ascent hand_ascent(const AscentData& data, const Ascent& start);
Rigid hand_rigid(const RigidData& data, const Rigid& start);

}  // namespace sim_bench
