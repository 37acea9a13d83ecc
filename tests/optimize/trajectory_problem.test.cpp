// Trajectories as optimization problems: restarted perturbed runs equal full reruns to the bit,
// results do not depend on the thread count, symmetric differences are second-order accurate,
// the seed's Example 1 converges to POST's optimum from a far guess, the payload as a control
// meets the rocket equation, a reorientation's target is a control, and bad formulations are
// diagnosed.

#include <post/optimize.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/ascent_optimization_case.hpp"

namespace {

using namespace ascent_optimization;

/// The same problem with every perturbed run flown from the start.
template <class AnyProblem>
struct FullReruns {
  const AnyProblem& problem;
  using Nominal = typename AnyProblem::Nominal;
  std::size_t control_count() const { return problem.control_count(); }
  std::string control_name(std::size_t j) const { return problem.control_name(j); }
  Eigen::VectorXd initial() const { return problem.initial(); }
  Eigen::VectorXd perturbations() const { return problem.perturbations(); }
  Eigen::VectorXd scales() const { return problem.scales(); }
  double objective_weight() const { return problem.objective_weight(); }
  const std::vector<post::ConstraintSpec>& constraints() const { return problem.constraints(); }
  Nominal evaluate(const Eigen::VectorXd& u) const { return problem.evaluate(u); }
  post::Evaluation evaluate_perturbed(const Nominal&, const Eigen::VectorXd& u, std::size_t) const {
    return problem.evaluate(u).evaluation;
  }
};

/// Checks that `problem`'s restarted perturbed runs give the full reruns' gradient and Jacobian
/// at its initial controls to the bit; returns the restarted sensitivities.
template <class AnyProblem>
post::Sensitivities restarts_match_full_reruns(const AnyProblem& problem, const typename AnyProblem::Nominal& nominal) {
  const Eigen::VectorXd u = problem.initial();
  const auto restarted = post::sensitivities(problem, nominal, u, problem.perturbations(), 1);
  const auto full = post::sensitivities(FullReruns{problem}, nominal, u, problem.perturbations(), 1);
  CHECK(restarted.gradient == full.gradient);
  CHECK(restarted.jacobian == full.jacobian);
  return restarted;
}

}  // namespace

TEST_CASE("restarted perturbed runs give the full-rerun gradient to the last bit, on any number of threads") {
  const auto simulator = sample_ascent::simulator();
  const Problem problem(simulator, phases(), formulation());
  const Eigen::VectorXd u = problem.initial();
  const auto nominal = problem.evaluate(u);
  const auto restarted = restarts_match_full_reruns(problem, nominal);
  const auto two_threads = post::sensitivities(problem, nominal, u, problem.perturbations(), 2);
  CHECK(two_threads.gradient == restarted.gradient);
  CHECK(two_threads.jacobian == restarted.jacobian);
  // Each pitch rate enters at its phase; the launch mass at the first.
  CHECK(problem.entry_phase(0) == 1);
  CHECK(problem.entry_phase(7) == 9);
  CHECK(problem.entry_phase(8) == 0);
}

TEST_CASE("a steering-table value in time restarts its perturbed runs where it starts to act, to the bit") {
  const auto earth = post::planets::spherical_earth();
  const post::test::PointMassVacuumSimulator simulator(earth, post::NoAtmosphere<>(),
                                                       post::LaunchSite<>{0.3, 1.0, 2.0e5, 0.5, 7000.0, 0.0, 1.0},
                                                       post::PointMassGravity<>(earth.gravitational_parameter));
  // Nine pitch values 20 s apart, interpolated linearly in time across four burns of 40 s.
  std::vector<double> times, pitch;
  for (int i = 0; i <= 8; ++i) {
    times.push_back(20.0 * i);
    pitch.push_back(-0.1 - 0.01 * i);
  }
  std::vector<post::PhaseInput<>> phases{
      {.name = "first",
       .stage = post::Stage<>{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt},
       .pitch = post::SteeringTable<>{post::Table<1>(times, pitch), "time"},
       .step = 1.0,
       .end = {"time", 40.0}},
      {.name = "second", .end = {"time", 80.0}},
      {.name = "third", .end = {"time", 120.0}},
      {.name = "fourth", .end = {"time", 160.0}}};
  post::SearchFormulation formulation;
  for (std::size_t i = 0; i < pitch.size(); ++i) {
    formulation.controls.push_back({"pitch " + std::to_string(i),
                                    post::control::SteeringTableValue{"first", post::SteeringChannel::pitch, i},
                                    pitch[i], 1e-4});
  }
  formulation.targets = {{.variable = "altitude", .value = 3.0e5, .tolerance = 100.0}};
  formulation.objective = post::Objective{.variable = "inertial_speed", .sense = post::Objective::Sense::maximize};
  const post::TrajectoryProblem problem(simulator, phases, formulation);
  const auto nominal = problem.evaluate(problem.initial());
  restarts_match_full_reruns(problem, nominal);
  // Value i acts from the breakpoint before it, 20 (i - 1) s; a phase is done with it when its
  // last step (RK4 steps of 1 s landing on the phase's end) ends before then. The first two
  // values also shape the table's start.
  const std::size_t expected[] = {0, 0, 0, 0, 1, 1, 2, 2, 3};
  for (std::size_t j = 0; j < pitch.size(); ++j) {
    CAPTURE(j);
    CHECK(problem.entry_phase(j) == 0);
    CHECK(problem.restart_phase(nominal.result, j) == expected[j]);
  }
  CHECK(nominal.result.phase_reach == std::vector<double>{40.0, 80.0, 120.0, 160.0});
}

TEST_CASE("symmetric differences are second-order accurate, forward differences first-order") {
  // d/du sin(u) at u = 1 against cos(1): the error falls as du^2 and du respectively.
  const auto sine = [](const Eigen::VectorXd& u) { return post::Evaluation{std::sin(u[0]), Eigen::VectorXd(0)}; };
  const post::FunctionModel model(sine, Eigen::VectorXd::Ones(1), {});
  const auto error = [&](auto policy, double du) {
    const auto nominal = model.evaluate(model.initial());
    const auto s =
        post::sensitivities<decltype(policy)>(model, nominal, model.initial(), Eigen::VectorXd::Constant(1, du));
    return std::abs(s.gradient[0] - std::cos(1.0));
  };
  const double symmetric_ratio = error(post::SymmetricDifference{}, 1e-2) / error(post::SymmetricDifference{}, 1e-3);
  const double forward_ratio = error(post::ForwardDifference{}, 1e-2) / error(post::ForwardDifference{}, 1e-3);
  CHECK(symmetric_ratio == doctest::Approx(100.0).epsilon(0.01));
  CHECK(forward_ratio == doctest::Approx(10.0).epsilon(0.01));
}

TEST_CASE("Example 1 converges from a far guess to POST's optimum, identically on 1 and 2 threads") {
  const auto simulator = sample_ascent::simulator();
  const Problem problem(simulator, phases(), formulation());
  const auto start = problem.evaluate(problem.initial());
  CHECK(post::weighted_error_p2(problem.constraints(), start.evaluation.dependent) >= 1e7);
  const auto result = post::projected_gradient(problem, options(1));
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(result.p2 <= 1.0);
  REQUIRE(result.ctha_deg);
  CHECK(*result.ctha_deg > 89.8);
  // POST's optimum is 310 300 lb (seed Table 13). Flown with POST's own optimal controls, our
  // model reaches burnout 410 ft high (its atmosphere and integration differ slightly), so its
  // optimum lies a little above: measured 310 510 lb, +0.07 %.
  const double burnout_lb = result.evaluation.objective / kPoundForce;
  CHECK(burnout_lb == doctest::Approx(310300.0).epsilon(1.5e-3));
  // Optimization steps judged after their correction, and no constraint step after one that
  // stays feasible: 21 iterations and 263 trajectories (32 and 340 with a constraint step after
  // every optimization step, as the seed's Figure 20 draws it).
  CHECK(result.iterations.size() <= 22);
  CHECK(result.trajectory_runs < 300);
  const auto parallel = post::projected_gradient(problem, options(2));
  CHECK(parallel.controls == result.controls);
  CHECK(parallel.iterations.size() == result.iterations.size());
}

TEST_CASE("staging by jettison carries a change of the launch mass one to one to burnout") {
  const auto simulator = sample_ascent::simulator();
  auto heavier = phases();
  heavier.front().stage->structure_mass += 1000.0;
  const auto nominal = simulator.run(phases());
  const auto changed = simulator.run(heavier);
  CHECK(changed.final.state.mass - nominal.final.state.mass == doctest::Approx(1000.0).epsilon(1e-9));
  // Replacing the stage instead forgets it.
  auto replaced = heavier;
  replaced[8].staging = post::Staging::replace;
  replaced[8].jettison_mass.reset();
  CHECK(simulator.run(replaced).final.state.mass == doctest::Approx(nominal.final.state.mass).epsilon(1e-12));
  // And staging by jettison matches the sample's replacement at the nominal launch mass.
  const auto sample = simulator.run(sample_ascent::phases());
  CHECK(nominal.final.state.mass == doctest::Approx(sample.final.state.mass).epsilon(1e-12));
  CHECK(nominal.final.variables.altitude == doctest::Approx(sample.final.variables.altitude).epsilon(1e-12));
}

TEST_CASE("bad formulations are diagnosed with the best point found, never a crash") {
  const auto simulator = sample_ascent::simulator();
  SUBCASE("an unknown phase, variable or steering law") {
    auto search = formulation();
    search.targets.push_back({.variable = "altitude", .at = {"no such phase"}, .value = 0.0});
    CHECK_THROWS_WITH_AS(Problem(simulator, phases(), search), doctest::Contains("no phase named"), post::InputError);
    search = formulation();
    search.targets.push_back({.variable = "altitud", .value = 0.0});
    CHECK_THROWS_AS(Problem(simulator, phases(), search), post::InputError);
    search = formulation();
    search.controls[0].handle = post::control::SteeringCoefficient{"8", post::SteeringChannel::pitch, 1};
    CHECK_THROWS_WITH_AS(Problem(simulator, phases(), search), doctest::Contains("phase '8' gives no such steering"),
                         post::InputError);
  }
  SUBCASE("contradictory targets end with no progress, not a crash") {
    auto search = formulation();
    search.targets.push_back({.variable = "altitude", .value = 350000.0 * kFoot, .tolerance = 100.0 * kFoot});
    const Problem problem(simulator, phases(), search);
    const auto result = post::projected_gradient(problem, options());
    CHECK(result.status == post::SearchStatus::no_progress);
    CHECK(result.p2 > 1.0);
    CHECK(result.message.find("infeasible") != std::string::npos);
  }
  SUBCASE("the iteration limit is a status") {
    auto limited = options();
    limited.max_iterations = 2;
    const Problem problem(simulator, phases(), formulation());
    const auto result = post::projected_gradient(problem, limited);
    CHECK(result.status == post::SearchStatus::iteration_limit);
    CHECK(result.iterations.size() == 3);
  }
}

TEST_CASE("the payload (WPLD) as a control: the largest that reaches a speed is the rocket equation's") {
  // In free space, burning 40 t of propellant on 10 t of structure at 300 s: V = c ln((s + p + P)/(s + P)).
  const double c = 9.80665 * 300.0, s = 1.0e4, p = 4.0e4, speed = 3000.0;
  const double payload = (s + p - s * std::exp(speed / c)) / (std::exp(speed / c) - 1.0);
  const post::Planet<> free_space{"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
  const post::test::VacuumSimulator sim(free_space, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const std::vector<post::PhaseInput<>> phases{{.name = "burn",
                                                .stage = post::Stage<>{s, p, {post::RocketEngine<>{1.0e6, 300.0}}},
                                                .payload_mass = 5000.0,
                                                .end = {"time_since_event", 200.0}}};
  const post::SearchFormulation search{.controls = {{.name = "payload",
                                                     .handle = post::control::Payload{"burn"},
                                                     .initial = 5000.0,
                                                     .perturbation = 1.0}},
                                       .targets = {{.variable = "inertial_speed", .value = speed, .tolerance = 1e-6}}};
  const post::TrajectoryProblem problem(sim, phases, search);
  const auto result = post::newton_raphson(problem);
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.controls[0] - payload) < 1e-4);
  auto flown = phases;
  flown.front().payload_mass = result.controls[0];
  CHECK(sim.run(flown).final.variables.payload_weight == doctest::Approx(9.80665 * payload).epsilon(1e-9));
}

TEST_CASE("a control bound short of the solution holds the payload there: never flown beyond it") {
  const post::Planet<> free_space{"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
  const post::test::VacuumSimulator sim(free_space, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const std::vector<post::PhaseInput<>> phases{
      {.name = "burn",
       .stage = post::Stage<>{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0}}},
       .payload_mass = 5000.0,
       .end = {"time_since_event", 200.0}}};
  // The payload that slows the burn to 3 km/s is 12 573 kg (the rocket equation); the bound allows 5 500.
  const post::SearchFormulation search{.controls = {{.name = "payload",
                                                     .handle = post::control::Payload{"burn"},
                                                     .initial = 5000.0,
                                                     .perturbation = 1.0,
                                                     .upper = 5500.0}},
                                       .targets = {{.variable = "inertial_speed", .value = 3000.0, .tolerance = 1e-3}}};
  const post::TrajectoryProblem problem(sim, phases, search);
  post::SearchOptions options;
  options.trace = true;
  const auto result = post::newton_raphson(problem, options);
  CHECK(result.status == post::SearchStatus::no_progress);
  CHECK(result.controls[0] == 5500.0);
  CHECK(result.iterations.back().at_bound == std::vector<std::size_t>{0});
  for (const post::TraceEntry& entry : result.trace)
    CHECK(entry.controls[0] <= 5500.0);
}

TEST_CASE("a reorientation's target as a control: the attitude it holds once arrived") {
  const post::Planet<> free_space{"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
  const post::test::VacuumSimulator sim(free_space, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const std::vector<post::PhaseInput<>> phases{
      {.name = "turn",
       .stage = post::Stage<>{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0}}},
       .pitch = post::SteeringAtRate<>{0.1, 0.02},
       .end = {"time_since_event", 50.0}}};
  const post::SearchFormulation search{
      .controls = {{.name = "pitch_target",
                    .handle = post::control::SteeringTarget{"turn", post::SteeringChannel::pitch},
                    .initial = 0.1,
                    .perturbation = 1e-4}},
      .targets = {{.variable = "pitch", .value = 0.3, .tolerance = 1e-9}}};
  const auto result = post::newton_raphson(post::TrajectoryProblem(sim, phases, search));
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(result.controls[0] == doctest::Approx(0.3).epsilon(1e-9));
}
