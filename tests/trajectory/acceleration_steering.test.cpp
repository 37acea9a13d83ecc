// Generalized acceleration steering (seed option 5, eqs. 24-25): the angle of attack and the
// throttle that hold the body-axis sensed accelerations at 3 g and 1 g satisfy the equations at
// every step; unreachable or unsolvable systems are reported with where and the best residual.
// A feedback law on a variable that follows from the attitude reads it at the nominal angle.

#include <post/planet/presets.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr double kG0 = 9.80665;

using Simulator = post::Simulator<post::UsStandard1962<>>;

/// Level flight east at 20 km and 1.5 km/s.
Simulator in_flight() {
  return {post::planets::spherical_earth(), post::UsStandard1962<>(),
          post::LaunchSite<>{.altitude = 20000.0, .relative_speed = 1500.0, .relative_heading = 1.5707963267948966}};
}

/// 10 t with a 500 kN rocket and lift/drag tables C_L = 2 alpha, C_D = 0.05 + 1.5 alpha^2 on 10 m^2,
/// flown in aerodynamic angles, bank and sideslip zero; the pitch channel (alpha) starts at 0.
post::PhaseInput<> powered_flight(post::AccelerationSteering<> steering, double duration = 20.0) {
  std::vector<double> alpha, mach{0.5, 10.0}, lift, drag;
  for (int a = -10; a <= 20; a += 2)
    alpha.push_back(a * 0.01745329251994330);
  for (const double a : alpha) {
    for (std::size_t m = 0; m < mach.size(); ++m) {
      lift.push_back(2.0 * a);
      drag.push_back(0.05 + 1.5 * a * a);
    }
  }
  const post::TableOptions<double> cubic{.interpolation = post::Interpolation::cubic};
  return {.name = "boost",
          .stage = post::Stage<>{4000.0,
                                 6000.0,
                                 {post::RocketEngine<>{5.0e5, 300.0, 0.0}},
                                 post::LiftDragAerodynamics<>(10.0, post::Table<2>({alpha, mach}, drag, cubic),
                                                              post::Table<2>({alpha, mach}, lift, cubic))},
          .attitude = post::AttitudeAngles::aerodynamic,
          .pitch = post::SteeringPolynomial<>{0.0, {}},
          .yaw = post::SteeringPolynomial<>{0.0, {}},
          .roll = post::SteeringPolynomial<>{0.0, {}},
          .acceleration_steering = std::move(steering),
          .step = 0.5,
          .end = {"time_since_event", duration}};
}

/// The seed's eq. 25: A_xB = 3 g and A_zB = -1 g (lift acts along -z_B) by alpha and throttle.
post::AccelerationSteering<> three_g_one_g(double axial_g = 3.0) {
  return {.unknowns = {post::SteeringUnknown::pitch, post::SteeringUnknown::throttle},
          .equations = {{"sensed_acceleration_x", axial_g * kG0, 1e-8}, {"sensed_acceleration_z", -kG0, 1e-8}}};
}

}  // namespace

TEST_CASE("the angle of attack and throttle hold A_xB = 3 g and A_zB = 1 g at every step") {
  const auto result = in_flight().run({powered_flight(three_g_one_g())});
  REQUIRE(result.samples.size() == 41);
  for (const auto& sample : result.samples) {
    const auto& v = sample.variables;
    CAPTURE(v.time);
    CHECK(std::abs(v.sensed_acceleration_x - 3.0 * kG0) <= 1e-8);
    CHECK(std::abs(v.sensed_acceleration_z + kG0) <= 1e-8);
    CHECK(v.throttle > 0.3);
    CHECK(v.throttle < 1.0);
    CHECK(v.angle_of_attack > 0.0);
  }
  // The throttle falls as the propellant burns (the same 3 g from less mass).
  CHECK(result.samples.back().variables.throttle < result.samples.front().variables.throttle);
  // An empty system returns the phase to its laws: alpha 0, full throttle.
  auto after = powered_flight({}, 1.0);
  after.stage.reset();
  after.name = "laws";
  const auto both = in_flight().run({powered_flight(three_g_one_g(), 2.0), after});
  CHECK(both.final.variables.throttle == 1.0);
  CHECK(std::abs(both.final.variables.angle_of_attack) < 1e-12);
}

TEST_CASE("generalized acceleration steering reports unreachable and unsolvable systems, and bad input") {
  const auto sim = in_flight();
  // 8 g along the axis needs more than full throttle.
  CHECK_THROWS_WITH_AS(sim.run({powered_flight(three_g_one_g(8.0))}), doctest::Contains("needs throttle"),
                       post::DomainError);
  // The altitude does not depend on the steering: no solution, with the best residual and the time.
  const post::AccelerationSteering<> unsolvable{
      .unknowns = {post::SteeringUnknown::pitch},
      .equations = {{"altitude", 0.0, 1.0}},
  };
  CHECK_THROWS_WITH_AS(sim.run({powered_flight(unsolvable)}), doctest::Contains("best residual is 20000 tolerances"),
                       post::DomainError);
  CHECK_THROWS_WITH_AS(sim.run({powered_flight(unsolvable)}), doctest::Contains("t = 0 s"), post::DomainError);
  const post::AccelerationSteering<> not_square{.unknowns = {post::SteeringUnknown::pitch, post::SteeringUnknown::yaw},
                                                .equations = {{"sensed_acceleration_z", -kG0, 1e-6}}};
  CHECK_THROWS_WITH_AS(sim.run({powered_flight(not_square)}), doctest::Contains("1 equations in 2 unknowns"),
                       post::InputError);
  const post::AccelerationSteering<> unknown_variable{.unknowns = {post::SteeringUnknown::pitch},
                                                      .equations = {{"normal_g", 1.0, 1e-6}}};
  CHECK_THROWS_WITH_AS(sim.run({powered_flight(unknown_variable)}), doctest::Contains("unknown variable 'normal_g'"),
                       post::InputError);
}

TEST_CASE("a feedback law on a variable that follows from the attitude reads it at the law's nominal angle") {
  // alpha = alpha_0 + K_D (A_zB(alpha_0) + g): the explicit predictor the law documents.
  const double alpha_0 = 5.0 * 0.01745329251994330, gain = 0.002;
  auto nominal = powered_flight({}, 0.0);
  nominal.pitch = post::SteeringPolynomial<>{alpha_0, {}};
  const double a_z = in_flight().run({nominal}).final.variables.sensed_acceleration_z;
  auto feedback = nominal;
  feedback.pitch = post::SteeringFeedback<>{.nominal = post::Table<1>({0.0}, {alpha_0}),
                                            .variable = "sensed_acceleration_z",
                                            .desired = post::Table<1>({0.0}, {-kG0}),
                                            .desired_variable = "time",
                                            .displacement_gain = gain};
  const auto& steered = in_flight().run({feedback}).final.variables;
  CHECK(steered.angle_of_attack == doctest::Approx(alpha_0 + gain * (a_z + kG0)).epsilon(1e-13));
}
