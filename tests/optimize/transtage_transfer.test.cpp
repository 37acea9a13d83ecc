// The seed's Example 3 (examples/transtage_transfer_case.hpp): the impulsive transfer's optimum
// against the analytic two-impulse transfer with the best split of the plane change, the rocket
// equation through both burns, and the finite-burn optimum's targets and loss.

#include <post/optimize.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/approx.hpp"

#include "../../examples/transtage_transfer_case.hpp"

using namespace transtage_transfer;
using post::test::relative_error;

namespace {

post::SearchResult solve(const Problem& problem) {
  return example::optimize(problem, options(), nullptr);
}

/// The speed changes (m/s) of the cheapest two-impulse transfer from the circular park orbit to
/// the target orbit's periapsis (a Hohmann transfer, seed eq. 41's a and e) with the plane change
/// from the park orbit's inclination to 5 deg split between the burns: the split minimizes
/// |v1 - v_c| + |v_f - v2| (law of cosines at each burn), found by golden-section search.
std::array<double, 2> two_impulse_optimum() {
  const double mu = planet().gravitational_parameter;
  const double r1 = planet().equatorial_radius + 100.0 * kNauticalMile;
  const double a = 138936480.0 * kFoot, r2 = a * (1.0 - 0.03), transfer = 0.5 * (r1 + r2);
  const double circular = std::sqrt(mu / r1), perigee = std::sqrt(mu * (2.0 / r1 - 1.0 / transfer));
  const double apogee = std::sqrt(mu * (2.0 / r2 - 1.0 / transfer)), final = std::sqrt(mu * (2.0 / r2 - 1.0 / a));
  const double plane_change = (28.6 - 5.0) * kDegree;
  const auto burns = [&](double first_change) {
    return std::array<double, 2>{
        std::sqrt(circular * circular + perigee * perigee - 2.0 * circular * perigee * std::cos(first_change)),
        std::sqrt(apogee * apogee + final * final - 2.0 * apogee * final * std::cos(plane_change - first_change))};
  };
  const auto total = [&](double x) { return burns(x)[0] + burns(x)[1]; };
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = plane_change;
  for (int i = 0; i < 200; ++i) {
    const double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    (total(x1) < total(x2) ? hi : lo) = total(x1) < total(x2) ? x2 : x1;
  }
  return burns(0.5 * (lo + hi));
}

}  // namespace

TEST_CASE("the impulsive transfer's optimum is the analytic two-impulse transfer, over J2-J4") {
  const auto flight = simulator();
  const Problem problem(flight, impulsive_phases(), impulsive_formulation(), simulation_options());
  const post::SearchResult result = solve(problem);
  REQUIRE(result.status == post::SearchStatus::converged);
  CHECK(result.p2 < 1.0);
  const double dv1 = result.controls[1] * kFoot, dv2 = result.controls[5] * kFoot;
  const auto analytic = two_impulse_optimum();
  // The zonal harmonics and the park orbit's J2 eccentricity (2e-3) move the optimum by about
  // 1e-4; the flight's and the analytic burns agree to 5e-4 in total and 2e-3 each.
  CHECK(relative_error(dv1 + dv2, analytic[0] + analytic[1]) < 5e-4);
  CHECK(relative_error(dv1, analytic[0]) < 2e-3);
  CHECK(relative_error(dv2, analytic[1]) < 2e-3);
  // The rocket equation through both burns and the ACS jettison between them.
  const double exhaust = kMainThrust / kMainFlow * 9.80665;
  const double after_first =
      (kStructureWeight + kPropellantWeight) * kPoundMass * std::exp(-dv1 / exhaust) - kAcsJettison * kPoundMass;
  CHECK(relative_error(result.evaluation.objective / 9.80665, after_first * std::exp(-dv2 / exhaust)) < 1e-12);
}

TEST_CASE("the finite burns reach the orbit and lose a little to the impulsive burns") {
  const auto flight = simulator();
  const Problem finite(flight, phases(), formulation(), simulation_options());
  const post::SearchResult result = solve(finite);
  REQUIRE(result.status == post::SearchStatus::converged);
  const auto& goals = formulation().targets;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    CAPTURE(goals[i].variable);
    CHECK(std::abs(result.evaluation.dependent[static_cast<Eigen::Index>(i)] - goals[i].value) < goals[i].tolerance);
  }
  const Problem impulsive(flight, impulsive_phases(), impulsive_formulation(), simulation_options());
  const double loss = (solve(impulsive).evaluation.objective - result.evaluation.objective) / kPoundForce;
  // The gravity and steering losses of a 306 s perigee burn at 0.55 g and a 103 s apogee burn,
  // and the settling jets' propellant: positive, and below 1 % of the final weight.
  CHECK(loss > 0.0);
  CHECK(loss < 0.01 * result.evaluation.objective / kPoundForce);
}

TEST_CASE("an impulse control needs a phase with an impulsive burn") {
  const auto flight = simulator();
  auto formulation = impulsive_formulation();
  formulation.controls[1].handle = post::control::Impulse{"coast_to_equator"};
  try {
    const Problem problem(flight, impulsive_phases(), formulation, simulation_options());
    FAIL("the control was accepted");
  } catch (const post::InputError& error) {
    CHECK(std::string(error.what()).find("phase 'coast_to_equator' gives none") != std::string::npos);
  }
}
