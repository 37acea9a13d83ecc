// Linear feedback steering (seed eq. 23) on a variable that follows from the attitude: the bank
// angle of a lifting entry on its sensed acceleration holds it near a 1.5 g limit, where a fixed
// bank reaches 2.35 g.

#include <post/trajectory.hpp>

#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/entry_targeting_case.hpp"

using namespace entry_targeting;

namespace {

constexpr double kG0 = 9.80665;

/// The glide with bank = 60 deg + K_D (a - 1.5 g) + K_R hdot, within [0, 85] deg: K_D = -400 deg
/// per g (less bank, more lift up, when the deceleration exceeds the limit), K_R = 0.5 deg per
/// m/s of altitude rate (damping of the phugoid).
double peak_in_held_segment(bool feedback, double& lowest) {
  auto glide = phases();
  if (feedback) {
    glide[0].roll = post::SteeringFeedback<>{.nominal = post::Table<1>({0.0}, {60.0 * kDegree}),
                                             .variable = "sensed_acceleration",
                                             .desired = post::Table<1>({0.0}, {1.5 * kG0}),
                                             .desired_variable = "time",
                                             .displacement_gain = -400.0 * kDegree / kG0,
                                             .rate_variable = "altitude_rate",
                                             .rate_gain = 0.5 * kDegree,
                                             .min_angle = 0.0,
                                             .max_angle = 85.0 * kDegree};
  } else {
    glide[0].roll = post::SteeringPolynomial<>{60.0 * kDegree, {}};
  }
  const auto result = simulator().run(glide);
  double peak = 0.0;
  lowest = 1e9;
  for (const auto& s : result.samples) {
    const auto& v = s.variables;
    if (v.relative_speed < 5800.0 && v.relative_speed > 1800.0) {
      peak = std::max(peak, v.sensed_acceleration / kG0);
      lowest = std::min(lowest, v.sensed_acceleration / kG0);
    }
  }
  return peak;
}

}  // namespace

TEST_CASE("bank feedback on the sensed acceleration holds a lifting entry near its limit") {
  double lowest = 0.0;
  const double fixed_peak = peak_in_held_segment(false, lowest);
  CHECK(fixed_peak > 2.3);
  const double held_peak = peak_in_held_segment(true, lowest);
  // Proportional feedback leaves a small offset below the limit: held within 0.07 g of it from
  // 5 800 to 1 800 m/s.
  CHECK(held_peak < 1.5);
  CHECK(lowest > 1.43);
}

TEST_CASE("sensed_acceleration_rate is the load's derivative along the motion, from where it is used") {
  // The glide at constant angles, in two phases: the second ends at the load's first peak.
  auto glide = phases();
  glide[0].end = {"altitude", 80000.0};
  glide[0].step = 0.5;
  glide.push_back({.name = "to the peak", .end = {"sensed_acceleration_rate", 0.0}});
  const auto result = simulator().run(glide);
  REQUIRE(result.phase_names.size() == 2);
  const std::size_t first = result.phase_sample[1];
  CHECK(std::isnan(result.samples[first - 1].variables.sensed_acceleration_rate));
  // Against the central difference of the flown samples, 0.5 s apart (error ~ dt^2 a''' / 6).
  double worst = 0.0;
  for (std::size_t i = first + 1; i + 2 < result.samples.size(); ++i) {
    const auto& before = result.samples[i - 1].variables;
    const auto& after = result.samples[i + 1].variables;
    const double flown = (after.sensed_acceleration - before.sensed_acceleration) / (after.time - before.time);
    worst = std::max(worst, std::abs(result.samples[i].variables.sensed_acceleration_rate - flown));
  }
  CHECK(worst < 1e-4);  // m/s^3, where the rate reaches 0.1 m/s^3
  // The end is the peak: no sample of the phase carries more load.
  double peak = 0.0;
  for (std::size_t i = first; i < result.samples.size(); ++i)
    peak = std::max(peak, result.samples[i].variables.sensed_acceleration);
  CHECK(result.final.variables.sensed_acceleration >= peak * (1.0 - 1e-9));
  CHECK(std::abs(result.final.variables.sensed_acceleration_rate) < 1e-8);
}
