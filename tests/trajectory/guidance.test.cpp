// User guidance (guidance.hpp): composed into the simulator, it replaces the steering laws in the
// phases that turn it on. Its angles fly exactly as the same law would, its throttle scales the
// flow, its mode reaches it, and bad commands or set-ups are clear errors.

#include <post/planet.hpp>
#include <post/trajectory.hpp>

#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

using Simulator = post::Simulator<post::UsStandard1962<>>;

Simulator simulator() {
  return {post::planets::spherical_earth(), post::UsStandard1962<>(post::AboveRange::vacuum),
          post::LaunchSite<>{.geocentric_latitude = 0.497, .longitude = -1.41, .azimuth = 1.571}};
}

constexpr double kPitchRate = -0.002;  // rad/s

/// Pitch over at kPitchRate from vertical, in mode 1; in mode 2, also at half throttle (which
/// still lifts the vehicle: below its weight it would sink, and the run end at the surface).
struct PitchOver {
  post::GuidanceCommand<> operator()(const post::GuidanceInput<>& in) const {
    const double y = in.variables.time_since_event;
    post::GuidanceCommand<> command;
    // The arithmetic of SteeringPolynomial::angle with c0 = 0 and c2 = c3 = 0.
    command.pitch = 0.0 + y * (kPitchRate + y * (0.0 + y * 0.0));
    if (in.mode == 2) command.throttle = 0.5;
    return command;
  }
};

std::vector<post::PhaseInput<>> burn(std::optional<int> guidance) {
  return {{.name = "burn",
           .stage = post::Stage<>{2.0e4, 8.0e4, {post::RocketEngine<>{3.0e6, 300.0, 1.0}}},
           .pitch = post::SteeringPolynomial<>{0.0, {guidance ? 0.0 : kPitchRate, 0.0, 0.0}},
           .guidance = guidance,
           .step = 1.0,
           .end = {"time_since_event", 60.0}}};
}

}  // namespace

TEST_CASE("guidance's angles fly exactly as the steering law that gives them") {
  const auto by_law = simulator().run(burn(std::nullopt));
  const auto guided = simulator().with_guidance(PitchOver{}).run(burn(1));
  CHECK(guided.final.state.position.components() == by_law.final.state.position.components());
  CHECK(guided.final.state.velocity.components() == by_law.final.state.velocity.components());
  CHECK(guided.final.variables.pitch == by_law.final.variables.pitch);
  // Mode 0 turns it off: the phase's own law (here a constant 0) steers.
  const auto off = simulator().with_guidance(PitchOver{}).run(burn(0));
  CHECK(off.final.variables.pitch == 0.0);
}

TEST_CASE("the mode reaches the guidance, and its throttle scales the flow") {
  const auto full = simulator().with_guidance(PitchOver{}).run(burn(1));
  const auto half = simulator().with_guidance(PitchOver{}).run(burn(2));
  const double burned_full = 1.0e5 - full.final.state.mass;
  const double burned_half = 1.0e5 - half.final.state.mass;
  CHECK(burned_half == doctest::Approx(0.5 * burned_full).epsilon(1e-12));
  CHECK(half.final.variables.throttle == 0.5);
}

TEST_CASE("bad guidance set-ups and commands are clear errors") {
  CHECK_THROWS_WITH_AS(simulator().run(burn(1)), doctest::Contains("the simulator has no guidance"), post::InputError);

  struct Overdrive {
    post::GuidanceCommand<> operator()(const post::GuidanceInput<>&) const { return {.throttle = 1.5}; }
  };
  CHECK_THROWS_WITH_AS(simulator().with_guidance(Overdrive{}).run(burn(1)),
                       doctest::Contains("commands a throttle of 1.5"), post::DomainError);

  struct Lost {
    post::GuidanceCommand<> operator()(const post::GuidanceInput<>& in) const {
      return {.pitch = in.time > 10.0 ? std::nan("") : 0.0};
    }
  };
  CHECK_THROWS_WITH_AS(simulator().with_guidance(Lost{}).run(burn(1)), doctest::Contains("non-finite angle"),
                       post::DomainError);

  auto both = burn(1);
  both[0].acceleration_steering = post::AccelerationSteering<>{
      .unknowns = {post::SteeringUnknown::pitch}, .equations = {{.variable = "sensed_acceleration_z", .value = 0.0}}};
  CHECK_THROWS_WITH_AS(simulator().with_guidance(PitchOver{}).run(both), doctest::Contains("both the user guidance"),
                       post::InputError);
}
