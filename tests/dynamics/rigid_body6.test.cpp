// The rigid-body skeleton of 6DOF flown by the phase engine: torque-free rotation keeps its
// kinetic energy and its inertial angular momentum (conservation laws), an axisymmetric body's
// rates precess at Euler's rate (the analytic solution), and with no moments the translation is
// 3DOF's, through the same phases, events and integrators.

#include <post/core/euler.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

using Rigid = post::RigidBodySimulator<post::NoAtmosphere<>, post::PointMassGravity<>>;
using Steered = post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>>;

static_assert(post::Dynamics<Rigid::dynamics_type>);
static_assert(post::Dynamics<Steered::dynamics_type>);
static_assert(post::FlightState<post::State6<long double>>);
static_assert(!Rigid::dynamics_type::steers_attitude && Steered::dynamics_type::steers_attitude);

/// A planet whose gravity is negligible (mu = 1 m^3/s^2) and which does not turn.
post::Planet<double> free_space() {
  return {"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
}

const post::LaunchSite<> kSite{0.3, 1.0, 1.0e6, 0.5};

Rigid free_body(const Eigen::Vector3d& rates) {
  return Rigid(free_space(), post::NoAtmosphere<>(), kSite, post::PointMassGravity<>(1.0), post::NoWind<>(),
               post::RigidBodyStart<>{.body_rates = post::Vector3<post::Body>(rates)});
}

/// A 1 t body without engines, of inertia `inertia` about its centre of mass at the origin.
post::Stage<> inert(const Eigen::Matrix3d& inertia) {
  return {1000.0, 0.0, {}, std::nullopt, post::MassProperties<>({}, inertia)};
}

post::StepControl tight(double tolerance) {
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = tolerance;
  return control;
}

}  // namespace

TEST_CASE("a torque-free rigid body keeps its energy and angular momentum through phases, events and integrators") {
  // A body off its principal axes, turning mostly about its intermediate axis (the tumbling
  // motion), flown by RK4, DOP853 and Adams, with repeating time events and an event on the
  // inertial Euler yaw (the middle angle, which does not wrap), which moves with the attitude only.
  Eigen::Matrix3d inertia;
  inertia << 1200.0, -50.0, 30.0, -50.0, 2000.0, -20.0, 30.0, -20.0, 2600.0;
  const Rigid body = free_body({0.05, 0.6, -0.08});
  post::PhaseInput<> rk4{.name = "rk4", .stage = inert(inertia), .step = 0.002, .end = {"time", 25.0}};
  rk4.interrupts.push_back({"every 5 s", post::EventKind::roving, "time", post::repeating_values(5.0, 5.0, 4), {}});
  post::PhaseInput<> dop853{
      .name = "dop853", .integrator = post::AdaptiveIntegration<post::Dop853>{tight(1e-13)}, .end = {"time", 60.0}};
  dop853.interrupts.push_back({"yaw up", post::EventKind::secondary, "yaw", {0.5}, {}});
  const post::PhaseInput<> adams{
      .name = "adams", .integrator = post::AdamsIntegration{tight(1e-13)}, .end = {"time", 100.0}};
  const auto result = body.run({rk4, dop853, adams});

  const auto& start = result.samples.front().state;
  const double energy = post::rotational_energy(inertia, start.body_rates);
  const auto momentum = Rigid::dynamics_type::angular_momentum(start, inertia);
  const auto check = [&](const post::State6<>& x) {
    CHECK(std::abs(post::rotational_energy(inertia, x.body_rates) - energy) <= 1e-10 * energy);
    CHECK((Rigid::dynamics_type::angular_momentum(x, inertia) - momentum).norm() <= 1e-10 * momentum.norm());
    CHECK(std::abs(x.attitude.norm() - 1.0) < 1e-10);
  };
  std::vector<std::string> names;
  for (const auto& e : result.events) {
    names.push_back(e.name);
    check(e.before.state);
    check(e.after.state);
  }
  check(result.final.state);
  CHECK(result.final.variables.time == doctest::Approx(100.0));
  CHECK(std::count(names.begin(), names.end(), "every 5 s") == 4);
  REQUIRE(std::count(names.begin(), names.end(), "yaw up") == 1);
  const auto yaw_up =
      std::find_if(result.events.begin(), result.events.end(), [](const auto& e) { return e.name == "yaw up"; });
  CHECK(yaw_up->before.variables.yaw == doctest::Approx(0.5).epsilon(1e-8));
  CHECK(yaw_up->before.variables.time > 25.0);
  // The rates moved: this was a rotation, not a body at rest.
  CHECK((result.final.state.body_rates - start.body_rates).norm() > 0.1);
}

TEST_CASE("an axisymmetric body's rates precess at Euler's rate (I3 - I1) / I1 omega_3") {
  // I = diag(I1, I1, I3): omega_3 is constant and (omega_1, omega_2) turns at lambda =
  // (I3 - I1) / I1 omega_3, so omega(t) = (w cos(lambda t), w sin(lambda t), omega_3).
  const double i1 = 100.0, i3 = 180.0, w = 0.3, w3 = 1.0;  // a flat disc-like body (i3 <= 2 i1)
  const Rigid body = free_body({w, 0.0, w3});
  const double lambda = (i3 - i1) / i1 * w3;
  const auto result = body.run({{.name = "spin",
                                 .stage = inert(Eigen::Vector3d(i1, i1, i3).asDiagonal()),
                                 .step = 0.001,
                                 .end = {"time", 20.0}}});
  for (const auto& s : result.samples) {
    const double t = s.variables.time;
    const Eigen::Vector3d expected(w * std::cos(lambda * t), w * std::sin(lambda * t), w3);
    CHECK((s.state.body_rates.components() - expected).norm() < 1e-10);
  }
}

TEST_CASE("with no moments the 6DOF translation is 3DOF's: a burn at a fixed inertial attitude") {
  // The 3DOF vehicle holds pitch 0.3 rad from the launch frame; the rigid body starts at that
  // attitude without rates, so it holds it too. Same Earth, engine, steps and event.
  const double pitch = 0.3;
  const auto earth = post::planets::spherical_earth();
  const post::LaunchSite<> pad{0.5, -1.4, 0.0, 1.57};
  const Rigid rigid(earth, post::NoAtmosphere<>(), pad, post::PointMassGravity<>(earth.gravitational_parameter),
                    post::NoWind<>(), post::RigidBodyStart<>{.pitch = pitch});
  const Steered steered(earth, post::NoAtmosphere<>(), pad, post::PointMassGravity<>(earth.gravitational_parameter));
  const post::Stage<> rocket{2.0e4, 8.0e4, {post::RocketEngine<>{2.0e6, 300.0, 1.0}}, std::nullopt};
  const auto three = steered.run({{.name = "burn",
                                   .stage = rocket,
                                   .pitch = post::SteeringPolynomial<>{pitch, {}},
                                   .step = 0.5,
                                   .end = {"propellant_mass", 1.0e4}}});
  post::Stage<> rigid_rocket = rocket;
  rigid_rocket.mass_properties = post::MassProperties<>({}, Eigen::Matrix3d::Identity() * 1e5);
  const auto six = rigid.run({{.name = "burn", .stage = rigid_rocket, .step = 0.5, .end = {"propellant_mass", 1.0e4}}});
  REQUIRE(three.samples.size() == six.samples.size());
  for (std::size_t i = 0; i < three.samples.size(); ++i) {
    const auto& a = three.samples[i];
    const auto& b = six.samples[i];
    CHECK((a.state.position - b.state.position).norm() < 1e-12 * a.state.position.norm());
    CHECK((a.state.velocity - b.state.velocity).norm() < 1e-12 * a.state.velocity.norm() + 1e-12);
    CHECK(a.state.mass == b.state.mass);
    CHECK(b.variables.pitch == doctest::Approx(pitch).epsilon(1e-12));
  }
  CHECK(six.final.variables.time == doctest::Approx(three.final.variables.time).epsilon(1e-12));
}

TEST_CASE("rigid-body phases give no steering, need mass properties, and the inertia must be physical") {
  const Rigid body = free_body({0.0, 0.0, 0.1});
  const post::PhaseInput<> steered{.name = "steered",
                                   .stage = inert(Eigen::Matrix3d::Identity()),
                                   .pitch = post::SteeringPolynomial<>{0.1, {}},
                                   .end = {"time", 1.0}};
  CHECK_THROWS_WITH_AS(body.run({steered}), doctest::Contains("integrate the attitude"), post::InputError);
  const post::PhaseInput<> massless{.name = "no inertia", .stage = post::Stage<>{1000.0}, .end = {"time", 1.0}};
  CHECK_THROWS_WITH_AS(body.run({massless}), doctest::Contains("no mass properties"), post::InputError);
  const auto refused = [](const Eigen::Matrix3d& inertia) {
    CHECK_THROWS_WITH_AS(post::MassProperties<>({}, inertia), doctest::Contains("triangle inequality"),
                         post::InputError);
  };
  Eigen::Matrix3d indefinite = Eigen::Matrix3d::Identity();
  indefinite(2, 2) = -1.0;
  refused(indefinite);
  refused(Eigen::Vector3d(1.0, 1.0, 2.5).asDiagonal());  // I_zz > I_xx + I_yy: no body has it
  Eigen::Matrix3d skew = Eigen::Matrix3d::Identity();
  skew(0, 1) = 0.1;
  refused(skew);
  CHECK_THROWS_WITH_AS(
      post::MassProperties<>({{2000.0, {}, Eigen::Matrix3d::Identity()}, {1000.0, {}, Eigen::Matrix3d::Identity()}}),
      doctest::Contains("strictly increasing"), post::InputError);
}

TEST_CASE("a start from angle rates turns the body at the rates the Euler kinematics give") {
  using B = post::Vector3<post::Body>;
  // Inertial Euler angles, C_body_launch = R2(pitch) R3(yaw) R1(roll) (frame rotations): the body
  // rate is pitch' y + R2(pitch) yaw' z + R2(pitch) R3(yaw) roll' x.
  const double roll = 0.3, yaw = -0.4, pitch = 0.7, roll_rate = 0.05, yaw_rate = -0.02, pitch_rate = 0.08;
  const auto frame = [](int axis, double a) {
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m(i, i) = c;
    m(i, j) = s;
    m(j, i) = -s;
    m(j, j) = c;
    return m;
  };
  const Eigen::Vector3d expected = pitch_rate * Eigen::Vector3d::UnitY() +
                                   frame(1, pitch) * (yaw_rate * Eigen::Vector3d::UnitZ()) +
                                   frame(1, pitch) * frame(2, yaw) * (roll_rate * Eigen::Vector3d::UnitX());
  const Rigid euler(free_space(), post::NoAtmosphere<>(), kSite, post::PointMassGravity<>(1.0), post::NoWind<>(),
                    post::RigidBodyStart<>{.roll = roll,
                                           .yaw = yaw,
                                           .pitch = pitch,
                                           .rates = post::StartRates::angle_rates,
                                           .roll_rate = roll_rate,
                                           .yaw_rate = yaw_rate,
                                           .pitch_rate = pitch_rate});
  // To the central difference's (d^2 / 6) omega^3 with d = 1 ms.
  CHECK((euler.dynamics().initial_state(1000.0).body_rates.components() - expected).norm() < 1e-9);

  // Relative Euler angles held still: the body turns with north-east-down, whose inertial rate as
  // it moves at v over a sphere is (v_E / r, -v_N / r, -v_E tan(lat) / r) in its own axes.
  const post::LaunchSite<> moving{0.6, 1.0, 1.0e6, 0.5, 7000.0, 0.1, 0.8};
  const Rigid held(free_space(), post::NoAtmosphere<>(), moving, post::PointMassGravity<>(1.0), post::NoWind<>(),
                   post::RigidBodyStart<>{.angles = post::AttitudeAngles::relative_euler,
                                          .roll = roll,
                                          .yaw = yaw,
                                          .pitch = pitch,
                                          .rates = post::StartRates::angle_rates});
  const auto x = held.dynamics().initial_state(1000.0);
  const double r = x.position.norm(), latitude = std::asin(x.position.z() / r);
  const auto v_ned = post::geographic_from_eci(x.position) * x.velocity;
  const Eigen::Vector3d ned(v_ned.y() / r, -v_ned.x() / r, -v_ned.y() * std::tan(latitude) / r);
  CHECK(x.body_rates.norm() == doctest::Approx(ned.norm()).epsilon(1e-8));
  CHECK(x.body_rates.norm() > 1e-4);  // the frame does turn: the check can fail

  // Angle rates need their own mode, not both kinds of rates, and not the aerodynamic angles.
  CHECK_THROWS_WITH_AS(post::RigidBodyStart<>{.pitch_rate = 0.1}.validate(),
                       doctest::Contains("set rates = StartRates::angle_rates"), post::InputError);
  CHECK_THROWS_WITH_AS(
      (post::RigidBodyStart<>{.body_rates = B(0.1, 0, 0), .rates = post::StartRates::angle_rates}.validate()),
      doctest::Contains("both body rates and angle rates"), post::InputError);
  CHECK_THROWS_WITH_AS(
      (post::RigidBodyStart<>{.angles = post::AttitudeAngles::aerodynamic, .rates = post::StartRates::angle_rates}
           .validate()),
      doctest::Contains("aerodynamic angles' rates"), post::InputError);
}
