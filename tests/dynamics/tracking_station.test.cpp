// A tracking station's view of the vehicle (seed Table 10): elevation, azimuth, range and range
// rate against hand geometry on WGS-84, the link's space loss against the textbook's dB form; a
// station's rise over the horizon as an event, against the circular orbit's closed form, with the
// station's cone and clock angles in the body axes there; and the stations that are refused.

#include <post/dynamics/tracking_station.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

using V = post::Vector3<post::Ecr>;
constexpr double kPi = std::numbers::pi;

}  // namespace

TEST_CASE("a station sees a point along its normal overhead, and points on its horizon at their bearings") {
  const post::Planet<double> wgs84 = post::planets::wgs84();
  const post::Ellipsoid<double> ellipsoid(wgs84.equatorial_radius, wgs84.polar_radius);
  const post::TrackingStation<double> station{0.5, 1.0, 100.0, 2.2e9};
  const double lat = station.geodetic_latitude, lon = station.longitude;
  const V site = ellipsoid.position(post::GeodeticPosition<double>{lat, lon, 100.0});
  const V up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  const V north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
  const V east(-std::sin(lon), std::cos(lon), 0.0);
  // Overhead, 300 km up the normal, climbing at 7 m/s.
  const auto overhead = post::track(station, ellipsoid, V(site + 3.0e5 * up), V(7.0 * up));
  CHECK(overhead.elevation == doctest::Approx(kPi / 2.0).epsilon(1e-12));
  CHECK(overhead.range == doctest::Approx(3.0e5).epsilon(1e-12));
  CHECK(overhead.range_rate == doctest::Approx(7.0).epsilon(1e-12));
  // Free-space loss: 20 log10(d / km) + 20 log10(f / MHz) + 32.4478 dB (the constant to 1e-4).
  CHECK(std::abs(overhead.space_loss - (20.0 * std::log10(300.0) + 20.0 * std::log10(2200.0) + 32.4478)) < 1e-4);
  // 50 km due north on the horizon plane, moving east: elevation 0, azimuth 0, range rate 0.
  const auto northward = post::track(station, ellipsoid, V(site + 5.0e4 * north), V(100.0 * east));
  CHECK(std::abs(northward.elevation) < 1e-12);
  CHECK(std::abs(northward.azimuth) < 1e-12);
  CHECK(northward.range == doctest::Approx(5.0e4).epsilon(1e-12));
  CHECK(std::abs(northward.range_rate) < 1e-9);
  // South-west and 30 deg up: azimuth -135 deg.
  const V direction =
      std::cos(kPi / 6.0) * (-std::sqrt(0.5) * north - std::sqrt(0.5) * east) + std::sin(kPi / 6.0) * up;
  const auto south_west = post::track(station, ellipsoid, V(site + 2.0e4 * direction), V(-3.0 * direction));
  CHECK(south_west.elevation == doctest::Approx(kPi / 6.0).epsilon(1e-12));
  CHECK(south_west.azimuth == doctest::Approx(-0.75 * kPi).epsilon(1e-12));
  CHECK(south_west.range_rate == doctest::Approx(-3.0).epsilon(1e-12));
}

TEST_CASE("a station's rise over the horizon ends a phase when the closed form says") {
  // An equatorial circular orbit 500 km over a spherical, turning Earth, 40 deg west of a station
  // on the equator at the Greenwich meridian: the vehicle rises when the central angle between
  // them is acos(R / r), after (40 deg - acos(R / r)) / (n - omega).
  const post::Planet<double> earth = post::planets::spherical_earth();
  const double R = earth.equatorial_radius, r = R + 5.0e5, mu = earth.gravitational_parameter;
  post::LaunchSite<> site;
  site.elements = post::ConicElements<double>{r, 0.0, 0.0, 0.0, 0.0, -40.0 * kPi / 180.0};
  site.tracking_station = post::TrackingStation<double>{0.0, 0.0, 0.0};
  const post::test::PointMassVacuumSimulator sim(earth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{mu});
  // The nose held up the local vertical (relative pitch 90 deg: y_B east, z_B north).
  const std::vector<post::PhaseInput<>> rise{{.name = "rise",
                                              .stage = post::Stage<>{1000.0, 0.0, {}},
                                              .attitude = post::AttitudeAngles::relative_euler,
                                              .pitch = post::SteeringPolynomial<>{kPi / 2.0, {}},
                                              .step = 1.0,
                                              .end = {"station_elevation", 0.0}}};
  const auto flown = sim.run(rise);
  const double rate = std::sqrt(mu / (r * r * r)) - earth.rotation_rate;
  const double expected = (40.0 * kPi / 180.0 - std::acos(R / r)) / rate;
  CHECK(flown.final.variables.time == doctest::Approx(expected).epsilon(1e-9));
  CHECK(flown.final.variables.station_azimuth == doctest::Approx(-kPi / 2.0).epsilon(1e-9));  // due west
  CHECK(flown.final.variables.station_range == doctest::Approx(std::sqrt(r * r - R * R)).epsilon(1e-9));
  // The line of sight grazes the station's horizon: asin(R / r) from the nadir, to the east.
  CHECK(flown.final.variables.station_cone_angle == doctest::Approx(kPi - std::asin(R / r)).epsilon(1e-9));
  CHECK(flown.final.variables.station_clock_angle == doctest::Approx(kPi / 2.0).epsilon(1e-9));
  CHECK(std::isnan(flown.final.variables.station_space_loss));  // no frequency
  CHECK(std::isnan(flown.final.variables.sun_cone_angle));      // no date
  // The range rate is the range's derivative: central differences over the 1 s samples.
  const auto& s = flown.samples;
  for (std::size_t i = 1; i + 1 < s.size() - 1; ++i) {
    const double dt = s[i + 1].variables.time - s[i - 1].variables.time;
    const double rate_by_difference = (s[i + 1].variables.station_range - s[i - 1].variables.station_range) / dt;
    CHECK(s[i].variables.station_range_rate == doctest::Approx(rate_by_difference).epsilon(1e-6));
  }
  // Without a station the variables are NaN.
  site.tracking_station.reset();
  const post::test::PointMassVacuumSimulator unseen(earth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{mu});
  std::vector<post::PhaseInput<>> coast = rise;
  coast.front().end = {"time", 10.0};
  post::SimulationOptions options;
  options.orbit_variables = true;
  const auto unseen_final = unseen.run(coast, options).final.variables;
  CHECK(std::isnan(unseen_final.station_elevation));
  CHECK(std::isnan(unseen_final.station_cone_angle));
}

TEST_CASE("a station below the surface, or with a negative frequency, is refused") {
  const post::Planet<double> earth = post::planets::spherical_earth();
  post::LaunchSite<> site;
  site.tracking_station = post::TrackingStation<double>{0.2, 0.1, -5.0};
  CHECK_THROWS_WITH_AS(post::test::PointMassVacuumSimulator(earth, post::NoAtmosphere<>(), site,
                                                            post::PointMassGravity<>{earth.gravitational_parameter}),
                       doctest::Contains("is not on or above the surface"), post::InputError);
  site.tracking_station = post::TrackingStation<double>{0.2, 0.1, 5.0, -1.0};
  CHECK_THROWS_WITH_AS(post::test::PointMassVacuumSimulator(earth, post::NoAtmosphere<>(), site,
                                                            post::PointMassGravity<>{earth.gravitational_parameter}),
                       doctest::Contains("link frequency is -1 Hz"), post::InputError);
}
