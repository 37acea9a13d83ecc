// The Sun and the planet's shadow (seed Table 10): the Sun's position and the sidereal time
// against Vallado's examples, the shadow function's sunlight, umbra and penumbra, and an eclipse's
// entry as an event at the time the geometry gives, the Sun's cone angle from the body axes there.

#include <post/planet/presets.hpp>
#include <post/planet/sidereal_time.hpp>
#include <post/planet/sun.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

TEST_CASE("the Sun's position and the sidereal time are Vallado's") {
  // Vallado, Fundamentals of Astrodynamics and Applications, Example 5-1: 2006 April 2, 00:00 UT1,
  // the Sun at (0.9771945, 0.1924424, 0.0834308) AU in the mean equator and equinox of date,
  // printed to 7 digits from the same formulas (with 1 AU = 149 597 870 km).
  const auto sun = post::sun_position(2453827.5);
  CHECK(std::abs(sun.x() / post::kAstronomicalUnit - 0.9771945) < 2e-6);
  CHECK(std::abs(sun.y() / post::kAstronomicalUnit - 0.1924424) < 2e-6);
  CHECK(std::abs(sun.z() / post::kAstronomicalUnit - 0.0834308) < 2e-6);
  // Example 3-5: 1992 August 20, 12:14:00 UT1, GMST = 152.578787810 deg.
  const double gmst = post::greenwich_mean_sidereal_time(2448854.5 + (12.0 + 14.0 / 60.0) / 24.0);
  CHECK(gmst * 180.0 / kPi == doctest::Approx(152.578787810).epsilon(1e-11));
}

TEST_CASE("the shadow function is 1 in sunlight, 0 in the umbra and the disk's fraction between") {
  using V = post::Vector3<post::Eci>;
  const double R = 6.378e6, r = R + 5.0e5;
  const V sun(post::kAstronomicalUnit, 0.0, 0.0);
  CHECK(post::shadow_function(V(r, 0.0, 0.0), sun, R) == 1.0);   // under the Sun
  CHECK(post::shadow_function(V(0.0, r, 0.0), sun, R) == 1.0);   // at the terminator, above it
  CHECK(post::shadow_function(V(-r, 0.0, 0.0), sun, R) == 0.0);  // behind the planet
  // Across the umbra's edge the function rises continuously and monotonically from 0 to 1.
  double previous = 0.0;
  for (double y = R - 2.0e4; y <= R + 2.0e4; y += 500.0) {
    const double nu = post::shadow_function(V(-std::sqrt(r * r - y * y), y, 0.0), sun, R);
    CHECK(nu >= previous - 1e-15);
    CHECK(nu >= 0.0);
    CHECK(nu <= 1.0);
    previous = nu;
  }
  CHECK(previous == 1.0);
}

TEST_CASE("an eclipse's entry is an event where the Sun's centre meets the planet's limb") {
  // An equatorial circular orbit 500 km over a spherical Earth on 2006 April 2, starting under
  // the Sun's meridian: the function falls through 1/2 when the Sun's centre, seen from the
  // vehicle, is on the limb, at asin(R / r) from the planet's centre.
  const post::Planet<double> earth = post::planets::spherical_earth();
  const double R = earth.equatorial_radius, r = R + 5.0e5, mu = earth.gravitational_parameter;
  const double jd = 2453827.5, gha = post::greenwich_mean_sidereal_time(jd);
  const auto sun_at = [&](double t) {  // the Sun in the inertial frame at t
    const auto s = post::sun_position(jd + t / 86400.0);
    return post::Vector3<post::Eci>(std::cos(gha) * s.x() + std::sin(gha) * s.y(),
                                    std::cos(gha) * s.y() - std::sin(gha) * s.x(), s.z());
  };
  const double u0 = std::atan2(sun_at(0.0).y(), sun_at(0.0).x()), n = std::sqrt(mu / (r * r * r));
  post::LaunchSite<> site;
  site.julian_date = jd;
  site.elements = post::ConicElements<double>{r, 0.0, 0.0, 0.0, 0.0, u0};
  const post::test::PointMassVacuumSimulator sim(earth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{mu});
  // The nose held up the local vertical (relative pitch 90 deg).
  const std::vector<post::PhaseInput<>> to_shadow{{.name = "day",
                                                   .stage = post::Stage<>{1000.0, 0.0, {}},
                                                   .attitude = post::AttitudeAngles::relative_euler,
                                                   .pitch = post::SteeringPolynomial<>{kPi / 2.0, {}},
                                                   .step = 5.0,
                                                   .end = {"shadow_function", 0.5}}};
  const auto flown = sim.run(to_shadow);
  // The limb condition on the exact circular motion, by bisection over the second quarter orbit.
  const auto limb = [&](double t) {
    const post::Vector3<post::Eci> position(r * std::cos(u0 + n * t), r * std::sin(u0 + n * t), 0.0);
    const auto to_sun = sun_at(t) - position;
    return std::acos(-dot(position, to_sun) / (r * to_sun.norm())) - std::asin(R / r);
  };
  double lo = 0.25 * 2.0 * kPi / n, hi = 0.5 * 2.0 * kPi / n;
  for (int i = 0; i < 100; ++i)
    (limb(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  CHECK(flown.final.variables.time == doctest::Approx(0.5 * (lo + hi)).epsilon(2e-5));
  CHECK(flown.samples.front().variables.shadow_function == 1.0);
  // On the limb the Sun is asin(R / r) from the nadir: its cone angle from the nose up (to the
  // event's 2e-5 of the time, 5e-5 rad).
  CHECK(std::abs(flown.final.variables.sun_cone_angle - (kPi - std::asin(R / r))) < 1e-4);
  // The date sets the hour angle; giving both is refused.
  CHECK(flown.final.variables.greenwich_hour_angle ==
        doctest::Approx(std::fmod(gha + earth.rotation_rate * flown.final.variables.time, 2.0 * kPi)).epsilon(1e-12));
  site.greenwich_hour_angle = 0.1;
  CHECK_THROWS_WITH_AS(
      post::test::PointMassVacuumSimulator(earth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{mu}),
      doctest::Contains("give the epoch one way"), post::InputError);
}
