// The reverse of a deck's run (io/deck_writer.hpp): the C++ sample ascent written as a deck reads
// back to the same case, flight and optimum; Figure 29's deck run, written and read again gives
// the same run and, written once more, the same cards; what a deck cannot express is refused.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "../../examples/ascent_optimization_case.hpp"
#include "post/io/deck_run.hpp"
#include "post/io/deck_writer.hpp"
#include "support/example_decks.hpp"

namespace {

post::DeckRun run_of(const std::string& text, const std::string& source) {
  const post::NamelistDeck deck = post::read_namelist_deck(text, source);
  const post::DeckHistory history(deck, post::deck_problems(deck));
  post::check_deck_names(deck);
  post::check_deck_tables(deck);
  return post::deck_run(history, 0);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

example::AscentSimulator simulator_of(const post::DeckTrajectory& trajectory) {
  return {trajectory.planet, post::PostStandard1962<>(), trajectory.site,
          post::PointMassGravity<>(trajectory.planet.gravitational_parameter)};
}

/// The C++ sample ascent of Example 1 as a deck's trajectory.
post::DeckTrajectory cpp_case() {
  post::DeckTrajectory trajectory;
  trajectory.title = "EXAMPLE 1 FROM C++";
  trajectory.planet = post::planets::spherical_earth();
  trajectory.gravity = post::DeckGravity::point_mass;
  trajectory.site = sample_ascent::launch_site();
  trajectory.phases = ascent_optimization::phases();
  trajectory.print = {.variables = {"time", "altitude", "inertial_speed", "weight"}, .interval = 50.0};
  return trajectory;
}

void same_burnout(const post::SimulationResult<>& a, const post::SimulationResult<>& b, double tolerance) {
  const auto &x = a.samples.back().variables, &y = b.samples.back().variables;
  CHECK(relative(x.time, y.time) < tolerance);
  CHECK(relative(x.altitude, y.altitude) < tolerance);
  CHECK(relative(x.inertial_speed, y.inertial_speed) < tolerance);
  CHECK(relative(x.weight, y.weight) < tolerance);
}

}  // namespace

TEST_CASE("the C++ sample ascent written as a deck reads back to the same flight and optimum") {
  const post::DeckTrajectory original = cpp_case();
  const std::string text =
      post::write_deck(original, ascent_optimization::formulation(), ascent_optimization::options());
  const post::DeckRun run = run_of(text, "written.inp");
  CHECK(run.trajectory.title == original.title);
  REQUIRE(run.trajectory.phases.size() == original.phases.size());
  // Masses go through pounds and back (x / c * c): the flights agree to rounding.
  const auto simulator = sample_ascent::simulator();
  same_burnout(simulator_of(run.trajectory).run(run.trajectory.phases), simulator.run(original.phases), 1e-14);

  const ascent_optimization::Problem written(simulator, run.trajectory.phases, run.search.formulation);
  const ascent_optimization::Problem cpp(simulator, original.phases, ascent_optimization::formulation());
  const post::SearchResult a = ascent_optimization::solve(written, run.search.options);
  const post::SearchResult b = ascent_optimization::solve(cpp, ascent_optimization::options());
  CHECK(a.iterations.size() == b.iterations.size());
  CHECK(a.trajectory_runs == b.trajectory_runs);
  // The search stops within its 1 lb tolerance, so flights 1e-14 apart end 2e-10 apart.
  CHECK(relative(a.evaluation.objective, b.evaluation.objective) < 1e-9);
}

TEST_CASE("Figure 29's deck, run, written and read again, is the same run; written again, the same cards") {
  const post::DeckRun first = run_of(test_support::example_deck("sample_ascent.inp"), "sample_ascent.inp");
  const std::string text = post::write_deck(first.trajectory, first.search.formulation, first.search.options);
  const post::DeckRun second = run_of(text, "written.inp");
  same_burnout(simulator_of(second.trajectory).run(second.trajectory.phases),
               simulator_of(first.trajectory).run(first.trajectory.phases), 1e-14);
  REQUIRE(second.search.formulation.controls.size() == first.search.formulation.controls.size());
  for (std::size_t j = 0; j < first.search.formulation.controls.size(); ++j) {
    CHECK(second.search.formulation.controls[j].name == first.search.formulation.controls[j].name);
    CHECK(second.search.formulation.controls[j].initial == first.search.formulation.controls[j].initial);
  }
  CHECK(post::write_deck(second.trajectory, second.search.formulation, second.search.options) == text);
}

TEST_CASE("start and jettison controls are written as AZL and WJETT and read back to the same handles") {
  post::SearchFormulation formulation = ascent_optimization::formulation();
  formulation.controls.push_back({.name = "launch_azimuth_deg",
                                  .handle = post::control::Start{&post::LaunchSite<>::azimuth},
                                  .initial = 90.0,
                                  .perturbation = 1e-3,
                                  .unit = ascent_optimization::kDegree,
                                  .scale = 1.0});
  formulation.controls.push_back({.name = "booster_jettison_lb",
                                  .handle = post::control::JettisonMass{"9"},
                                  .initial = 665000.0,
                                  .perturbation = 1.0,
                                  .unit = example::english::kPoundMass,
                                  .scale = 1000.0});
  const post::DeckRun run =
      run_of(post::write_deck(cpp_case(), formulation, ascent_optimization::options()), "written.inp");
  REQUIRE(run.search.formulation.controls.size() == 11);
  const post::Control &azimuth = run.search.formulation.controls[9], &jettison = run.search.formulation.controls[10];
  CHECK(azimuth.name == "AZL at 1");
  REQUIRE(std::holds_alternative<post::control::Start>(azimuth.handle));
  CHECK(std::get<post::control::Start>(azimuth.handle).field == &post::LaunchSite<>::azimuth);
  CHECK(azimuth.initial == 90.0);
  CHECK(azimuth.unit == doctest::Approx(ascent_optimization::kDegree).epsilon(1e-15));
  CHECK(jettison.name == "WJETT at 9");
  REQUIRE(std::holds_alternative<post::control::JettisonMass>(jettison.handle));
  CHECK(std::get<post::control::JettisonMass>(jettison.handle).phase == "9");
  CHECK(jettison.initial == 665000.0);
  CHECK(*jettison.scale == doctest::Approx(1000.0).epsilon(1e-15));
}

TEST_CASE("what a deck cannot express is refused, named") {
  post::DeckTrajectory trajectory = cpp_case();
  const auto refusal = [&] {
    try {
      (void)post::write_deck(trajectory);
    } catch (const post::InputError& error) {
      return std::string(error.problem());
    }
    return std::string("(written)");
  };
  SUBCASE("an interrupting event") {
    trajectory.phases[2].interrupts.push_back({.name = "q", .variable = "dynamic_pressure", .values = {1e4}});
    CHECK(refusal() == "phase 3's interrupting events, which a deck cannot express yet");
  }
  SUBCASE("a density multiplier") {
    trajectory.phases[1].density_multiplier = 1.05;
    CHECK(refusal() == "phase 2's density multiplier, which a deck cannot express yet");
  }
  SUBCASE("a steering law other than a polynomial") {
    trajectory.phases[3].pitch = post::SteeringToEvent<double>{};
    CHECK(refusal().find("phase 4's PITPC law") == 0);
  }
  SUBCASE("a start by date") {
    trajectory.site.julian_date = 2451545.0;
    CHECK(refusal().find("the start's date") == 0);
  }
  SUBCASE("a variable without a POST name") {
    trajectory.print.variables.push_back("mass");
    CHECK(refusal().find("has no POST name") != std::string::npos);
  }
}
