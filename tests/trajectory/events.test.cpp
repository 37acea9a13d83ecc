// Secondary, roving and repeating events (seed, "Events and phases") against analytic crossing
// times of a vacuum burn, POST's ordering rules, exact restarts across them, and a crossing that a
// step hides (out and back within it) found where another event lies inside it.

#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr double kG0 = 9.80665;
constexpr double kExhaustSpeed = kG0 * 300.0;
constexpr double kMassFlow = 1.0e6 / kExhaustSpeed;  // kg/s
constexpr double kStartMass = 5.0e4;                 // kg

/// A planet whose gravity is negligible (mu = 1 m^3/s^2) and which does not turn.
post::Planet<double> free_space() {
  return {"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
}

post::Simulator<post::NoAtmosphere<>> simulator() {
  return {free_space(), post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5}};
}

/// One engine of 1 MN vacuum thrust and 300 s Isp on 10 t of structure and 40 t of propellant.
post::Stage<> test_stage() {
  return {1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt};
}

/// The time of a vacuum burn from rest to `speed`: m0 / m_dot (1 - exp(-v / v_e)).
double time_to_speed(double speed) {
  return kStartMass / kMassFlow * (1.0 - std::exp(-speed / kExhaustSpeed));
}

post::InterruptEvent<> at_speed(std::string name, post::EventKind kind, double speed, post::PhaseInput<> changes = {}) {
  return {std::move(name), kind, "inertial_speed", {speed}, std::move(changes)};
}

post::SimulationOptions tight() {
  post::SimulationOptions options;
  options.event_tolerance = 1e-9;
  return options;
}

std::vector<std::string> names(const post::SimulationResult<>& result) {
  std::vector<std::string> out;
  for (const auto& e : result.events)
    out.push_back(e.name);
  return out;
}

}  // namespace

TEST_CASE("a roving event interrupts the phase at its criterion and the phase goes on to its end") {
  // Shut the engine down at 1000 m/s; the phase still ends at t = 60 s.
  post::PhaseInput<> burn{.name = "burn", .stage = test_stage(), .step = 0.5, .end = {"time", 60.0}};
  burn.interrupts.push_back(
      at_speed("cutoff", post::EventKind::roving, 1000.0, {.engines = std::vector<post::Engine<>>{}}));
  const auto result = simulator().run({burn}, tight());
  REQUIRE(result.events.size() == 1);
  const auto& cutoff = result.events.front();
  CHECK(cutoff.name == "cutoff");
  CHECK(cutoff.source.interrupt == 0u);
  CHECK(std::abs(cutoff.before.variables.inertial_speed - 1000.0) <= 1e-9);
  CHECK(cutoff.before.variables.time == doctest::Approx(time_to_speed(1000.0)).epsilon(1e-11));
  CHECK(cutoff.before.variables.thrust == doctest::Approx(1.0e6));
  CHECK(cutoff.after.variables.thrust == 0.0);
  // The time since the event restarts there, as at any event (POST's TDURP).
  CHECK(cutoff.after.variables.time_since_event == 0.0);
  CHECK(result.final.variables.time == 60.0);
  CHECK(result.final.variables.inertial_speed == doctest::Approx(1000.0).epsilon(1e-12));
}

TEST_CASE("a repeating event occurs at every listed value, in order") {
  // Drop 100 kg of structure every 5 s from t = 5 s, seven times, within a 40 s phase.
  post::PhaseInput<> burn{.name = "burn", .stage = test_stage(), .step = 0.7, .end = {"time", 40.0}};
  burn.interrupts.push_back(
      {"drop", post::EventKind::roving, "time", post::repeating_values(5.0, 5.0, 7), {.jettison_mass = 100.0}});
  const auto result = simulator().run({burn});
  REQUIRE(result.events.size() == 7);
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& e = result.events[i];
    CAPTURE(i);
    CHECK(e.source.value == i);
    CHECK(e.before.variables.time == doctest::Approx(5.0 * static_cast<double>(i + 1)).epsilon(1e-15));
    CHECK(e.before.state.mass - e.after.state.mass == doctest::Approx(100.0).epsilon(1e-12));
  }
  // Flow continued throughout, and each drop took 100 kg.
  CHECK(result.final.state.mass == doctest::Approx(kStartMass - 40.0 * kMassFlow - 700.0).epsilon(1e-13));
}

TEST_CASE("time references run at their rates from the event that last set them, and events fire on them") {
  // At t = 10 s TIMRF1 is reset to 0 at rate 2 and TIMRF3 slowed to rate 0.5; TIMRF2 runs on
  // with the clock. The phase ends when TIMRF1 reaches 6 (t = 13 s); a repeating event fires at
  // TIMRF1 = 1, 2, 3 (t = 10.5, 11, 11.5 s).
  post::PhaseInput<> first{.name = "first", .stage = test_stage(), .step = 0.3, .end = {"time", 10.0}};
  post::PhaseInput<> second{.name = "second", .end = {"TIMRF1", 6.0}};
  second.time_references[0] = post::TimeReference<double>{.value = 0.0, .rate = 2.0};
  second.time_references[2] = post::TimeReference<double>{.rate = 0.5};
  second.interrupts.push_back({"mark", post::EventKind::roving, "time_reference_1", {1.0, 2.0, 3.0}, {}});
  const auto result = simulator().run({first, second}, tight());
  const auto& end = result.final.variables;
  CHECK(end.time == doctest::Approx(13.0).epsilon(1e-12));
  CHECK(end.time_reference_1 == doctest::Approx(6.0).epsilon(1e-9));
  CHECK(end.time_reference_2 == doctest::Approx(13.0).epsilon(1e-12));
  CHECK(end.time_reference_3 == doctest::Approx(11.5).epsilon(1e-12));
  REQUIRE(result.events.size() == 4);  // the start of "second", then the three marks
  for (std::size_t i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(result.events[i + 1].before.variables.time ==
          doctest::Approx(10.5 + 0.5 * static_cast<double>(i)).epsilon(1e-12));
  }
  second.time_references[1] = post::TimeReference<double>{.value = std::nan("")};
  CHECK_THROWS_WITH_AS(simulator().run({first, second}), doctest::Contains("time reference 2"), post::InputError);
}

TEST_CASE("secondary events: any may occur first, it cancels those listed before it, and a primary cancels all") {
  post::PhaseInput<> first{.name = "first", .stage = test_stage(), .step = 0.5, .end = {"inertial_speed", 2000.0}};
  // Listed first but reached later: cancelled when "second" occurs at 1000 m/s.
  first.interrupts.push_back(at_speed("late", post::EventKind::secondary, 1500.0));
  first.interrupts.push_back(at_speed("second", post::EventKind::secondary, 1000.0));
  // Listed after "second": still armed, occurs at 1200 m/s.
  first.interrupts.push_back(at_speed("third", post::EventKind::secondary, 1200.0));
  // Not reached before the primary at 2000 m/s, so cancelled by it although phase 2 passes 2500.
  first.interrupts.push_back(at_speed("never", post::EventKind::secondary, 2500.0));
  // A roving event survives the primary and occurs in phase 2.
  first.interrupts.push_back(at_speed("rover", post::EventKind::roving, 2400.0));
  const post::PhaseInput<> second{.name = "second phase", .end = {"inertial_speed", 3000.0}};
  const auto result = simulator().run({first, second}, tight());
  CHECK(names(result) == std::vector<std::string>{"second", "third", "second phase", "rover"});
  const double expected[] = {1000.0, 1200.0, 2000.0, 2400.0};
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(std::abs(result.events[i].before.variables.inertial_speed - expected[i]) <= 1e-9);
    CHECK(result.events[i].before.variables.time == doctest::Approx(time_to_speed(expected[i])).epsilon(1e-11));
  }
  CHECK(result.phase_event == std::vector<std::size_t>{0, 2});
  CHECK(result.events[3].source.phase == 0);
}

TEST_CASE("a rerun from a later phase replays the interrupts before it and equals the full run bit for bit") {
  post::PhaseInput<> first{.name = "first", .stage = test_stage(), .step = 0.5, .end = {"time", 20.0}};
  first.interrupts.push_back({"drops", post::EventKind::roving, "time", {4.0, 12.0, 24.0}, {.jettison_mass = 50.0}});
  first.interrupts.push_back(
      at_speed("throttle", post::EventKind::secondary, 300.0,
               {.engines = std::vector<post::Engine<>>{post::RocketEngine<>{5.0e5, 300.0, 0.0}}}));
  const post::PhaseInput<> second{
      .name = "second", .pitch = post::SteeringPolynomial<>{{}, {-0.01, 0.0, 0.0}}, .end = {"time_since_event", 10.0}};
  post::PhaseInput<> third{.name = "third", .end = {"time_since_event", 5.0}};
  const auto sim = simulator();
  const auto full = sim.run({first, second, third});
  CHECK(names(full) == std::vector<std::string>{"drops", "drops", "throttle", "second", "drops", "third"});
  third.pitch = post::SteeringPolynomial<>{{}, {0.02, 0.0, 0.0}};
  const auto changed = sim.run({first, second, third});
  const auto rerun = sim.rerun_from(full, 2, {first, second, third});
  REQUIRE(rerun.samples.size() == changed.samples.size());
  for (std::size_t i = 0; i < rerun.samples.size(); ++i) {
    CAPTURE(i);
    REQUIRE(rerun.samples[i].state.position.components() == changed.samples[i].state.position.components());
    REQUIRE(rerun.samples[i].state.mass == changed.samples[i].state.mass);
  }
  CHECK(names(rerun) == names(changed));
  // A rerun whose earlier phases lost an interrupt the run applied is a clear error, not a read
  // past the interrupts' end.
  post::PhaseInput<> fewer = first;
  fewer.interrupts.pop_back();
  CHECK_THROWS_WITH_AS(sim.rerun_from(full, 2, {fewer, second, third}),
                       doctest::Contains("applied interrupt 2 of phase first, which the phases given do not have"),
                       post::InputError);
}

TEST_CASE("unusable interrupts are rejected with the phase and the interrupt named") {
  const auto sim = simulator();
  post::PhaseInput<> phase{.name = "burn", .stage = test_stage(), .end = {"time", 10.0}};
  phase.interrupts.push_back({"twice", post::EventKind::secondary, "time", {1.0, 2.0}, {}});
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("make it a roving event"), post::InputError);
  phase.interrupts = {{"past", post::EventKind::roving, "time", {0.0}, {}}};
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("phase burn"), post::InputError);
  phase.interrupts = {{"unordered", post::EventKind::roving, "time", {3.0, 2.0}, {}}};
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("increasing order"), post::InputError);
  phase.interrupts = {{"ends", post::EventKind::roving, "time", {3.0}, {.end = {"time", 5.0}}}};
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("end criterion"), post::InputError);
  phase.interrupts = {{"typo", post::EventKind::roving, "sped", {3.0}, {}}};
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("unknown variable 'sped'"), post::InputError);
  phase.interrupts = {{"empty", post::EventKind::roving, "time", {}, {}}};
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("has no value"), post::InputError);
  // An error in an interrupt's changes names the interrupt.
  phase.interrupts = {{"too much", post::EventKind::roving, "time", {3.0}, {.jettison_mass = 1.0e6}}};
  CHECK_THROWS_WITH_AS(sim.run({phase}), doctest::Contains("event too much (time = 3)"), post::InputError);
}

TEST_CASE("a criterion that crosses and crosses back within one step is found when the event found lies between") {
  // Pitch 0.1 t - 0.001 t^2 rad rises through 2 at t = 50 - sqrt(500) s, peaks at 2.5 rad at
  // 50 s and is back to 0 at the end of a 100 s step: no sign change of pitch - 2 across the
  // step, but the phase's end (the mass at 50 s) lies inside the excursion, so the crossing
  // comes first.
  post::PhaseInput<> burn{.name = "burn",
                          .stage = test_stage(),
                          .pitch = post::SteeringPolynomial<>{0.0, {0.1, -0.001, 0.0}},
                          .step = 100.0,
                          .end = {"mass", kStartMass - 50.0 * kMassFlow}};
  burn.interrupts.push_back({"turn", post::EventKind::roving, "pitch", {2.0}, {}});
  const auto result = simulator().run({burn}, tight());
  REQUIRE(names(result) == std::vector<std::string>{"turn"});
  CHECK(result.events.front().before.variables.time == doctest::Approx(50.0 - std::sqrt(500.0)).epsilon(1e-9));
  CHECK(result.final.variables.time == doctest::Approx(50.0).epsilon(1e-9));
}
