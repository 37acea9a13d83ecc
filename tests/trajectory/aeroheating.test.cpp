// Aeroheating (seed Table 2 and "Aeroheating"): Chapman's check value, heat loads and the heating
// indicator against their analytic integrals on a constant-condition segment and on a linear
// heat rate, the heat rate's rate against its analytic form, the thermal-protection mass, and
// bad input.

#include <post/planet/exponential_atmosphere.hpp>
#include <post/planet/presets.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr double kFoot = 0.3048;
constexpr double kBtuPerFt2S = 1055.05585262 / (kFoot * kFoot);                         // W/m^2
constexpr double kSlugPerFt3 = 0.45359237 * 9.80665 / kFoot / (kFoot * kFoot * kFoot);  // lbf s^2/ft per ft^3

using Simulator = post::Simulator<post::UsStandard1962<>>;

/// A body with neither engines nor aerodynamics, held on a constant radius (horizontal takeoff's
/// constraint) while it moves east along the equator at 6 km/s relative, 60 km up: its density
/// and relative speed stay constant.
Simulator constant_condition() {
  return {post::planets::spherical_earth(), post::UsStandard1962<>(),
          post::LaunchSite<>{.altitude = 60000.0, .relative_speed = 6000.0, .relative_heading = 1.5707963267948966}};
}

post::PhaseInput<> coast(post::Aeroheating<> heating, double duration) {
  return {.name = "coast",
          .stage = post::Stage<>{1000.0, 0.0, {}, std::nullopt},
          .constraint = post::GroundConstraint::horizontal_takeoff,
          .step = 2.0,
          .heating = std::move(heating),
          .end = {"time_since_event", duration}};
}

}  // namespace

TEST_CASE("Chapman's equation gives the reference's check value") {
  // ../shared/reference/README.md section 4: R_N = 1 ft, rho = 1e-4 rho_SL, V = 26 000 ft/s
  // give 176 BTU/(ft^2 s).
  const post::ChapmanHeating<> chapman{.nose_radius = kFoot};
  post::FlightVariables<> v;
  v.density = 1e-4 * 0.0023769 * kSlugPerFt3;
  v.relative_speed = 26000.0 * kFoot;
  CHECK(chapman.rate(v) / kBtuPerFt2S == doctest::Approx(176.0).epsilon(1e-12));
}

TEST_CASE("on a constant-condition segment the heat load and indicator are the rates times the time") {
  const auto sim = constant_condition();
  const double nose = 0.5;
  // Chapman in English units, from the 1962 atmosphere's density at 60 km.
  const double rho = post::UsStandard1962<>()(60000.0).density;
  const double rate = 17600.0 / std::sqrt(nose / kFoot) * std::sqrt(rho / (0.0023769 * kSlugPerFt3)) *
                      std::pow(6000.0 / kFoot / 26000.0, 3.15) * kBtuPerFt2S;
  const double indicator_rate = 0.5 * rho * 6000.0 * 6000.0 * 6000.0;
  // RK4's inner stages lie off the constant radius by up to V^2 h^2 / (8 r) = 2.8 m at 2 s steps,
  // where the air is thinner: the integrals are exact to the method's error, which falls as h^4.
  double load_error[2], indicator_error[2];
  for (const int k : {0, 1}) {
    auto phase = coast({.rate = post::ChapmanHeating<>{.nose_radius = nose}}, 100.0);
    phase.step = 2.0 / (1 + k);
    const auto& end = sim.run({phase}).final.variables;
    CHECK(end.altitude == doctest::Approx(60000.0).epsilon(1e-9));
    CHECK(end.relative_speed == doctest::Approx(6000.0).epsilon(1e-9));
    CHECK(end.heat_rate == doctest::Approx(rate).epsilon(1e-12));
    load_error[k] = std::abs(end.heat_load / (100.0 * rate) - 1.0);
    indicator_error[k] = std::abs(end.heating_indicator / (100.0 * indicator_rate) - 1.0);
  }
  CHECK(load_error[0] < 3e-8);
  CHECK(indicator_error[0] < 6e-8);
  CHECK(load_error[0] / load_error[1] == doctest::Approx(16.0).epsilon(0.15));
  CHECK(indicator_error[0] / indicator_error[1] == doctest::Approx(16.0).epsilon(0.15));
}

TEST_CASE("a heat rate linear in time integrates exactly, and sizes the thermal-protection panels") {
  // q = 1000 + 10 t W/m^2 (a table in time): Q(50 s) = 1000 x 50 + 5 x 50^2 = 62 500 J/m^2.
  const auto sim = constant_condition();
  post::Aeroheating<> heating{
      .rate = post::TableHeating<>{post::VariableTable<>(post::Table<1>({0.0, 100.0}, {1000.0, 2000.0}), {"time"},
                                                         "the heat-rate table")},
      .panels = post::thermal_protection_panels(
          {2.0, 3.0}, {1.0, 0.5}, {post::Table<1>({0.0, 1e6}, {1.0, 11.0}), post::Table<1>({0.0, 1e6}, {4.0, 4.0})})};
  const auto result = sim.run({coast(heating, 50.0)});
  const auto& end = result.final.variables;
  CHECK(end.heat_load == doctest::Approx(62500.0).epsilon(1e-13));
  // W_TPS = 2 (1 + 1e-5 x 62 500) + 3 x 4 kg.
  CHECK(end.tps_mass == doctest::Approx(2.0 * (1.0 + 1e-5 * 62500.0) + 12.0).epsilon(1e-13));
  // The heating does not act on the motion.
  const auto cold = sim.run({coast({}, 50.0)});
  CHECK(cold.final.state.position.components() == result.final.state.position.components());
  CHECK(cold.final.variables.heat_load == 0.0);
}

TEST_CASE("modified Chapman scales Chapman's rate by its table; the turbulent form takes other exponents") {
  post::FlightVariables<> v;
  v.density = 3e-4;
  v.relative_speed = 5000.0;
  v.mach = 16.0;
  const post::ChapmanHeating<> laminar{.nose_radius = 0.8};
  post::ChapmanHeating<> modified = laminar;
  modified.scale = post::VariableTable<>(post::Table<1>({10.0, 20.0}, {1.0, 2.0}), {"MACH"}, "K");
  CHECK(modified.rate(v) == doctest::Approx(1.6 * laminar.rate(v)).epsilon(1e-14));
  post::ChapmanHeating<> turbulent = laminar;
  turbulent.density_exponent = 0.8;
  turbulent.velocity_exponent = 3.37;
  CHECK(turbulent.rate(v) / laminar.rate(v) ==
        doctest::Approx(std::pow(v.density / laminar.reference_density, 0.3) *
                        std::pow(v.relative_speed / laminar.reference_speed, 0.22))
            .epsilon(1e-12));
}

TEST_CASE("bad aeroheating input is refused with the reason") {
  const auto sim = constant_condition();
  CHECK_THROWS_WITH_AS(sim.run({coast({.rate = post::ChapmanHeating<>{}}, 10.0)}),
                       doctest::Contains("positive nose radius"), post::InputError);
  CHECK_THROWS_WITH_AS(sim.run({coast({.rate = post::UserHeating<>{}}, 10.0)}), doctest::Contains("not given"),
                       post::InputError);
  const post::Aeroheating<> on_alpha{.rate = post::TableHeating<>{post::VariableTable<>(
                                         post::Table<1>({0.0, 1.0}, {0.0, 1.0}), {"angle_of_attack"}, "q(alpha)")}};
  CHECK_THROWS_WITH_AS(sim.run({coast(on_alpha, 10.0)}), doctest::Contains("'angle_of_attack'"), post::InputError);
  CHECK_THROWS_WITH_AS(post::thermal_protection_panels({1.0, 2.0}, {1.0}, {post::Table<1>({0.0}, {1.0})}),
                       doctest::Contains("2 areas, 1 heat ratios and 1 unit-mass tables"), post::InputError);
  auto encke = coast({.rate = post::ChapmanHeating<>{.nose_radius = 1.0}}, 10.0);
  encke.constraint = post::GroundConstraint::none;
  encke.integrator = post::EnckeIntegration<post::ClassicalRungeKutta4>{};
  CHECK_THROWS_WITH_AS(sim.run({encke}), doctest::Contains("integrates only the motion"), post::InputError);
}

TEST_CASE("a user correlation is called with the dictionary") {
  const auto sim = constant_condition();
  const post::Aeroheating<> user{
      .rate = post::UserHeating<>{[](const post::FlightVariables<>& v) { return 1e-3 * v.relative_speed; }}};
  const auto result = sim.run({coast(user, 10.0)});
  CHECK(result.final.variables.heat_load == doctest::Approx(10.0 * 6.0).epsilon(1e-9));
}

TEST_CASE("the heat rate's rate along a descent is the derivative of Chapman's equation") {
  // On an exponential atmosphere, d rho/dt = -rho hdot / H, so Chapman's rate is
  // q (0.5 (-hdot / H) + 3.15 dV_R/dt / V_R); the dictionary's is a 1 ms central difference.
  const double scale_height = 7000.0;
  const post::Simulator<post::ExponentialAtmosphere<>> sim(
      post::planets::spherical_earth(), post::ExponentialAtmosphere<>(1.225, scale_height, 288.15),
      post::LaunchSite<>{.altitude = 80000.0,
                         .relative_speed = 6000.0,
                         .relative_flight_path_angle = -0.0872664626,
                         .relative_heading = 1.5707963267948966});
  const auto result = sim.run({{.name = "descent",
                                .stage = post::Stage<>{1000.0, 0.0, {}, std::nullopt},
                                .step = 1.0,
                                .heating = post::Aeroheating<>{.rate = post::ChapmanHeating<>{.nose_radius = 1.0}},
                                .end = {"time_since_event", 30.0}}});
  for (const std::size_t i : {0, 15, 30}) {
    const auto& v = result.samples[i].variables;
    CAPTURE(v.time);
    const double expected =
        v.heat_rate * (-0.5 * v.altitude_rate / scale_height + 3.15 * v.relative_speed_rate / v.relative_speed);
    CHECK(v.heat_rate_rate > 0.0);
    CHECK(v.heat_rate_rate == doctest::Approx(expected).epsilon(1e-6));
  }
}
