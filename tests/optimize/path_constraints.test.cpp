// Path (functional) inequality constraints: the largest or smallest value of a variable over a
// span of phases, against an orbit's apses, inside a search whose perturbed runs see them, and
// the formulations that are refused.

#include <post/optimize.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

const post::Planet<double> kEarth = post::planets::spherical_earth();
const double kRadius = kEarth.equatorial_radius, kMu = kEarth.gravitational_parameter;

/// On the orbit of `elements` over a spherical Earth in vacuum.
post::test::PointMassVacuumSimulator on(const post::ConicElements<double>& elements) {
  post::LaunchSite<> site;
  site.elements = elements;
  return {kEarth, post::NoAtmosphere<>(), site, post::PointMassGravity<>{kMu}};
}

/// A coast of `duration` s on RK4 steps of `step` s, as phases "first" (a third of it) and "second".
std::vector<post::PhaseInput<>> coast(double duration, double step = 60.0) {
  return {{.name = "first", .stage = post::Stage<>{1000.0, 0.0, {}}, .step = step, .end = {"time", duration / 3.0}},
          {.name = "second", .end = {"time", duration}}};
}

/// A formulation of `target` whose one control is the end time of `phases`.
post::SearchFormulation reading(const post::Target& target, const std::vector<post::PhaseInput<>>& phases) {
  return {.controls = {{.name = "end",
                        .handle = post::control::EndValue{"second"},
                        .initial = phases.back().end.value,
                        .perturbation = 1.0}},
          .targets = {target}};
}

}  // namespace

TEST_CASE("a path constraint reads the apses of an orbit, refined between the samples") {
  // a = 8000 km, e = 0.1: the altitude peaks at a(1 + e) - R and dips to a(1 - e) - R; starting
  // near the periapsis, steps of 20 s sample neither apex nor nadir exactly.
  const double p = 8.0e6 * (1.0 - 0.01), a = 8.0e6, e = 0.1;
  const double period = 2.0 * std::numbers::pi * std::sqrt(a * a * a / kMu);
  const auto sim = on({p, e, 0.3, 0.0, 0.0, 0.05});
  auto phases = coast(1.2 * period, 20.0);
  const auto flown = sim.run(phases);
  double sampled_max = -1e300;
  for (const auto& s : flown.samples)
    sampled_max = std::max(sampled_max, s.variables.altitude);
  const double apoapsis = a * (1.0 + e) - kRadius, periapsis = a * (1.0 - e) - kRadius;
  const post::TrajectoryProblem highest(
      sim, phases,
      reading({.variable = "altitude", .over = post::PathSpan{}, .relation = post::Relation::at_most, .value = 0.0},
              phases));
  const double top = highest.evaluate(highest.initial()).evaluation.dependent[0];
  // The samples miss the apex by 9 m; the parabola through the three around it comes within 4 cm,
  // RK4's own error over half an orbit included.
  CHECK(apoapsis - sampled_max > 5.0);
  CHECK(std::abs(top - apoapsis) < 0.05);
  const post::TrajectoryProblem lowest(
      sim, phases,
      reading({.variable = "altitude", .over = post::PathSpan{}, .relation = post::Relation::at_least, .value = 0.0},
              phases));
  CHECK(std::abs(lowest.evaluate(lowest.initial()).evaluation.dependent[0] - periapsis) < 0.05);
  // Over the second phase alone (from a third of the way round) the apoapsis is still there; over
  // the first phase alone (from the periapsis to a third of a period) the top is its end.
  const post::TrajectoryProblem first_only(sim, phases,
                                           reading({.variable = "altitude",
                                                    .over = post::PathSpan{"first", "first"},
                                                    .relation = post::Relation::at_most,
                                                    .value = 0.0},
                                                   phases));
  const double first_top = first_only.evaluate(first_only.initial()).evaluation.dependent[0];
  CHECK(first_top < apoapsis - 1.0e5);
  CHECK(first_top == flown.phase_starts[1].variables.altitude);
}

TEST_CASE("a search keeps the apoapsis under a path constraint: the largest burn that does") {
  // From a circular orbit at 300 km, the largest prograde impulse whose orbit stays below
  // 2000 km: the Hohmann transfer's first burn to that apoapsis.
  const double r0 = kRadius + 3.0e5, ra = kRadius + 2.0e6;
  const double analytic = std::sqrt(kMu * (2.0 / r0 - 2.0 / (r0 + ra))) - std::sqrt(kMu / r0);
  const auto sim = on({r0, 0.0, 0.4, 0.0, 0.0, 0.0});
  const double period = 2.0 * std::numbers::pi * std::sqrt(std::pow(0.5 * (r0 + ra), 3) / kMu);
  auto phases = coast(period, 20.0);
  phases.front().impulse = post::ImpulsiveBurn<>{.delta_v = 300.0};
  const post::SearchFormulation search{
      .controls = {{.name = "delta_v",
                    .handle = post::control::Impulse{"first"},
                    .initial = 300.0,
                    .perturbation = 1e-3,
                    .scale = 100.0}},
      .targets = {{.variable = "altitude",
                   .over = post::PathSpan{},
                   .relation = post::Relation::at_most,
                   .value = 2.0e6,
                   .tolerance = 1.0}},
      .objective = post::Objective{.variable = "impulsive_delta_v", .sense = post::Objective::Sense::maximize}};
  const post::TrajectoryProblem problem(sim, phases, search);
  post::SearchOptions options;
  options.cost_tolerance = 1e-4;
  const auto result = post::projected_gradient(problem, options);
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.evaluation.dependent[0] - 2.0e6) < 1.0);
  CHECK(std::abs(result.controls[0] - analytic) < 1e-3);
}

TEST_CASE("a path constraint that cannot be read is refused") {
  const auto sim = on({8.0e6, 0.0, 0.3, 0.0, 0.0, 0.0});
  const auto phases = coast(600.0);
  const auto refused = [&](const post::Target& target, const std::string& expected) {
    try {
      const post::TrajectoryProblem problem(sim, phases, reading(target, phases));
      FAIL("accepted");
    } catch (const post::InputError& error) {
      CHECK(std::string(error.what()).find(expected) != std::string::npos);
    }
  };
  refused({.variable = "altitude", .over = post::PathSpan{}, .relation = post::Relation::equal}, "is an equality");
  refused({.variable = "altitude", .over = post::PathSpan{"second", "first"}, .relation = post::Relation::at_most},
          "back to the earlier phase 'first'");
  refused({.variable = "altitude",
           .at = {.phase = "second"},
           .over = post::PathSpan{},
           .relation = post::Relation::at_most},
          "not both");
  refused({.variable = "altitude", .over = post::PathSpan{"third", ""}, .relation = post::Relation::at_most},
          "no phase named 'third'");
}
