// Targets and objectives read at interrupt events (secondary, roving, a repeating event's
// occurrences), and their errors.

#include <post/optimize.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

/// A circular orbit at 400 km inclined 0.6 rad, starting north of the equator, over a spherical
/// Earth in vacuum.
post::test::PointMassVacuumSimulator orbit() {
  const post::Planet<double> earth = post::planets::spherical_earth();
  post::LaunchSite<> site;
  site.elements = post::ConicElements<double>{earth.equatorial_radius + 4.0e5, 0.0, 0.6, 0.0, 0.0, 0.5};
  return {earth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{earth.gravitational_parameter}};
}

/// A coast of 12 000 s with the equatorial crossings as a repeating event `node`.
std::vector<post::PhaseInput<>> coast() {
  post::PhaseInput<> phase{
      .name = "coast", .stage = post::Stage<>{1000.0, 0.0, {}}, .step = 10.0, .end = {"time", 12000.0}};
  phase.interrupts.push_back({.name = "node", .variable = "geocentric_latitude", .values = {0.0, 0.0, 0.0}});
  return {phase};
}

post::SearchFormulation reading(const post::EventPoint& at) {
  return {.controls =
              {{.name = "end", .handle = post::control::EndValue{"coast"}, .initial = 12000.0, .perturbation = 1.0}},
          .targets = {{.variable = "time", .at = at, .value = 0.0}}};
}

}  // namespace

TEST_CASE("a target reads an occurrence of a repeating event") {
  const auto sim = orbit();
  const auto flown = sim.run(coast());
  REQUIRE(flown.events.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    const post::TrajectoryProblem problem(sim, coast(), reading({.event = "node", .occurrence = k}));
    CHECK(problem.evaluate(problem.initial()).evaluation.dependent[0] == flown.events[k].after.variables.time);
  }
  // The first crossing is the descending node, at argument of latitude pi from 0.5 rad; the
  // next come half a period apart.
  const post::Planet<double> earth = post::planets::spherical_earth();
  const double r = earth.equatorial_radius + 4.0e5,
               period = 2 * kPi * std::sqrt(r * r * r / earth.gravitational_parameter);
  CHECK(std::abs(flown.events[0].after.variables.time - (kPi - 0.5) / (2 * kPi) * period) < 1e-3);
  CHECK(std::abs(flown.events[1].after.variables.time - flown.events[0].after.variables.time - period / 2) < 1e-3);
}

TEST_CASE("an event read that cannot be made is an error: unknown, ambiguous, or not reached") {
  const auto sim = orbit();
  using Problem = post::TrajectoryProblem<post::test::PointMassVacuumSimulator>;
  CHECK_THROWS_WITH_AS(Problem(sim, coast(), reading({.event = "no such event"})),
                       doctest::Contains("no interrupt event named 'no such event'"), post::InputError);
  CHECK_THROWS_WITH_AS(Problem(sim, coast(), reading({.phase = "coast", .event = "node"})),
                       doctest::Contains("a phase or an event, not both"), post::InputError);
  const Problem late(sim, coast(), reading({.event = "node", .occurrence = 5}));
  CHECK_THROWS_WITH_AS(late.evaluate(late.initial()), doctest::Contains("occurred 3 times"), post::DomainError);
}
