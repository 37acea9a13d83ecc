// Linear feedback steering (seed eq. 23): the command is its formula at every point, respects
// its limits, and closes the loop on the controlled variable. Reorientation at a rate (Table 9):
// each channel turns linearly to its target and holds it, the phase ends when the last arrives,
// and adaptive steps end at the arrivals. Models that read the angle-like dictionary variables
// (latitude, path angles, altitude rate, sideslip) get them computed.

#include <post/planet/exponential_atmosphere.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory.hpp>

#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

/// A planet of negligible gravity and curvature (radius 6.4e9 m), which does not turn.
post::Planet<double> flat_free_space() {
  return {"flat free space", 6.4e9, 6.4e9, 1.0, 0, 0, 0, 0};
}

post::Stage<> test_stage() {
  return {1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt};
}

/// Ten seconds tipped 30 deg from the vertical, then relative Euler pitch under `pitch`.
std::vector<post::PhaseInput<>> flight(const post::SteeringFeedback<>& pitch, double duration) {
  return {{.name = "tipped",
           .stage = test_stage(),
           .pitch = post::SteeringPolynomial<>{-0.5, {}},
           .step = 0.25,
           .end = {"time", 10.0}},
          {.name = "feedback",
           .attitude = post::AttitudeAngles::relative_euler,
           .pitch = pitch,
           .yaw = post::SteeringPolynomial<>{0.3, {}},
           .end = {"time_since_event", duration}}};
}

post::Table<1> constant(double value) {
  return post::Table<1>({0.0, 1.0}, {value, value});
}

}  // namespace

TEST_CASE("feedback steering commands c1 + K_D (F - F_d) + K_R (Fdot - Fdot_d) within its limits") {
  const post::Simulator<post::NoAtmosphere<>> sim(flat_free_space(), post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const post::Table<1> desired_altitude({0.0, 100.0}, {1.0e6, 1.01e6});
  const post::Table<1> desired_rate({0.0, 100.0}, {50.0, 150.0});
  const post::SteeringFeedback<> law{.nominal = post::Table<1>({0.0, 60.0}, {0.2, -0.1}),
                                     .variable = "altitude",
                                     .desired = desired_altitude,
                                     .desired_variable = "time",
                                     .displacement_gain = -2.0e-4,
                                     .rate_variable = "altitude_rate",
                                     .desired_rate = desired_rate,
                                     .rate_gain = -1.0e-3,
                                     .min_angle = -0.05,
                                     .max_angle = 0.1};
  const auto result = sim.run(flight(law, 60.0));
  int limited = 0;
  for (std::size_t i = result.phase_sample[1]; i < result.samples.size(); ++i) {
    const auto& v = result.samples[i].variables;
    CAPTURE(v.time);
    const double nominal = 0.2 - 0.3 * std::clamp(v.time_since_event / 60.0, 0.0, 1.0);
    const double command =
        nominal - 2.0e-4 * (v.altitude - desired_altitude(v.time)) - 1.0e-3 * (v.altitude_rate - desired_rate(v.time));
    CHECK(v.pitch == doctest::Approx(std::clamp(command, -0.05, 0.1)).epsilon(1e-12));
    limited += command < -0.05 || command > 0.1;
  }
  CHECK(limited > 0);  // the limits took part
}

TEST_CASE("feedback on the altitude rate holds it at the desired value") {
  // d(hdot)/dt = (T/m) sin(theta) with theta = K_D (hdot - hdot_d): a stable first-order loop.
  const post::Simulator<post::NoAtmosphere<>> sim(flat_free_space(), post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const post::SteeringFeedback<> law{.nominal = constant(0.0),
                                     .variable = "altitude_rate",
                                     .desired = constant(50.0),
                                     .desired_variable = "time",
                                     .displacement_gain = -5.0e-3};
  const auto result = sim.run(flight(law, 100.0));
  CHECK(std::abs(result.phase_starts[1].variables.altitude_rate - 50.0) > 100.0);
  CHECK(std::abs(result.final.variables.altitude_rate - 50.0) < 0.01);
}

TEST_CASE("unusable feedback laws are rejected") {
  const post::Simulator<post::NoAtmosphere<>> sim(flat_free_space(), post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  post::SteeringFeedback<> law{.nominal = constant(0.0),
                               .variable = "altitude_rate",
                               .desired = constant(50.0),
                               .desired_variable = "time",
                               .rate_gain = 1.0};
  CHECK_THROWS_WITH_AS(sim.run(flight(law, 1.0)), doctest::Contains("no rate variable"), post::InputError);
  law.rate_gain = 0.0;
  law.min_angle = 1.0;
  law.max_angle = 0.0;
  CHECK_THROWS_WITH_AS(sim.run(flight(law, 1.0)), doctest::Contains("not ordered"), post::InputError);
  law.max_angle = 2.0;
  law.variable = "sensed_accel";
  CHECK_THROWS_WITH_AS(sim.run(flight(law, 1.0)), doctest::Contains("unknown variable 'sensed_accel'"),
                       post::InputError);
  law.variable = "altitude_rate";
  law.desired_variable = "throttle";
  CHECK_THROWS_WITH_AS(sim.run(flight(law, 1.0)), doctest::Contains("depends on the attitude"), post::InputError);
}

TEST_CASE("coefficient terms in angle-like variables see them computed inside the integration") {
  // C_A = 0.5 + gamma_I + beta: the right-hand side without the dictionary (as the integrator
  // calls it) must equal the one that fills the dictionary, which computes every variable.
  const post::ExponentialAtmosphere<> air(1.225, 7000.0, 288.15);
  const post::Simulator<post::ExponentialAtmosphere<>> sim(flat_free_space(), air,
                                                           post::LaunchSite<>{0.3, 1.0, 1.0e3, 0.5});
  post::Stage<> stage = test_stage();
  stage.aerodynamics = post::CoefficientAerodynamics<>(post::CoefficientAxes::axial_normal, 1.0,
                                                       {{post::Table<0>(0.5), {}, ""},
                                                        {post::Table<0>(1.0), {}, "inertial_flight_path_angle"},
                                                        {post::Table<0>(1.0), {}, "sideslip_angle"}},
                                                       {});
  const post::PhaseInput<> climb{
      .name = "climb", .stage = stage, .pitch = post::SteeringPolynomial<>{-0.5, {}}, .end = {"time", 20.0}};
  const auto result = sim.run({climb});
  post::State3<> pad;
  const auto active = sim.first_phase(climb, pad);
  post::State3<> x = result.final.state;
  x.velocity += post::Vector3<post::Eci>(30.0, -20.0, 10.0);  // some sideslip
  post::FlightVariables<> v;
  const auto with_dictionary = sim.derivative(active, 20.0, x, &v);
  const auto without = sim.derivative(active, 20.0, x);
  CHECK(v.inertial_flight_path_angle > 0.5);
  CHECK(std::abs(v.sideslip_angle) > 1e-3);
  CHECK(without.velocity.components() == with_dictionary.velocity.components());
}

TEST_CASE("a reorientation at a rate turns each channel linearly to its target, then holds it") {
  const post::Simulator<post::NoAtmosphere<>> sim(flat_free_space(), post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  // From pitch 0.2 rad and yaw 0 at 5 s: pitch to -0.3 at 0.05 rad/s (10 s), yaw to 0.1 at
  // 0.02 rad/s (5 s); the phase ends when both have arrived, then holds for 5 s.
  const post::PhaseInput<> tipped{.name = "tipped",
                                  .stage = test_stage(),
                                  .pitch = post::SteeringPolynomial<>{0.2, {}},
                                  .step = 0.25,
                                  .end = {"time", 5.0}};
  const post::PhaseInput<> turn{.name = "turn",
                                .pitch = post::SteeringAtRate<>{-0.3, 0.05},
                                .yaw = post::SteeringAtRate<>{0.1, 0.02},
                                .end = {"reorientation_time_left", 0.0}};
  const post::PhaseInput<> hold{.name = "hold", .end = {"time_since_event", 5.0}};
  const auto result = sim.run({tipped, turn, hold});
  REQUIRE(result.phase_starts.size() == 3);
  CHECK(result.phase_starts[2].variables.time == doctest::Approx(15.0).epsilon(1e-12));
  CHECK(result.phase_starts[1].variables.reorientation_time_left == doctest::Approx(10.0).epsilon(1e-12));
  // The laws carry into "hold" at their targets: arrived at its start.
  CHECK(result.final.variables.reorientation_time_left == doctest::Approx(-5.0).epsilon(1e-12));
  CHECK(std::isnan(result.samples.front().variables.reorientation_time_left));
  for (const auto& s : result.samples) {
    const auto& v = s.variables;
    CAPTURE(v.time);
    const double since = std::clamp(v.time - 5.0, 0.0, 10.0);
    CHECK(v.pitch == doctest::Approx(0.2 - 0.05 * since).epsilon(1e-12));
    CHECK(v.yaw == doctest::Approx(std::min(0.02 * since, 0.1)).epsilon(1e-12));
  }

  // The yaw's arrival at 10 s is a kink in the thrust direction: adaptive steps end there, so a
  // tight DOPRI5 run meets a fine RK4 run whose steps fall on both arrivals.
  auto adaptive = turn;
  post::StepControl tight;
  tight.relative_tolerance = 1e-12;
  tight.absolute_tolerance = 1e-9;
  adaptive.integrator = post::AdaptiveIntegration<post::DormandPrince54>{tight};
  auto fine = turn;
  fine.step = 0.01;
  const auto adaptive_run = sim.run({tipped, adaptive});
  CHECK(std::any_of(adaptive_run.samples.begin(), adaptive_run.samples.end(),
                    [](const auto& s) { return std::abs(s.variables.time - 10.0) < 1e-6; }));
  const auto& a = adaptive_run.final.state;
  const auto f = sim.run({tipped, fine}).final.state;
  CHECK((a.velocity - f.velocity).norm() < 1e-9 * f.velocity.norm());
  CHECK((a.position - f.position).norm() < 1e-9 * (f.position.norm() - 1.0e6));

  auto backwards = turn;
  backwards.pitch = post::SteeringAtRate<>{-0.3, -0.05};
  CHECK_THROWS_WITH_AS(sim.run({tipped, backwards}), doctest::Contains("reorientation to -0.3 rad at -0.05 rad/s"),
                       post::InputError);
}
