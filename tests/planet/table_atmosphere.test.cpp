#include <post/planet/concepts.hpp>
#include <post/planet/exponential_atmosphere.hpp>
#include <post/planet/table_atmosphere.hpp>

#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/approx.hpp"

static_assert(post::Atmosphere<post::ExponentialAtmosphere<double>>);

using post::test::relative_error;

namespace {

/// An isothermal layer tabulated every 2 km; its ln p is exactly linear in height.
post::AtmosphereColumns<double> isothermal_columns(const post::ExponentialAtmosphere<double>& truth, bool density) {
  post::AtmosphereColumns<double> columns;
  for (double h = 0.0; h <= 40000.0; h += 2000.0) {
    const auto s = truth(h);
    columns.altitude.push_back(h);
    columns.pressure.push_back(s.pressure);
    (density ? columns.density : columns.temperature).push_back(density ? s.density : s.temperature);
  }
  return columns;
}

}  // namespace

TEST_CASE("seed eq. 2 fills in density and speed of sound, or temperature from density") {
  const post::ExponentialAtmosphere<double> truth(1.225, 7200.0, 250.0);
  for (const bool from_density : {false, true}) {
    const post::TableAtmosphere<double> table(isothermal_columns(truth, from_density));
    for (const double h : {0.0, 1234.0, 17000.0, 39999.0}) {
      CAPTURE(h);
      const auto expected = truth(h);
      const auto s = table(h);
      CHECK(relative_error(s.pressure, expected.pressure) < 1e-13);
      CHECK(relative_error(s.density, expected.density) < 1e-13);
      CHECK(relative_error(s.temperature, 250.0) < 1e-13);
      CHECK(relative_error(s.speed_of_sound, std::sqrt(1.4 * 8314.32 / 28.9644 * 250.0)) < 1e-13);
    }
  }
}

TEST_CASE("the exponential atmosphere is an ideal gas whose density falls by e per scale height") {
  const post::ExponentialAtmosphere<double> atmosphere(1.225, 7200.0, 250.0);
  CHECK(atmosphere(7200.0).density == doctest::Approx(1.225 / std::exp(1.0)).epsilon(1e-15));
  const auto s = atmosphere(3000.0);
  CHECK(s.pressure == doctest::Approx(s.density * 8314.32 / 28.9644 * 250.0).epsilon(1e-15));
  CHECK_THROWS_AS(post::ExponentialAtmosphere<double>(-1.0, 7200.0, 250.0), post::InputError);
  CHECK_THROWS_WITH_AS(post::ExponentialAtmosphere<double>(1.2, 7200.0, 250.0, {.molecular_weight = 0.0}),
                       doctest::Contains("gas constants"), post::InputError);
  CHECK_THROWS_WITH_AS(atmosphere(-INFINITY), doctest::Contains("not a finite number"), post::DomainError);
}

TEST_CASE("bad atmosphere tables are rejected") {
  using post::InputError;
  post::AtmosphereColumns<double> c{{0.0, 1000.0, 2000.0}, {1.0e5, 9.0e4, 8.0e4}, {288.0, 281.0, 275.0}, {}, {}};
  CHECK_NOTHROW(post::TableAtmosphere<double>{c});
  auto mismatch = c;
  mismatch.temperature.pop_back();
  CHECK_THROWS_WITH_AS(post::TableAtmosphere<double>{mismatch}, doctest::Contains("2 entries for 3 altitudes"),
                       InputError);
  auto negative = c;
  negative.pressure[1] = -3.0;
  CHECK_THROWS_WITH_AS(post::TableAtmosphere<double>{negative}, doctest::Contains("pressure entry 1"), InputError);
  auto unordered = c;
  unordered.altitude = {0.0, 2000.0, 1000.0};
  CHECK_THROWS_WITH_AS(post::TableAtmosphere<double>{unordered}, doctest::Contains("strictly increasing"), InputError);
  auto neither = c;
  neither.temperature.clear();
  CHECK_THROWS_WITH_AS(post::TableAtmosphere<double>{neither}, doctest::Contains("neither temperature nor density"),
                       InputError);
  const post::TableAtmosphere<double> table(c, {.name = "mars_mcd"});
  CHECK_THROWS_WITH_AS(table(2500.0), doctest::Contains("atmosphere 'mars_mcd'"), post::DomainError);
  CHECK_THROWS_AS(table(-1.0), post::DomainError);
}

TEST_CASE("the exponential atmosphere refuses depths where its pressure would overflow, instead of infinity") {
  // rho_0 = 1.225 kg/m^3, H = 7200 m, T = 250 K: p = rho R T stays finite down to
  // -H ln(DBL_MAX / (rho_0 R T)), about 5.03e6 m below the base, and 1e7 m below once gave infinity.
  const post::ExponentialAtmosphere<double> air(1.225, 7200.0, 250.0);
  const double bottom = air.altitude_range().bottom;
  CHECK(bottom < -4.9e6);
  CHECK(bottom > -5.1e6);
  CHECK(std::isfinite(air(0.999 * bottom).pressure));
  CHECK_THROWS_WITH_AS(air(-1.0e7), doctest::Contains("outside the model's range"), post::DomainError);
}
