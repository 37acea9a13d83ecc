// Newton-Raphson targeting of an entry by its initial flight-path angle and heading (controls on
// the start), and the start in flight that it builds on.

#include <post/optimize.hpp>

#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/entry_targeting_case.hpp"

using namespace entry_targeting;

TEST_CASE("a start in flight has the relative speed, flight-path angle and heading it was given") {
  const auto site = entry_interface(-1.3, 60.0);
  const auto flight = simulator().with_site(site);
  auto short_glide = phases();
  short_glide.front().end = {"time", 1.0};
  const auto result = flight.run(short_glide);
  const auto& start = result.samples.front();
  CHECK(start.variables.relative_speed == doctest::Approx(7400.0).epsilon(1e-14));
  CHECK(start.variables.relative_flight_path_angle == doctest::Approx(-1.3 * kDegree).epsilon(1e-12));
  CHECK(start.variables.altitude == doctest::Approx(121920.0).epsilon(1e-12));
  // The heading from the relative velocity's north and east components.
  const auto& r = start.state.position;
  const auto v = post::earth_relative_velocity(post::planets::spherical_earth(), r, start.state.velocity);
  const auto ned = post::geographic_from_eci(r) * v;
  CHECK(std::atan2(ned.y(), ned.x()) == doctest::Approx(60.0 * kDegree).epsilon(1e-12));
  // A site that cannot be is refused.
  auto bad = site;
  bad.relative_speed = std::nan("");
  CHECK_THROWS_AS(simulator().with_site(bad), post::InputError);
}

TEST_CASE("Newton-Raphson brings the entry to the landing site, converging quadratically") {
  const auto flight = simulator();
  const Problem problem(flight, phases(), formulation());
  post::SearchOptions options;
  options.p2_tolerance = 1e-2;
  std::vector<double> p2;
  const auto result =
      post::newton_raphson(problem, options, [&](const post::IterationRecord& r) { p2.push_back(r.p2); });
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(result.iterations.size() <= 6);
  // Once close, each constraint error (sqrt P2) is about the square of the one before, in units of
  // its size at the start of that quadratic phase: 3.6e-2 -> 1.6e-13 measured.
  for (std::size_t i = 1; i < p2.size(); ++i) {
    if (p2[i - 1] < 1e5 && p2[i - 1] > 1e-6) CHECK(std::sqrt(p2[i]) < std::sqrt(p2[i - 1]) * 1e-2);
  }
  // Flown again from the start found, independently of the problem, the glide ends over the site.
  const auto end = flight.with_site(problem.site(result.controls)).run(phases()).final.variables;
  CHECK(std::abs(end.geocentric_latitude / kDegree - kSiteLatitudeDeg) < 1e-4);
  CHECK(std::abs(end.longitude / kDegree - kSiteLongitudeDeg) < 1e-4);
  CHECK(end.altitude == doctest::Approx(30480.0).epsilon(1e-9));
}
