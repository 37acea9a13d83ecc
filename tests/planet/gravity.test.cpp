#include <post/planet/concepts.hpp>
#include <post/planet/gravity.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>

#include <cmath>

#include <doctest/doctest.h>

#include "support/approx.hpp"

static_assert(post::GravityModel<post::ZonalGravity<double>, double>);
static_assert(post::GravityModel<post::ZonalGravity<long double>, long double>);

namespace {

/// Central-difference gradient of the potential, step h (m).
template <class T>
post::Vector3<post::Eci, T> numeric_gradient(const post::ZonalGravity<T>& g, const post::Vector3<post::Eci, T>& r,
                                             T h) {
  post::Vector3<post::Eci, T> gradient;
  for (int i = 0; i < 3; ++i) {
    auto plus = r;
    auto minus = r;
    plus[i] += h;
    minus[i] -= h;
    gradient[i] = (g.potential(plus) - g.potential(minus)) / (T(2) * h);
  }
  return gradient;
}

}  // namespace

TEST_CASE_TEMPLATE("seed eq. 1 is the gradient of the zonal potential", T, double, long double) {
  // Harmonics exaggerated a thousandfold so that each term is far above the difference error.
  const post::ZonalGravity<T> g(T(3.986e14), T(6.378e6), T(1.08e0), T(-2.5e-3), T(-1.6e-3));
  for (const auto& r : {post::Vector3<post::Eci, T>(T(6.5e6), T(1.0e6), T(2.0e6)),
                        post::Vector3<post::Eci, T>(T(-3.0e6), T(4.0e6), T(-5.5e6)),
                        post::Vector3<post::Eci, T>(T(1.0e5), T(0), T(7.0e6)),
                        post::Vector3<post::Eci, T>(T(4.2e7), T(-1.0e6), T(3.0e5))}) {
    const auto analytic = g.acceleration(r);
    const auto numeric = numeric_gradient(g, r, T(1.0));
    CHECK(static_cast<double>((analytic - numeric).norm() / analytic.norm()) < 1e-8);
  }
}

TEST_CASE("without harmonics the field is the point mass") {
  const post::ZonalGravity<double> g(3.986004418e14, 6378137.0);
  const post::Vector3<post::Eci> r(-1.0e6, 6.0e6, 2.5e6);
  const auto expected = -3.986004418e14 / std::pow(r.norm(), 3) * r;
  CHECK((g.acceleration(r) - expected).norm() < 1e-15 * expected.norm());
  CHECK(g.potential(r) == doctest::Approx(3.986004418e14 / r.norm()).epsilon(1e-15));
}

TEST_CASE("WGS-84 attraction at the equator and pole matches the published normal gravity") {
  // NIMA TR8350.2 Table 3.4: gamma_e = 9.7803253359, gamma_p = 9.8321849378 m/s^2 on the
  // ellipsoid; gamma includes the centrifugal term omega^2 a at the equator. The normal field is
  // not EGM96 truncated at J4: its J4 is -2.37e-6 against -1.61e-6, and it has J6. Measured
  // differences: 1.4e-6 at the equator, 6.4e-6 at the pole.
  const auto planet = post::planets::wgs84();
  const auto g = planet.gravity();
  const double at_equator = g.acceleration(post::Vector3<post::Eci>(planet.equatorial_radius, 0, 0)).norm();
  const double centrifugal = planet.rotation_rate * planet.rotation_rate * planet.equatorial_radius;
  CHECK(post::test::relative_error(at_equator - centrifugal, 9.7803253359) < 3e-6);
  const double at_pole = g.acceleration(post::Vector3<post::Eci>(0, 0, planet.polar_radius)).norm();
  CHECK(post::test::relative_error(at_pole, 9.8321849378) < 1e-5);
}

TEST_CASE("the zonal field is symmetric about the pole, and J3 makes the hemispheres differ") {
  const auto g = post::planets::smithsonian().gravity();
  const post::Vector3<post::Eci> r(5.0e6, 0.0, 4.0e6);
  const double c = std::cos(1.2), s = std::sin(1.2);
  const post::Vector3<post::Eci> turned(c * r.x(), s * r.x(), r.z());
  const auto a = g.acceleration(r);
  const auto b = g.acceleration(turned);
  CHECK(b.x() == doctest::Approx(c * a.x()).epsilon(1e-14));
  CHECK(b.y() == doctest::Approx(s * a.x()).epsilon(1e-14));
  CHECK(b.z() == doctest::Approx(a.z()).epsilon(1e-14));
  const double north = g.acceleration(post::Vector3<post::Eci>(0, 0, 7.0e6)).norm();
  const double south = g.acceleration(post::Vector3<post::Eci>(0, 0, -7.0e6)).norm();
  // U = mu/r [1 - J3 (R/r)^3 P3(Z)], P3(+-1) = +-1: with J3 < 0 the radial attraction is
  // mu/r^2 (1 -+ 4 J3 (R/r)^3) at the north and south poles, apart from the common J2, J4 terms.
  CHECK(north > south);
  CHECK((north - south) / north ==
        doctest::Approx(8.0 * 2.565e-6 * std::pow(20925741.0 * 0.3048 / 7.0e6, 3)).epsilon(5e-3));
}

TEST_CASE("unusable gravity constants are rejected") {
  CHECK_THROWS_WITH_AS(post::ZonalGravity<double>(-1.0, 6.4e6), doctest::Contains("positive mu"), post::InputError);
  CHECK_THROWS_AS(post::ZonalGravity<double>(3.9e14, 6.4e6, NAN), post::InputError);
  const auto g = post::planets::wgs84().gravity();
  CHECK_THROWS_WITH_AS(g.acceleration(post::Vector3<post::Eci>()), doctest::Contains("not defined"), post::DomainError);
  CHECK_THROWS_AS(g.potential(post::Vector3<post::Eci>(NAN, 0, 0)), post::DomainError);
}

TEST_CASE("the zonal field is an exterior field: it is refused deep inside the planet, the point mass at its centre") {
  // Half the reference radius is the deepest the zonal series is evaluated; a metre from the
  // centre it once returned -4e14 m/s^2.
  const auto g = post::planets::wgs84().gravity();
  const double half = 0.5 * 6378137.0;
  CHECK(std::isfinite(g.acceleration(post::Vector3<post::Eci>(1.001 * half, 0.0, 0.0)).norm()));
  CHECK_THROWS_WITH_AS(g.acceleration(post::Vector3<post::Eci>(1.0, 0.0, 0.0)),
                       doctest::Contains("must be finite and above"), post::DomainError);
  CHECK_THROWS_AS(g.potential(post::Vector3<post::Eci>(0.0, 0.0, 0.999 * half)), post::DomainError);
  const post::PointMassGravity<> point(3.986004418e14);
  CHECK(point.acceleration(post::Vector3<post::Eci>(1.0, 0.0, 0.0)).norm() == doctest::Approx(3.986004418e14));
  CHECK_THROWS_WITH_AS(point.acceleration(post::Vector3<post::Eci>()), doctest::Contains("away from the centre"),
                       post::DomainError);
}
