#pragma once
// The NESC 6-DOF verification check-cases 1-10 (NASA/TM-2015-218675; the set-up and the tools'
// results as ../shared/reference/nesc-6dof-check-cases.md gives them): a dropped sphere and a
// tumbling brick over the WGS-84 Earth with J2 or a round Earth, with drag, damping and winds,
// flown by the rigid-body simulator. Compiled once, in compiled_once/nesc_check_cases.cpp.

#include <string>
#include <vector>

namespace example::nesc {

/// One logged point of a case, in the check-cases' English units and names: geodetic altitude
/// and latitude, Earth-relative velocity in north-east-down axes, inertial body rates, and the
/// 3-2-1 yaw, pitch, roll of the body from north-east-down.
struct Point {
  double time_s;
  double altitude_ft;
  double latitude_deg;
  double longitude_deg;
  double v_north_fps;
  double v_east_fps;
  double v_down_fps;
  double p_deg_s;
  double q_deg_s;
  double r_deg_s;
  double yaw_deg;
  double pitch_deg;
  double roll_deg;
  double mach;
};

/// A flown case: its number and title, the points every 0.1 s from 0 to 30 s, and the rotational
/// invariants at the start and the end (the angular momentum's magnitude, slug ft^2/s, and the
/// rotational kinetic energy, ft lbf, from the body rates relative to the inertial frame).
struct Case {
  int number;
  std::string title;
  std::vector<Point> points;
  double angular_momentum_start;
  double angular_momentum_end;
  double rotational_energy_start;
  double rotational_energy_end;
};

/// The check-case `number` (1 to 10) flown by RK4 at `step` seconds (a divisor of 0.1 s).
/// Throws `post::InputError` for another number.
Case fly(int number, double step = 0.005);

/// The numbers of the cases `fly` knows.
inline constexpr int kFirstCase = 1;
inline constexpr int kLastCase = 10;

}  // namespace example::nesc
