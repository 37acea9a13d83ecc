// The vacuum impact point of a conic against the closed forms on a sphere.

#include <post/orbit.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMu = 3.986004418e14;
constexpr double kRadius = 6.371e6;

const post::Ellipsoid<> kSphere(kRadius, kRadius);

}  // namespace

TEST_CASE("a suborbital ellipse meets the sphere where r(nu) = R, at Kepler's time and the vis-viva speed") {
  const double p = 5.0e6, e = 0.4;
  const post::ConicElements<double> climbing{p, e, 0.7, 0.1, 0.2, 2.5};  // r = 7.36e6 m, climbing
  const auto impact = post::vacuum_impact(climbing, kMu, kSphere);
  REQUIRE(impact);
  const double nu = 2 * kPi - std::acos((p / kRadius - 1) / e);
  CHECK(std::abs(impact->true_anomaly - nu) < 1e-14);
  CHECK(std::abs(impact->position.norm() - kRadius) < 1e-6);
  const double a = p / (1 - e * e);
  CHECK(std::abs(impact->speed - std::sqrt(kMu * (2 / kRadius - 1 / a))) < 1e-9);
  // Kepler's time: (M(nu_i) - M(nu)) / n with M = E - e sin E.
  const auto mean = [&](double anomaly) {
    const double E = 2 * std::atan(std::sqrt((1 - e) / (1 + e)) * std::tan(anomaly / 2));
    return E - e * std::sin(E);
  };
  const double n = std::sqrt(kMu / (a * a * a));
  CHECK(std::abs(impact->time - (mean(nu) + 2 * kPi - mean(2.5)) / n) < 1e-7);
  // On the way down, just above the ground: the same point, a moment ahead.
  post::ConicElements<double> falling = climbing;
  falling.true_anomaly = nu - 1e-6;
  const auto soon = post::vacuum_impact(falling, kMu, kSphere);
  REQUIRE(soon);
  CHECK(std::abs(soon->true_anomaly - nu) < 1e-14);
  CHECK(soon->time > 0.0);
  CHECK(soon->time < 1.0);
}

TEST_CASE("no impact ahead: an orbit above the ground, a body below it, a circle") {
  CHECK(!post::vacuum_impact(post::ConicElements<double>{8.0e6, 0.1, 0.5, 0.0, 0.0, 1.0}, kMu, kSphere));
  const post::ConicElements<double> suborbital{5.0e6, 0.4, 0.7, 0.1, 0.2, 2.0};
  post::ConicElements<double> underground = suborbital;
  underground.true_anomaly = 2 * kPi - 0.1;
  CHECK(!post::vacuum_impact(underground, kMu, kSphere));
  CHECK(!post::vacuum_impact(post::ConicElements<double>{7.0e6, 0.0, 0.5, 0.0, 0.0, 1.0}, kMu, kSphere));
}

TEST_CASE("a hyperbola inbound meets the sphere before its periapsis") {
  const double p = 1.0e7, e = 1.5;
  const post::ConicElements<double> inbound{p, e, 0.3, 0.0, 0.0, -1.5};
  const auto impact = post::vacuum_impact(inbound, kMu, kSphere);
  REQUIRE(impact);
  CHECK(std::abs(impact->true_anomaly + std::acos((p / kRadius - 1) / e)) < 1e-14);
  CHECK(impact->time > 0.0);
  post::ConicElements<double> outbound = inbound;
  outbound.true_anomaly = 1.5;
  CHECK(!post::vacuum_impact(outbound, kMu, kSphere));
}
