// Steering by body rates in 3DOF (POST's first guidance type, seed eq. 19): the attitude
// quaternion integrated from the channels' rates, against the closed forms of a steady pitch rate
// (the inertial pitch program of the same rate) and of constant body rates (a turn about a fixed
// body axis); its start from the attitude in force and the return to angles; the refusals.

#include <post/dynamics/rigid_body6.hpp>
#include <post/integrate/dormand_prince54.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <string>

#include <doctest/doctest.h>

namespace {

using RateModels = post::ModelSet<
    post::Engines<post::RocketEngine>, post::Aerodynamics<>, post::Steering<post::SteeringPolynomial>,
    post::HeatRates<>,
    post::Integrators<post::FixedStepRk4, post::AdaptiveIntegration<post::DormandPrince54>, post::LaplaceIntegration>,
    post::IntegratedOutputs<post::BodyRateAttitude>>;
using RateSimulator =
    post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>, post::NoWind<>, post::NoGuidance, RateModels>;
using Phase = post::PhaseInput<double, RateModels>;

/// An Earth-sized planet turning like the Earth, with the Earth's gravity: the thrust's direction
/// shows in the path.
RateSimulator simulator() {
  const auto earth = post::planets::spherical_earth<>();
  return RateSimulator(earth, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 2.0e5, 0.5, 6000.0, 0.1, 1.0},
                       post::PointMassGravity<>(earth.gravitational_parameter));
}

post::Stage<double, RateModels> stage() {
  return {1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt};
}

post::SteeringPolynomial<> linear(double c0, double c1) {
  return {c0, {c1, 0.0, 0.0}};
}

/// The largest element of the difference of two attitudes.
double apart(const post::Rotation<post::Body, post::Eci>& a, const post::Rotation<post::Body, post::Eci>& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

post::Rotation<post::Body, post::Eci> attitude_of(const post::FlightVariables<>& v) {
  return post::Quaternion<post::Body, post::Eci, double>(v.quaternion_0, v.quaternion_1, v.quaternion_2, v.quaternion_3)
      .to_rotation();
}

}  // namespace

TEST_CASE("a steady body pitch rate flies the inertial pitch program of the same rate") {
  // Roll and yaw zero: the body's y axis is the launch frame's, so q = dtheta/dt exactly.
  const double theta0 = -0.3, rate = -0.01;
  const auto sim = simulator();
  const Phase by_angles{.name = "angles",
                        .stage = stage(),
                        .pitch = linear(theta0, rate),
                        .step = 0.5,
                        .end = {"time_since_event", 60.0}};
  const Phase by_rates{.name = "rates",
                       .stage = stage(),
                       .attitude = post::AttitudeAngles::body_rates,
                       .pitch = linear(rate, 0.0),
                       .yaw = linear(0.0, 0.0),
                       .roll = linear(0.0, 0.0),
                       .body_attitude = post::InertialAttitude<>{0.0, 0.0, theta0},
                       .step = 0.5,
                       .end = {"time_since_event", 60.0}};
  const auto a = sim.run({by_angles});
  const auto b = sim.run({by_rates});
  REQUIRE(a.samples.size() == b.samples.size());
  // The two are RK4 solutions of the same motion, one with the attitude exact at each stage, the
  // other with it integrated: they differ by RK4's error, about 1e-12 of the speed gained.
  const double gained = b.final.variables.inertial_speed - b.samples.front().variables.inertial_speed;
  CHECK(gained > 800.0);
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const auto& va = a.samples[i].variables;
    const auto& vb = b.samples[i].variables;
    CAPTURE(vb.time);
    CHECK(std::abs(vb.pitch - (theta0 + rate * vb.time_since_event)) < 1e-12);
    CHECK(std::abs(vb.yaw) < 1e-12);
    CHECK(std::abs(vb.roll) < 1e-12);
    CHECK(vb.body_pitch_rate == rate);
    CHECK(vb.body_roll_rate == 0.0);
    CHECK(apart(attitude_of(va), attitude_of(vb)) < 1e-12);
    CHECK((a.samples[i].state.position - b.samples[i].state.position).norm() < 1e-6);
    CHECK((a.samples[i].state.velocity - b.samples[i].state.velocity).norm() < 1e-11 * gained);
  }
}

TEST_CASE("constant body rates turn the attitude about a fixed body axis") {
  // C_body_eci(t) = R(n, |w| t) C_body_eci(0): the body turns about n = w/|w|, fixed in it.
  const post::Vector3<post::Body> omega(0.02, -0.015, 0.03);
  const auto sim = simulator();
  const Phase turning{.name = "turning",
                      .stage = stage(),
                      .attitude = post::AttitudeAngles::body_rates,
                      .pitch = linear(omega.y(), 0.0),
                      .yaw = linear(omega.z(), 0.0),
                      .roll = linear(omega.x(), 0.0),
                      .body_attitude = post::InertialAttitude<>{0.4, -0.2, 0.9},
                      .step = 0.25,
                      .end = {"time", 100.0}};
  // A second phase gives no laws: its rates carry on from the first's, so the turn goes on.
  const Phase going_on{.name = "going on", .attitude = post::AttitudeAngles::body_rates, .end = {"time", 150.0}};
  const auto result = sim.run({turning, going_on});
  REQUIRE(result.phase_starts.size() == 2);
  const auto start = attitude_of(result.samples.front().variables);
  double worst = 0.0;
  for (const auto& sample : result.samples) {
    const double t = sample.variables.time;
    const auto turned = post::Quaternion<post::Body, post::Body, double>::from_axis_angle(omega, omega.norm() * t);
    worst = std::max(worst, apart(attitude_of(sample.variables), turned.to_rotation() * start));
    CHECK(sample.variables.body_yaw_rate == omega.z());
  }
  CHECK(worst < 1e-10);
  CHECK(result.final.variables.time == doctest::Approx(150.0));
  // The start's attitude is the inertial Euler angles given.
  CHECK(result.samples.front().variables.roll == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(result.samples.front().variables.yaw == doctest::Approx(-0.2).epsilon(1e-12));
  CHECK(result.samples.front().variables.pitch == doctest::Approx(0.9).epsilon(1e-12));
}

TEST_CASE("an adaptive coast turning by body rates keeps the attitude to its tolerance") {
  // No force depends on the attitude in a coast: the step control must watch the quaternion.
  const post::Vector3<post::Body> omega(0.0, 0.05, 0.01);
  const auto sim = simulator();
  const Phase coast{.name = "coast",
                    .stage = post::Stage<double, RateModels>{1.0e4, 0.0, {}, std::nullopt},
                    .attitude = post::AttitudeAngles::body_rates,
                    .pitch = linear(omega.y(), 0.0),
                    .yaw = linear(omega.z(), 0.0),
                    .roll = linear(omega.x(), 0.0),
                    .body_attitude = post::InertialAttitude<>{0.0, 0.0, 0.5},
                    .integrator = post::AdaptiveIntegration<post::DormandPrince54>{},
                    .end = {"time", 600.0}};
  const auto result = sim.run({coast});
  const auto turned =
      post::Quaternion<post::Body, post::Body, double>::from_axis_angle(omega, omega.norm() * 600.0).to_rotation();
  // 30 rad turned at tolerances of 1e-8 a step.
  CHECK(apart(attitude_of(result.final.variables), turned * attitude_of(result.samples.front().variables)) < 1e-6);
}

TEST_CASE("a body-rate phase starts from the attitude in force, and angles carry on from its end") {
  const auto sim = simulator();
  const Phase steered{.name = "steered",
                      .stage = stage(),
                      .pitch = linear(-0.5, 0.0),
                      .yaw = linear(0.1, 0.0),
                      .roll = linear(0.2, 0.0),
                      .step = 0.5,
                      .end = {"time_since_event", 10.0}};
  // No laws given: the channels' constant polynomials carry on from rest, so the attitude holds.
  const Phase held{.name = "held", .attitude = post::AttitudeAngles::body_rates, .end = {"time_since_event", 10.0}};
  const Phase pitching{.name = "pitching", .pitch = linear(-0.01, 0.0), .end = {"time_since_event", 10.0}};
  const Phase back{.name = "back", .attitude = post::AttitudeAngles::inertial_euler, .end = {"time_since_event", 10.0}};
  const auto result = sim.run({steered, held, pitching, back});
  const auto& end_steered = result.events[0].before.variables;
  for (std::size_t i = result.phase_sample[1]; i < result.phase_sample[2]; ++i) {
    const auto& v = result.samples[i].variables;
    CAPTURE(v.time);
    CHECK(apart(attitude_of(v), attitude_of(end_steered)) < 1e-12);
    CHECK(v.pitch == doctest::Approx(-0.5).epsilon(1e-12));
    CHECK(v.yaw == doctest::Approx(0.1).epsilon(1e-12));
    CHECK(v.roll == doctest::Approx(0.2).epsilon(1e-12));
  }
  // The pitch rate's phase starts from the body rates of the held phase (zero) and turns 0.1 rad
  // in 10 s at -0.01 rad/s, about the body's y axis; the angle phase after it keeps that attitude.
  const auto& end_pitching = result.events[2].before.variables;
  const auto turned =
      post::Quaternion<post::Body, post::Body, double>::from_axis_angle(post::Vector3<post::Body>(0.0, 1.0, 0.0), -0.1);
  CHECK(apart(attitude_of(end_pitching), turned.to_rotation() * attitude_of(end_steered)) < 1e-9);
  for (std::size_t i = result.phase_sample[3]; i < result.samples.size(); ++i) {
    CHECK(apart(attitude_of(result.samples[i].variables), attitude_of(end_pitching)) < 1e-12);
  }
}

TEST_CASE("steering by body rates is refused where it cannot fly, naming the fix") {
  const auto sim = simulator();
  const auto problem = [](const auto& simulator, const auto& phases) {
    try {
      simulator.run(phases);
    } catch (const post::InputError& error) {
      return std::string(error.problem()) + " | " + std::string(error.fix());
    }
    return std::string("(flown)");
  };
  Phase first{.name = "first",
              .stage = stage(),
              .attitude = post::AttitudeAngles::body_rates,
              .step = 0.5,
              .end = {"time_since_event", 10.0}};
  SUBCASE("the first phase without an attitude to start from") {
    CHECK(problem(sim, std::vector<Phase>{first}).find("gives no attitude to start from") != std::string::npos);
  }
  SUBCASE("a body attitude that is not finite") {
    first.body_attitude = post::InertialAttitude<>{0.0, NAN, 0.0};
    CHECK(problem(sim, std::vector<Phase>{first})
              .find("the body attitude (roll 0, yaw nan, pitch 0 rad) is not finite") == 0);
  }
  SUBCASE("a body attitude in a phase steered by angles") {
    first.attitude = post::AttitudeAngles::inertial_euler;
    first.body_attitude = post::InertialAttitude<>{};
    CHECK(problem(sim, std::vector<Phase>{first}).find("does not steer by body rates") != std::string::npos);
  }
  SUBCASE("Laplace's method, which moves only the position and velocity") {
    first.body_attitude = post::InertialAttitude<>{};
    first.stage = post::Stage<double, RateModels>{1.0e4, 0.0, {}, std::nullopt};
    first.integrator = post::LaplaceIntegration{};
    CHECK(problem(sim, std::vector<Phase>{first}).find("Laplace's method moves only") != std::string::npos);
  }
  SUBCASE("a model set that does not integrate the attitude") {
    const auto earth = post::planets::spherical_earth<>();
    const post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>> plain(
        earth, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 2.0e5, 0.5, 6000.0, 0.1, 1.0},
        post::PointMassGravity<>(earth.gravitational_parameter));
    const post::PhaseInput<> rates{.name = "rates",
                                   .stage = post::Stage<>{1.0e4, 4.0e4, {}, std::nullopt},
                                   .attitude = post::AttitudeAngles::body_rates,
                                   .body_attitude = post::InertialAttitude<>{},
                                   .end = {"time_since_event", 10.0}};
    CHECK(problem(plain, std::vector<post::PhaseInput<>>{rates}).find("IntegratedOutputs<BodyRateAttitude>") !=
          std::string::npos);
  }
  SUBCASE("a rigid body's start given as body rates") {
    CHECK_THROWS_AS(post::RigidBodyStart<>{.angles = post::AttitudeAngles::body_rates}.validate(), post::InputError);
  }
}
