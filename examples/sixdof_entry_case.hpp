#pragma once
// The seed's Example 6: the Space Shuttle entry as a closed-loop 6DOF simulation, from the
// initial conditions of Figure 39's deck (152 488.89 ft, 8 734.53 ft/s, gamma_R -0.529 deg,
// azimuth 153.94 deg at 39.5009 N, 121.214 W, t = 1500 s; 182 986 lb; S = 2690 ft^2; DREFR,
// DREFP, DREFY 78.06, 39.57, 78.06 ft; relative Euler angles YAWR, PITR, ROLR 178.88212,
// 17.370592, 56.46 deg; RK4 at DT = 0.0625 s; the deck's spherical Earth MU, RE, OMEGA and the
// 1962 standard atmosphere) to the terminal area (2500 ft/s). Guidance commands an angle of
// attack falling with speed and a bank with two reversals; an entry autopilot flies them through
// the elevons (elevator and aileron) and the aft yaw jets. The seed gives neither aerodynamic nor
// mass-property data: the lift and drag are Betts's published Shuttle model, the rest a
// documented, plausible model (compiled_once/sixdof_entry.cpp). Compiled once.

#include <string>
#include <vector>

namespace example::sixdof_entry {

/// One logged point, in the deck's English units: the trajectory, the aerodynamic angles flown
/// and commanded, the body rates, the autopilot's attitude error and its effectors.
struct Point {
  double time_s;
  double altitude_ft;
  double relative_speed_fps;
  double mach;
  double dynamic_pressure_psf;
  double latitude_deg;
  double longitude_deg;
  double alpha_deg;
  double alpha_command_deg;
  double sideslip_deg;
  double bank_deg;
  double bank_command_deg;
  double p_deg_s;
  double q_deg_s;
  double r_deg_s;
  double attitude_error_deg;
  double elevator_deg;
  double aileron_deg;
  double yaw_jet_thrust_lbf;  ///< the aft yaw jets' thrust, positive firing to yaw right
  double weight_lb;
};

/// The flown entry: the points every `sample_interval` seconds (and at the events), and the
/// evaluations of the equations of motion the integration took (four per RK4 step).
struct Flight {
  std::vector<Point> points;
  long evaluations;
};

/// The entry flown by RK4 at `step` seconds, stored every `sample_interval` seconds.
Flight fly(double step = 0.0625, double sample_interval = 0.5);

/// The same entry in 3DOF: the guidance's attitude flown exactly (a perfect autopilot), the
/// effectors at rest; the body rates and effector fields are NaN.
Flight fly_steered(double step = 0.0625, double sample_interval = 0.5);

/// The deck's initial time and the terminal area's speed.
inline constexpr double kStartTime = 1500.0;         // s
inline constexpr double kTerminalSpeedFps = 2500.0;  // ft/s

}  // namespace example::sixdof_entry
