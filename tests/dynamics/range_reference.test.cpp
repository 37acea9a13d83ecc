// Downrange and crossrange (range_reference.hpp) against the along-track and cross-track
// distances of spherical trigonometry, and on the equator against longitude and latitude.

#include <post/dynamics/range_reference.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

namespace {

constexpr double kRadius = 6378137.0;  // m
constexpr double kDegree = std::numbers::pi / 180.0;

post::Vector3<post::Ecr> at(double latitude, double longitude, double radius = kRadius) {
  return {radius * std::cos(latitude) * std::cos(longitude), radius * std::cos(latitude) * std::sin(longitude),
          radius * std::sin(latitude)};
}

}  // namespace

TEST_CASE("heading east along the equator, downrange is longitude and crossrange is minus latitude") {
  const auto east = post::RangeReference<double>::through(0.0, 0.0, 90.0 * kDegree);
  CHECK(east.downrange(at(0.0, 30.0 * kDegree), kRadius) == doctest::Approx(kRadius * 30.0 * kDegree));
  CHECK(std::abs(east.crossrange(at(0.0, 30.0 * kDegree), kRadius)) < 1e-6);
  // North of an eastbound path is to its left: negative.
  CHECK(east.crossrange(at(10.0 * kDegree, 50.0 * kDegree), kRadius) == doctest::Approx(-kRadius * 10.0 * kDegree));
  CHECK(east.downrange(at(10.0 * kDegree, 50.0 * kDegree), kRadius) == doctest::Approx(kRadius * 50.0 * kDegree));
  // The altitude of the point does not change its arcs.
  CHECK(east.crossrange(at(-7.0 * kDegree, 20.0 * kDegree, 2.0 * kRadius), kRadius) ==
        doctest::Approx(kRadius * 7.0 * kDegree));
}

TEST_CASE("on any great circle the arcs are spherical trigonometry's along-track and cross-track distances") {
  const double lat1 = 28.5 * kDegree, lon1 = -80.6 * kDegree, course = 55.0 * kDegree;
  const auto reference = post::RangeReference<double>::through(lat1, lon1, course);
  for (const auto& [lat2, lon2] : {std::pair{40.0, -40.0}, std::pair{10.0, -60.0}, std::pair{55.0, -100.0}}) {
    const double p2 = lat2 * kDegree, l2 = lon2 * kDegree;
    // Distance and initial bearing from the start to the point (haversine and atan2 forms).
    const double d13 =
        2.0 * std::asin(std::sqrt(std::pow(std::sin((p2 - lat1) / 2.0), 2) +
                                  std::cos(lat1) * std::cos(p2) * std::pow(std::sin((l2 - lon1) / 2.0), 2)));
    const double bearing =
        std::atan2(std::sin(l2 - lon1) * std::cos(p2),
                   std::cos(lat1) * std::sin(p2) - std::sin(lat1) * std::cos(p2) * std::cos(l2 - lon1));
    const double cross_track = std::asin(std::sin(d13) * std::sin(bearing - course));  // positive right
    const double along_track = std::acos(std::cos(d13) / std::cos(cross_track));
    CAPTURE(lat2);
    CAPTURE(lon2);
    CHECK(reference.crossrange(at(p2, l2), kRadius) == doctest::Approx(kRadius * cross_track).epsilon(1e-12));
    CHECK(std::abs(reference.downrange(at(p2, l2), kRadius)) == doctest::Approx(kRadius * along_track).epsilon(1e-12));
  }
}
