// Impulsive burns (seed Table 9) against the rocket equation, a Hohmann transfer and a plane
// change by the textbook formulas; and the burns that cannot be made.

#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/approx.hpp"
#include "support/simulators.hpp"

using post::test::relative_error;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG0 = 9.80665;

double mu() {
  return post::planets::spherical_earth().gravitational_parameter;
}

/// On the orbit of `elements` over a spherical Earth in vacuum.
post::test::PointMassVacuumSimulator on(const post::ConicElements<double>& elements) {
  post::LaunchSite<> site;
  site.elements = elements;
  return {post::planets::spherical_earth(), post::NoAtmosphere<>(), site, post::PointMassGravity<>{mu()}};
}

/// The circle of radius `r` (m) in the plane of inclination `i`, at argument of latitude `u`.
post::ConicElements<double> circle(double r, double i = 0.0, double u = 0.0) {
  return {r, 0.0, i, 0.0, 0.0, u};
}

/// A phase that burns `impulse` at its start, with 1000 kg of structure and 500 kg of
/// propellant, and coasts `duration` s.
post::PhaseInput<> burn(const post::ImpulsiveBurn<>& impulse, double duration = 1.0) {
  return {.name = "burn",
          .stage = post::Stage<>{1000.0, 500.0, {}},
          .impulse = impulse,
          .integrator = post::LaplaceIntegration{600.0},
          .end = {"time_since_event", duration}};
}

post::SimulationOptions with_orbit() {
  post::SimulationOptions options;
  options.orbit_variables = true;
  return options;
}

}  // namespace

TEST_CASE("a speed change with a specific impulse burns the rocket equation's propellant") {
  const double r = 7.0e6, v = std::sqrt(mu() / r);
  const auto result = on(circle(r)).run({burn({.delta_v = 100.0, .specific_impulse = 300.0})});
  const auto& after = result.samples.front();
  CHECK(relative_error(after.variables.inertial_speed, v + 100.0) < 1e-14);
  CHECK(relative_error(after.state.mass, 1500.0 * std::exp(-100.0 / (kG0 * 300.0))) < 1e-14);
  CHECK(relative_error(after.variables.propellant_consumed, 1500.0 - after.state.mass) < 1e-12);
  CHECK(after.variables.impulsive_delta_v == 100.0);
  // Without a specific impulse the mass stays.
  CHECK(on(circle(r)).run({burn({.delta_v = 100.0})}).samples.front().state.mass == 1500.0);
}

TEST_CASE("a burn sized by its propellant makes the rocket equation's speed change") {
  const double r = 7.0e6, v = std::sqrt(mu() / r);
  const auto after = on(circle(r)).run({burn({.propellant = 50.0, .specific_impulse = 320.0})}).samples.front();
  const double delta_v = kG0 * 320.0 * std::log(1500.0 / 1450.0);
  CHECK(relative_error(after.variables.inertial_speed, v + delta_v) < 1e-14);
  CHECK(after.state.mass == 1450.0);
  CHECK(relative_error(after.variables.impulsive_delta_v, delta_v) < 1e-14);
}

TEST_CASE("a burn to a target speed: along the velocity, and across it") {
  const double r = 7.0e6, v = std::sqrt(mu() / r);
  const auto along = on(circle(r)).run({burn({.target_speed = v + 250.0})}).samples.front().variables;
  CHECK(relative_error(along.inertial_speed, v + 250.0) < 1e-14);
  CHECK(relative_error(along.impulsive_delta_v, 250.0) < 1e-11);
  // Straight up (pitch 90 deg): dV = sqrt(V^2 - v^2), and the flight-path angle is atan(dV / v).
  const auto up = on(circle(r)).run({burn({.target_speed = v + 250.0, .pitch = kPi / 2})}).samples.front().variables;
  const double delta_v = std::sqrt((v + 250.0) * (v + 250.0) - v * v);
  CHECK(relative_error(up.impulsive_delta_v, delta_v) < 1e-12);
  CHECK(std::abs(up.inertial_flight_path_angle - std::atan(delta_v / v)) < 1e-13);
}

TEST_CASE("a Hohmann transfer by two burns to target speeds circularizes at the far radius") {
  const double r1 = 6.778e6, r2 = 4.2164e7, a = (r1 + r2) / 2;
  const double v_transfer_p = std::sqrt(mu() * (2 / r1 - 1 / a)), v2 = std::sqrt(mu() / r2);
  post::PhaseInput<> first = burn({.target_speed = v_transfer_p});
  first.end = {"TRUAN", kPi};
  post::PhaseInput<> second{
      .name = "circularize", .impulse = post::ImpulsiveBurn<>{.target_speed = v2}, .end = {"time_since_event", 1.0}};
  const auto result = on(circle(r1)).run({first, second}, with_orbit());
  const auto& apoapsis = result.phase_starts[1].variables;
  // The textbook transfer: half the ellipse's period, and dV = (v_p - v1) + (v2 - v_a).
  CHECK(std::abs(apoapsis.time - kPi * std::sqrt(a * a * a / mu())) < 1e-4);
  CHECK(relative_error(apoapsis.radius, r2) < 1e-12);
  // (The event finds TA = 180 deg to 1e-8 rad: the burn leaves e ~ e_transfer 1e-8.)
  CHECK(apoapsis.eccentricity < 1e-8);
  const double v1 = std::sqrt(mu() / r1), v_transfer_a = v_transfer_p * r1 / r2;
  CHECK(relative_error(apoapsis.impulsive_delta_v, (v_transfer_p - v1) + (v2 - v_transfer_a)) < 1e-10);
}

TEST_CASE("a plane change at the node turns the orbit by its angle at 2 v sin(di/2)") {
  const double r = 7.0e6, v = std::sqrt(mu() / r), turn = 0.2;
  const auto after = on(circle(r, 0.5))
                         .run({burn({.delta_v = 2 * v * std::sin(turn / 2), .yaw = kPi / 2 + turn / 2})}, with_orbit())
                         .samples.front()
                         .variables;
  CHECK(relative_error(after.inertial_speed, v) < 1e-13);
  CHECK(std::abs(std::abs(after.inclination - 0.5) - turn) < 1e-13);
  CHECK(after.eccentricity < 1e-12);
}

TEST_CASE("burns that cannot be made are refused, naming the phase") {
  const auto sim = on(circle(7.0e6));
  CHECK_THROWS_WITH_AS(sim.run({burn({.delta_v = 5000.0, .specific_impulse = 300.0})}),
                       doctest::Contains("needs 1225.8"), post::InputError);
  CHECK_THROWS_WITH_AS(sim.run({burn({.delta_v = 5000.0, .specific_impulse = 300.0})}),
                       doctest::Contains("the stage has 500 kg"), post::InputError);
  CHECK_THROWS_WITH_AS(sim.run({burn({.delta_v = 10.0, .propellant = 1.0, .specific_impulse = 300.0})}),
                       doctest::Contains("sized 2 ways"), post::InputError);
  CHECK_THROWS_WITH_AS(sim.run({burn({.propellant = 10.0})}), doctest::Contains("no specific impulse"),
                       post::InputError);
  // Straight up, no speed below the horizontal one is reachable.
  CHECK_THROWS_WITH_AS(sim.run({burn({.target_speed = 1000.0, .pitch = kPi / 2})}),
                       doctest::Contains("cannot reach the speed"), post::InputError);
  CHECK_THROWS_WITH_AS(sim.run({burn({.delta_v = -1.0})}), doctest::Contains("negative"), post::InputError);
  try {
    sim.run({burn({.delta_v = 5000.0, .specific_impulse = 300.0})});
  } catch (const post::Error& error) {
    CHECK(error.where().phase == "burn");
    CHECK(!error.fix().empty());
  }
}
