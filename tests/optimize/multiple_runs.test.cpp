// Multiple runs (seed, "Multiple Runs"): a study reproduces the single runs it is made of, bit
// for bit; a run that starts from the previous result carries its converged controls; the
// summary has one row per run; an error names its run.

#include <post/optimize.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/entry_targeting_case.hpp"

using namespace entry_targeting;

namespace {

post::RunInput base_input() {
  post::RunInput input{.phases = phases(), .search = formulation()};
  input.search_options.p2_tolerance = 1e-2;
  return input;
}

const auto kNewton = [](const auto& problem, const post::SearchOptions& options) {
  return post::newton_raphson(problem, options);
};

}  // namespace

TEST_CASE("a study reproduces its single runs, and a continued run starts from the previous optimum") {
  const auto flight = simulator();
  const auto further_east = [](post::RunInput& in) { in.search.targets[1].value = -60.0 * kDegree; };
  const auto flown_only = [](post::RunInput& in) { in.search.controls.clear(); };
  const auto runs = post::multiple_runs(flight, base_input(), kNewton, post::Run{"to the site", [](post::RunInput&) {}},
                                        post::Run{"further east", further_east, post::RunStart::previous_result},
                                        post::Run{"flown", flown_only});
  REQUIRE(runs.size() == 3);

  // Run 1 is the single targeting problem.
  const post::RunInput one = base_input();
  const Problem first(flight, one.phases, one.search);
  const auto single = post::newton_raphson(first, one.search_options);
  REQUIRE(runs[0].search);
  CHECK(runs[0].search->status == post::SearchStatus::converged);
  CHECK(runs[0].search->controls == single.controls);
  CHECK(runs[0].search->trajectory_runs == single.trajectory_runs);

  // Run 2 is the moved target, started from run 1's controls.
  post::RunInput two = base_input();
  further_east(two);
  for (std::size_t j = 0; j < 2; ++j)
    two.search.controls[j].initial = single.controls[static_cast<Eigen::Index>(j)];
  const Problem second(flight, two.phases, two.search);
  const auto moved = post::newton_raphson(second, two.search_options);
  REQUIRE(runs[1].search);
  CHECK(runs[1].search->status == post::SearchStatus::converged);
  CHECK(runs[1].search->controls == moved.controls);
  CHECK(runs[1].input.search.controls[0].initial == single.controls[0]);
  CHECK(runs[1].trajectory.final.variables.longitude == doctest::Approx(-60.0 * kDegree).epsilon(1e-4));

  // Run 3 only flies: no search, the trajectory of the phases as the runs left them.
  CHECK(!runs[2].search);
  const auto flown = flight.run(phases());
  CHECK(runs[2].trajectory.final.state.position.components() == flown.final.state.position.components());

  std::ostringstream summary;
  post::write_run_summary(summary, runs, {"geocentric_latitude", "longitude"});
  const std::string text = summary.str();
  CHECK(text.starts_with("run,status,iterations,trajectories,objective,p2,geocentric_latitude,longitude\n"));
  CHECK(text.find("\nto the site,converged,") != std::string::npos);
  CHECK(text.find("\nfurther east,converged,") != std::string::npos);
  CHECK(text.find("\nflown,flown,0,1,,,") != std::string::npos);
}

TEST_CASE("an error in a run names the run") {
  const auto flight = simulator();
  const auto bad = [](post::RunInput& in) { in.search.targets[0].variable = "latitude_of_landing"; };
  CHECK_THROWS_WITH_AS(post::multiple_runs(flight, base_input(), kNewton, post::Run{"typo", bad}),
                       doctest::Contains("run typo"), post::InputError);
}

TEST_CASE("a continued run keeps the phases it adds and flies them with the previous run's controls") {
  const auto flight = simulator();
  // Run 1 finds the bank angle that ends the glide at the latitude a 5 deg bank reaches.
  auto banked = phases();
  banked[0].roll = post::SteeringPolynomial<>{5.0 * kDegree, {}};
  const double latitude = flight.run(banked).final.variables.geocentric_latitude;
  post::RunInput base{.phases = phases()};
  base.search.controls = {{.name = "bank_deg",
                           .handle = post::control::SteeringCoefficient{"glide", post::SteeringChannel::roll, 0},
                           .initial = 1.0,
                           .perturbation = 1e-4,
                           .unit = kDegree}};
  base.search.targets = {{.variable = "geocentric_latitude", .value = latitude, .tolerance = 1e-6 * kDegree}};
  // Run 2 adds a phase below 100 000 ft and only flies.
  const auto lower = [](post::RunInput& in) {
    in.phases.push_back({.name = "lower", .end = {"altitude", 25000.0}});
    in.search = {};
  };
  const auto runs = post::multiple_runs(flight, base, kNewton, post::Run{"bank", [](post::RunInput&) {}},
                                        post::Run{"lower", lower, post::RunStart::previous_result});
  REQUIRE(runs[0].search);
  REQUIRE(runs[0].search->status == post::SearchStatus::converged);
  const double bank = runs[0].search->controls[0];
  CHECK(bank == doctest::Approx(5.0).epsilon(1e-6));

  REQUIRE(runs[1].input.phases.size() == 2);
  CHECK(runs[1].trajectory.phase_names == std::vector<std::string>{"glide", "lower"});
  CHECK(std::get<post::SteeringPolynomial<>>(*runs[1].input.phases[0].roll).c0 == bank * kDegree);
  auto expected = banked;
  expected[0].roll = post::SteeringPolynomial<>{bank * kDegree, {}};
  expected.push_back({.name = "lower", .end = {"altitude", 25000.0}});
  CHECK(runs[1].trajectory.final.state.position.components() == flight.run(expected).final.state.position.components());
}

TEST_CASE("a run's change may read the runs before: the TPS one run sizes is flown by the next") {
  const auto flight = simulator();
  post::RunInput base{.phases = phases()};
  // One 100 m^2 panel of 2 kg/m^2 per 10^8 J/m^2 of heat load.
  base.phases[0].heating = post::Aeroheating<>{
      .rate = post::ChapmanHeating<>{.nose_radius = 1.0},
      .panels = {{.area = 100.0, .heat_ratio = 1.0, .unit_mass = post::Table<1>({0.0, 1e9}, {0.0, 20.0})}}};
  const auto sized = [](post::RunInput& in, const std::vector<post::RunRecord>& before) {
    in.phases[0].stage->structure_mass += before.back().trajectory.final.variables.tps_mass;
  };
  const auto runs =
      post::multiple_runs(flight, base, kNewton, post::Run{"bare", [](post::RunInput&) {}}, post::Run{"sized", sized});
  const double tps = runs[0].trajectory.final.variables.tps_mass;
  CHECK(tps == doctest::Approx(100.0 * 20.0 * runs[0].trajectory.final.variables.heat_load / 1e9));
  CHECK(tps > 100.0);
  CHECK(runs[1].trajectory.phase_starts[0].state.mass == 90000.0 + tps);
  CHECK(runs[1].trajectory.final.variables.time != runs[0].trajectory.final.variables.time);
}

TEST_CASE("a study listed at run time flies the same runs; a summary record keeps what the table needs") {
  const auto flight = simulator();
  post::RunInput base{.phases = phases()};
  // A sweep of the entry mass: each run 100 kg heavier than the one before.
  const auto heavier = [](post::RunInput& in) { in.phases[0].stage->structure_mass += 100.0; };
  std::vector<post::Run<decltype(heavier)>> sweep;
  for (int k = 0; k < 3; ++k)
    sweep.push_back({"+" + std::to_string(100 * (k + 1)) + " kg", heavier});
  const auto whole = post::multiple_runs(flight, base, kNewton, sweep);
  const auto brief = post::multiple_runs(flight, base, kNewton, sweep, post::RunRecording::summary);
  const auto listed = post::multiple_runs(flight, base, kNewton, sweep[0], sweep[1], sweep[2]);
  REQUIRE(whole.size() == 3);
  REQUIRE(brief.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(whole[k].name == listed[k].name);
    CHECK(whole[k].trajectory.final.state.position.components() ==
          listed[k].trajectory.final.state.position.components());
    CHECK(brief[k].trajectory.final.state.position.components() ==
          whole[k].trajectory.final.state.position.components());
    CHECK(brief[k].trajectory.events.size() == whole[k].trajectory.events.size());
    CHECK(brief[k].trajectory.samples.empty());
    CHECK(brief[k].input.phases.empty());
    CHECK(whole[k].input.phases[0].stage->structure_mass == 90000.0 + 100.0 * static_cast<double>(k + 1));
  }
  // The third run is the single run of its input.
  auto third = phases();
  third[0].stage->structure_mass += 300.0;
  CHECK(whole[2].trajectory.final.state.position.components() == flight.run(third).final.state.position.components());
  // A summarized trajectory cannot seed a restart: refused, not read out of bounds.
  auto two_phases = third;
  two_phases.push_back({.name = "lower", .end = {"altitude", 25000.0}});
  auto restartable = flight.run(two_phases);
  restartable.samples = {};
  CHECK_THROWS_WITH_AS(flight.rerun_from(restartable, 1, two_phases), doctest::Contains("samples were dropped"),
                       post::InputError);
}
