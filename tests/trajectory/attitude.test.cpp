// Aerodynamic and inertial aerodynamic attitude angles: the commanded bank, sideslip and angle
// of attack are what the dictionary measures from the velocity relative to the air, and with all
// three zero the thrust stays along the inertial velocity; and the relative Euler angles whose yaw
// is measured from the inertial velocity's azimuth.

#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/wind.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

/// A planet whose gravity is negligible (mu = 1 m^3/s^2); it turns like the Earth.
post::Planet<double> free_space() {
  return {"free space", 6.4e6, 6.4e6, 1.0, 7.292115e-5, 0, 0, 0};
}

post::Stage<> test_stage() {
  return {1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt};
}

/// A burn tipped 30 deg downrange, so that the velocity is neither zero nor vertical.
post::PhaseInput<> tipped() {
  return {.name = "tipped",
          .stage = test_stage(),
          .pitch = post::SteeringPolynomial<>{-0.5, {}},
          .step = 0.25,
          .end = {"time", 10.0}};
}

post::SteeringPolynomial<> constant(double angle) {
  return {angle, {}};
}

}  // namespace

TEST_CASE("aerodynamic angles set the bank, sideslip and angle of attack relative to the air") {
  using Wind = post::GeographicWind<>;
  const Wind wind(post::Table<1>({0.0, 2.0e6}, {20.0, -30.0}), post::Table<1>({0.0, 2.0e6}, {15.0, 40.0}),
                  post::Table<1>({0.0, 2.0e6}, {0.0, 0.0}));
  const post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>, Wind> sim(
      free_space(), post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5}, post::PointMassGravity<>(1.0),
      wind);
  const double alpha = 0.08, beta = -0.03, bank = 0.6;
  const post::PhaseInput<> flown{.name = "angles",
                                 .attitude = post::AttitudeAngles::aerodynamic,
                                 .pitch = constant(alpha),
                                 .yaw = constant(beta),
                                 .roll = constant(bank),
                                 .end = {"time_since_event", 20.0}};
  const auto result = sim.run({tipped(), flown});
  for (std::size_t i = result.phase_sample[1]; i < result.samples.size(); ++i) {
    const auto& v = result.samples[i].variables;
    CAPTURE(v.time);
    CHECK(v.angle_of_attack == doctest::Approx(alpha).epsilon(1e-12));
    CHECK(v.sideslip_angle == doctest::Approx(beta).epsilon(1e-12));
    CHECK(v.bank_angle == doctest::Approx(bank).epsilon(1e-12));
  }
}

TEST_CASE("zero inertial aerodynamic angles keep the thrust along the inertial velocity") {
  // Without gravity or drag the path is then a straight line at the rocket-equation speed.
  const post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>> sim(
      free_space(), post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5}, post::PointMassGravity<>(1.0));
  const post::PhaseInput<> along{.name = "along",
                                 .attitude = post::AttitudeAngles::inertial_aerodynamic,
                                 .pitch = constant(0.0),
                                 .yaw = constant(0.0),
                                 .roll = constant(0.0),
                                 .end = {"time_since_event", 30.0}};
  const auto result = sim.run({tipped(), along});
  const auto& start = result.phase_starts[1].state;
  const auto& end = result.final.state;
  const double turn = cross(start.velocity, end.velocity).norm() / (start.velocity.norm() * end.velocity.norm());
  CHECK(turn < 1e-12);
  const double gain = 9.80665 * 300.0 * std::log(start.mass / end.mass);
  CHECK(end.velocity.norm() - start.velocity.norm() == doctest::Approx(gain).epsilon(1e-11));
}

TEST_CASE("aerodynamic angles on the pad, where the air-relative velocity is zero, are a clear error") {
  const post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>> sim(
      free_space(), post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 0.0, 0.5}, post::PointMassGravity<>(1.0));
  post::PhaseInput<> on_pad = tipped();
  on_pad.attitude = post::AttitudeAngles::aerodynamic;
  CHECK_THROWS_WITH_AS(sim.run({on_pad}), doctest::Contains("zero or vertical"), post::DomainError);
  CHECK_THROWS_WITH_AS(sim.run({on_pad}), doctest::Contains("phase tipped"), post::DomainError);
}

TEST_CASE("relative Euler angles with the inertial velocity's yaw reference turn from its azimuth") {
  using V = post::Vector3<post::Eci>;
  // At latitude 0, longitude 0 (x axis), moving north-east and slightly up.
  const V r(7.0e6, 0.0, 0.0), v(100.0, 5000.0, 5000.0);
  const post::Rotation<post::Launch, post::Eci> unused = post::Rotation<post::Launch, post::Eci>::identity();
  const auto body_x = [&](double yaw, double pitch) {
    const auto C =
        post::steered_attitude(post::AttitudeAngles::relative_euler_velocity_yaw, 0.0, yaw, pitch, unused, r, v, v);
    return C.inverse_times(post::Vector3<post::Body>(1.0, 0.0, 0.0));
  };
  const double s = std::sqrt(0.5);
  // Zero angles: along the velocity's horizontal part (north-east), not along north.
  const V along = body_x(0.0, 0.0);
  CHECK(along.x() == doctest::Approx(0.0).epsilon(1e-15));
  CHECK(along.y() == doctest::Approx(s).epsilon(1e-15));
  CHECK(along.z() == doctest::Approx(s).epsilon(1e-15));
  // A yaw of 45 deg turns clockwise seen from above, to east (+y); 90 deg pitch points up (+x).
  const V east = body_x(std::numbers::pi / 4.0, 0.0);
  CHECK(east.y() == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(east.z()) < 1e-15);
  CHECK(body_x(0.3, std::numbers::pi / 2.0).x() == doctest::Approx(1.0).epsilon(1e-15));
  // A vertical velocity gives no azimuth.
  CHECK_THROWS_AS(post::steered_attitude(post::AttitudeAngles::relative_euler_velocity_yaw, 0.0, 0.0, 0.0, unused, r,
                                         V(3.0, 0.0, 0.0), V(3.0, 0.0, 0.0)),
                  post::DomainError);
}
