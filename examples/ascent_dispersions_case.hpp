#pragma once
// The dispersion study of POST's sample ascent at its optimum (the seed's Example 1, flown with
// POST's converged pitch rates: examples/sample_ascent_case.hpp): what the study disperses, how
// much, and what it records of each run. Shared by examples/ascent_dispersions.cpp, the MPI
// test and the sweep example.
//
// The dispersions are this example's choice, of the size launch-vehicle performance studies
// carry (1 sigma: thrust 0.5 %, Isp 1 s, loaded propellant 0.15 %, second-stage dry mass 0.3 %,
// drag +-10 % uniform, launch azimuth 0.05 deg), not figures of the seed or of any vehicle; each engine's thrust and
// Isp are correlated 0.5 (a hotter-running engine has both up).

#include <post/study.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sample_ascent_case.hpp"

namespace ascent_dispersions {

/// The study's default seed.
inline constexpr std::uint64_t kSeed = 20261224;

/// The dispersed inputs, each through its handle. A thrust is drawn as a multiple of the
/// nominal (the unit is the nominal thrust, N).
inline post::DispersionStudy study(std::uint64_t seed = kSeed) {
  namespace control = post::control;
  const auto thrust = [](const auto& stage) {
    return post::model_if<post::RocketEngine<>>(stage.engines.front())->vacuum_thrust;
  };
  const double stage_1_thrust = thrust(sample_ascent::first_stage());
  const double stage_2_thrust = thrust(sample_ascent::second_stage());
  const auto impulse = control::Engine::Value::specific_impulse;
  const double propellant_1 = sample_ascent::first_stage().propellant_mass;
  const double propellant_2 = sample_ascent::second_stage().propellant_mass;
  const double structure_2 = sample_ascent::second_stage().structure_mass;
  std::vector<post::DispersedInput> inputs{
      {"stage_1_thrust", post::Normal{1.0, 0.005}, control::Engine{"1", 0}, stage_1_thrust},
      {"stage_1_isp_s", post::Normal{439.0, 1.0}, control::Engine{"1", 0, impulse}},
      {"stage_2_thrust", post::Normal{1.0, 0.005}, control::Engine{"9", 0}, stage_2_thrust},
      {"stage_2_isp_s", post::Normal{459.0, 1.0}, control::Engine{"9", 0, impulse}},
      {"stage_1_propellant_kg",
       post::TruncatedNormal{propellant_1, 0.0015 * propellant_1, 0.9955 * propellant_1, 1.0045 * propellant_1},
       control::StagePropellant{"1"}},
      {"stage_2_propellant_kg", post::Normal{propellant_2, 0.0015 * propellant_2}, control::StagePropellant{"9"}},
      {"stage_2_structure_kg", post::Normal{structure_2, 0.003 * structure_2}, control::StageStructure{"9"}},
      {"stage_1_drag", post::Uniform{0.9, 1.1}, control::AerodynamicMultiplier{"1", 0}},
      {"launch_azimuth_deg", post::Normal{90.0, 0.05}, control::Start{&post::LaunchSite<>::azimuth},
       post::kRadiansPerDegree<double>},
  };
  Eigen::MatrixXd correlation = Eigen::MatrixXd::Identity(9, 9);
  correlation(0, 1) = correlation(1, 0) = 0.5;
  correlation(2, 3) = correlation(3, 2) = 0.5;
  return post::DispersionStudy(seed, std::move(inputs), correlation);
}

/// What a run records: the burnout state (NaN for a run that failed).
struct Burnout {
  double time_s = std::numeric_limits<double>::quiet_NaN();
  double altitude_m = std::numeric_limits<double>::quiet_NaN();
  double inertial_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  double flight_path_angle_deg = std::numeric_limits<double>::quiet_NaN();
  double mass_kg = std::numeric_limits<double>::quiet_NaN();

  bool failed() const { return std::isnan(time_s); }
  static constexpr std::array<const char*, 5> names{"time_s", "altitude_m", "inertial_speed_m_s",
                                                    "flight_path_angle_deg", "mass_kg"};
  std::array<double, 5> values() const {
    return {time_s, altitude_m, inertial_speed_m_s, flight_path_angle_deg, mass_kg};
  }
};

using Trajectory = post::StudyTrajectory<example::AscentSimulator>;

/// The runs' options: a study reads the burnout only, so a run stores the samples at its events
/// and none between them. Storing every step's doubles a run's cost on one thread and keeps two
/// threads from scaling (measured: 0.65 of one thread's time instead of 0.50): each run grows a
/// buffer large enough to be mapped afresh, and the threads wait on each other's page faults.
inline post::SimulationOptions options() {
  return {.sample_interval = 1e9};
}

/// Run `values` of the study: its burnout, or NaN where the trajectory cannot be flown (a
/// `post::Error`, or a run stopped early: the dispersed vehicle does not reach burnout).
inline Burnout fly(const Trajectory& trajectory, const std::vector<double>& values) {
  try {
    const auto result = trajectory.fly(values);
    if (!result.termination.empty()) return {};
    const auto& b = result.final.variables;
    return {b.time, b.altitude, b.inertial_speed, b.inertial_flight_path_angle / post::kRadiansPerDegree<double>,
            b.mass};
  } catch (const post::Error&) {
    return {};
  }
}

}  // namespace ascent_dispersions
