#include <post/core/units.hpp>

#include <doctest/doctest.h>

using post::Dimension;
using post::UnitSystem;

TEST_CASE("English units convert by their legal definitions") {
  // NIST SP 811 (2008), Appendix B: exact or to the digits listed there.
  CHECK(post::to_si(1.0, Dimension::length, UnitSystem::english) == 0.3048);
  CHECK(post::to_si(1.0, Dimension::weight, UnitSystem::english) == doctest::Approx(4.4482216152605).epsilon(1e-14));
  CHECK(post::to_si(1.0, Dimension::mass, UnitSystem::english) == doctest::Approx(14.59390).epsilon(1e-6));
  CHECK(post::to_si(1.0, Dimension::pressure, UnitSystem::english) == doctest::Approx(47.88026).epsilon(1e-6));
  CHECK(post::to_si(1.0, Dimension::density, UnitSystem::english) == doctest::Approx(515.3788).epsilon(1e-6));
  CHECK(post::to_si(1.0, Dimension::heat_rate, UnitSystem::english) == doctest::Approx(11356.53).epsilon(1e-6));
  CHECK(post::to_si(1.8, Dimension::temperature, UnitSystem::english) == doctest::Approx(1.0));
  CHECK(post::to_si(180.0, Dimension::angle, UnitSystem::metric) == doctest::Approx(std::numbers::pi));
  CHECK(post::to_si(2.5, Dimension::pressure, UnitSystem::metric) == 2.5);
  // ft^2/s^2 and ft^2/s: 0.3048^2.
  CHECK(post::to_si(1.0, Dimension::specific_energy, UnitSystem::english) ==
        doctest::Approx(0.09290304).epsilon(1e-15));
  CHECK(post::to_si(1.0, Dimension::specific_angular_momentum, UnitSystem::english) ==
        doctest::Approx(0.09290304).epsilon(1e-15));
  // 1 ft lbf = 0.3048 m x 4.4482216152605 N; 1 slug ft^2 = 14.593902937 kg x 0.3048^2 m^2 (NIST SP 811).
  CHECK(post::to_si(1.0, Dimension::moment, UnitSystem::english) == doctest::Approx(1.3558179483314).epsilon(1e-12));
  CHECK(post::to_si(1.0, Dimension::moment_of_inertia, UnitSystem::english) ==
        doctest::Approx(1.3558179483314).epsilon(1e-12));
}

TEST_CASE("conversion round-trips and the constants can be changed") {
  for (int d = 0; d <= static_cast<int>(Dimension::moment_of_inertia); ++d) {
    const auto dimension = static_cast<Dimension>(d);
    const double si = post::to_si(123.456, dimension, UnitSystem::english);
    CHECK(post::from_si(si, dimension, UnitSystem::english) == doctest::Approx(123.456).epsilon(1e-15));
    CHECK(!post::unit_symbol(dimension, UnitSystem::english).empty());
  }
  post::UnitConstants survey;
  survey.meters_per_foot = 1200.0 / 3937.0;  // the U.S. survey foot
  CHECK(post::to_si(3937.0, Dimension::length, UnitSystem::english, survey) == doctest::Approx(1200.0));
  CHECK(post::unit_symbol(Dimension::speed, UnitSystem::english) == "ft/s");
  CHECK(post::unit_symbol(Dimension::speed, UnitSystem::metric) == "m/s");
}
