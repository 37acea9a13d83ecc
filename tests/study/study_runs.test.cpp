// A study's inputs written through handles (against the same change made by hand), a sweep's
// grid (against its definition), the CSV and JSON of a study (read back), and the progress line.

#include <post/planet/presets.hpp>
#include <post/study.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

using post::test::PointMassVacuumSimulator;
using Phase = PointMassVacuumSimulator::Phase;

const post::Planet<>& earth() {
  static const auto planet = post::planets::spherical_earth();
  return planet;
}

PointMassVacuumSimulator shooter(double speed) {
  return {earth(), post::NoAtmosphere<>(), post::LaunchSite<>{0.1, 0.2, 10.0, 0.3, speed, 0.7, 0.3},
          post::PointMassGravity<>(earth().gravitational_parameter)};
}

/// A rocket that burns 20 s, then coasts to the ground.
std::vector<Phase> burn_and_coast(double thrust, double impulse) {
  return {{.name = "burn",
           .stage = post::Stage<>{100.0, 50.0, {post::RocketEngine<>{thrust, impulse}}},
           .step = 0.1,
           .end = {"time", 20.0}},
          {.name = "coast", .engines = decltype(Phase::engines)::value_type{}, .end = {"altitude", 0.0}}};
}

}  // namespace

TEST_CASE("a study's inputs are written through their handles, as the same change by hand") {
  const post::ParameterSweep sweep(
      {{"speed", {150.0, 250.0}, post::control::Start{&post::LaunchSite<>::relative_speed}},
       {"thrust", {2.0, 3.0}, post::control::Engine{"burn", 0}, 1000.0},
       {"isp", {250.0}, post::control::Engine{"burn", 0, post::control::Engine::Value::specific_impulse}},
       {"free", {7.0}}});
  const auto base = shooter(200.0);
  const post::StudyTrajectory trajectory(base, burn_and_coast(1000.0, 300.0), sweep);
  for (std::uint64_t k = 0; k < sweep.runs(); ++k) {
    const auto v = sweep.draw(k);
    const auto by_handles = trajectory.fly(v);
    const auto by_hand = shooter(v[0]).run(burn_and_coast(v[1] * 1000.0, v[2]));
    CHECK(by_handles.final.variables.time == by_hand.final.variables.time);
    CHECK(by_handles.final.variables.mass == by_hand.final.variables.mass);
  }
  // The burn's propellant flow is T / (g0 Isp).
  const auto two = trajectory.fly(sweep.draw(1));
  CHECK(two.phase_starts[1].variables.mass == doctest::Approx(150.0 - 20.0 * 3000.0 / (9.80665 * 250.0)));
}

TEST_CASE("a sweep runs every point of its grid, the last input fastest") {
  const post::ParameterSweep sweep({{"a", {1.0, 2.0, 3.0}}, {"b", {10.0, 20.0}}});
  CHECK(sweep.runs() == 6);
  CHECK(sweep.draw(0) == std::vector<double>{1.0, 10.0});
  CHECK(sweep.draw(1) == std::vector<double>{1.0, 20.0});
  CHECK(sweep.draw(4) == std::vector<double>{3.0, 10.0});
  CHECK(sweep.draw(5) == std::vector<double>{3.0, 20.0});
  CHECK_THROWS_WITH_AS(sweep.draw(6), doctest::Contains("the sweep has no run 6 (it has 6)"), post::InputError);
  CHECK(post::ParameterSweep({{"a", {1.0, 2.0, 3.0}}, {"b", {10.0, 21.0}}}).fingerprint() != sweep.fingerprint());
  CHECK(post::ParameterSweep({{"a", {1.0, 2.0, 3.0}}, {"b", {10.0, 20.0}}}).fingerprint() == sweep.fingerprint());
  CHECK_THROWS_WITH_AS(post::ParameterSweep({post::SweptInput{"a", {}}}),
                       doctest::Contains("the swept input 'a' has no values"), post::InputError);
  CHECK_THROWS_WITH_AS(post::ParameterSweep({{"a", {NAN}}}), doctest::Contains("not finite"), post::InputError);
  const post::DispersionStudy study(3, {{"x", post::Normal{0.0, 1.0}}});
  CHECK(post::DispersionStudy(3, {{"x", post::Normal{0.0, 1.0}}}).fingerprint() == study.fingerprint());
  CHECK(post::DispersionStudy(4, {{"x", post::Normal{0.0, 1.0}}}).fingerprint() != study.fingerprint());
  CHECK(post::DispersionStudy(3, {{"x", post::Normal{0.0, 1.5}}}).fingerprint() != study.fingerprint());
}

TEST_CASE("the air's handles write a phase's density and wind multipliers, as the same change by hand") {
  const post::test::ExponentialSimulator air(earth(), post::ExponentialAtmosphere<>(1.2, 7000.0, 250.0),
                                             post::LaunchSite<>{0.3, 1.0, 1000.0, 0.5});
  const std::vector<double> alpha{-0.5, 0.5}, mach{0.0, 10.0};
  const std::vector<post::test::ExponentialSimulator::Phase> phases{
      {.name = "burn",
       .stage = post::Stage<>{1.0e4,
                              4.0e4,
                              {post::RocketEngine<>{1.0e6, 300.0, 0.0}},
                              post::LiftDragAerodynamics<>(2.0, post::Table<2>({alpha, mach}, {0.6, 0.3, 0.5, 0.2}),
                                                           post::Table<2>({alpha, mach}, {0.0, 0.0, 0.0, 0.0}))},
       .pitch = post::SteeringPolynomial<>{-0.2, {-0.004, 0.0, 0.0}},
       .step = 0.5,
       .end = {"time", 30.0}}};
  using Air = post::control::Air;
  const post::ParameterSweep sweep(
      {{"density", {0.9, 1.1}, Air{"burn"}}, {"wind", {0.0, 2.0}, Air{"burn", Air::Value::wind}}});
  const post::StudyTrajectory trajectory(air, phases, sweep);
  std::vector<double> speeds;
  for (std::uint64_t k = 0; k < sweep.runs(); ++k) {
    const auto v = sweep.draw(k);
    auto by_hand = phases;
    by_hand[0].density_multiplier = v[0];
    by_hand[0].wind_multiplier = v[1];
    const auto flown = trajectory.fly(v).final.variables;
    CHECK(flown.relative_speed == air.run(by_hand).final.variables.relative_speed);
    speeds.push_back(flown.relative_speed);
  }
  CHECK(speeds[0] > speeds[2] + 1.0);  // thinner air, less drag
}

TEST_CASE("a handle the phases cannot take is refused with the input named") {
  const auto base = shooter(200.0);
  const post::ParameterSweep unknown_phase({{"thrust", {2.0}, post::control::Engine{"boost", 0}}});
  CHECK_THROWS_WITH_AS(post::StudyTrajectory(base, burn_and_coast(1000.0, 300.0), unknown_phase),
                       doctest::Contains("there is no phase named 'boost' (used by the study input 'thrust')"),
                       post::InputError);
  const post::ParameterSweep no_engine({{"thrust", {2.0}, post::control::Engine{"burn", 1}}});
  CHECK_THROWS_WITH_AS(post::StudyTrajectory(base, burn_and_coast(1000.0, 300.0), no_engine),
                       doctest::Contains("the study input 'thrust' sets engine 1 of the 1 engines phase 'burn' gives"),
                       post::InputError);
  const post::ParameterSweep speeds({{"speed", {150.0}, post::control::Start{&post::LaunchSite<>::relative_speed}}});
  const post::StudyTrajectory trajectory(base, burn_and_coast(1000.0, 300.0), speeds);
  CHECK_THROWS_WITH_AS(trajectory.fly({150.0, 2.0}), doctest::Contains("a run of the study has 2 values for 1 inputs"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(post::DispersionStudy(1, {{"v", post::Normal{}, std::nullopt, 0.0}}),
                       doctest::Contains("the dispersed input 'v' has the unit 0"), post::InputError);
}

TEST_CASE("a study's CSV and summary read back, and its progress line counts the runs") {
  const post::ParameterSweep sweep({{"x", {1.0, 2.0, 3.0, 4.0}}});
  post::ThreadPool pool(2);
  std::ostringstream line;
  post::ProgressLine progress(line, "sweep", 4, std::chrono::seconds(0));
  const auto squares = post::run_study(
      sweep, 0, 4, pool, [](std::uint64_t, const std::vector<double>& v) { return v[0] * v[0]; }, &progress);
  progress.finish();
  CHECK(progress.done() == 4);
  CHECK(line.str().find("sweep: 4/4 runs") != std::string::npos);
  const std::vector<post::StudyColumn> columns{{"square", squares}};
  std::ostringstream csv;
  post::write_study_csv(csv, sweep, 0, columns);
  CHECK(csv.str() == "run,x,square\n0,1,1\n1,2,4\n2,3,9\n3,4,16\n");
  std::ostringstream json;
  post::write_study_summary(json, columns, 0,
                            {{"square below 10", post::fraction_meeting(squares, [](double s) { return s < 10.0; })}});
  CHECK(json.str().find("{\"runs\": 4, \"failed\": 0, \"outputs\": {\"square\": {\"mean\": 7.5,") == 0);
  CHECK(json.str().find("\"maximum\": 16, \"p1\": 1.09,") != std::string::npos);
  CHECK(json.str().find("\"constraints\": {\"square below 10\": 0.75}}") != std::string::npos);
  CHECK_THROWS_WITH_AS(post::write_study_csv(csv, sweep, 0, {{"a", {1.0}}, {"b", {1.0, 2.0}}}),
                       doctest::Contains("the study's output 'b' has 2 values where the first has 1"),
                       post::InputError);
}
