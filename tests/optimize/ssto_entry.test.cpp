// The seed's Example 2 (examples/ssto_entry_case.hpp): run 1's pull-out bank angle agrees with
// the one POST converged to (the deck's DBANK); run 2 rides the heat-rate boundary, stays under
// the acceleration limit and reaches the crossrange, and its departure time is the largest that
// reaches it, as a bisection on the departure time finds independently.

#include <post/optimize.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/ssto_entry_case.hpp"

using namespace ssto_entry;

namespace {

double peak(const post::SimulationResult<>& flight, post::FlightVariable<double> field) {
  double most = -INFINITY;
  for (const post::TrajectorySample<>& s : flight.samples)
    most = std::max(most, s.variables.*field);
  return most;
}

/// Run 2's phases after run 1 with the departure banks and time given.
std::vector<post::PhaseInput<>> departure(double pull_out_bank_deg, const double (&bank_deg)[3], double time_s) {
  auto phases = pull_out_phases();
  std::get<post::SteeringToEvent<>>(*phases[1].roll).target = pull_out_bank_deg * kDegree;
  auto more = closed_loop_phases();
  more[1].end.value = time_s;
  for (std::size_t k = 0; k < 3; ++k)
    std::get<post::SteeringToEvent<>>(*more[2 + k].roll).target = bank_deg[k] * kDegree;
  phases.insert(phases.end(), more.begin(), more.end());
  return phases;
}

}  // namespace

TEST_CASE("the pull-out bank angle is the one POST converged to") {
  const Simulator flight = simulator();
  // POST's own converged value, flown here: the heat rate peaks within 0.05 % of the limit.
  const auto deck = flight.run(pull_out_phases());
  CHECK(deck.final.variables.heat_rate / kBtuPerFt2S == doctest::Approx(kMaxHeatRateBtu).epsilon(5e-4));
  // The run ends at the peak: Qdot = 0 there, and no sample before it is hotter.
  CHECK(std::abs(deck.final.variables.heat_rate_rate / kBtuPerFt2S2) < 1e-6);
  CHECK(peak(deck, &post::FlightVariables<>::heat_rate) <= deck.final.variables.heat_rate * (1.0 + 1e-9));

  const post::TrajectoryProblem<Simulator> problem(flight, pull_out_phases(), pull_out_search());
  const post::SearchResult result = post::newton_raphson(problem, options());
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.controls[0] - kPullOutBankDeg) < 0.02);
  CHECK(std::abs(result.evaluation.dependent[0] / kBtuPerFt2S - kMaxHeatRateBtu) <= 0.01);
}

TEST_CASE("run 2 holds the boundaries and departs at the latest time that reaches the crossrange") {
  const Simulator flight = simulator();
  const std::vector<post::RunRecord> runs = study(flight);
  REQUIRE(runs.size() == 2);
  for (const post::RunRecord& run : runs) {
    REQUIRE(run.search);
    REQUIRE(run.search->status == post::SearchStatus::converged);
  }
  const post::SimulationResult<>& path = runs[1].trajectory;
  CHECK(std::abs(path.final.variables.crossrange / kNauticalMile - kCrossrangeNmi) <= 5.0);
  CHECK(path.final.variables.altitude / kFoot == doctest::Approx(50000.0));

  // On the heat-rate boundary the feedback holds the heat rate within 1.5 % below its limit, and
  // nowhere does it exceed the limit by more than 0.02 %; the load stays within 2 % of its limit.
  const auto on = [&](const std::string& name) {
    const auto k = static_cast<std::size_t>(std::find(path.phase_names.begin(), path.phase_names.end(), name) -
                                            path.phase_names.begin());
    REQUIRE(k + 1 < path.phase_names.size());
    return std::pair{path.phase_sample[k], path.phase_sample[k + 1]};
  };
  const auto [first, last] = on("heat_rate_limit");
  REQUIRE(last > first + 50);
  for (std::size_t i = first; i < last; ++i)
    CHECK(path.samples[i].variables.heat_rate / kBtuPerFt2S >= 0.985 * kMaxHeatRateBtu);
  CHECK(peak(path, &post::FlightVariables<>::heat_rate) / kBtuPerFt2S <= kMaxHeatRateBtu * 1.0002);
  CHECK(peak(path, &post::FlightVariables<>::sensed_acceleration) / kG0 <= kMaxSensedAccelG * 1.02);

  // The departure banks end at their bound 0 (un-banking sooner would have to shorten the time
  // on the g-boundary), and the crossrange then fixes the departure time: a bisection on it,
  // flying the phases directly, finds the same time.
  const double pull_out = runs[0].search->controls[0];
  const double t_d = runs[1].search->controls[3];
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(std::abs(runs[1].search->controls[static_cast<Eigen::Index>(k)]) < 0.01);
  const double level[3] = {0.0, 0.0, 0.0};
  const auto crossrange_nmi = [&](double time_s) {
    return flight.run(departure(pull_out, level, time_s)).final.variables.crossrange / kNauticalMile;
  };
  double low = 100.0, high = 400.0;
  REQUIRE(crossrange_nmi(low) > kCrossrangeNmi);
  REQUIRE(crossrange_nmi(high) < kCrossrangeNmi);
  while (high - low > 1e-3) {
    const double mid = 0.5 * (low + high);
    (crossrange_nmi(mid) > kCrossrangeNmi ? low : high) = mid;
  }
  CHECK(std::abs(t_d - 0.5 * (low + high)) < 0.5);
  // Banking a departure leg instead turns the vehicle further: past the crossrange at that time.
  const double banked[3] = {-5.0, 0.0, 0.0};
  CHECK(flight.run(departure(pull_out, banked, t_d)).final.variables.crossrange / kNauticalMile < kCrossrangeNmi - 1.0);
}
