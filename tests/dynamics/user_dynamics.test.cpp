// Equations of motion written by a user, not the library: a point mass on a Kepler orbit, a
// `Dynamics` of 30 lines, flown by the phase engine through RK4 and DOP853 phases and an event
// on the altitude. The event's time and the state after one period are Kepler's (the analytic
// solution), so the engine asks nothing of the dynamics beyond the concept.

#include <post/planet/presets.hpp>
#include <post/trajectory/phase_engine.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

namespace {

/// A point mass in a vacuum about a spherical planet, starting at periapsis: dr/dt = v,
/// dv/dt = -mu r / |r|^3, dm/dt = 0.
struct KeplerOrbit {
  using scalar = double;
  using State = post::State3<>;
  using models = post::AllModels;
  using Data = post::PhaseData<>;
  static constexpr bool steers_attitude = false;  // nothing steers: its phases give no steering
  static constexpr bool has_guidance = false;

  post::Planet<> earth = post::planets::spherical_earth();
  double periapsis_radius, periapsis_speed;  // m, m/s

  State initial_state(double mass) const {
    return {post::Vector3<post::Eci>(periapsis_radius, 0.0, 0.0), post::Vector3<post::Eci>(0.0, periapsis_speed, 0.0),
            mass};
  }
  State derivative(const Data& data, double t, const State& x, post::FlightVariables<>* out = nullptr) const {
    const double r = x.position.norm();
    if (out) {
      out->time = t;
      out->time_since_event = t - data.event_time;
      out->mass = x.mass;
      out->altitude = r - earth.equatorial_radius;
    }
    return {x.velocity, x.position * (-earth.gravitational_parameter / (r * r * r)), 0.0};
  }
  void variables_before_attitude(const Data& data, double t, const State& x, post::FlightVariables<>& f) const {
    derivative(data, t, x, &f);
  }
  int piece(const Data&, double, const State&) const { return 0; }  // one smooth piece
  const State& at_event(const State& x) const { return x; }
  const post::Planet<>& planet() const { return earth; }
};
static_assert(post::Dynamics<KeplerOrbit>);

post::StepControl tight() {
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-12;
  return control;
}

}  // namespace

TEST_CASE("a user's dynamics flies through the phase engine's phases and events to Kepler's solution") {
  const KeplerOrbit orbit{.periapsis_radius = 7.0e6, .periapsis_speed = 8.2e3};
  const double mu = orbit.earth.gravitational_parameter, rp = orbit.periapsis_radius;
  const double a = 1.0 / (2.0 / rp - orbit.periapsis_speed * orbit.periapsis_speed / mu);
  const double e = 1.0 - rp / a, n = std::sqrt(mu / (a * a * a)), period = 2.0 * std::numbers::pi / n;
  // Kepler's equation at r = a: cos E = 0, t = (E - e sin E) / n with E = pi / 2.
  const double t_at_a = (std::numbers::pi / 2.0 - e) / n;

  const post::PhaseEngine<KeplerOrbit> engine(orbit);
  const post::Stage<> inert{100.0, 0.0, {}, std::nullopt};
  const post::PhaseInput<> climb{
      .name = "to r = a", .stage = inert, .step = 1.0, .end = {"altitude", a - orbit.earth.equatorial_radius}};
  const post::PhaseInput<> rest{.name = "the rest of the orbit",
                                .integrator = post::AdaptiveIntegration<post::Dop853>{tight()},
                                .end = {"time", period}};
  const auto result = engine.run({climb, rest});

  REQUIRE(result.events.size() == 1);  // the second phase's start
  CHECK(result.events[0].after.variables.time == doctest::Approx(t_at_a).epsilon(1e-9));
  const auto& end = result.final.state;
  CHECK(result.final.variables.time == doctest::Approx(period).epsilon(1e-12));
  CHECK((end.position - post::Vector3<post::Eci>(rp, 0.0, 0.0)).norm() < 1e-10 * rp);
  CHECK((end.velocity - post::Vector3<post::Eci>(0.0, orbit.periapsis_speed, 0.0)).norm() <
        1e-10 * orbit.periapsis_speed);
}
