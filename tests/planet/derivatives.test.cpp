// The planet models run on a user scalar type (a dual number), and the exact derivatives it
// yields satisfy the equations that define the models.

#include <post/core/dual.hpp>
#include <post/core/table.hpp>
#include <post/planet/gravity.hpp>
#include <post/planet/post_standard_1962.hpp>
#include <post/planet/presets.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/planet/wind.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/approx.hpp"

using Dual = post::Dual<1>;
using post::test::relative_error;

static_assert(post::Scalar<Dual>);

TEST_CASE("the gravity gradient is symmetric and traceless, and matches finite differences") {
  // g = grad U with U harmonic outside the planet: dg_i/dx_j = dg_j/dx_i and sum_i dg_i/dx_i = 0.
  const auto planet = post::planets::smithsonian();
  const post::ZonalGravity<Dual> gravity(planet.gravitational_parameter, planet.equatorial_radius, planet.j2, planet.j3,
                                         planet.j4);
  const post::ZonalGravity<double> plain = planet.gravity();
  for (const auto& r : {Eigen::Vector3d(6.5e6, 1.0e6, 2.0e6), Eigen::Vector3d(-1.0e6, 2.0e6, -6.4e6)}) {
    Eigen::Matrix3d jacobian;
    for (int j = 0; j < 3; ++j) {
      post::Vector3<post::Eci, Dual> seeded(r.x(), r.y(), r.z());
      seeded[j].d[0] = 1.0;
      const auto g = gravity.acceleration(seeded);
      for (int i = 0; i < 3; ++i)
        jacobian(i, j) = g[i].d[0];
      post::Vector3<post::Eci> plus(r), minus(r);
      plus[j] += 1.0;
      minus[j] -= 1.0;
      const Eigen::Vector3d numeric = (plain.acceleration(plus) - plain.acceleration(minus)).components() / 2.0;
      CHECK((jacobian.col(j) - numeric).norm() < 1e-7 * jacobian.norm());
    }
    const double scale = jacobian.norm();
    CHECK((jacobian - jacobian.transpose()).norm() < 1e-14 * scale);
    CHECK(std::abs(jacobian.trace()) < 1e-14 * scale);
  }
}

TEST_CASE("the 1962 standards satisfy the hydrostatic equation dp/dZ = -rho g0 (r0/(r0+Z))^2") {
  const post::UsStandard1962<Dual> standard;
  const post::PostStandard1962<Dual> post_table;
  for (const double z : {-3000.0, 500.0, 11500.0, 30000.0, 60000.0, 85000.0, 95000.0, 130000.0, 400000.0, 690000.0}) {
    CAPTURE(z);
    const Dual altitude = Dual::seeded(z, 0);
    const double g = 9.80665 * std::pow(6356766.0 / (6356766.0 + z), 2);
    const auto s = standard(altitude);
    CHECK(relative_error(s.pressure.d[0], -s.density.value * g) < 1e-12);
    const auto p = post_table(altitude);
    CHECK(relative_error(p.pressure.d[0], -p.density.value * g) < 1e-12);
  }
}

TEST_CASE("a meteorologic wind turns with its azimuth") {
  // d/dA of (V cos(A + bias), V sin(A + bias)) at A = 90 deg, bias 180 deg: (V, 0).
  const post::Table<1, Dual> speed({Dual(0.0), Dual(1.0e4)}, {Dual(20.0), Dual(20.0)});
  const post::Table<1, Dual> azimuth({Dual(0.0), Dual(1.0e4)},
                                     {Dual::seeded(std::numbers::pi / 2, 0), Dual::seeded(std::numbers::pi / 2, 0)});
  const post::MeteorologicWind<Dual> wind(speed, azimuth);
  const auto w = wind(Dual(5000.0));
  CHECK(w.x().d[0] == doctest::Approx(20.0));
  CHECK(w.y().d[0] == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("a linear table's derivative is the slope of its interval") {
  const post::Table<1, Dual> table({Dual(0.0), Dual(1.0), Dual(3.0)}, {Dual(2.0), Dual(4.0), Dual(-2.0)});
  CHECK(table(Dual::seeded(0.5, 0)).d[0] == doctest::Approx(2.0));
  CHECK(table(Dual::seeded(2.0, 0)).d[0] == doctest::Approx(-3.0));
}
