// Turbojet and ramjet forms of seed Table 7, checked against the pressure and temperature ratios
// of the U.S. Standard Atmosphere 1962 at 11 km, and inside a run.

#include <post/planet/presets.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/trajectory.hpp>
#include <post/vehicle/air_breathing_engine.hpp>

#include <cmath>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

/// U.S. Standard Atmosphere 1962 at the tropopause, 11 000 m geopotential (Table I).
constexpr double kPressure = 22632.06;   // Pa
constexpr double kTemperature = 216.65;  // K

post::Turbojet<> turbojet() {
  // Corrected thrust falling with Mach, corrected sfc 1.0 lb/(lbf h) = 2.8325e-5 kg/(N s) rising.
  return {post::Table<1>({0.0, 2.0}, {1.2e5, 0.8e5}), post::Table<1>({0.0, 2.0}, {2.8325e-5, 3.4e-5})};
}

}  // namespace

TEST_CASE("a turbojet's thrust scales with the pressure ratio and its flow with sfc times thrust") {
  const auto jet = turbojet().validate();
  const post::EngineConditions<double> air{kPressure, kTemperature, 0.8, 0.0};
  const double delta = kPressure / 101325.0, theta = kTemperature / 288.15;
  const double corrected_thrust = 1.2e5 - 0.4e5 * 0.8 / 2.0, corrected_sfc = 2.8325e-5 + (3.4e-5 - 2.8325e-5) * 0.4;
  CHECK(jet.thrust(air, 1.0) == doctest::Approx(delta * corrected_thrust).epsilon(1e-14));
  CHECK(jet.thrust(air, 0.5) == doctest::Approx(0.5 * delta * corrected_thrust).epsilon(1e-14));
  CHECK(jet.mass_flow(air, 1.0) ==
        doctest::Approx(std::sqrt(theta) * corrected_sfc * delta * corrected_thrust).epsilon(1e-14));
  // At sea level the corrected values are the actual ones.
  const post::EngineConditions<double> sea{101325.0, 288.15, 0.0, 0.0};
  CHECK(jet.thrust(sea, 1.0) == doctest::Approx(1.2e5).epsilon(1e-15));
  CHECK(jet.mass_flow(sea, 1.0) / jet.thrust(sea, 1.0) == doctest::Approx(2.8325e-5).epsilon(1e-15));
}

TEST_CASE("a ramjet's thrust is C_T q A and its flow sfc times thrust") {
  const post::Ramjet<> ramjet{post::Table<1>({1.5, 4.0}, {0.6, 0.3}), post::Table<1>({1.5, 4.0}, {6e-5, 8e-5}), 0.5};
  const post::EngineConditions<double> air{kPressure, kTemperature, 3.0, 5.0e4};
  const double c_t = 0.6 - 0.3 * 1.5 / 2.5, sfc = 6e-5 + 2e-5 * 1.5 / 2.5;
  CHECK(ramjet.validate().thrust(air, 1.0) == doctest::Approx(c_t * 5.0e4 * 0.5).epsilon(1e-14));
  CHECK(ramjet.mass_flow(air, 1.0) == doctest::Approx(sfc * c_t * 5.0e4 * 0.5).epsilon(1e-14));
  const post::Ramjet<> no_area{ramjet.thrust_coefficient, ramjet.fuel_consumption, 0.0};
  CHECK_THROWS_WITH_AS(no_area.validate(), doctest::Contains("reference area"), post::InputError);
}

TEST_CASE("a run with a turbojet burns fuel at sfc times thrust in the air it flies through") {
  // Holddown on the pad at sea level: the engine sees 101 325 Pa, 288.15 K, Mach 0.
  const post::Simulator<post::UsStandard1962<>> sim(post::planets::fisher_1960(), post::UsStandard1962<>(),
                                                    post::LaunchSite<>{0.5, 0.0, 0.0, 0.0});
  const post::Stage<> aircraft{2.0e4, 5.0e3, {turbojet()}, std::nullopt};
  const auto result = sim.run({{.name = "run-up",
                                .stage = aircraft,
                                .constraint = post::GroundConstraint::vertical_holddown,
                                .end = {"time", 60.0}}});
  const auto& f = result.final.variables;
  CHECK(f.thrust == doctest::Approx(1.2e5).epsilon(1e-6));
  CHECK(f.mass_flow == doctest::Approx(2.8325e-5 * 1.2e5).epsilon(1e-6));
  CHECK(result.final.state.mass == doctest::Approx(2.5e4 - 60.0 * 2.8325e-5 * 1.2e5).epsilon(1e-9));
  // Counting only some engines of a stage with air-breathing engines is refused.
  const post::Stage<> mixed{2.0e4, 5.0e3, {turbojet(), post::RocketEngine<>{1.0e5, 300.0, 0.0}}, std::nullopt};
  CHECK_THROWS_WITH_AS(
      sim.run(
          {{.name = "mixed", .stage = mixed, .propellant_engines = std::vector<std::size_t>{1}, .end = {"time", 1.0}}}),
      doctest::Contains("air-breathing"), post::InputError);
}
