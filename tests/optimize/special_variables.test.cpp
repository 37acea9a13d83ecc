// Special variables (POST's): targets, path constraints and the objective read functions of the
// sample at their event point as they read dictionary variables. A burn targeted to circular
// speed at its end meets v = sqrt(mu / r) there; restarted perturbed runs read them to the bit; a
// path constraint over one takes its extremum; bad definitions are refused.

#include <post/optimize.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

using Simulator = post::test::PointMassVacuumSimulator;
using Problem = post::TrajectoryProblem<Simulator>;
using Sample = Problem::Sample;

const post::Planet<double> kEarth = post::planets::spherical_earth();

/// A suborbital start at 200 km, horizontal, 7 km/s relative to the planet at heading 1 rad.
Simulator simulator() {
  return {kEarth, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 2.0e5, 0.5, 7000.0, 0.0, 1.0},
          post::PointMassGravity<>(kEarth.gravitational_parameter)};
}

/// A burn along the horizontal velocity (heading 1 rad), then a coast of 600 s.
std::vector<post::PhaseInput<>> phases() {
  return {
      {.name = "burn",
       .stage = post::Stage<>{1.0e4, 3.0e4, {post::RocketEngine<>{2.0e5, 320.0, 0.0}}, std::nullopt},
       .attitude = post::AttitudeAngles::relative_euler,
       .pitch = post::SteeringPolynomial<>{0.0, {}},
       .yaw = post::SteeringPolynomial<>{1.0, {}},
       .step = 0.5,
       .end = {"time", 60.0}},
      {.name = "coast", .engines = std::vector<post::AllModels::engine<double>>{}, .end = {"time_since_event", 600.0}}};
}

/// v - sqrt(mu / r): zero on a circular speed.
double circular_speed_error(const Sample& s) {
  return s.state.velocity.norm() - std::sqrt(kEarth.gravitational_parameter / s.state.position.norm());
}

post::SearchFormulation to_circular() {
  return {.controls =
              {{.name = "burn end", .handle = post::control::EndValue{"burn"}, .initial = 60.0, .perturbation = 0.01}},
          .targets = {{.variable = "circular_speed_error", .at = {.phase = "coast"}, .value = 0.0, .tolerance = 1e-3}}};
}

}  // namespace

TEST_CASE("a burn targeted to a special variable, the circular speed, ends on it") {
  const auto sim = simulator();
  const Problem problem(sim, phases(), to_circular(), {}, {{"circular_speed_error", circular_speed_error}});
  const auto start = problem.evaluate(problem.initial());
  // A 60 s burn from 7 km/s (relative) at 200 km leaves the speed about 79 m/s short of circular.
  CHECK(start.evaluation.dependent[0] < -50.0);
  const auto result = post::newton_raphson(problem);
  REQUIRE(result.status == post::SearchStatus::converged);
  const auto flown = problem.evaluate(result.controls);
  const auto& at_coast = flown.result.phase_starts[1];
  const double r = at_coast.state.position.norm(), v = at_coast.state.velocity.norm();
  CHECK(std::abs(v - std::sqrt(kEarth.gravitational_parameter / r)) < 1e-3);
  CHECK(flown.evaluation.dependent[0] == circular_speed_error(at_coast));
  // Perturbed runs restart at the burn's end and read the special variable there to the bit.
  Eigen::VectorXd moved = result.controls;
  moved[0] += 0.25;
  CHECK(problem.evaluate_perturbed(flown, moved, 0).dependent == problem.evaluate(moved).evaluation.dependent);
}

TEST_CASE("the objective and a path constraint read special variables") {
  const auto sim = simulator();
  // The specific orbital energy, and the speed over circular along the coast.
  const auto energy = [](const Sample& s) {
    return s.state.velocity.squared_norm() / 2.0 - kEarth.gravitational_parameter / s.state.position.norm();
  };
  auto formulation = to_circular();
  formulation.targets = {{.variable = "circular_speed_error",
                          .over = post::PathSpan{"coast", "coast"},
                          .relation = post::Relation::at_most,
                          .value = 0.0}};
  formulation.objective = post::Objective{.variable = "energy"};
  const Problem problem(sim, phases(), formulation, {},
                        {{"circular_speed_error", circular_speed_error}, {"energy", energy}});
  const auto nominal = problem.evaluate(problem.initial());
  CHECK(nominal.evaluation.objective == energy(nominal.result.final));
  // The coast's samples bound the path extremum from below; its parabola refines it by little.
  double largest = circular_speed_error(nominal.result.phase_starts[1]);
  for (std::size_t i = nominal.result.phase_sample[1]; i < nominal.result.samples.size(); ++i)
    largest = std::max(largest, circular_speed_error(nominal.result.samples[i]));
  CHECK(nominal.evaluation.dependent[0] >= largest);
  CHECK(nominal.evaluation.dependent[0] <= largest + 1e-3);
}

TEST_CASE("special variables are refused without a name or function, or with a dictionary variable's name") {
  const auto sim = simulator();
  const auto problem = [&](std::vector<Problem::Special> specials) {
    try {
      Problem(sim, phases(), to_circular(), {}, std::move(specials));
    } catch (const post::InputError& error) {
      return std::string(error.problem());
    }
    return std::string("(made)");
  };
  CHECK(problem({{"circular_speed_error", nullptr}}) == "special variable 1 has no function");
  CHECK(problem({{"", circular_speed_error}}) == "special variable 1 has no name");
  CHECK(problem({{"altitude", circular_speed_error}}) ==
        "the special variable 'altitude' has the name of a dictionary variable");
  CHECK(problem({{"circular_speed_error", circular_speed_error}, {"circular_speed_error", circular_speed_error}}) ==
        "two special variables are named 'circular_speed_error'");
  CHECK(problem({}) == "unknown variable 'circular_speed_error'");
  CHECK(problem({{"speed_error", circular_speed_error}}) == "unknown variable 'circular_speed_error'");
  // A special variable that is not finite where it is read names itself.
  const Problem nan(sim, phases(), to_circular(), {}, {{"circular_speed_error", [](const Sample&) { return NAN; }}});
  CHECK_THROWS_WITH_AS(nan.evaluate(nan.initial()), doctest::Contains("the special variable 'circular_speed_error' is"),
                       post::DomainError);
}
