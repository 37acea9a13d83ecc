// The starts of seed Table 8: an inertial state, conic elements, a planet-fixed site at a later
// time, speeds against the planet, the air or the inertial frame, a geodetic site, the epoch.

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

post::test::VacuumSimulator vacuum(const post::LaunchSite<>& site) {
  return {post::planets::wgs84(), post::NoAtmosphere<>(), site};
}

/// A 1 t body coasting for `duration` seconds.
std::vector<post::PhaseInput<>> coast(double duration) {
  return {
      {.name = "coast", .stage = post::Stage<>{1000.0, 0.0, {}}, .step = 1.0, .end = {"time_since_event", duration}}};
}

post::SimulationOptions with_orbit() {
  post::SimulationOptions options;
  options.orbit_variables = true;
  return options;
}

/// The angle from `a` to `b` wrapped into [-pi, pi).
double angle_between(double a, double b) {
  return post::criterion_distance(b, a, true);
}

}  // namespace

TEST_CASE("an inertial start is the state given, at its time") {
  post::LaunchSite<> site;
  site.time = 483.893;
  site.inertial_state = post::ConicState<post::Eci>{{6.6e6, 1.0e6, 2.0e5}, {-1000.0, 7600.0, 300.0}};
  const auto result = vacuum(site).run(coast(10.0));
  const auto& first = result.samples.front();
  CHECK(first.state.position == site.inertial_state->position);
  CHECK(first.state.velocity == site.inertial_state->velocity);
  CHECK(first.variables.time == 483.893);
  CHECK(std::abs(result.final.variables.time - 493.893) < 1e-9);
  // The planet has turned by Omega_p t: the longitude is that of the inertial one less the turn.
  const double inertial_longitude = std::atan2(1.0e6, 6.6e6);
  CHECK(std::abs(angle_between(first.variables.longitude,
                               inertial_longitude - post::planets::wgs84().rotation_rate * 483.893)) < 1e-14);
}

TEST_CASE("a start from conic elements has those elements") {
  post::LaunchSite<> site;
  site.elements = post::ConicElements<double>{8.0e6, 0.1, 0.5, 1.0, 2.0, 0.3};
  const auto f = vacuum(site).run(coast(1.0), with_orbit()).samples.front().variables;
  CHECK(relative_error(f.semi_latus_rectum, 8.0e6) < 1e-13);
  CHECK(std::abs(f.eccentricity - 0.1) < 1e-14);
  CHECK(std::abs(f.inclination - 0.5) < 1e-14);
  CHECK(std::abs(f.longitude_of_node - 1.0) < 1e-14);
  CHECK(std::abs(f.argument_of_periapsis - 2.0) < 1e-12);
  CHECK(std::abs(f.true_anomaly - 0.3) < 1e-12);
}

TEST_CASE("a planet-fixed start at a later time is at the site; its speeds are against the chosen frame") {
  post::LaunchSite<> site{0.5, 1.2, 3.0e4, 0.0, 2000.0, 0.1, 0.7};
  site.time = 1000.0;
  const double omega = post::planets::wgs84().rotation_rate;
  SUBCASE("planet-relative") {
    const auto f = vacuum(site).run(coast(1.0), with_orbit()).samples.front().variables;
    CHECK(std::abs(f.longitude - 1.2) < 1e-14);
    CHECK(std::abs(f.geocentric_latitude - 0.5) < 1e-15);
    CHECK(std::abs(f.altitude - 3.0e4) < 1e-8);
    CHECK(relative_error(f.relative_speed, 2000.0) < 1e-14);
    CHECK(std::abs(f.relative_flight_path_angle - 0.1) < 1e-14);
    CHECK(std::abs(f.relative_azimuth - 0.7) < 1e-14);
  }
  SUBCASE("inertial") {
    site.velocity = post::StartVelocity::inertial;
    const auto sim = vacuum(site);
    const auto f = sim.run(coast(1.0), with_orbit()).samples.front().variables;
    CHECK(relative_error(f.inertial_speed, 2000.0) < 1e-14);
    CHECK(std::abs(f.inertial_flight_path_angle - 0.1) < 1e-14);
    CHECK(std::abs(f.inertial_azimuth - 0.7) < 1e-14);
    const auto r = sim.initial_state(1.0).position;
    CHECK(std::abs(angle_between(std::atan2(r.y(), r.x()), 1.2 + omega * 1000.0)) < 1e-14);
  }
  SUBCASE("atmosphere-relative, in a wind") {
    site.velocity = post::StartVelocity::atmosphere_relative;
    const post::Table<1> north({0.0, 1.0e5}, {20.0, 20.0}), east({0.0, 1.0e5}, {-35.0, -35.0}),
        down({0.0, 1.0e5}, {0.0, 0.0});
    const post::Simulator<post::ExponentialAtmosphere<>, post::ZonalGravity<>, post::GeographicWind<>> windy(
        post::planets::wgs84(), post::ExponentialAtmosphere<>(1.225, 7000.0, 250.0), site,
        post::planets::wgs84().gravity(), post::GeographicWind<>(north, east, down));
    const auto f = windy.run(coast(1.0)).samples.front().variables;
    CHECK(relative_error(f.atmosphere_speed, 2000.0) < 1e-13);
    CHECK(std::abs(f.relative_speed - 2000.0) > 1.0);
  }
}

TEST_CASE("a geodetic site is placed on the normal at its geodetic latitude") {
  const post::Ellipsoid<> wgs84(6378137.0, 6356752.314245);
  const auto site = post::geodetic_site(wgs84, 0.6, -1.3, 2500.0);
  const auto r = vacuum(site).initial_state(1.0).position;
  const auto g = wgs84.geodetic(r);
  CHECK(std::abs(g.latitude - 0.6) < 1e-14);
  CHECK(std::abs(g.longitude + 1.3) < 1e-14);
  CHECK(std::abs(g.altitude - 2500.0) < 1e-6);  // rounding of a 6.4e6 m position: 1e-13 relative
  // The geocentric latitude is below the geodetic one in the north (by about 11.5' at 34 deg).
  CHECK(site.geocentric_latitude < 0.6 - 0.003);
}

TEST_CASE("the epoch places the vernal equinox: the Greenwich hour angle and the node's right ascension") {
  post::LaunchSite<> site;
  site.time = 600.0;
  site.greenwich_hour_angle = 1.0;
  site.elements = post::ConicElements<double>{7.0e6, 0.01, 0.9, 2.0, 0.5, 0.0};
  const auto result = vacuum(site).run(coast(1000.0), with_orbit());
  const double omega = post::planets::wgs84().rotation_rate;
  const auto& start = result.samples.front().variables;
  CHECK(std::abs(angle_between(start.greenwich_hour_angle, 1.0)) < 1e-15);
  CHECK(std::abs(angle_between(result.final.variables.greenwich_hour_angle, 1.0 + omega * 1000.0)) < 1e-12);
  CHECK(std::abs(angle_between(start.right_ascension_of_node, 2.0 + 1.0 - omega * 600.0)) < 1e-14);
}

TEST_CASE("a start given two ways, or not finite, is refused with the field named") {
  post::LaunchSite<> site;
  site.inertial_state = post::ConicState<post::Eci>{{7.0e6, 0.0, 0.0}, {0.0, 7500.0, 0.0}};
  site.elements = post::ConicElements<double>{7.0e6, 0.0, 0.0, 0.0, 0.0, 0.0};
  CHECK_THROWS_WITH_AS(vacuum(site), doctest::Contains("both an inertial state and conic elements"), post::InputError);
  post::LaunchSite<> late;
  late.time = std::nan("");
  CHECK_THROWS_WITH_AS(vacuum(late), doctest::Contains("LaunchSite::time is nan"), post::InputError);
  post::LaunchSite<> open;
  open.elements = post::ConicElements<double>{7.0e6, -0.2, 0.0, 0.0, 0.0, 0.0};
  CHECK_THROWS_AS(vacuum(open).run(coast(1.0)), post::InputError);
  post::LaunchSite<> buried;
  buried.elements = post::ConicElements<double>{6.0e6, 0.0, 0.0, 0.0, 0.0, 0.0};
  CHECK_THROWS_WITH_AS(vacuum(buried).run(coast(1.0)), doctest::Contains("outside the bounds"), post::InputError);
}
