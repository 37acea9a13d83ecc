// The 3DOF run loop against analytic solutions: the rocket equation, Kepler's problem, event
// times, the acceleration limit, staging; and its errors.

#include <post/planet/exponential_atmosphere.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/planet_frames.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "support/approx.hpp"

using post::test::relative_error;

namespace {

constexpr double kG0 = 9.80665;
constexpr double kPi = std::numbers::pi;

/// A planet whose gravity is negligible (mu = 1 m^3/s^2) and which does not turn.
post::Planet<double> free_space() {
  return {"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
}

/// One engine of 1 MN vacuum thrust and 300 s Isp on 10 t of structure and 40 t of propellant.
post::Stage<> test_stage() {
  return {1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt};
}

post::PhaseInput<> burn(const std::string& variable, double value) {
  return {.name = "burn", .stage = test_stage(), .step = 0.5, .end = {variable, value}};
}

post::Simulator<post::NoAtmosphere<>> simulator(post::Planet<double> planet = free_space(), double altitude = 1.0e6) {
  return {std::move(planet), post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, altitude, 0.5}};
}

}  // namespace

TEST_CASE("a vacuum burn follows the rocket equation") {
  // With no gravity, drag or rotation: v = v_e ln(m0 / m), and the distance flown is
  // s = v_e t - (v_e m / m_dot) ln(m0 / m), v_e = g0 Isp.
  const auto result = simulator().run({burn("time", 100.0)});
  const double v_e = kG0 * 300.0;
  const double m_dot = 1.0e6 / v_e;
  const double m0 = 5.0e4, m = m0 - m_dot * 100.0;
  const auto& end = result.final;
  CHECK(relative_error(end.state.mass, m) < 1e-13);
  CHECK(relative_error(end.variables.inertial_speed, v_e * std::log(m0 / m)) < 1e-10);
  const double distance = v_e * 100.0 - v_e * m / m_dot * std::log(m0 / m);
  const auto start = result.phase_starts.front().state.position;
  CHECK(relative_error((end.state.position - start).norm(), distance) < 1e-10);
  // With all Euler angles zero the thrust is along x_L, the launch site's geodetic vertical.
  CHECK(relative_error(end.variables.altitude - 1.0e6, distance) < 1e-9);
}

TEST_CASE("events on a non-time criterion are found by the secant iteration to their tolerance") {
  // Speed 1000 m/s is reached at t* = (m0 / m_dot) (1 - exp(-1000 / v_e)).
  const double v_e = kG0 * 300.0;
  const double m_dot = 1.0e6 / v_e;
  post::SimulationOptions options;
  options.event_tolerance = 1e-9;
  const auto result = simulator().run({burn("inertial_speed", 1000.0)}, options);
  CHECK(std::abs(result.final.variables.inertial_speed - 1000.0) <= 1e-9);
  CHECK(result.final.variables.time == doctest::Approx(5.0e4 / m_dot * (1.0 - std::exp(-1000.0 / v_e))).epsilon(1e-11));
  // Depletion, by POST's name for the propellant: t = 40 t / m_dot exactly.
  const auto depleted = simulator().run({burn("WPROP", 0.0)}, options);
  CHECK(depleted.final.variables.time == doctest::Approx(4.0e4 / m_dot).epsilon(1e-12));
}

TEST_CASE("the acceleration limit throttles the engines to hold the sensed acceleration") {
  // 1 MN on 50 t is 20 m/s^2 at ignition: a 25 m/s^2 limit engages once the mass is below 40 t.
  auto phase = burn("time", 60.0);
  phase.max_acceleration = 25.0;
  const auto result = simulator().run({phase});
  const double v_e = kG0 * 300.0;
  const double t_limit = 1.0e4 / (1.0e6 / v_e);  // 10 t burnt
  int limited = 0;
  for (const auto& s : result.samples) {
    if (s.variables.time <= t_limit) {
      CHECK(s.variables.throttle == 1.0);
    } else {
      ++limited;
      CHECK(relative_error(s.variables.sensed_acceleration, 25.0) < 1e-12);
      CHECK(s.variables.throttle < 1.0);
    }
  }
  CHECK(limited > 10);
  // Past the onset the speed grows by exactly 25 m/s^2.
  const double v_onset = v_e * std::log(5.0e4 / 4.0e4);
  CHECK(relative_error(result.final.variables.inertial_speed, v_onset + 25.0 * (60.0 - t_limit)) < 1e-6);
}

TEST_CASE("a coast in vacuum follows Kepler's problem") {
  // Burn horizontally (pitch -90 deg tips x_B from the vertical to downrange) to 7.9 km/s at
  // 300 km, then coast.
  auto earth = post::planets::spherical_earth();
  earth.rotation_rate = 0.0;
  const auto sim = simulator(earth, 3.0e5);
  const post::PhaseInput<> first{.name = "burn",
                                 .stage = post::Stage<>{1.0e4, 9.0e4, {post::RocketEngine<>{1.0e7, 450.0, 0.0}}},
                                 .pitch = post::SteeringPolynomial<>{-kPi / 2, {0, 0, 0}},
                                 .step = 0.5,
                                 .end = {"inertial_speed", 7900.0}};
  const post::PhaseInput<> coast{
      .name = "coast", .engines = std::vector<post::Engine<>>{}, .step = 1.0, .end = {"time_since_event", 2000.0}};
  const auto result = sim.run({first, coast});
  const auto start = result.phase_starts.back().state;
  const auto end = result.final.state;
  // Elliptic Kepler propagation from the coast's start: Kepler's equation by Newton's method and
  // the f and g functions (Battin, An Introduction to the Mathematics of Astrodynamics, 4.3).
  const double mu = earth.gravitational_parameter;
  const Eigen::Vector3d r0 = start.position.components(), v0 = start.velocity.components();
  const double r0n = r0.norm(), a = 1.0 / (2.0 / r0n - v0.squaredNorm() / mu), n = std::sqrt(mu / (a * a * a));
  const double e_cos = 1.0 - r0n / a, e_sin = r0.dot(v0) / std::sqrt(mu * a);
  double delta_e = n * 2000.0;
  for (int i = 0; i < 50; ++i) {
    delta_e -= (delta_e - e_cos * std::sin(delta_e) + e_sin * (1.0 - std::cos(delta_e)) - n * 2000.0) /
               (1.0 - e_cos * std::cos(delta_e) + e_sin * std::sin(delta_e));
  }
  const double f = 1.0 - a / r0n * (1.0 - std::cos(delta_e));
  const double g = 2000.0 - (delta_e - std::sin(delta_e)) / n;
  const Eigen::Vector3d r = f * r0 + g * v0;
  CHECK((end.position.components() - r).norm() / r.norm() < 1e-8);
  // Energy and angular momentum are conserved along the coast.
  const auto energy = [&](const post::State3<>& s) { return s.velocity.squared_norm() / 2 - mu / s.position.norm(); };
  CHECK(relative_error(energy(end), energy(start)) < 1e-9);
  CHECK(relative_error(cross(end.position, end.velocity).norm(), cross(start.position, start.velocity).norm()) < 1e-9);
  CHECK(end.mass == start.mass);
}

TEST_CASE("a new stage jettisons the old one; both sides of the event are recorded") {
  const post::Stage<> upper{2.0e3, 8.0e3, {post::RocketEngine<>{2.0e5, 450.0, 0.0}}, std::nullopt};
  const post::PhaseInput<> second{.name = "upper", .stage = upper, .end = {"time_since_event", 10.0}};
  const auto result = simulator().run({burn("propellant_mass", 0.0), second});
  REQUIRE(result.events.size() == 1);
  const auto& event = result.events.front();
  CHECK(event.name == "upper");
  CHECK(event.before.variables.time == event.after.variables.time);
  CHECK(relative_error(event.before.variables.mass, 1.0e4) < 1e-9);
  CHECK(event.after.variables.mass == 1.0e4);
  CHECK(event.after.variables.propellant_mass == 8.0e3);
  CHECK(event.before.variables.thrust == doctest::Approx(1.0e6));
  CHECK(event.after.variables.thrust == doctest::Approx(2.0e5));
  CHECK(result.phase_starts.size() == 2);
}

TEST_CASE("a steering law carries over an event continuously, whatever its argument") {
  // Pitch linear in altitude; the next phase only jettisons, so the same law goes on, and a
  // re-given law without c0 continues from the angle the previous one reached.
  auto first = burn("time", 10.0);
  first.pitch = post::SteeringPolynomial<>{0.01, {-2.0e-5, 0.0, 0.0}, "altitude"};
  const post::PhaseInput<> drop{.name = "drop", .jettison_mass = 100.0, .end = {"time_since_event", 5.0}};
  const post::PhaseInput<> regiven{.name = "regiven",
                                   .pitch = post::SteeringPolynomial<>{std::nullopt, {-4.0e-5, 0.0, 0.0}, "altitude"},
                                   .end = {"time_since_event", 5.0}};
  const auto result = simulator().run({first, drop, regiven});
  REQUIRE(result.events.size() == 2);
  for (const auto& event : result.events) {
    CAPTURE(event.name);
    CHECK(event.after.variables.pitch == doctest::Approx(event.before.variables.pitch).epsilon(1e-14));
  }
  // The carried law is the same polynomial: 0.01 - 2e-5 h through the jettison phase.
  const auto& mid = result.samples[result.phase_sample[1] + 2].variables;
  CHECK(mid.pitch == doctest::Approx(0.01 - 2.0e-5 * mid.altitude).epsilon(1e-12));
  CHECK(result.phase_starts.size() == 3);
}

TEST_CASE("each steering law reproduces its formula (seed eqs. 20-22)") {
  // Polynomial in altitude (eq. 20): pitch = c0 + c1 h.
  auto by_altitude = burn("time", 20.0);
  by_altitude.pitch = post::SteeringPolynomial<>{0.01, {-2.0e-5, 0.0, 0.0}, "ALTITO"};
  for (const auto& s : simulator().run({by_altitude}).samples) {
    CHECK(s.variables.pitch == doctest::Approx(0.01 - 2.0e-5 * s.variables.altitude).epsilon(1e-13));
  }
  // Table in time (eq. 21), with the table's multiplier.
  const post::Table<1> profile({0.0, 10.0, 20.0}, {0.0, -0.2, -0.5}, {.multiplier = 0.5});
  auto by_table = burn("time", 20.0);
  by_table.pitch = post::SteeringTable<>{profile, "time"};
  for (const auto& s : simulator().run({by_table}).samples) {
    CHECK(s.variables.pitch == doctest::Approx(profile(s.variables.time)).epsilon(1e-13));
  }
  // Piecewise linear to the end event (eq. 22): from the carried -0.1 rad at speed v1 to
  // -0.6 rad at the speed of the event, linear in speed between.
  auto first = burn("time", 5.0);
  first.pitch = post::SteeringPolynomial<>{-0.1, {0.0, 0.0, 0.0}};
  const post::PhaseInput<> to_event{
      .name = "to event", .pitch = post::SteeringToEvent<>{-0.6}, .end = {"inertial_speed", 1500.0}};
  const auto result = simulator().run({first, to_event});
  const double v1 = result.phase_starts.back().variables.inertial_speed;
  CHECK(result.phase_starts.back().variables.pitch == doctest::Approx(-0.1));
  CHECK(result.final.variables.pitch == doctest::Approx(-0.6).epsilon(1e-9));
  for (const auto& s : result.samples) {
    if (s.variables.time <= 5.0) continue;
    CHECK(s.variables.pitch ==
          doctest::Approx(-0.1 - 0.5 * (s.variables.inertial_speed - v1) / (1500.0 - v1)).epsilon(1e-12));
  }
}

TEST_CASE("relative Euler angles steer from the local north-east-down axes") {
  // Pitch +90 deg: the nose up the local vertical, so a burn from rest in free space is radial
  // and the altitude gained is the rocket-equation distance.
  auto up = burn("time", 50.0);
  up.attitude = post::AttitudeAngles::relative_euler;
  up.pitch = post::SteeringPolynomial<>{kPi / 2, {0.0, 0.0, 0.0}};
  const auto result = simulator().run({up});
  const double v_e = kG0 * 300.0, m_dot = 1.0e6 / v_e, m = 5.0e4 - m_dot * 50.0;
  const double distance = v_e * 50.0 - v_e * m / m_dot * std::log(5.0e4 / m);
  CHECK(relative_error(result.final.variables.altitude - 1.0e6, distance) < 1e-9);
  // Yaw +90 deg, pitch 0: the nose east, so a 1 s burn from rest heads east.
  auto east = burn("time", 1.0);
  east.attitude = post::AttitudeAngles::relative_euler;
  east.yaw = post::SteeringPolynomial<>{kPi / 2, {0.0, 0.0, 0.0}};
  const auto heading = simulator().run({east}).final.state;
  const auto& r = heading.position;
  const auto east_axis = post::Vector3<post::Eci>(-r.y(), r.x(), 0.0).normalized();
  CHECK(dot(heading.velocity.normalized(), east_axis) == doctest::Approx(1.0).epsilon(1e-6));
}

TEST_CASE("engine incidence turns the thrust (seed eq. 14), and the limit holds along it") {
  // All Euler angles zero: body axes are the launch axes, x up and z downrange.
  const double incidence = 0.3;
  auto phase = burn("time", 10.0);
  std::get<post::RocketEngine<>>(phase.stage->engines.front()).pitch_incidence = incidence;
  phase.max_acceleration = 21.0;
  const auto sim = simulator();
  const auto result = sim.run({phase});
  // The free-space planet is a sphere: geodetic latitude = geocentric, 0.3 rad.
  const auto C_launch_eci = post::launch_from_eci(0.3, 1.0, 0.5);
  const auto v_launch = C_launch_eci * result.final.state.velocity;
  CHECK(v_launch.x() / v_launch.norm() == doctest::Approx(std::cos(incidence)).epsilon(1e-9));
  CHECK(v_launch.z() / v_launch.norm() == doctest::Approx(-std::sin(incidence)).epsilon(1e-9));
  CHECK(v_launch.y() == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(relative_error(result.final.variables.sensed_acceleration, 21.0) < 1e-12);
}

TEST_CASE("a jettison drops structure at the event (seed eq. 7)") {
  const post::PhaseInput<> drop{.name = "fairing", .jettison_mass = 2500.0, .end = {"time_since_event", 1.0}};
  const auto result = simulator().run({burn("time", 10.0), drop});
  const auto& event = result.events.front();
  CHECK(event.after.variables.mass == doctest::Approx(event.before.variables.mass - 2500.0).epsilon(1e-15));
  CHECK(event.after.variables.propellant_mass == doctest::Approx(event.before.variables.propellant_mass));
  const post::PhaseInput<> too_much{.name = "2", .jettison_mass = 2.0e4, .end = {"time_since_event", 1.0}};
  CHECK_THROWS_WITH_AS(simulator().run({burn("time", 10.0), too_much}), doctest::Contains("jettison mass"),
                       post::InputError);
}

TEST_CASE("the air-relative velocity includes the wind (seed eq. 4)") {
  // A burn through a constant wind of (10 N, 15 E, 2 down) m/s: the simulator's air speed equals
  // |V_I - Omega x r - [IG]^-1 V_WG| computed from the planet functions at every sample.
  const post::Table<1> north({0.0, 1.0e7}, {10.0, 10.0}), east({0.0, 1.0e7}, {15.0, 15.0}),
      down({0.0, 1.0e7}, {2.0, 2.0});
  const post::GeographicWind<double> wind(north, east, down);
  auto planet = free_space();
  planet.rotation_rate = 7.29e-5;
  const post::Simulator<post::ExponentialAtmosphere<>, post::ZonalGravity<double>, post::GeographicWind<double>> windy(
      planet, post::ExponentialAtmosphere<>(1.2, 7000.0, 250.0), post::LaunchSite<>{0.3, 1.0, 1000.0, 0.5},
      planet.gravity(), wind);
  auto phase = burn("time", 10.0);
  phase.pitch = post::SteeringPolynomial<>{-0.4, {0.0, 0.0, 0.0}};
  for (const auto& s : windy.run({phase}).samples) {
    const auto& r = s.state.position;
    const double latitude = post::Ellipsoid<double>::geocentric_latitude(r);
    const double longitude = std::atan2(r.y(), r.x());  // inertial
    const auto C_g_eci = post::geographic_from<post::Eci>(latitude, longitude);
    const double expected = post::atmosphere_relative_velocity(planet, r, s.state.velocity, C_g_eci, wind(0.0)).norm();
    CHECK(relative_error(s.variables.atmosphere_speed, expected) < 1e-12);
    CHECK(relative_error(s.variables.dynamic_pressure, 0.5 * s.variables.density * expected * expected) < 1e-12);
  }
}

/// A winged test stage: drag and lift coefficients that vary in angle of attack and Mach.
post::Stage<> winged_stage() {
  const std::vector<double> alpha{-0.5, 0.5}, mach{0.0, 10.0};
  return {1.0e4,
          4.0e4,
          {post::RocketEngine<>{1.0e6, 300.0, 0.0}},
          post::LiftDragAerodynamics<>(2.0, post::Table<2>({alpha, mach}, {0.6, 0.3, 0.5, 0.2}),
                                       post::Table<2>({alpha, mach}, {-0.8, -0.5, 0.8, 0.5}))};
}

TEST_CASE("a density multiplier acts as the same multiplier on every aerodynamic coefficient") {
  // D = 1/2 (k rho) V^2 S C_D = 1/2 rho V^2 S (k C_D): the two runs feel the same forces, and
  // the dictionary's density and dynamic pressure are k times the model's.
  const post::Simulator<post::ExponentialAtmosphere<>> air(post::planets::spherical_earth(),
                                                           post::ExponentialAtmosphere<>(1.2, 7000.0, 250.0),
                                                           post::LaunchSite<>{0.3, 1.0, 1000.0, 0.5});
  auto phase = burn("time", 40.0);
  phase.stage = winged_stage();
  phase.pitch = post::SteeringPolynomial<>{-0.2, {-0.004, 0.0, 0.0}};
  auto denser = phase;
  denser.density_multiplier = 1.15;
  auto multiplied = phase;
  auto& tables = std::get<post::LiftDragAerodynamics<>>(*multiplied.stage->aerodynamics);
  tables.set_drag_multiplier(1.15);
  tables.set_lift_multiplier(1.15);
  const auto plain = air.run({phase}), dense = air.run({denser}), scaled = air.run({multiplied});
  const auto& d = dense.final;
  CHECK(relative_error(d.state.position.norm(), plain.final.state.position.norm()) > 1e-7);  // the air acts
  CHECK((d.state.position - scaled.final.state.position).norm() < 1e-9 * d.state.position.norm());
  CHECK((d.state.velocity - scaled.final.state.velocity).norm() < 1e-9 * d.state.velocity.norm());
  CHECK(relative_error(d.variables.density, 1.15 * scaled.final.variables.density) < 1e-14);
  CHECK(relative_error(d.variables.dynamic_pressure, 1.15 * scaled.final.variables.dynamic_pressure) < 1e-14);
  // Carried over to the next phase, until changed: the density against the model's at the
  // altitude reached.
  const post::ExponentialAtmosphere<> model(1.2, 7000.0, 250.0);
  const auto model_density = [&](const auto& f) { return model(f.altitude).density; };
  auto coast =
      post::PhaseInput<>{.name = "coast", .engines = std::vector<post::Engine<>>{}, .end = {"time_since_event", 5.0}};
  const auto carried = air.run({denser, coast}).final.variables;
  CHECK(relative_error(carried.density, 1.15 * model_density(carried)) < 1e-14);
  coast.density_multiplier = 1.0;
  const auto reset = air.run({denser, coast}).final.variables;
  CHECK(relative_error(reset.density, model_density(reset)) < 1e-14);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    denser.density_multiplier = bad;
    CHECK_THROWS_WITH_AS(air.run({denser}), doctest::Contains("is not a positive finite factor"), post::InputError);
  }
}

TEST_CASE("a wind multiplier flies the wind model scaled") {
  // A wind profile times 2 by the multiplier, and the profile of twice the wind: the same flight.
  const post::Table<1> north({0.0, 1.0e5}, {10.0, 30.0}), east({0.0, 1.0e5}, {15.0, -5.0}),
      down({0.0, 1.0e5}, {2.0, 0.0});
  const post::Table<1> north2({0.0, 1.0e5}, {20.0, 60.0}), east2({0.0, 1.0e5}, {30.0, -10.0}),
      down2({0.0, 1.0e5}, {4.0, 0.0});
  using Windy =
      post::Simulator<post::ExponentialAtmosphere<>, post::ZonalGravity<double>, post::GeographicWind<double>>;
  const auto planet = post::planets::spherical_earth();
  const post::LaunchSite<> site{0.3, 1.0, 1000.0, 0.5};
  const Windy once(planet, post::ExponentialAtmosphere<>(1.2, 7000.0, 250.0), site, planet.gravity(),
                   post::GeographicWind<double>(north, east, down));
  const Windy twice(planet, post::ExponentialAtmosphere<>(1.2, 7000.0, 250.0), site, planet.gravity(),
                    post::GeographicWind<double>(north2, east2, down2));
  auto phase = burn("time", 40.0);
  phase.stage = winged_stage();
  phase.pitch = post::SteeringPolynomial<>{-0.2, {-0.004, 0.0, 0.0}};
  const auto doubled = twice.run({phase});
  phase.wind_multiplier = 2.0;
  const auto scaled = once.run({phase});
  CHECK((scaled.final.state.position - doubled.final.state.position).norm() < 1e-9);
  CHECK(relative_error(scaled.final.variables.atmosphere_speed, doubled.final.variables.atmosphere_speed) < 1e-12);
  phase.wind_multiplier = 0.0;
  const auto calm = once.run({phase}).final.variables;
  CHECK(relative_error(calm.atmosphere_speed, calm.relative_speed) < 1e-14);
  phase.wind_multiplier = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(once.run({phase}), doctest::Contains("wind multiplier is not finite"), post::InputError);
}

TEST_CASE("reaching an altitude bound ends the run there, with the reason") {
  // Straight up for 20 s on the spherical Earth, then a coast that would last an hour: the
  // vehicle falls back to the 1000 km floor well before, and stops on it.
  auto earth = post::planets::spherical_earth();
  earth.rotation_rate = 0.0;
  post::SimulationOptions bounded;
  bounded.min_altitude = 1.0e6;
  const post::PhaseInput<> coast{
      .name = "coast", .engines = std::vector<post::Engine<>>{}, .end = {"time_since_event", 3600.0}};
  const auto result = simulator(earth, 1.0e6 + 1.0).run({burn("time", 20.0), coast}, bounded);
  CHECK(result.termination.find("reached its lower bound of 1e+06 m in phase coast") != std::string::npos);
  CHECK(result.final.variables.altitude == doctest::Approx(1.0e6).epsilon(1e-14));
  CHECK(result.final.variables.time < 3600.0);
  CHECK(simulator().run({burn("time", 1.0)}).termination.empty());
}

TEST_CASE("the surface ends a run by default: a fall in a vacuum stops at impact") {
  // Dropped from 10 km over a spherical Earth that does not turn, with no atmosphere: the fall
  // once went through the centre and out at 127 km/s. It stops at the surface (1 mm below it,
  // the default bound), after the free-fall time of the inverse-square field.
  auto earth = post::planets::spherical_earth();
  earth.rotation_rate = 0.0;
  const double mu = earth.gravitational_parameter, r0 = earth.equatorial_radius + 1.0e4,
               r1 = earth.equatorial_radius - 1.0e-3;
  // Radial fall from rest at r0 (Kepler's degenerate ellipse): t = sqrt(r0^3 / 2 mu) (sqrt(x (1 - x)) + acos(sqrt(x))),
  // x = r1 / r0.
  const double x = r1 / r0;
  const double fall_time = std::sqrt(r0 * r0 * r0 / (2.0 * mu)) * (std::sqrt(x * (1.0 - x)) + std::acos(std::sqrt(x)));
  const post::Stage<> inert{1000.0, 0.0, {}, std::nullopt};
  const auto result = simulator(earth, 1.0e4).run({{.name = "fall", .stage = inert, .end = {"time", 3600.0}}});
  CHECK(result.termination.find("(the surface: impact) in phase fall") != std::string::npos);
  CHECK(result.final.variables.altitude == doctest::Approx(-1.0e-3).epsilon(1e-6));
  CHECK(result.final.variables.time == doctest::Approx(fall_time).epsilon(1e-9));
}

TEST_CASE("a start below the surface or beyond the planet's centre is refused") {
  const post::PhaseInput<> phase = burn("time", 1.0);
  CHECK_THROWS_WITH_AS(simulator(free_space(), -100.0).run({phase}),
                       doctest::Contains("starts at an altitude of -100 m, outside the bounds"), post::InputError);
  CHECK_THROWS_WITH_AS(simulator(free_space(), -1.3e7), doctest::Contains("deeper than the planet's centre"),
                       post::InputError);
  const auto site = [](double latitude, double speed) {
    return post::LaunchSite<>{.geocentric_latitude = latitude, .altitude = 1.0, .relative_speed = speed};
  };
  using Sim = post::Simulator<post::NoAtmosphere<>>;
  CHECK_THROWS_WITH_AS(Sim(free_space(), post::NoAtmosphere<>(), site(2.0, 0.0)),
                       doctest::Contains("LaunchSite::geocentric_latitude is 2"), post::InputError);
  CHECK_THROWS_WITH_AS(Sim(free_space(), post::NoAtmosphere<>(), site(0.0, -5.0)),
                       doctest::Contains("LaunchSite::relative_speed is -5"), post::InputError);
  CHECK_THROWS_WITH_AS(Sim(free_space(), post::NoAtmosphere<>(), site(0.0, NAN)),
                       doctest::Contains("LaunchSite::relative_speed is nan"), post::InputError);
  post::SimulationOptions underground;
  underground.min_altitude = -1.0e3;
  CHECK(simulator(free_space(), -100.0).run({phase}, underground).termination.empty());
}

TEST_CASE("a sample interval bounds the record of many short steps without changing the flight") {
  const auto sim = simulator();
  post::PhaseInput<> fine = burn("time", 10.0);
  fine.step = 1.0e-3;
  const post::PhaseInput<> coast{.name = "coast", .step = 1.0e-3, .end = {"time_since_event", 5.0}};
  post::SimulationOptions every_second;
  every_second.sample_interval = 1.0;
  const auto all = sim.run({fine, coast});
  const auto thinned = sim.run({fine, coast}, every_second);
  CHECK(all.samples.size() == 15'001);
  // The start, one a second in each phase, the phase's end: 1 + 10 + 5 (the ends fall on whole seconds).
  CHECK(thinned.samples.size() == 16);
  // Each a sample of the full record, at most a second and a step after the one before (shorter
  // before an event).
  std::size_t j = 0;
  for (std::size_t k = 1; k < thinned.samples.size(); ++k) {
    const double t = thinned.samples[k].variables.time;
    CHECK(t - thinned.samples[k - 1].variables.time <= 1.0 + 1.0e-3 + 1e-9);
    while (j < all.samples.size() && all.samples[j].variables.time < t)
      ++j;
    REQUIRE(j < all.samples.size());
    CHECK(all.samples[j].state.position == thinned.samples[k].state.position);
  }
  // Storing fewer samples changes nothing flown: the same steps, the same events, the same end.
  CHECK(thinned.final.state.position == all.final.state.position);
  CHECK(thinned.final.state.velocity == all.final.state.velocity);
  REQUIRE(thinned.events.size() == all.events.size());
  CHECK(thinned.events[0].after.variables.time == all.events[0].after.variables.time);
  post::SimulationOptions backwards;
  backwards.sample_interval = -1.0;
  CHECK_THROWS_WITH_AS(sim.run({fine}, backwards), doctest::Contains("SimulationOptions::sample_interval is -1"),
                       post::InputError);
}

TEST_CASE("bad input is refused with the phase, event and time") {
  const auto sim = simulator();
  CHECK_THROWS_WITH_AS(sim.run({burn("ALTITUD", 1.0)}), doctest::Contains("unknown variable 'ALTITUD'"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(sim.run({burn("ALTITUD", 1.0)}), doctest::Contains("phase burn"), post::InputError);
  post::SimulationOptions short_run;
  short_run.max_time = 50.0;
  auto never = burn("inertial_speed", 1.0e7);
  never.engines = std::vector<post::Engine<>>{};
  CHECK_THROWS_WITH_AS(sim.run({never}, short_run), doctest::Contains("did not occur within t = 50 s"),
                       post::DomainError);
  CHECK_THROWS_WITH_AS(sim.run({never}, short_run), doctest::Contains("event inertial_speed = 1e+07"),
                       post::DomainError);
  // An adaptive integrator's steps end on the time limit: there it is the limit that is named
  // (once "the step became too small for the time to advance").
  for (const post::PhaseIntegrator& adaptive :
       {post::PhaseIntegrator(post::AdaptiveIntegration<post::DormandPrince54>{}),
        post::PhaseIntegrator(post::AdamsIntegration{})}) {
    never.integrator = adaptive;
    CHECK_THROWS_WITH_AS(sim.run({never}, short_run), doctest::Contains("did not occur within t = 50 s"),
                         post::DomainError);
  }
  const post::PhaseInput<> no_stage{.name = "1", .end = {"time", 1.0}};
  CHECK_THROWS_WITH_AS(sim.run({no_stage}), doctest::Contains("gives no stage"), post::InputError);
  auto bad_step = burn("time", 1.0);
  bad_step.step = 0.0;
  CHECK_THROWS_WITH_AS(sim.run({bad_step}), doctest::Contains("step of 0 s is not a finite step"), post::InputError);
  auto crowded = burn("time", 1.0);
  crowded.stage->engines.assign(16, post::RocketEngine<>{1.0e5, 300.0, 0.0});
  CHECK_THROWS_WITH_AS(sim.run({crowded}), doctest::Contains("at most 15 engines"), post::InputError);
  const post::PhaseInput<> back_in_time{.name = "2", .end = {"time", 5.0}};
  CHECK_THROWS_WITH_AS(sim.run({burn("time", 10.0), back_in_time}), doctest::Contains("has already passed"),
                       post::InputError);
  auto circular = burn("time", 1.0);
  circular.pitch = post::SteeringPolynomial<>{0.0, {1.0, 0.0, 0.0}, "angle_of_attack"};
  CHECK_THROWS_WITH_AS(sim.run({circular}), doctest::Contains("depends on the attitude"), post::InputError);
  post::SimulationOptions endless;
  endless.max_time = INFINITY;
  CHECK_THROWS_WITH_AS(sim.run({burn("time", 1.0)}, endless), doctest::Contains("SimulationOptions::max_time is inf"),
                       post::InputError);
  post::SimulationOptions sloppy;
  sloppy.event_tolerance = 0.0;
  CHECK_THROWS_WITH_AS(sim.run({burn("time", 1.0)}, sloppy), doctest::Contains("event_tolerance is 0"),
                       post::InputError);
  sloppy.event_tolerance = 1e5;  // once ended every phase at t = 0
  CHECK_THROWS_WITH_AS(sim.run({burn("time", 100.0)}, sloppy), doctest::Contains("event_tolerance is 100000"),
                       post::InputError);
  // Steps too short to fly a phase: refused, or stopped at the samples' bound with the step named,
  // instead of filling the memory (a 1e-5 s step once stored 7.2 GB in 85 s).
  post::PhaseInput<> sliver{.name = "sliver", .step = 1e-300, .end = {"time_since_event", 1.0}};
  CHECK_THROWS_WITH_AS(sim.run({burn("time", 10.0), sliver}), doctest::Contains("step of 1e-300 s is not a finite"),
                       post::InputError);
  post::SimulationOptions few_samples;
  few_samples.max_samples = 1000;
  post::PhaseInput<> fine = burn("time", 100.0);
  fine.step = 1e-5;
  CHECK_THROWS_WITH_AS(sim.run({fine}, few_samples),
                       doctest::Contains("stored 1000 samples, one per step (the last of 1e-05 s)"), post::DomainError);
  auto nan_end = burn("time", NAN);
  CHECK_THROWS_WITH_AS(sim.run({nan_end}), doctest::Contains("not finite"), post::InputError);
  auto negative_propellant = burn("time", 1.0);
  negative_propellant.stage->propellant_mass = -1.0;
  CHECK_THROWS_WITH_AS(sim.run({negative_propellant}), doctest::Contains("non-negative"), post::InputError);
  auto massless = burn("time", 1.0);
  massless.stage->structure_mass = 0.0;
  massless.stage->propellant_mass = 0.0;
  CHECK_THROWS_WITH_AS(sim.run({massless}), doctest::Contains("structure mass is 0 kg"), post::InputError);
  auto nan_pitch = burn("time", 1.0);
  nan_pitch.pitch = post::SteeringPolynomial<>{0.0, {NAN, 0.0, 0.0}};
  CHECK_THROWS_WITH_AS(sim.run({nan_pitch}), doctest::Contains("coefficient c1 is nan"), post::InputError);
  auto infinite_target = burn("time", 1.0);
  infinite_target.pitch = post::SteeringToEvent<>{INFINITY};
  CHECK_THROWS_WITH_AS(sim.run({infinite_target}), doctest::Contains("target angle is inf"), post::InputError);
  const post::PhaseInput<> again{.name = "burn", .end = {"time_since_event", 1.0}};
  CHECK_THROWS_WITH_AS(sim.run({burn("time", 1.0), again}), doctest::Contains("phases 1 and 2 are both named 'burn'"),
                       post::InputError);
}
