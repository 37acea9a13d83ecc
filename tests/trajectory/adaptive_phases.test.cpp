// Phases flown by the adaptive pairs: events located to their tolerance against an analytic
// crossing, POST's sample ascent flown through all its events agreeing with RK4 and across the
// two pairs, and restarts still exact.

#include <post/planet/no_atmosphere.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../../examples/sample_ascent_case.hpp"
#include "support/approx.hpp"

namespace {

constexpr double kG0 = 9.80665;

post::Planet<double> free_space() {
  return {"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
}

template <class Method>
post::PhaseIntegrator adaptive(double tolerance) {
  post::StepControl control;
  control.relative_tolerance = tolerance;
  control.absolute_tolerance = tolerance * 1e3;
  return post::AdaptiveIntegration<Method>{control};
}

/// The sample ascent with every phase on `integrator`.
std::vector<post::PhaseInput<>> sample_ascent_with(const post::PhaseIntegrator& integrator) {
  auto phases = sample_ascent::phases();
  phases.front().integrator = integrator;
  return phases;
}

}  // namespace

TEST_CASE("an adaptive phase finds an event on speed on its dense output, to its tolerance at the analytic time") {
  const post::Simulator<post::NoAtmosphere<>> sim(free_space(), post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  post::SimulationOptions options;
  options.event_tolerance = 1e-9;
  const double v_e = kG0 * 300.0, m_dot = 1.0e6 / v_e;
  const double exact = 5.0e4 / m_dot * (1.0 - std::exp(-1000.0 / v_e));  // the rocket equation
  const auto time_error = [&](const post::PhaseIntegrator& integrator, post::SimulationResult<>* out = nullptr) {
    auto result = sim.run({{.name = "burn",
                            .stage = post::Stage<>{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}},
                            .integrator = integrator,
                            .end = {"inertial_speed", 1000.0}}},
                          options);
    CHECK(std::abs(result.final.variables.inertial_speed - 1000.0) <= 1e-9);
    const double error = std::abs(result.final.variables.time - exact) / exact;
    if (out) *out = std::move(result);
    return error;
  };
  const auto adams = [](double tolerance) {
    post::StepControl control;
    control.relative_tolerance = tolerance;
    control.absolute_tolerance = tolerance * 1e3;
    return post::PhaseIntegrator(post::AdamsIntegration{control});
  };
  post::SimulationResult<> dopri5, dop853;
  // The event's time is as accurate as the dense output at the event: its error is proportional
  // to the tolerance (measured at 1e-12: 1.3e-11 for DOPRI5's 4th-order dense output, 1e-12 for
  // DOP853's 7th-order one, 1.6e-12 for the Adams interpolant) and falls with it.
  CHECK(time_error(adaptive<post::DormandPrince54>(1e-12), &dopri5) < 2e-11);
  CHECK(time_error(adaptive<post::Dop853>(1e-12), &dop853) < 2e-11);
  CHECK(time_error(adams(1e-12)) < 2e-11);
  CHECK(time_error(adaptive<post::DormandPrince54>(1e-9)) > 100.0 * time_error(adaptive<post::DormandPrince54>(1e-12)));
  CHECK(time_error(adams(1e-9)) > 100.0 * time_error(adams(1e-12)));
  // No step is retaken to find it: the evaluations are the start's two (f0 and Hairer's initial
  // step), the steps' (none is rejected here) and, for DOP853, its dense output's 3 extra stages.
  const std::size_t dopri5_steps = dopri5.samples.size() - 1, dop853_steps = dop853.samples.size() - 1;
  CHECK(dopri5.phase_evaluations.at(0) == 2 + 6 * dopri5_steps);
  CHECK(dop853.phase_evaluations.at(0) == 2 + 12 * dop853_steps + 3);
  // Fewer steps than RK4's 84 of 0.5 s.
  CHECK(dopri5_steps < 30);
  CHECK(dop853_steps < 10);
}

TEST_CASE("the sample ascent flown by DOPRI5, DOP853 and Adams agrees with RK4 at POST's steps and across methods") {
  const auto sim = sample_ascent::simulator();
  const auto rk4 = sim.run(sample_ascent::phases());
  const auto dopri5 = sim.run(sample_ascent_with(adaptive<post::DormandPrince54>(1e-11)));
  const auto dop853 = sim.run(sample_ascent_with(adaptive<post::Dop853>(1e-11)));
  post::StepControl tight;
  tight.relative_tolerance = 1e-12;
  tight.absolute_tolerance = 1e-9;
  const auto adams = sim.run(sample_ascent_with(post::AdamsIntegration{tight}));
  REQUIRE(dopri5.events.size() == rk4.events.size());
  REQUIRE(dop853.events.size() == rk4.events.size());
  REQUIRE(adams.events.size() == rk4.events.size());
  const auto& a = dopri5.final.variables;
  const auto& b = dop853.final.variables;
  const auto& c = rk4.final.variables;
  // The two pairs converge on the same burnout: 1e-9 relative in speed and weight.
  CHECK(post::test::relative_error(a.inertial_speed, b.inertial_speed) < 1e-9);
  CHECK(post::test::relative_error(a.weight, b.weight) < 1e-9);
  CHECK(post::test::relative_error(a.altitude, b.altitude) < 3e-8);
  // So does the Adams method, restarting at every event and change of piece.
  const auto& d = adams.final.variables;
  CHECK(post::test::relative_error(d.inertial_speed, b.inertial_speed) < 1e-9);
  CHECK(post::test::relative_error(d.altitude, b.altitude) < 3e-8);
  // RK4 with POST's 5-20 s steps is within its own truncation error of them (measured: speed
  // 6e-6, burnout altitude 3e-4, the 20 s steps of the second stage).
  CHECK(post::test::relative_error(a.inertial_speed, c.inertial_speed) < 1e-5);
  CHECK(post::test::relative_error(a.altitude, c.altitude) < 5e-4);
  // A restart from phase 6 of an adaptive run is exact too.
  auto changed = sample_ascent_with(adaptive<post::DormandPrince54>(1e-11));
  changed[5].pitch = sample_ascent::pitch_rates(-0.29, 0, 0);
  const auto full = sim.run(changed);
  const auto restarted = sim.rerun_from(dopri5, 5, changed);
  REQUIRE(restarted.samples.size() == full.samples.size());
  CHECK(restarted.final.state.position.components() == full.final.state.position.components());
  CHECK(restarted.final.state.mass == full.final.state.mass);
}

TEST_CASE("an adaptive phase with an unusable step control is rejected with the phase named") {
  const auto sim = sample_ascent::simulator();
  post::StepControl control;
  control.relative_tolerance = -1.0;
  auto phases = sample_ascent::phases();
  phases[2].integrator = post::AdaptiveIntegration<post::DormandPrince54>{control};
  CHECK_THROWS_WITH_AS(sim.run(phases), doctest::Contains("phase 3"), post::InputError);
}

TEST_CASE("an Encke coast phase on a J2 planet follows a DOP853 coast, with steps in time or in true anomaly") {
  // A horizontal burn from 600 km to about orbital speed, then two orbits of coast.
  const post::Simulator<post::NoAtmosphere<>> sim(post::planets::wgs84(), post::NoAtmosphere<>(),
                                                  post::LaunchSite<>{0.4, 1.0, 6.0e5, 1.2});
  const post::PhaseInput<> burn{.name = "burn",
                                .stage = post::Stage<>{1.0e4, 5.3e4, {post::RocketEngine<>{1.5e6, 400.0, 0.0}}},
                                .pitch = post::SteeringPolynomial<>{-1.4, {}},
                                .step = 0.5,
                                .end = {"propellant_mass", 0.0}};
  const auto coast = [](const post::PhaseIntegrator& integrator) {
    return post::PhaseInput<>{.name = "coast",
                              .engines = std::vector<post::Engine<>>{},
                              .integrator = integrator,
                              .end = {"time_since_event", 11000.0}};
  };
  post::StepControl tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-7;
  const auto reference = sim.run({burn, coast(post::AdaptiveIntegration<post::Dop853>{tight})}).final.state;
  const auto by_time = sim.run({burn, coast(post::EnckeIntegration<post::ClassicalRungeKutta4>{.step = 60.0})});
  const auto by_anomaly = sim.run(
      {burn, coast(post::EnckeIntegration<post::ClassicalRungeKutta4>{.step = 60.0, .true_anomaly_step = 0.05})});
  CHECK((by_time.final.state.position - reference.position).norm() < 0.5);  // m, after 90 000 km
  CHECK((by_anomaly.final.state.position - reference.position).norm() < 0.5);
  // Steps of 0.05 rad: about 125 per orbit, two orbits.
  const std::size_t coast_steps = by_anomaly.samples.size() - by_anomaly.phase_sample[1];
  CHECK(coast_steps > 230);
  CHECK(coast_steps < 270);
  // With engines burning, Encke's method is refused.
  CHECK_THROWS_WITH_AS(sim.run({{.name = "powered",
                                 .stage = post::Stage<>{1.0e4, 5.3e4, {post::RocketEngine<>{1.5e6, 400.0, 0.0}}},
                                 .integrator = post::EnckeIntegration<post::ClassicalRungeKutta4>{},
                                 .end = {"time", 10.0}}}),
                       doctest::Contains("coasts"), post::InputError);
}

TEST_CASE("a Laplace coast over a spherical planet is the exact two-body motion; perturbations are refused") {
  const auto earth = post::planets::spherical_earth();
  const post::Simulator<post::NoAtmosphere<>, post::PointMassGravity<>> sim(
      earth, post::NoAtmosphere<>(), post::LaunchSite<>{0.4, 1.0, 6.0e5, 1.2},
      post::PointMassGravity<>(earth.gravitational_parameter));
  const post::PhaseInput<> burn{.name = "burn",
                                .stage = post::Stage<>{1.0e4, 5.3e4, {post::RocketEngine<>{1.5e6, 400.0, 0.0}}},
                                .pitch = post::SteeringPolynomial<>{-1.4, {}},
                                .step = 0.5,
                                .end = {"propellant_mass", 0.0}};
  const auto coast = [](const post::PhaseIntegrator& integrator, const char* variable, double value) {
    return post::PhaseInput<>{
        .name = "coast", .engines = std::vector<post::Engine<>>{}, .integrator = integrator, .end = {variable, value}};
  };
  post::StepControl tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-7;
  const auto reference =
      sim.run({burn, coast(post::AdaptiveIntegration<post::Dop853>{tight}, "time_since_event", 9000.0)});
  const auto laplace = sim.run({burn, coast(post::LaplaceIntegration{.step = 900.0}, "time_since_event", 9000.0)});
  CHECK((laplace.final.state.position - reference.final.state.position).norm() < 1e-4);  // m
  // Ten steps of 900 s: the two-body motion needs no small steps.
  CHECK(laplace.samples.size() - laplace.phase_sample[1] == 10);
  // An event on a non-time criterion, found by the secant iteration over exact steps.
  const auto apoapsis =
      sim.run({burn, coast(post::LaplaceIntegration{.true_anomaly_step = 0.3}, "altitude_rate", 0.0)});
  CHECK(std::abs(apoapsis.final.variables.altitude_rate) < 1e-6);
  // On the J2 planet the same coast is refused at its first step.
  const post::Simulator<post::NoAtmosphere<>> oblate(post::planets::wgs84(), post::NoAtmosphere<>(),
                                                     post::LaunchSite<>{0.4, 1.0, 6.0e5, 1.2});
  CHECK_THROWS_WITH_AS(oblate.run({burn, coast(post::LaplaceIntegration{}, "time_since_event", 9000.0)}),
                       doctest::Contains("two-body"), post::DomainError);
}
