// The throttle, and a rocket's thrust and specific impulse, as tables of a dictionary variable
// (seed Table 9) against the rocket equation in free space: a constant throttle doubles the burn
// time, a linear one burns the integral of the table, an adaptive integrator ends its steps at the
// table's breakpoints; a thrust trace burns its integral at the rocket equation's speed; a rising
// Isp burns the closed-form propellant and gives the quadrature's speed; and the tables refused.

#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/approx.hpp"
#include "support/simulators.hpp"

using post::test::relative_error;

namespace {

constexpr double kExhaust = 9.80665 * 300.0;
constexpr double kFlow = 1.0e6 / kExhaust;  // kg/s at full throttle
constexpr double kStart = 5.0e4;            // kg

post::Simulator<post::NoAtmosphere<>> simulator() {
  const post::Planet<> free_space{"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
  return {free_space, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5}};
}

/// 10 t of structure, 40 t of propellant and a 1 MN rocket at 300 s, throttled by `throttle`.
post::PhaseInput<> burn(const post::ThrottleTable<double>& throttle, double duration) {
  return {.name = "burn",
          .stage = post::Stage<>{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0}}},
          .throttle = throttle,
          .end = {"time_since_event", duration}};
}

/// `phase` on DOPRI5 at a relative tolerance of 1e-12.
post::PhaseInput<> on_tight_dopri5(post::PhaseInput<> phase) {
  post::StepControl tight;
  tight.relative_tolerance = 1e-12;
  tight.absolute_tolerance = 1e-9;
  phase.integrator = post::AdaptiveIntegration<post::DormandPrince54>{tight};
  return phase;
}

post::ThrottleTable<double> in_time(std::vector<double> t, std::vector<double> throttle) {
  return {post::Table<1>(std::move(t), std::move(throttle)), "time_since_event"};
}

}  // namespace

TEST_CASE("a constant throttle of 0.5 halves the flow: the propellant lasts twice as long") {
  const auto result = simulator().run({burn(in_time({0.0, 1000.0}, {0.5, 0.5}), 300.0)});
  const auto depletion =
      std::find_if(result.events.begin(), result.events.end(), [](const auto& e) { return e.source.depletion; });
  REQUIRE(depletion != result.events.end());
  CHECK(relative_error(depletion->before.variables.time, 2.0 * 4.0e4 / kFlow) < 1e-9);
  CHECK(result.samples[1].variables.throttle == 0.5);
}

TEST_CASE("a throttle falling linearly burns the table's integral, on fixed and on adaptive steps") {
  // From 1 at 0 s to 0.5 at 50 s, then held: 100 s burn 100 - 12.5 - 25 = 62.5 s of full flow.
  const auto table = in_time({0.0, 50.0, 100.0}, {1.0, 0.5, 0.5});
  const double mass = kStart - kFlow * 62.5;
  auto fixed = burn(table, 100.0);
  fixed.step = 0.5;
  const auto adaptive = on_tight_dopri5(fixed);
  for (const auto& phase : {fixed, adaptive}) {
    const auto f = simulator().run({phase}).final.variables;
    CAPTURE(phase.integrator.has_value());  // the adaptive run
    CHECK(relative_error(f.mass, mass) < 1e-12);
    // The thrust stays along the launch frame's x axis: the rocket equation, whatever the throttle.
    CHECK(relative_error(f.inertial_speed, kExhaust * std::log(kStart / mass)) < 1e-9);
  }
}

TEST_CASE("throttle tables that cannot be flown are refused, naming the problem") {
  CHECK_THROWS_WITH_AS(simulator().run({burn(in_time({0.0, 10.0}, {1.0, 1.2}), 5.0)}),
                       doctest::Contains("the throttle table has the value 1.2, outside [0, 1]"), post::InputError);
  CHECK_THROWS_WITH_AS(simulator().run({burn({post::Table<1>({0.0, 1.0}, {1.0, 0.5}), "angle_of_attack"}, 5.0)}),
                       doctest::Contains("a throttle table in 'angle_of_attack'"), post::InputError);
  auto limited = burn(in_time({0.0, 10.0}, {1.0, 0.5}), 5.0);
  limited.max_acceleration = 30.0;
  CHECK_THROWS_WITH_AS(simulator().run({limited}), doctest::Contains("both a throttle table and the acceleration"),
                       post::InputError);
  // Extrapolated past its end the table leaves [0, 1]: an error at the time it does.
  const post::ThrottleTable<double> extrapolated{
      post::Table<1>({0.0, 10.0}, {1.0, 0.5}, {.out_of_range = post::OutOfRange::extrapolate}), "time_since_event"};
  CHECK_THROWS_WITH_AS(simulator().run({burn(extrapolated, 30.0)}), doctest::Contains("the throttle table gives -"),
                       post::DomainError);
  // No table returns to full throttle.
  const post::PhaseInput<> full{
      .name = "full", .throttle = post::ThrottleTable<double>{}, .end = {"time_since_event", 1.0}};
  const auto result = simulator().run({burn(in_time({0.0, 10.0}, {0.5, 0.5}), 1.0), full});
  CHECK(result.final.variables.throttle == 1.0);
}

namespace {

/// A rocket of 300 s whose vacuum thrust falls from 1 MN to 0.5 MN over 60 s, then holds.
post::RocketEngine<> traced_rocket() {
  post::RocketEngine<> rocket{.vacuum_specific_impulse = 300.0};
  rocket.vacuum_thrust_table = post::PerformanceTable<>{post::Table<1>({0.0, 60.0}, {1.0e6, 0.5e6}), "time"};
  return rocket;
}

post::PhaseInput<> rockets_burn(std::vector<post::AllModels::engine<double>> engines, double duration) {
  return {.name = "burn",
          .stage = post::Stage<>{1.0e4, 4.0e4, std::move(engines)},
          .step = 0.5,
          .end = {"time_since_event", duration}};
}

}  // namespace

TEST_CASE("a thrust trace burns its integral, and the speed is the rocket equation's at the common Isp") {
  // The trace's 100 s burn 45 + 20 MN s, beside a constant 0.2 MN rocket's 20 MN s, at 300 s;
  // the adaptive steps end at the trace's breakpoint.
  const double mass = kStart - (65.0e6 + 20.0e6) / kExhaust;
  auto fixed = rockets_burn({traced_rocket(), post::RocketEngine<>{0.2e6, 300.0}}, 100.0);
  const auto adaptive = on_tight_dopri5(fixed);
  for (const auto& phase : {fixed, adaptive}) {
    const auto result = simulator().run({phase});
    const auto& f = result.final.variables;
    CAPTURE(phase.integrator.has_value());  // the adaptive run
    CHECK(relative_error(f.mass, mass) < 1e-12);
    CHECK(relative_error(f.inertial_speed, kExhaust * std::log(kStart / mass)) < 1e-9);
    CHECK(relative_error(f.thrust, 0.7e6) < 1e-12);  // 0.5 MN + 0.2 MN at 100 s
    CHECK(std::isnan(f.velocity_margin));            // no single exhaust speed
    CHECK(std::any_of(result.samples.begin(), result.samples.end(),
                      [](const auto& s) { return std::abs(s.variables.time - 60.0) < 1e-6; }));
  }
}

TEST_CASE("a specific impulse rising in time burns the closed-form propellant and gives the quadrature's speed") {
  // Isp = 300 + 0.3 t s at a constant 1 MN: m(t) = m0 - T/(g0 b) ln(Isp(t)/Isp0), b = 0.3 s/s.
  post::RocketEngine<> rocket{.vacuum_thrust = 1.0e6};
  rocket.specific_impulse_table =
      post::PerformanceTable<>{post::Table<1>({0.0, 100.0}, {300.0, 330.0}), "time_since_event"};
  const double g0 = 9.80665, thrust = 1.0e6, b = 0.3;
  const auto mass = [&](double t) { return kStart - thrust / (g0 * b) * std::log((300.0 + b * t) / 300.0); };
  // Simpson's rule on T/m over 100 s (2000 intervals: error ~1e-15 of the integral).
  double speed = 0.0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    speed += weight * thrust / mass(100.0 * i / n);
  }
  speed *= 100.0 / n / 3.0;
  auto phase = rockets_burn({rocket}, 100.0);
  phase.step = 0.1;
  const auto f = simulator().run({phase}).final.variables;
  CHECK(relative_error(f.mass, mass(100.0)) < 1e-12);
  CHECK(relative_error(f.inertial_speed, speed) < 1e-10);
  CHECK(relative_error(f.mass_flow, thrust / (g0 * 330.0)) < 1e-12);
}

TEST_CASE("rocket tables that cannot be flown are refused, naming the problem") {
  auto negative = traced_rocket();
  negative.vacuum_thrust_table->table = post::Table<1>({0.0, 10.0}, {1.0e6, -1.0});
  CHECK_THROWS_WITH_AS(simulator().run({rockets_burn({negative}, 5.0)}),
                       doctest::Contains("the rocket's vacuum thrust table in time has the value -1 N"),
                       post::InputError);
  post::RocketEngine<> no_impulse{.vacuum_thrust = 1.0e6};
  no_impulse.specific_impulse_table = post::PerformanceTable<>{post::Table<1>({0.0, 1.0}, {300.0, 0.0}), "time"};
  CHECK_THROWS_WITH_AS(simulator().run({rockets_burn({no_impulse}, 5.0)}),
                       doctest::Contains("specific impulse table in time has the value 0 s"), post::InputError);
  auto by_attitude = traced_rocket();
  by_attitude.vacuum_thrust_table->variable = "angle_of_attack";
  CHECK_THROWS_WITH_AS(simulator().run({rockets_burn({by_attitude}, 5.0)}),
                       doctest::Contains("a rocket's thrust table in 'angle_of_attack'"), post::InputError);
  // Extrapolated past its end the trace goes negative: an error at the time it does.
  auto extrapolated = traced_rocket();
  extrapolated.vacuum_thrust_table->table =
      post::Table<1>({0.0, 100.0}, {1.0e6, 0.5e6}, {.out_of_range = post::OutOfRange::extrapolate});
  CHECK_THROWS_WITH_AS(simulator().run({rockets_burn({extrapolated}, 250.0)}),
                       doctest::Contains("the rocket's tables give a vacuum thrust of -"), post::DomainError);
  // A stage of a traced and a constant rocket cannot count only one: their shares change.
  auto partial = rockets_burn({traced_rocket(), post::RocketEngine<>{0.5e6, 300.0}}, 5.0);
  partial.propellant_engines = std::vector<std::size_t>{1};
  CHECK_THROWS_WITH_AS(simulator().run({partial}), doctest::Contains("tabulated rockets, whose share"),
                       post::InputError);
}
