// 6DOF moments and mass properties against hand-computed mechanics: the aerodynamic moment
// moved from its reference point to the centre of mass, the thrust moment of a gimballed engine
// off the centre of mass, Euler's equations with a varying inertia (the inertial angular momentum
// is conserved when no moment acts, seed eq. 27), a damping moment's energy balance, the start's
// attitude and rates in each angle set, and 3DOF's report of the same variables.

#include <post/planet/exponential_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>
#include <post/vehicle/coefficient_aerodynamics.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

namespace {

using Models = post::ModelSet<post::Engines<post::RocketEngine>, post::Aerodynamics<post::CoefficientAerodynamics>,
                              post::HeatRates<>, post::Integrators<post::FixedStepRk4>>;
using Air = post::ExponentialAtmosphere<>;
using Rigid = post::RigidBodySimulator<Air, post::PointMassGravity<>, post::NoWind<>, Models>;
using Steered = post::Simulator<Air, post::PointMassGravity<>, post::NoWind<>, post::NoGuidance, Models>;
using Stage = post::Stage<double, Models>;
using Phase = post::PhaseInput<double, Models>;
using B = post::Vector3<post::Body>;

const post::Planet<> kEarth = post::planets::spherical_earth();
const Air kAir(1.225, 7200.0, 288.15);

/// In flight at 20 km, 600 m/s, 10 deg below the horizontal, heading east.
post::LaunchSite<> in_flight() {
  post::LaunchSite<> site{0.2, 0.5, 20000.0, 1.5};
  site.relative_speed = 600.0;
  site.relative_flight_path_angle = -10.0 * std::numbers::pi / 180.0;
  site.relative_heading = std::numbers::pi / 2.0;
  return site;
}

Rigid rigid(const post::RigidBodyStart<>& start, const post::LaunchSite<>& site = in_flight()) {
  return Rigid(kEarth, kAir, site, post::PointMassGravity<>(kEarth.gravitational_parameter), post::NoWind<>(), start);
}

Eigen::Matrix3d inertia() {
  return post::inertia_tensor(800.0, 5000.0, 5200.0, 30.0, -60.0, 10.0);
}

/// The derivative and the dictionary at the start of `phase`.
struct Start {
  post::State6<> x;
  post::State6<> dx;
  post::FlightVariables<> f;
};
Start at_start(const Rigid& simulator, const Phase& phase) {
  Start s;
  const auto data = simulator.first_phase(phase, s.x);
  s.dx = simulator.dynamics().derivative(data, simulator.dynamics().start_time(), s.x, &s.f);
  return s;
}

/// Euler's equations by hand: I^-1 (M - w x I w - I' w).
Eigen::Vector3d euler_equations(const Eigen::Matrix3d& i, const Eigen::Vector3d& w, const Eigen::Vector3d& m,
                                const Eigen::Matrix3d& i_rate = Eigen::Matrix3d::Zero()) {
  return i.inverse() * (m - w.cross(i * w) - i_rate * w);
}

}  // namespace

TEST_CASE("the aerodynamic moment: q S (b C_l, c C_m, b C_n) at the reference point, moved to the centre of mass") {
  const B cg(1.0, 0.1, -0.2), reference(2.5, 0.0, 0.3);
  Stage stage{2000.0, 0.0, {}, std::nullopt, post::MassProperties<>(cg, inertia())};
  // C_A = 0.3, C_N = 2 alpha, C_Y = 0.05; C_l = 0.01, C_m = -0.4 alpha, C_n = 0.02.
  stage.aerodynamics =
      post::CoefficientAerodynamics<>(post::CoefficientAxes::axial_normal, 3.0, {{post::Table<0>(0.3), {}, ""}},
                                      {{post::Table<0>(2.0), {}, "angle_of_attack"}}, {{post::Table<0>(0.05), {}, ""}});
  stage.moments =
      post::AerodynamicMoments<>(3.0, {4.0, 1.5, 4.0}, reference, {{post::Table<0>(0.01), {}, ""}},
                                 {{post::Table<0>(-0.4), {}, "angle_of_attack"}}, {{post::Table<0>(0.02), {}, ""}});
  const post::RigidBodyStart<> start{.angles = post::AttitudeAngles::aerodynamic,
                                     .roll = 0.1,
                                     .yaw = 0.02,
                                     .pitch = 0.08,
                                     .body_rates = B(0.02, -0.05, 0.01)};
  const Rigid simulator = rigid(start);
  const auto s = at_start(simulator, {.name = "glide", .stage = stage, .step = 0.01, .end = {"time", 1.0}});
  const double q = s.f.dynamic_pressure, alpha = s.f.angle_of_attack;
  CHECK(alpha == doctest::Approx(0.08).epsilon(1e-12));
  const Eigen::Vector3d force = q * 3.0 * Eigen::Vector3d(-0.3, 0.05, -2.0 * alpha);
  const Eigen::Vector3d at_reference = q * 3.0 * Eigen::Vector3d(4.0 * 0.01, 1.5 * -0.4 * alpha, 4.0 * 0.02);
  const Eigen::Vector3d moment = at_reference + (reference.components() - cg.components()).cross(force);
  CHECK(s.f.roll_moment == doctest::Approx(moment.x()).epsilon(1e-12));
  CHECK(s.f.pitch_moment == doctest::Approx(moment.y()).epsilon(1e-12));
  CHECK(s.f.yaw_moment == doctest::Approx(moment.z()).epsilon(1e-12));
  CHECK(s.f.pitch_moment_coefficient == doctest::Approx(-0.4 * alpha).epsilon(1e-12));
  const Eigen::Vector3d expected = euler_equations(inertia(), s.x.body_rates.components(), moment);
  CHECK((s.dx.body_rates.components() - expected).norm() <= 1e-12 * expected.norm());
  // The dictionary's mass properties: seed eq. 11's products are the tensor's negated.
  CHECK(s.f.inertia_xy == doctest::Approx(30.0));
  CHECK(s.f.inertia_xz == doctest::Approx(-60.0));
  CHECK(s.f.center_of_mass_z == doctest::Approx(-0.2));
}

TEST_CASE("the thrust moment of a gimballed engine behind the centre of mass: (r_e - r_cg) x F") {
  const B cg(3.0, 0.0, 0.0), gimbal(-2.0, 0.1, 0.0);
  const double thrust = 1.0e5, dp = 0.05, dy = -0.02;
  post::RocketEngine<> engine{thrust, 300.0, 0.0, dp, dy};
  engine.gimbal_point = gimbal;
  const Stage stage{1000.0, 3000.0, {engine}, std::nullopt, post::MassProperties<>(cg, inertia())};
  post::LaunchSite<> space = in_flight();
  space.altitude = 400000.0;  // no air: the thrust alone
  space.relative_speed = 7500.0;
  space.relative_flight_path_angle = 0.0;
  const Rigid simulator = rigid({.body_rates = B(0.01, 0.0, 0.0)}, space);
  const auto s = at_start(simulator, {.name = "burn", .stage = stage, .step = 0.01, .end = {"time", 1.0}});
  const Eigen::Vector3d f = thrust * post::thrust_direction(dp, dy).components();
  const Eigen::Vector3d moment = (gimbal.components() - cg.components()).cross(f);
  CHECK(s.f.pitch_moment == doctest::Approx(moment.y()).epsilon(1e-12));
  CHECK(s.f.yaw_moment == doctest::Approx(moment.z()).epsilon(1e-12));
  CHECK(s.f.roll_moment == doctest::Approx(moment.x()).epsilon(1e-9));
  const Eigen::Vector3d expected = euler_equations(inertia(), s.x.body_rates.components(), moment);
  CHECK((s.dx.body_rates.components() - expected).norm() <= 1e-12 * expected.norm());
}

TEST_CASE("a burning spinner whose inertia shrinks with its mass keeps its inertial angular momentum (seed eq. 27)") {
  // Thrust through the centre of mass: no moment. I = I(m) from a table; d(C I w)/dt = 0 makes the
  // spin about the symmetry axis grow as I_xx falls, and the coning keep |H|.
  // (A table's breakpoint is a kink in I(m): a fixed step across it, or one ending on it, takes
  // one slope for the other and loses the invariant to O(h) there; this table has none inside.)
  const post::MassPoint<> empty{1000.0, B(), post::inertia_tensor(300.0, 2000.0, 2000.0)};
  const post::MassPoint<> full{4000.0, B(), post::inertia_tensor(800.0, 6000.0, 6000.0)};
  const post::RocketEngine<> engine{1.0e5, 300.0, 0.0};
  const Stage stage{1000.0, 3000.0, {engine}, std::nullopt, post::MassProperties<>({empty, full})};
  post::LaunchSite<> space = in_flight();
  space.altitude = 400000.0;
  space.relative_speed = 7500.0;
  space.relative_flight_path_angle = 0.0;
  const Rigid simulator = rigid({.body_rates = B(2.0, 0.03, -0.02)}, space);
  const auto result =
      simulator.run({{.name = "burn", .stage = stage, .step = 0.002, .end = {"propellant_mass", 200.0}}});
  const auto momentum = [&](const auto& sample) {
    const auto at = stage.mass_properties->at(sample.state.mass);
    return Rigid::dynamics_type::angular_momentum(sample.state, at.inertia);
  };
  const auto h0 = momentum(result.samples.front());
  for (const auto& s : result.samples)
    CHECK((momentum(s) - h0).norm() <= 1e-9 * h0.norm());
  const auto& end = result.final.state;
  CHECK(end.mass < 1300.0);
  // The spin about x: I_xx w_x is constant (the products are zero, I_yy = I_zz).
  const double ixx_end = stage.mass_properties->at(end.mass).inertia(0, 0);
  CHECK(end.body_rates.x() == doctest::Approx(2.0 * 800.0 / ixx_end).epsilon(1e-9));
}

TEST_CASE("a roll-damping moment C_lp p b/2V takes out exactly the energy its moment does: dE/dt = p L") {
  Stage stage{500.0, 0.0, {}, std::nullopt, post::MassProperties<>({}, post::inertia_tensor(50.0, 400.0, 400.0))};
  stage.moments = post::AerodynamicMoments<>(1.0, {2.0, 1.0, 2.0}, {},
                                             {{post::Table<0>(-0.5), {}, "nondimensional_roll_rate"}}, {}, {});
  // Rolling about the velocity, from the air's point of view: no angle of attack, the roll alone.
  const Rigid simulator = rigid({.angles = post::AttitudeAngles::aerodynamic,
                                 .body_rates = B(3.0, 0.0, 0.0),
                                 .rates = post::StartRates::planet_relative});
  const auto result = simulator.run({{.name = "roll", .stage = stage, .step = 0.001, .end = {"time", 5.0}}});
  double dissipated = 0.0;
  for (std::size_t i = 1; i < result.samples.size(); ++i) {
    const auto& a = result.samples[i - 1].variables;
    const auto& b = result.samples[i].variables;
    const auto power = [](const post::FlightVariables<>& v) {
      return v.body_roll_rate * v.roll_moment + v.body_pitch_rate * v.pitch_moment + v.body_yaw_rate * v.yaw_moment;
    };
    dissipated += 0.5 * (power(a) + power(b)) * (b.time - a.time);
  }
  const Eigen::Matrix3d i = stage.mass_properties->points().front().inertia;
  const double e0 = post::rotational_energy(i, result.samples.front().state.body_rates);
  const double e1 = post::rotational_energy(i, result.final.state.body_rates);
  CHECK(e1 < 0.9 * e0);
  CHECK(e1 - e0 == doctest::Approx(dissipated).epsilon(1e-6));
  const auto& first = result.samples.front().variables;
  CHECK(first.nondimensional_roll_rate ==
        doctest::Approx(first.relative_roll_rate * 2.0 / (2.0 * first.atmosphere_speed)).epsilon(1e-12));
}

TEST_CASE("the start's attitude in each angle set, and its rates inertial or relative to the planet") {
  const Stage stage{1000.0, 0.0, {}, std::nullopt, post::MassProperties<>({}, inertia())};
  const Phase phase{.name = "fly", .stage = stage, .step = 0.01, .end = {"time", 0.1}};
  const auto start = [&](post::AttitudeAngles angles, post::StartRates rates) {
    return at_start(rigid({angles, 0.3, -0.2, 0.4, B(0.01, 0.02, 0.03), rates}), phase).f;
  };
  const auto relative = start(post::AttitudeAngles::relative_euler, post::StartRates::planet_relative);
  CHECK(relative.relative_roll == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(relative.relative_yaw == doctest::Approx(-0.2).epsilon(1e-12));
  CHECK(relative.relative_pitch == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(relative.relative_roll_rate == doctest::Approx(0.01).epsilon(1e-12));
  CHECK(relative.relative_yaw_rate == doctest::Approx(0.03).epsilon(1e-12));
  CHECK(relative.body_yaw_rate != doctest::Approx(0.03).epsilon(1e-9));
  const auto aerodynamic = start(post::AttitudeAngles::aerodynamic, post::StartRates::inertial);
  CHECK(aerodynamic.bank_angle == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(aerodynamic.sideslip_angle == doctest::Approx(-0.2).epsilon(1e-12));  // the yaw channel is beta
  CHECK(aerodynamic.angle_of_attack == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(aerodynamic.body_roll_rate == doctest::Approx(0.01).epsilon(1e-12));
  const auto inertial = start(post::AttitudeAngles::inertial_euler, post::StartRates::inertial);
  CHECK(inertial.roll == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(inertial.yaw == doctest::Approx(-0.2).epsilon(1e-12));
  CHECK(inertial.pitch == doctest::Approx(0.4).epsilon(1e-12));
  CHECK_THROWS_WITH_AS(rigid({.roll = std::nan("")}), doctest::Contains("not finite"), post::InputError);
}

TEST_CASE("3DOF reports the relative Euler angles of its steered attitude, the stage's mass properties and C_m") {
  Stage stage{2000.0, 0.0, {}, std::nullopt, post::MassProperties<>(B(1.0, 0.0, 0.0), inertia())};
  stage.moments =
      post::AerodynamicMoments<>(3.0, {4.0, 1.5, 4.0}, {}, {}, {{post::Table<0>(-0.4), {}, "angle_of_attack"}}, {});
  const Steered simulator(kEarth, kAir, in_flight(), post::PointMassGravity<>(kEarth.gravitational_parameter));
  const auto result = simulator.run({{.name = "glide",
                                      .stage = stage,
                                      .attitude = post::AttitudeAngles::relative_euler,
                                      .pitch = post::SteeringPolynomial<>{-0.05, {}},
                                      .yaw = post::SteeringPolynomial<>{1.4, {}},
                                      .roll = post::SteeringPolynomial<>{0.1, {}},
                                      .step = 0.05,
                                      .end = {"time", 2.0}}});
  for (const auto& s : result.samples) {
    CHECK(s.variables.relative_roll == doctest::Approx(0.1).epsilon(1e-12));
    CHECK(s.variables.relative_yaw == doctest::Approx(1.4).epsilon(1e-12));
    CHECK(s.variables.relative_pitch == doctest::Approx(-0.05).epsilon(1e-12));
    CHECK(s.variables.pitch_moment_coefficient == doctest::Approx(-0.4 * s.variables.angle_of_attack).epsilon(1e-12));
    CHECK(s.variables.inertia_xx == 800.0);
    CHECK(s.variables.center_of_mass_x == 1.0);
    CHECK(std::isnan(s.variables.body_roll_rate));
    CHECK(std::isnan(s.variables.pitch_moment));
  }
}

TEST_CASE("wind-axes coefficients: the drag opposes the air-relative velocity at any angle of attack and sideslip") {
  for (const double alpha : {-2.0, -0.3, 0.0, 0.7, 1.9}) {
    for (const double beta : {-1.2, 0.0, 0.4}) {
      const B f = post::wind_axes_force(2.0, 1.5, 0.4, 0.0, 0.0, alpha, beta);
      const B along(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
      CHECK((f.components() + 2.0 * 1.5 * 0.4 * along.components()).norm() < 1e-14);
      // At zero sideslip they are seed eq. 15's lift and drag.
      const B at_zero = post::wind_axes_force(2.0, 1.5, 0.4, 0.9, 0.0, alpha, 0.0);
      const B body = post::aerodynamic_force(2.0, 1.5, post::axial_normal_from_lift_drag(0.4, 0.9, alpha));
      CHECK((at_zero.components() - body.components()).norm() < 1e-14);
    }
  }
}
