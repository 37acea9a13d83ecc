// The seed's Example 4 (examples/cruise_point_performance_case.hpp): the projected gradient
// method finds the highest point of the cruise envelope that nested bisections find; the
// zero-length phase flies no time; the rate variables are the derivatives of a flown trajectory;
// aerodynamic multipliers act as controls; the detailed trace and the JSON hold the whole search.

#include <post/optimize.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/cruise_point_performance_case.hpp"

using namespace cruise_point_performance;

TEST_CASE("the maximum cruise speed is the highest point of the cruise envelope") {
  const auto flight = simulator();
  const Problem problem(flight, phases(), formulation());
  const post::SearchResult result = post::projected_gradient(problem, options());
  REQUIRE(result.status == post::SearchStatus::converged);
  const CruisePoint envelope = envelope_maximum(problem);
  // The envelope's speed is exact to 1e-6 ft/s at each altitude and flat (quadratic) about its
  // maximum, so the search's speed must match closely and its altitude loosely.
  CHECK(result.evaluation.objective / kFoot == doctest::Approx(envelope.speed_ft_s).epsilon(0.05 / 4500.0));
  CHECK(result.evaluation.objective / kFoot <= envelope.speed_ft_s + 0.01);
  CHECK(std::abs(result.controls[0] - envelope.altitude_ft) < 500.0);
  CHECK(result.p2 < 1.0);
  CHECK(*result.ctha_deg > 89.5);
  // The cruise conditions hold at the optimum: the angle of attack trims it.
  const Trim at = trim(problem, result.controls[0], result.controls[1]);
  CHECK(at.alpha_deg == doctest::Approx(result.controls[2]).epsilon(1e-4));
  CHECK(std::abs(at.speed_rate) < 0.001 * kFoot);
}

TEST_CASE("the zero-length phase flies no time, and its rates are the derivatives of a flown cruise") {
  const auto flight = simulator();
  const auto point = flight.run(phases());
  CHECK(point.final.variables.time == 0.0);
  CHECK(point.samples.size() == 1);
  // Fly the guess for 4 s in steps of 0.05 s and difference the speed and flight-path angle.
  auto cruise = phases();
  cruise[0].end = {"time_since_event", 4.0};
  cruise[0].step = 0.05;
  const auto flown = flight.run(cruise);
  REQUIRE(flown.samples.size() == 81);
  for (const std::size_t i : {1, 40, 79}) {
    CAPTURE(i);
    const auto& before = flown.samples[i - 1].variables;
    const auto& now = flown.samples[i].variables;
    const auto& after = flown.samples[i + 1].variables;
    const double h = after.time - now.time;
    CHECK(now.relative_speed_rate ==
          doctest::Approx((after.relative_speed - before.relative_speed) / (2 * h)).epsilon(1e-5));
    CHECK(now.relative_flight_path_angle_rate ==
          doctest::Approx((after.relative_flight_path_angle - before.relative_flight_path_angle) / (2 * h))
              .epsilon(1e-4));
  }
}

TEST_CASE("drag and lift multipliers are controls: Newton-Raphson trims the guess in one step") {
  // At the deck's guess, dV/dt is affine in the drag multiplier and d gamma/dt in the lift
  // multiplier (lift is normal to the velocity), so the square system is linear.
  const auto flight = simulator();
  post::SearchFormulation search = formulation();
  search.objective.reset();
  search.controls = {
      {.name = "drag_multiplier",
       .handle = post::control::AerodynamicMultiplier{"cruise_point", 0},
       .initial = 1.0,
       .perturbation = 1e-6},
      {.name = "lift_multiplier",
       .handle = post::control::AerodynamicMultiplier{"cruise_point", 1},
       .initial = 1.0,
       .perturbation = 1e-6},
  };
  const post::TrajectoryProblem<Simulator> problem(flight, phases(), search);
  post::SearchOptions settings;
  settings.p2_tolerance = 1e-6;
  const auto result = post::newton_raphson(problem, settings);
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(result.iterations.size() <= 3);
  // The drag multiplier is the root of the line through dV/dt at multipliers 0 and 1.
  const auto speed_rate = [&](double drag) {
    return problem.evaluate(Eigen::Vector2d(drag, result.controls[1])).evaluation.dependent[0];
  };
  const double at_0 = speed_rate(0.0), at_1 = speed_rate(1.0);
  CHECK(result.controls[0] == doctest::Approx(at_0 / (at_0 - at_1)).epsilon(1e-9));

  search.controls[0].handle = post::control::AerodynamicMultiplier{"cruise_point", 2};
  CHECK_THROWS_WITH_AS(post::TrajectoryProblem<Simulator>(flight, phases(), search),
                       doctest::Contains("lift/drag tables"), post::InputError);
}

TEST_CASE("the detailed trace lists every trajectory of the search in order, and the JSON holds it all") {
  const auto flight = simulator();
  const Problem problem(flight, phases(), formulation());
  post::SearchOptions settings = options();
  settings.trace = true;
  const post::SearchResult result = post::projected_gradient(problem, settings);
  REQUIRE(!result.trace.empty());
  CHECK(result.trace.front().kind == post::TraceEntry::Kind::start);
  std::size_t runs = 0, trials = 0;
  for (std::size_t k = 0; k < result.trace.size(); ++k) {
    const post::TraceEntry& e = result.trace[k];
    runs += e.runs;
    trials += e.kind == post::TraceEntry::Kind::trial;
    if (k > 0) CHECK(e.iteration >= result.trace[k - 1].iteration);
    if (e.kind == post::TraceEntry::Kind::sensitivities) {
      CHECK(e.jacobian.rows() == 2);
      CHECK(e.jacobian.cols() == 3);
    }
  }
  CHECK(runs == result.trajectory_runs);
  CHECK(trials >= result.iterations.size() / 2);
  std::ostringstream json;
  post::write_json(json, result, problem);
  const std::string text = json.str();
  CHECK(text.starts_with("{\"status\": \"converged\""));
  CHECK(text.find("\"controls\": {\"altitude_ft\": ") != std::string::npos);
  CHECK(text.find("\"constraints\": {\"relative_speed_rate at the end\": ") != std::string::npos);
  std::size_t listed = 0;
  for (std::size_t at = text.find("\"kind\": \"trial\""); at != std::string::npos;
       at = text.find("\"kind\": \"trial\"", at + 1))
    ++listed;
  CHECK(listed == trials);
  CHECK(std::count(text.begin(), text.end(), '{') == std::count(text.begin(), text.end(), '}'));
  CHECK(std::count(text.begin(), text.end(), '[') == std::count(text.begin(), text.end(), ']'));
}
