#pragma once
// The seed's Example 4, hypersonic aircraft point performance: the cruise altitude, speed and
// angle of attack that maximize the cruise speed subject to dV_R/dt = 0 and d gamma_R/dt = 0,
// evaluated at one instant (a zero-length phase: its end criterion is zero time since its start,
// POST's "zero-length event"). Shared by examples/cruise_point_performance.cpp and
// tests/optimize/cruise_point_performance.test.cpp.
//
// From the seed's deck (Figure 36): gross weight 27 500 lb with 9 000 lb of propellant, reference
// area 569.2 ft^2, one engine whose thrust-coefficient table (TVC1T) and fuel-flow table (WD1T,
// read as specific fuel consumption in lb/(lb s)) are in Mach number; the start at the equator,
// heading east, level, at the $SEARCH block's guess (90 000 ft, 4 500 ft/s, 10 deg). The deck's
// aerodynamic tables and the area its thrust coefficient refers to were lost in scanning, and its
// JPL 32-1306 Earth constants are not in the seed; each choice made instead is marked "Our
// choice" below.

#include <post/optimize.hpp>
#include <post/planet.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "compiled_once.hpp"
#include "english_units.hpp"

namespace cruise_point_performance {

using namespace example::english;
const double kDegree = post::kRadiansPerDegree<double>;  // rad

/// Our choice: the ramjet's capture area, to which its thrust coefficient refers (T = C_T q A).
/// 16 ft^2 puts the maximum cruise speed near the seed's 4 536 ft/s.
constexpr double kCaptureAreaFt2 = 16.0;

/// The ramjet of the deck: C_T (TVC1T) and sfc (WD1T, 1/s, i.e. lb of fuel per lb of thrust per
/// second) in Mach number. Above Mach 4.65, the deck's last point, C_T goes on falling along its
/// last interval (our choice: clamping it would let the engine outrun its inlet), reaching zero
/// at Mach 5.55.
inline post::Ramjet<> ramjet() {
  const std::vector<double> thrust_mach{2.5, 3.0, 3.5, 4.0, 4.25, 4.40, 4.50, 4.60, 4.65};
  const std::vector<double> thrust_coefficient{1.33, 1.32, 1.27, 1.19, 1.13, 1.08, 1.03, 0.95, 0.90};
  const std::vector<double> fuel_mach{2.5, 3.0, 3.5, 4.0, 4.5, 4.65};
  std::vector<double> sfc{6.390e-4, 6.364e-4, 6.457e-4, 6.344e-4, 6.311e-4, 6.667e-4};
  for (double& s : sfc)
    s /= kStandardGravity;  // 1 lb/(lbf s) = 1/g0 kg/(N s)
  return {.thrust_coefficient = post::Table<1>(thrust_mach, thrust_coefficient,
                                               {.out_of_range = post::OutOfRange::extrapolate, .name = "TVC1T"}),
          .fuel_consumption = post::Table<1>(fuel_mach, sfc, {.name = "WD1T"}),
          .reference_area = kCaptureAreaFt2 * kSquareFoot};
}

/// Our choice of aerodynamics, a representative lifting body: C_L = C_L_alpha(M) alpha with the
/// supersonic slope C_L_alpha = 3 / sqrt(M^2 - 1) per rad, and the drag polar
/// C_D = C_D0(M) + K(M) C_L^2 with C_D0 = 0.018 + 0.03 / M. K(M) is the one aerodynamic table of
/// the deck whose values survived the scan (0.39 at Mach 2 down to 0.287 at Mach 6 and beyond;
/// its name did not survive): we read it as the drag-due-to-lift factor, which it resembles.
/// Tabulated every 2 deg and every half Mach number, interpolated cubically: exact in alpha,
/// smooth in Mach.
inline post::LiftDragAerodynamics<> aerodynamics() {
  const post::Table<1> induced_drag_factor({2.0, 3.0, 4.0, 5.0, 6.0, 100.0}, {0.39, 0.35, 0.317, 0.297, 0.287, 0.287});
  std::vector<double> alpha, mach;
  for (int a = -4; a <= 20; a += 2)
    alpha.push_back(a * kDegree);
  for (int m = 4; m <= 14; ++m)
    mach.push_back(0.5 * m);
  std::vector<double> lift, drag;
  for (const double a : alpha) {
    for (const double m : mach) {
      const double lift_coefficient = 3.0 / std::sqrt(m * m - 1.0) * a;
      lift.push_back(lift_coefficient);
      drag.push_back(0.018 + 0.03 / m + induced_drag_factor(m) * lift_coefficient * lift_coefficient);
    }
  }
  const post::TableOptions<double> cubic{.interpolation = post::Interpolation::cubic};
  return post::LiftDragAerodynamics<>(569.2 * kSquareFoot, post::Table<2>({alpha, mach}, drag, cubic),
                                      post::Table<2>({alpha, mach}, lift, cubic));
}

/// The deck's guess for the controls: altitude (ft), relative speed (ft/s), angle of attack (deg).
struct Guess {
  double altitude_ft = 90000.0;
  double speed_ft_s = 4500.0;
  double alpha_deg = 10.0;
};

/// Level flight heading east over the equator at the guess.
inline post::LaunchSite<> start(const Guess& guess = {}) {
  return {.altitude = guess.altitude_ft * kFoot,
          .relative_speed = guess.speed_ft_s * kFoot,
          .relative_heading = 90.0 * kDegree};
}

using Simulator = example::EntrySimulator;

/// Our choice of Earth: POST's default 1960 Fisher Earth with the 1962 U.S. Standard Atmosphere.
inline Simulator simulator(const Guess& guess = {}) {
  return {post::planets::fisher_1960(), post::UsStandard1962<>(), start(guess)};
}

/// The zero-length phase: the vehicle at full throttle and constant angle of attack, ending at
/// zero time since it began.
inline std::vector<post::PhaseInput<>> phases(const Guess& guess = {}) {
  const double gross = 27500.0 * kPoundMass, propellant = 9000.0 * kPoundMass;
  return {{.name = "cruise_point",
           .stage = post::Stage<>{gross - propellant, propellant, {ramjet()}, aerodynamics()},
           .attitude = post::AttitudeAngles::aerodynamic,
           .pitch = post::SteeringPolynomial<>{guess.alpha_deg * kDegree, {}},
           .yaw = post::SteeringPolynomial<>{0.0, {}},
           .roll = post::SteeringPolynomial<>{0.0, {}},
           .end = {"time_since_event", 0.0}}};
}

/// The $SEARCH block: maximize V_R subject to dV_R/dt = 0 (within 0.001 ft/s^2) and
/// d gamma_R/dt = 0 (within 0.001 deg/s), by altitude, speed and angle of attack.
inline post::SearchFormulation formulation(const Guess& guess = {}) {
  post::SearchFormulation search;
  search.controls = {
      {.name = "altitude_ft",
       .handle = post::control::Start{&post::LaunchSite<>::altitude},
       .initial = guess.altitude_ft,
       .perturbation = 1.0,
       .unit = kFoot,
       .scale = 5000.0},
      {.name = "speed_ft_s",
       .handle = post::control::Start{&post::LaunchSite<>::relative_speed},
       .initial = guess.speed_ft_s,
       .perturbation = 0.01,
       .unit = kFoot,
       .scale = 200.0},
      {.name = "alpha_deg",
       .handle = post::control::SteeringCoefficient{"cruise_point", post::SteeringChannel::pitch, 0},
       .initial = guess.alpha_deg,
       .perturbation = 1e-4,
       .unit = kDegree,
       .scale = 2.0},
  };
  search.targets = {
      {.variable = "relative_speed_rate", .value = 0.0, .tolerance = 0.001 * kFoot},
      {.variable = "relative_flight_path_angle_rate", .value = 0.0, .tolerance = 0.001 * kDegree},
  };
  search.objective = post::Objective{.variable = "relative_speed", .sense = post::Objective::Sense::maximize};
  return search;
}

/// Converged when two iteration pairs change the speed by less than 0.01 ft/s and the scaled
/// controls by less than 1e-4 (0.5 ft, 0.02 ft/s, 2e-4 deg).
inline post::SearchOptions options() {
  post::SearchOptions options;
  options.max_iterations = 40;
  options.cost_tolerance = 0.01 * kFoot;
  options.control_tolerance = 1e-4;
  return options;
}

using Problem = post::TrajectoryProblem<Simulator>;

/// \brief The search: the projected gradient method from the problem's initial controls,
/// reporting each iteration to `progress` when given (compiled once: example::optimize).
inline post::SearchResult solve(const Problem& problem, const post::SearchOptions& settings,
                                example::Progress progress = nullptr) {
  return example::optimize(problem, settings, progress);
}

// The cruise envelope the search replaces (the seed: "it eliminates the requirement of plotting
// families of thrust required and thrust available curves"), by nested bisections that use the
// problem only as a function: an independent check of the search's optimum.

/// The angle of attack (deg) at which the flight-path angle holds (d gamma_R/dt = 0) at altitude
/// `altitude_ft` and speed `speed_ft_s`, and dV_R/dt (m/s^2) there.
struct Trim {
  double alpha_deg = 0.0;
  double speed_rate = 0.0;
};

inline Trim trim(const Problem& problem, double altitude_ft, double speed_ft_s) {
  const auto rates = [&](double alpha_deg) {
    return problem.evaluate(Eigen::Vector3d(altitude_ft, speed_ft_s, alpha_deg)).evaluation.dependent;
  };
  // d gamma/dt rises with alpha (lift) across the tables' range of -4 to 20 deg.
  double low = -4.0, high = 20.0;
  if (!(rates(low)[1] < 0.0 && rates(high)[1] > 0.0)) {
    throw post::DomainError("no angle of attack from -4 to 20 deg holds the flight path at " +
                                std::to_string(altitude_ft) + " ft and " + std::to_string(speed_ft_s) + " ft/s",
                            "ask for a condition the vehicle can fly level");
  }
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (low + high);
    (rates(middle)[1] < 0.0 ? low : high) = middle;
  }
  const double alpha = 0.5 * (low + high);
  return {alpha, rates(alpha)[0]};
}

/// The highest speed (ft/s) at which the vehicle cruises at `altitude_ft`: the root of dV_R/dt
/// at trim between `low_ft_s` (where the thrust exceeds the drag) and `high_ft_s` (where it no
/// longer does), to 1e-6 ft/s.
inline double max_cruise_speed(const Problem& problem, double altitude_ft, double low_ft_s = 3500.0,
                               double high_ft_s = 5400.0) {
  if (!(trim(problem, altitude_ft, low_ft_s).speed_rate > 0.0 &&
        trim(problem, altitude_ft, high_ft_s).speed_rate < 0.0)) {
    throw post::DomainError("the thrust does not exceed the drag at " + std::to_string(low_ft_s) +
                                " ft/s and fall short at " + std::to_string(high_ft_s) + " ft/s, at " +
                                std::to_string(altitude_ft) + " ft",
                            "bracket the maximum cruise speed");
  }
  while (high_ft_s - low_ft_s > 1e-6) {
    const double middle = 0.5 * (low_ft_s + high_ft_s);
    (trim(problem, altitude_ft, middle).speed_rate > 0.0 ? low_ft_s : high_ft_s) = middle;
  }
  return 0.5 * (low_ft_s + high_ft_s);
}

/// The envelope's highest point: the altitude (ft) and speed (ft/s) maximizing
/// `max_cruise_speed`, by golden-section search between `low_ft` and `high_ft` to 1 ft.
struct CruisePoint {
  double altitude_ft = 0.0;
  double speed_ft_s = 0.0;
};

inline CruisePoint envelope_maximum(const Problem& problem, double low_ft = 60000.0, double high_ft = 100000.0) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = low_ft, b = high_ft;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = max_cruise_speed(problem, x1), f2 = max_cruise_speed(problem, x2);
  while (b - a > 1.0) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = max_cruise_speed(problem, x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = max_cruise_speed(problem, x1);
    }
  }
  const double altitude = 0.5 * (a + b);
  return {altitude, max_cruise_speed(problem, altitude)};
}

}  // namespace cruise_point_performance
