// The launch options of seed Table 9: vertical holddown keeps the vehicle fixed to the turning
// pad; horizontal takeoff keeps it on a constant radius while the engines accelerate it.

#include <post/planet/no_atmosphere.hpp>
#include <post/planet/planet_frames.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "support/approx.hpp"

using post::test::relative_error;

namespace {

constexpr double kG0 = 9.80665;

/// 2 MN and 400 s Isp on 50 t of structure and 100 t of propellant: thrust/weight 1.36.
post::Stage<> booster() {
  return {5.0e4, 1.0e5, {post::RocketEngine<>{2.0e6, 400.0, 0.0}}, std::nullopt};
}

}  // namespace

TEST_CASE("vertical holddown keeps the vehicle fixed to the rotating pad while the engines burn") {
  const auto planet = post::planets::fisher_1960();
  const post::Simulator<post::NoAtmosphere<>> sim(planet, post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.497, -1.40, 0.0, 1.57});
  const post::PhaseInput<> hold{.name = "hold",
                                .stage = booster(),
                                .constraint = post::GroundConstraint::vertical_holddown,
                                .step = 0.5,
                                .end = {"time", 8.0}};
  const post::PhaseInput<> release{
      .name = "release", .constraint = post::GroundConstraint::none, .end = {"time_since_event", 5.0}};
  const auto result = sim.run({hold, release});
  const auto pad = post::ecr_from_eci(planet, 0.0) * result.samples.front().state.position;
  const double m_dot = 2.0e6 / (kG0 * 400.0);
  for (std::size_t i = 0; i < result.phase_sample[1]; ++i) {
    const auto& s = result.samples[i];
    CAPTURE(s.variables.time);
    const auto r_ecr = post::ecr_from_eci(planet, s.variables.time) * s.state.position;
    CHECK((r_ecr - pad).norm() < 1e-6);  // m, on a radius of 6.4e6 m
    CHECK(s.variables.relative_speed < 1e-9);
    CHECK(relative_error(s.state.mass, 1.5e5 - m_dot * s.variables.time) < 1e-14);
    CHECK(s.variables.thrust == doctest::Approx(2.0e6));
  }
  // Released, the vehicle climbs.
  CHECK(result.final.variables.altitude > 10.0);
  CHECK(result.final.variables.relative_speed > 5.0);
}

TEST_CASE("horizontal takeoff keeps the radius and accelerates along the runway by the rocket equation") {
  // On the equator of a spherical planet with point-mass gravity, the body x axis east (relative
  // yaw 90 deg) is along the inertial velocity, so |V_I| gains v_e ln(m0/m) while r stays.
  const auto planet = post::planets::spherical_earth();
  const post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>> sim(
      planet, post::NoAtmosphere<>(), post::LaunchSite<>{0.0, 0.3, 0.0, 0.0},
      post::PointMassGravity<>(planet.gravitational_parameter));
  const post::PhaseInput<> roll{.name = "roll",
                                .stage = booster(),
                                .attitude = post::AttitudeAngles::relative_euler,
                                .yaw = post::SteeringPolynomial<>{std::numbers::pi / 2, {}},
                                .constraint = post::GroundConstraint::horizontal_takeoff,
                                .step = 0.5,
                                .end = {"time", 60.0}};
  const auto result = sim.run({roll});
  const auto& start = result.samples.front();
  const double r0 = start.state.position.norm();
  const double v_e = kG0 * 400.0;
  for (const auto& s : result.samples) {
    CAPTURE(s.variables.time);
    CHECK(std::abs(s.state.position.norm() - r0) < 1e-6);
    const double gain = v_e * std::log(start.state.mass / s.state.mass);
    CHECK(std::abs(s.variables.inertial_speed - start.variables.inertial_speed - gain) < 1e-9 * gain + 1e-9);
  }
  CHECK(result.final.variables.relative_speed > 800.0);
}
