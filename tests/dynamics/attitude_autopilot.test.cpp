// The 6DOF attitude autopilot against linear control theory and against 3DOF: each axis is the
// second-order system phi'' + 2 zeta w_n phi' + w_n^2 phi = 0, so a command turning at rate rho is
// followed with the steady lag 2 zeta rho / w_n, a step settles as the closed form says, and a
// burn whose pitch program the autopilot tracks flies 3DOF's trajectory of the same steering to
// within what that lag turns of the thrust.

#include <post/core/rotation.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

namespace {

using Models =
    post::ModelSet<post::Engines<post::RocketEngine>, post::Aerodynamics<>, post::Steering<post::SteeringPolynomial>,
                   post::HeatRates<>, post::Integrators<post::FixedStepRk4>>;
using Vacuum = post::NoAtmosphere<>;
using Piloted =
    post::RigidBodySimulator<Vacuum, post::PointMassGravity<>, post::NoWind<>, Models, post::AttitudeAutopilot<>>;
using Unpiloted = post::RigidBodySimulator<Vacuum, post::PointMassGravity<>, post::NoWind<>, Models>;
using Steered = post::Simulator<Vacuum, post::PointMassGravity<>, post::NoWind<>, post::NoGuidance, Models>;
using Stage = post::Stage<double, Models>;
using B = post::Vector3<post::Body>;

const post::Planet<> kEarth = post::planets::spherical_earth();
const post::LaunchSite<> kPad{0.5, -1.4, 0.0, 1.57};

post::AttitudeAutopilot<> pilot(double wn, double zeta) {
  return {B(wn, wn, wn), B(zeta, zeta, zeta)};
}

Piloted piloted(const post::AttitudeAutopilot<>& autopilot, const post::RigidBodyStart<>& start = {}) {
  return Piloted(kEarth, Vacuum(), kPad, post::PointMassGravity<>(kEarth.gravitational_parameter), post::NoWind<>(),
                 start, autopilot);
}

/// A 20 t rocket burning 80 t of propellant at 2 MN, its engine through the centre of mass.
Stage rocket() {
  return {2.0e4,
          8.0e4,
          {post::RocketEngine<>{2.0e6, 300.0, 0.0}},
          std::nullopt,
          post::MassProperties<>({}, post::inertia_tensor(4.0e4, 9.0e5, 9.0e5))};
}

}  // namespace

/// The samples after 5 s (28 time constants 1 / (zeta w_n): the start's transient is gone, e^-28)
/// of a pitch program turning at `rho` rad/s, tracked by `autopilot`.
static std::vector<post::FlightVariables<>> turning(const post::AttitudeAutopilot<>& autopilot, double rho) {
  const auto result = piloted(autopilot).run({{.name = "turn",
                                               .stage = rocket(),
                                               .pitch = post::SteeringPolynomial<>{0.0, {rho}},
                                               .step = 0.002,
                                               .end = {"time", 10.0}}});
  std::vector<post::FlightVariables<>> settled;
  for (const auto& s : result.samples)
    if (s.variables.time >= 5.0) settled.push_back(s.variables);
  return settled;
}

TEST_CASE("a pitch program turning at rate rho is followed with the steady lag 2 zeta rho / w_n, none fed forward") {
  const double wn = 8.0, zeta = 0.7, rho = 0.02;
  for (const auto& v : turning(pilot(wn, zeta), rho)) {
    CHECK(v.attitude_error == doctest::Approx(2.0 * zeta * rho / wn).epsilon(1e-6));
    CHECK(v.body_pitch_rate == doctest::Approx(rho).epsilon(1e-6));  // the pitch turns about y_B
  }
  // With the commanded rate fed forward, what remains of the lag (3.5e-3 rad) is the central
  // difference's and the integration's error.
  post::AttitudeAutopilot<> fed = pilot(wn, zeta);
  fed.rate = post::CommandRate::fed_forward;
  for (const auto& v : turning(fed, rho)) {
    CHECK(v.attitude_error < 1e-9);
    CHECK(v.body_pitch_rate == doctest::Approx(rho).epsilon(1e-9));
  }
}

TEST_CASE("a step in attitude settles as the closed-form second-order response") {
  // From 0.1 rad off the command, at rest: phi(t) = phi0 e^(-zeta w t) (cos(w_d t) + zeta w / w_d sin(w_d t)).
  const double wn = 5.0, zeta = 0.4, phi0 = 0.1;
  const auto result =
      piloted(pilot(wn, zeta), {.pitch = phi0})
          .run({{.name = "hold",
                 .stage =
                     post::Stage<double, Models>{1.0e3,
                                                 0.0,
                                                 {},
                                                 std::nullopt,
                                                 post::MassProperties<>({}, post::inertia_tensor(50.0, 80.0, 90.0))},
                 .pitch = post::SteeringPolynomial<>{0.0, {}},
                 .step = 0.001,
                 .end = {"time", 3.0}}});
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  for (const auto& s : result.samples) {
    const double t = s.variables.time;
    const double expected = phi0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    CHECK(std::abs(s.variables.attitude_error - std::abs(expected)) < 1e-8);
  }
}

TEST_CASE("a 6DOF burn whose autopilot tracks the pitch program flies the 3DOF trajectory of the same steering") {
  // The 3DOF vehicle points exactly where the program says; the 6DOF one lags it by
  // e = 2 zeta rho / w_n, which turns the thrust by e: the velocities differ by about e times
  // the thrust's ideal speed change v_e ln(m0 / m1), and the positions by less than that times
  // the burn's duration.
  const double wn = 20.0, zeta = 0.7, rho = -0.01, pitch0 = -0.05;
  const post::PhaseInput<double, Models> burn{.name = "burn",
                                              .stage = rocket(),
                                              .pitch = post::SteeringPolynomial<>{pitch0, {rho}},
                                              .step = 0.01,
                                              .end = {"propellant_mass", 1.0e4}};
  const Steered three(kEarth, Vacuum(), kPad, post::PointMassGravity<>(kEarth.gravitational_parameter));
  const auto a = three.run({burn});
  const auto b = piloted(pilot(wn, zeta), {.pitch = pitch0}).run({burn});
  const double lag = 2.0 * zeta * std::abs(rho) / wn;
  const double ideal = 300.0 * 9.80665 * std::log(1.0e5 / 3.0e4);
  const double dv = (a.final.state.velocity - b.final.state.velocity).norm();
  const double dr = (a.final.state.position - b.final.state.position).norm();
  MESSAGE("lag " << lag << " rad; ideal speed change " << ideal << " m/s; |dv| " << dv << " m/s; |dr| " << dr << " m");
  CHECK(dv < 1.05 * lag * ideal);
  CHECK(dv > 0.8 * lag * ideal);  // the lag is real: the comparison can fail
  CHECK(dr < lag * ideal * a.final.variables.time);
  CHECK(b.final.variables.time == doctest::Approx(a.final.variables.time).epsilon(1e-9));
  CHECK(b.final.variables.attitude_error == doctest::Approx(lag).epsilon(1e-3));
  CHECK(b.final.variables.pitch == doctest::Approx(a.final.variables.pitch + lag).epsilon(1e-3));
  // With the commanded rate fed forward the lag is gone, and what is left is the start's transient.
  post::AttitudeAutopilot<> fed = pilot(wn, zeta);
  fed.rate = post::CommandRate::fed_forward;
  const auto c = piloted(fed, {.pitch = pitch0}).run({burn});
  const double dv_fed = (a.final.state.velocity - c.final.state.velocity).norm();
  MESSAGE("fed forward: |dv| " << dv_fed << " m/s, attitude error " << c.final.variables.attitude_error << " rad");
  CHECK(dv_fed < 0.02 * dv);
  CHECK(c.final.variables.attitude_error < 1e-8);
  // The fed-forward rate reads the steering ahead of each evaluation: the phase's reach, after
  // which a change of the steering leaves it as it was (restarts), counts it.
  CHECK(c.phase_reach.back() >= c.final.variables.time + 2e-3);
}

TEST_CASE("the autopilot's gains are checked, and an unpiloted rigid body still refuses steering") {
  CHECK_THROWS_WITH_AS(piloted(pilot(0.0, 0.7)), doctest::Contains("natural frequency"), post::InputError);
  CHECK_THROWS_WITH_AS(piloted(pilot(5.0, -0.1)), doctest::Contains("damping ratio"), post::InputError);
  const Unpiloted free(kEarth, Vacuum(), kPad, post::PointMassGravity<>(kEarth.gravitational_parameter),
                       post::NoWind<>(), post::RigidBodyStart<>{});
  CHECK_THROWS_WITH_AS(
      free.run(
          {{.name = "burn", .stage = rocket(), .pitch = post::SteeringPolynomial<>{0.0, {}}, .end = {"time", 1.0}}}),
      doctest::Contains("AttitudeAutopilot"), post::InputError);
}
