// The dictionary's orbit variables against closed forms (vis-viva, the apses, Kepler's period),
// and as event criteria: a coast to apoapsis against Kepler's time to it, equatorial crossings
// half a period apart, a longitude across the date line, the longitude under the periapsis.

#include <post/dynamics/orbit_variables.hpp>
#include <post/integrate/integrator_choice.hpp>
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
constexpr double kMu = 3.986004418e14;
constexpr double kRadius = 6.378137e6;
/// A sphere of radius kRadius and gravitational parameter kMu that does not turn.
const post::Planet<double> kSphere{"sphere", kRadius, kRadius, kMu, 0.0, 0.0, 0.0, 0.0};

/// The orbit variables of the conic of `elements` on a sphere of radius kRadius.
post::FlightVariables<> of(const post::ConicElements<double>& elements,
                           const post::Ellipsoid<>& surface = {kRadius, kRadius}) {
  const auto state = post::conic_state(elements, kMu);
  post::FlightVariables<> f;
  post::orbit_variables(kSphere, surface, 0.0, state.position, state.velocity, state.velocity, f);
  return f;
}

/// The radius (m) of an altitude over the spherical Earth, and the speed of a circular orbit there.
double radius_at(double altitude) {
  return post::planets::spherical_earth().equatorial_radius + altitude;
}
double circular_speed(double altitude) {
  return std::sqrt(post::planets::spherical_earth().gravitational_parameter / radius_at(altitude));
}

/// A vehicle in vacuum over a spherical Earth that does not turn, starting at `site`.
post::test::PointMassVacuumSimulator orbiting(const post::LaunchSite<>& site) {
  auto earth = post::planets::spherical_earth();
  earth.rotation_rate = 0.0;
  return {earth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{earth.gravitational_parameter}};
}

/// On a circular equatorial orbit at 400 km, eastward.
post::test::PointMassVacuumSimulator circular_orbit() {
  return orbiting({0.0, 0.0, 4.0e5, kPi / 2, circular_speed(4.0e5), 0.0, kPi / 2});
}

post::Stage<> satellite() {
  return {1000.0, 0.0, {}};
}

}  // namespace

TEST_CASE("a circular equatorial orbit: its altitudes, speeds, period and azimuth by hand") {
  const double r = kRadius + 4.0e5;
  const post::ConicElements<double> circle{r, 0.0, 0.0, 0.0, 0.0, 1.0};
  const auto f = of(circle);
  CHECK(relative_error(f.radius, r) < 1e-15);
  CHECK(std::abs(f.apoapsis_altitude - 4.0e5) < 1e-6);
  CHECK(std::abs(f.periapsis_altitude - 4.0e5) < 1e-6);
  CHECK(relative_error(f.semi_major_axis, r) < 1e-14);
  CHECK(relative_error(f.period, 2 * kPi * std::sqrt(r * r * r / kMu)) < 1e-14);
  CHECK(relative_error(f.circular_speed, std::sqrt(kMu / r)) < 1e-15);
  CHECK(relative_error(f.periapsis_speed, f.circular_speed) < 1e-14);
  CHECK(relative_error(f.apoapsis_speed, f.circular_speed) < 1e-14);
  CHECK(f.speed_to_circularize < 1e-8);
  CHECK(relative_error(f.orbital_energy, -kMu / (2 * r)) < 1e-14);
  // Eastward along the equator; the true longitude of 1 rad is the argument of latitude.
  CHECK(std::abs(f.inertial_azimuth - kPi / 2) < 1e-14);
  CHECK(std::abs(f.argument_of_latitude - 1.0) < 1e-14);
  CHECK(std::abs(f.geodetic_latitude) < 1e-15);
}

TEST_CASE("an inclined ellipse: vis-viva at the apses, the apse latitude, the circularization at apoapsis") {
  const double a = 2.4e7, e = 0.7;
  const post::ConicElements<double> ellipse{a * (1 - e * e), e, 0.5, 1.2, 0.9, kPi};
  const auto f = of(ellipse);
  CHECK(relative_error(f.semi_major_axis, a) < 1e-13);
  CHECK(relative_error(f.apoapsis_radius, a * (1 + e)) < 1e-13);
  CHECK(relative_error(f.periapsis_radius, a * (1 - e)) < 1e-13);
  CHECK(relative_error(f.periapsis_speed, std::sqrt(kMu / a * (1 + e) / (1 - e))) < 1e-13);
  CHECK(relative_error(f.apoapsis_speed, std::sqrt(kMu / a * (1 - e) / (1 + e))) < 1e-13);
  CHECK(std::abs(f.periapsis_latitude - std::asin(std::sin(0.5) * std::sin(0.9))) < 1e-14);
  // At apoapsis the velocity is horizontal: the burn to circularize is v_c - v_a.
  CHECK(relative_error(f.speed_to_circularize, f.circular_speed - f.apoapsis_speed) < 1e-12);
  CHECK(std::abs(f.time_to_apoapsis) < 1e-6);
  CHECK(relative_error(f.time_to_periapsis, f.period / 2) < 1e-13);
  CHECK(std::abs(f.mean_anomaly - kPi) < 1e-13);
  CHECK(relative_error(f.inclination, 0.5) < 1e-14);
  CHECK(relative_error(f.longitude_of_node, 1.2) < 1e-14);
  CHECK(relative_error(f.argument_of_periapsis, 0.9) < 1e-13);
}

TEST_CASE("the apsis altitudes are above the oblate surface under the apse") {
  // Periapsis over the north pole (i = 90 deg, omega = 90 deg): above the polar radius.
  const post::Ellipsoid<> wgs84(6.378137e6, 6.356752314245e6);
  const double rp = 6.8e6, ra = 7.2e6;
  const post::ConicElements<double> polar{
      2 * rp * ra / (rp + ra), (ra - rp) / (ra + rp), kPi / 2, 0.3, kPi / 2, 2 * kPi - 0.4};
  const auto f = of(polar, wgs84);
  CHECK(std::abs(f.periapsis_latitude - kPi / 2) < 1e-7);
  CHECK(std::abs(f.periapsis_altitude - (rp - 6.356752314245e6)) < 1e-6);
  CHECK(std::abs(f.apoapsis_altitude - (ra - 6.356752314245e6)) < 1e-6);
  // Northbound on a polar orbit: azimuth 0 (or 2 pi).
  CHECK(std::abs(std::sin(f.inertial_azimuth)) < 1e-12);
  CHECK(std::cos(f.inertial_azimuth) > 0.0);
}

TEST_CASE("open conics and rectilinear paths: what is infinite, what is undefined") {
  const post::ConicElements<double> hyperbola{2.0e7, 1.5, 0.2, 0.0, 0.0, 0.3};
  const auto f = of(hyperbola);
  CHECK(f.semi_major_axis < 0.0);
  CHECK(std::isinf(f.apoapsis_radius));
  CHECK(std::isinf(f.apoapsis_altitude));
  CHECK(std::isinf(f.period));
  CHECK(std::isnan(f.apoapsis_speed));
  CHECK(f.orbital_energy > 0.0);
  // Straight up: the energy and the radius are known, the plane is not.
  post::FlightVariables<> up;
  const post::Vector3<post::Eci> r(7.0e6, 0.0, 0.0), v(3000.0, 0.0, 0.0);
  post::orbit_variables(kSphere, post::Ellipsoid<>(kRadius, kRadius), 0.0, r, v, v, up);
  CHECK(relative_error(up.orbital_energy, 4.5e6 - kMu / 7.0e6) < 1e-15);
  CHECK(std::isnan(up.inclination));
  CHECK(std::isnan(up.true_anomaly));
  CHECK(std::isnan(up.apoapsis_altitude));
  CHECK(up.angular_momentum == 0.0);
}

TEST_CASE("a coast ends at apoapsis (TA = 180 deg) at Kepler's time to apoapsis") {
  // 5 % above circular speed, climbing 1 deg: an ellipse past its periapsis.
  const auto sim = orbiting({0.4, 1.0, 3.0e5, 0.0, 1.05 * circular_speed(3.0e5), kPi / 180, 1.1});
  const auto result = sim.run(
      {{.name = "coast", .stage = satellite(), .integrator = post::LaplaceIntegration{300.0}, .end = {"TRUAN", kPi}}});
  const auto& start = result.samples.front().variables;
  const auto& end = result.final.variables;
  CHECK(std::abs(end.true_anomaly - kPi) < 1e-8);
  CHECK(std::abs(end.time - start.time_to_apoapsis) < 1e-4);
  CHECK(relative_error(end.radius, start.apoapsis_radius) < 1e-12);
  CHECK(std::abs(end.apoapsis_altitude - start.apoapsis_altitude) < 1e-5);
}

TEST_CASE("equatorial crossings of an inclined orbit come half a period apart (a repeating event)") {
  const auto sim = orbiting({0.2, 0.0, 4.0e5, 0.0, circular_speed(4.0e5), 0.0, 0.6});
  post::PhaseInput<> coast{.name = "coast", .stage = satellite(), .step = 10.0, .end = {"time", 12000.0}};
  coast.interrupts.push_back({.name = "node", .variable = "geocentric_latitude", .values = {0.0, 0.0, 0.0}});
  const auto result = sim.run({coast});
  REQUIRE(result.events.size() == 3);
  const double period = 2 * kPi * radius_at(4.0e5) / circular_speed(4.0e5);
  CHECK(std::abs(result.events[1].before.variables.time - result.events[0].before.variables.time - period / 2) < 1e-3);
  CHECK(std::abs(result.events[2].before.variables.time - result.events[1].before.variables.time - period / 2) < 1e-3);
}

TEST_CASE("a repeating event's next value met within the step after the last is not lost") {
  // Descending through the equator: latitude 0, then -1e-4 rad a tenth of a second later.
  const auto sim = orbiting({0.2, 0.0, 4.0e5, 0.0, circular_speed(4.0e5), 0.0, 0.6});
  post::PhaseInput<> coast{.name = "coast", .stage = satellite(), .step = 10.0, .end = {"time", 3000.0}};
  coast.interrupts.push_back({.name = "south", .variable = "geocentric_latitude", .values = {0.0, -1e-4}});
  const auto result = sim.run({coast});
  REQUIRE(result.events.size() == 2);
  CHECK(std::abs(result.events[1].before.variables.geocentric_latitude + 1e-4) < 1e-8);
  CHECK(result.events[1].before.variables.time - result.events[0].before.variables.time < 1.0);
}

TEST_CASE("an angle criterion is met on any turn: a longitude across the date line") {
  // East along the equator from longitude 0 to -2.5 rad: through pi, where the longitude wraps,
  // and past 0.64 rad, where its distance from -2.5 wraps (which is no crossing).
  const auto sim = circular_orbit();
  const auto result = sim.run({{.name = "coast", .stage = satellite(), .step = 10.0, .end = {"longitude", -2.5}}});
  const double rate = circular_speed(4.0e5) / radius_at(4.0e5);
  CHECK(std::abs(result.final.variables.longitude + 2.5) < 1e-8);
  CHECK(std::abs(result.final.variables.time - (2 * kPi - 2.5) / rate) < 1e-3);
  CHECK(relative_error(post::criterion_distance(3.0, -3.0, true), 6.0 - 2 * kPi) < 1e-15);
  CHECK(post::criterion_distance(0.5, 0.2, false) == 0.5 - 0.2);
}

TEST_CASE("the samples compute the orbit variables where a criterion, a target or the options ask") {
  const auto sim = circular_orbit();
  const std::vector<post::PhaseInput<>> coast{
      {.name = "coast", .stage = satellite(), .step = 10.0, .end = {"time", 100.0}}};
  CHECK(std::isnan(sim.run(coast).final.variables.apoapsis_altitude));
  post::SimulationOptions asked;
  asked.orbit_variables = true;
  const double apoapsis = sim.run(coast, asked).final.variables.apoapsis_altitude;
  CHECK(std::abs(apoapsis - 4.0e5) < 1e-3);
  // A target reads it from samples that compute it.
  const post::SearchFormulation search{
      .controls = {{.name = "end", .handle = post::control::EndValue{"coast"}, .initial = 100.0, .perturbation = 1.0}},
      .targets = {{.variable = "HAPO", .value = 4.0e5}}};
  const post::TrajectoryProblem problem(sim, coast, search);
  CHECK(problem.evaluate(problem.initial()).evaluation.dependent[0] == apoapsis);
}

TEST_CASE("the vacuum impact point agrees with a ballistic coast to the ground over the turning oblate Earth") {
  // A point mass in vacuum over WGS-84's ellipsoid and rotation: the two-body conic is exact,
  // so Laplace's method flies the path the prediction assumes.
  const post::Planet<double> earth = post::planets::wgs84();
  post::LaunchSite<> site{0.6, -1.2, 2.0e4, 0.0, 3500.0, 0.5, 1.0};
  const post::test::PointMassVacuumSimulator sim(earth, post::NoAtmosphere<>(), site,
                                                 post::PointMassGravity<>{earth.gravitational_parameter});
  post::SimulationOptions options;
  options.orbit_variables = true;
  options.min_altitude = -1.0e3;
  const auto result = sim.run({{.name = "ballistic",
                                .stage = satellite(),
                                .integrator = post::LaplaceIntegration{30.0},
                                .end = {"altitude", 0.0}}},
                              options);
  const auto& start = result.samples.front().variables;
  const auto& ground = result.final.variables;
  REQUIRE(ground.time > 200.0);
  // The event finds the altitude to 1e-8 m, falling at ~1 km/s: 1e-11 s.
  CHECK(std::abs(ground.time - start.time_to_impact) < 1e-7);
  const auto geodetic = post::Ellipsoid<>(earth.equatorial_radius, earth.polar_radius)
                            .geodetic(post::ecr_from_eci(earth, ground.time) * result.final.state.position);
  CHECK(std::abs(geodetic.latitude - start.impact_latitude) < 1e-10);
  CHECK(std::abs(ground.longitude - start.impact_longitude) < 1e-10);
  CHECK(relative_error(ground.inertial_speed, start.impact_speed) < 1e-11);
  // Along the way the prediction stays put, and at the ground the time to it is zero.
  const auto& midway = result.samples[result.samples.size() / 2].variables;
  CHECK(std::abs(midway.time + midway.time_to_impact - ground.time) < 1e-7);
  CHECK(std::abs(midway.impact_longitude - start.impact_longitude) < 1e-10);
}

TEST_CASE("the periapsis longitude is the turning Earth's longitude under the next periapsis passage") {
  post::LaunchSite<> site;
  site.elements = post::ConicElements<double>{8.0e6, 0.1, 0.9, 0.4, 2.0, -1.5};
  site.time = 500.0;
  const auto earth = post::planets::spherical_earth();
  const post::test::PointMassVacuumSimulator sim(earth, post::NoAtmosphere<>(), site,
                                                 post::PointMassGravity<>{earth.gravitational_parameter});
  post::SimulationOptions options;
  options.orbit_variables = true;
  options.event_tolerance = 1e-10;
  const auto result = sim.run(
      {{.name = "coast", .stage = satellite(), .integrator = post::LaplaceIntegration{300.0}, .end = {"TRUAN", 0.0}}},
      options);
  const auto& start = result.samples.front().variables;
  const auto& at = result.final.variables;
  CHECK(std::abs(at.time - start.time - start.time_to_periapsis) < 1e-6);
  CHECK(std::abs(at.longitude - start.periapsis_longitude) < 1e-9);
  CHECK(std::abs(at.geocentric_latitude - start.periapsis_latitude) < 1e-9);
  // A hyperbola past its periapsis has no next passage.
  CHECK(std::isnan(of({8.0e6, 1.5, 0.3, 0.0, 0.0, 0.2}).periapsis_longitude));
}
