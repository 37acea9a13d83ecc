// The flight control system's stages against what they must reproduce: an actuator's first- and
// second-order responses and its limits in closed form; a reaction jet through the centre of
// mass flying the rocket equation; a pitch loop of jet couples whose closed loop is the
// second-order system its gains make; a rate gyro's bias offsetting the attitude by the ratio of
// the gains and its noise having the deviation asked for; surfaces feeding the moment
// coefficients; and every bad input refused with the item named.

#include <post/core/counter_random.hpp>
#include <post/dynamics/flight_control_system.hpp>
#include <post/planet.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <doctest/doctest.h>

namespace {

using Models =
    post::ModelSet<post::Engines<post::RocketEngine>, post::Aerodynamics<>, post::Steering<post::SteeringPolynomial>,
                   post::HeatRates<>, post::Integrators<post::FixedStepRk4>>;
using Vacuum = post::NoAtmosphere<>;
using Stage = post::Stage<double, Models>;
using B = post::Vector3<post::Body>;
using Jet = post::ReactionJet<>;
using Dynamic = Eigen::MatrixXd;

const post::Planet<> kEarth = post::planets::spherical_earth();
/// Far from the Earth (10^9 m), where gravity's gradient does not disturb a few seconds' flight.
const post::LaunchSite<> kDeepSpace{0.0, 0.0, 1.0e9, 0.0};
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class Control>
using Controlled = post::RigidBodySimulator<Vacuum, post::PointMassGravity<>, post::NoWind<>, Models, Control>;

template <class Control>
Controlled<Control> simulator(const Control& control, const post::RigidBodyStart<>& start = {}) {
  return Controlled<Control>(kEarth, Vacuum(), kDeepSpace, post::PointMassGravity<>(kEarth.gravitational_parameter),
                             post::NoWind<>(), start, control);
}

/// 1000 kg of structure and 100 kg of jet propellant, I = diag(100, 200, 250) kg m^2.
Stage spacecraft() {
  return {1000.0, 100.0, {}, std::nullopt, post::MassProperties<>({}, post::inertia_tensor(100.0, 200.0, 250.0))};
}

post::PhaseInput<double, Models> hold(double duration, double step) {
  return {.name = "hold",
          .stage = spacecraft(),
          .pitch = post::SteeringPolynomial<>{0.0, {}},
          .yaw = post::SteeringPolynomial<>{0.0, {}},
          .roll = post::SteeringPolynomial<>{0.0, {}},
          .step = step,
          .end = {"time", duration}};
}

/// Integrates one actuator alone under the constant command `c` by RK4 for `duration` s.
post::ActuatorRates<double> fly_actuator(const post::Actuator<>& a, double c, double duration, double h) {
  double d = 0.0, v = 0.0;
  for (double t = 0.0; t < duration - 0.5 * h; t += h) {
    const auto k1 = a.rates(c, d, v);
    const auto k2 = a.rates(c, d + 0.5 * h * k1.position, v + 0.5 * h * k1.rate);
    const auto k3 = a.rates(c, d + 0.5 * h * k2.position, v + 0.5 * h * k2.rate);
    const auto k4 = a.rates(c, d + h * k3.position, v + h * k3.rate);
    d += h / 6.0 * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
    v += h / 6.0 * (k1.rate + 2.0 * k2.rate + 2.0 * k3.rate + k4.rate);
  }
  return {d, v};
}

/// Four proportional jets making pitch couples of 2 F L about y_B: jets 1 and 2 pitch up, 3 and
/// 4 down, each pair at x = -L and +L firing along z, with valves of time constant `tau`.
std::array<post::Effector<>, 4> pitch_jets(double thrust, double arm, double tau) {
  const post::Actuator<> valve{.time_constant = tau, .minimum = 0.0, .maximum = 1.0};
  const auto jet = [&](double x, double z) { return Jet{B(x, 0.0, 0.0), B(0.0, 0.0, z), thrust, 220.0}; };
  return {post::Effector<>{jet(-arm, 1.0), valve}, post::Effector<>{jet(arm, -1.0), valve},
          post::Effector<>{jet(-arm, -1.0), valve}, post::Effector<>{jet(arm, 1.0), valve}};
}

Dynamic pitch_mixing() {
  Dynamic m(4, 3);
  m << 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, -1, 0;
  return m;
}

}  // namespace

TEST_CASE("an actuator lags its command as the first- and second-order closed forms say, within its limits") {
  const post::Actuator<> first{.time_constant = 0.05};
  for (const double t : {0.01, 0.05, 0.2})
    CHECK(fly_actuator(first, 0.1, t, 1e-4).position ==
          doctest::Approx(0.1 * (1.0 - std::exp(-t / 0.05))).epsilon(1e-9));
  // Rate limited: a command far away is approached at the limit.
  const post::Actuator<> slow{.time_constant = 0.05, .rate_limit = 0.5};
  CHECK(fly_actuator(slow, 1.0, 0.4, 1e-4).position == doctest::Approx(0.2).epsilon(1e-9));
  // Stopped: a command past the stop drives it to the stop.
  const post::Actuator<> stopped{.time_constant = 0.05, .minimum = -0.3, .maximum = 0.2};
  CHECK(fly_actuator(stopped, 1.0, 2.0, 1e-3).position == doctest::Approx(0.2).epsilon(1e-12));
  CHECK(fly_actuator(stopped, -1.0, 2.0, 1e-3).position == doctest::Approx(-0.3).epsilon(1e-12));
  // Second order: d(t) = c (1 - e^(-zeta w t) (cos w_d t + zeta w / w_d sin w_d t)).
  const double w = 30.0, zeta = 0.5, wd = w * std::sqrt(1.0 - zeta * zeta);
  const post::Actuator<> second{.order = post::ActuatorOrder::second, .natural_frequency = w, .damping_ratio = zeta};
  for (const double t : {0.03, 0.1, 0.3}) {
    const double expected =
        0.1 * (1.0 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t)));
    CHECK(fly_actuator(second, 0.1, t, 1e-4).position == doctest::Approx(expected).epsilon(1e-8));
  }
  // Its overshoot stops at the stop; its speed stops growing at the rate limit.
  const post::Actuator<> stop2{.order = post::ActuatorOrder::second,
                               .natural_frequency = w,
                               .damping_ratio = 0.2,
                               .rate_limit = 1.0,
                               .maximum = 0.1};
  double peak = 0.0, fastest = 0.0;
  for (double t = 0.01; t < 0.5; t += 0.01) {
    const auto s = fly_actuator(stop2, 0.1, t, 1e-4);
    peak = std::max(peak, s.position);
    fastest = std::max(fastest, s.rate);
  }
  CHECK(peak < 0.1 + 1e-4);  // one step's travel at most past the stop
  CHECK(fastest < 1.0 + 1e-2);
}

TEST_CASE("a reaction jet through the centre of mass flies the rocket equation and turns nothing") {
  // One jet at the centre of mass firing along x_B at its trim level 1 (no channel mixed onto it).
  const double thrust = 500.0, isp = 200.0, duration = 10.0;
  const post::FlightControlSystem<1> control(
      {B(), B()}, {post::Effector<>{Jet{B(), B(2.0, 0.0, 0.0), thrust, isp}, {.minimum = 0.0, .maximum = 1.0}, 1.0}},
      Dynamic::Zero(1, 3));
  const auto lit = simulator(control).run({hold(duration, 0.01)});
  const auto dark =
      simulator(post::FlightControlSystem<1>(
                    {B(), B()},
                    {post::Effector<>{Jet{B(), B(1.0, 0.0, 0.0), thrust, isp}, {.minimum = 0.0, .maximum = 1.0}}},
                    Dynamic::Zero(1, 3)))
          .run({hold(duration, 0.01)});
  const double m0 = 1100.0, m1 = m0 - thrust * duration / (isp * post::kStandardGravity);
  CHECK(lit.final.state.mass == doctest::Approx(m1).epsilon(1e-12));
  CHECK(dark.final.state.mass == doctest::Approx(m0).epsilon(1e-15));
  const double dv = (lit.final.state.velocity - dark.final.state.velocity).norm();
  CHECK(dv == doctest::Approx(isp * post::kStandardGravity * std::log(m0 / m1)).epsilon(1e-9));
  CHECK(lit.final.state.body_rates.norm() < 1e-15);
  CHECK(lit.final.variables.reaction_control_thrust == doctest::Approx(thrust));
  CHECK(lit.final.variables.sensed_acceleration == doctest::Approx(thrust / m1).epsilon(1e-12));
  // With 1 kg of propellant the jet runs dry after 3.9 s: firing on is an error, not a lighter structure.
  auto dry = hold(duration, 0.01);
  dry.stage->propellant_mass = 1.0;
  CHECK_THROWS_WITH_AS(simulator(control).run({dry}), doctest::Contains("jets have burned the stage's propellant"),
                       post::DomainError);
}

TEST_CASE("jet couples under attitude and rate feedback make the second-order loop their gains say") {
  // M_y = 2 F L u with u = K_phi phi - K_omega q: w_n^2 = 2 F L K_phi / I_yy, 2 zeta w_n = 2 F L K_omega / I_yy.
  const double thrust = 10.0, arm = 1.0, iyy = 200.0, wn = 2.0, zeta = 0.5, phi0 = 0.02;
  const double gain = 2.0 * thrust * arm / iyy;
  const post::AttitudeRateLaw<> law{B(0.0, wn * wn / gain, 0.0), B(0.0, 2.0 * zeta * wn / gain, 0.0)};
  const post::FlightControlSystem<4> control(law, pitch_jets(thrust, arm, 1e-3), pitch_mixing());
  const auto result = simulator(control, {.pitch = phi0}).run({hold(4.0, 2e-4)});
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  double worst = 0.0, peak_command = 0.0;
  for (const auto& s : result.samples) {
    const double t = s.variables.time;
    const double expected = phi0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(s.variables.attitude_error - std::abs(expected)));
    peak_command = std::max(peak_command, std::abs(s.variables.pitch_command));
  }
  MESSAGE("largest departure from the ideal loop: " << worst / phi0 << " of the step, with 1 ms valves");
  CHECK(peak_command < 1.0);              // the jets never saturated: the loop stayed linear
  CHECK(worst < 2.0 * wn * 1e-3 * phi0);  // the valves' lag, w_n tau, is all that separates them
  CHECK(worst > 0.0);
  CHECK(result.final.state.mass < 1100.0);                     // the jets burned propellant
  CHECK(std::abs(result.final.state.body_rates.x()) < 1e-15);  // pure couples about y turn nothing else
}

TEST_CASE("a rate gyro's bias offsets the held attitude by K_omega b / K_phi; its noise is as deviant as asked") {
  const double thrust = 10.0, arm = 1.0, iyy = 200.0, wn = 2.0, zeta = 0.7, bias = 0.002;
  const double gain = 2.0 * thrust * arm / iyy, kp = wn * wn / gain, kd = 2.0 * zeta * wn / gain;
  const post::AttitudeRateLaw<> law{B(0.0, kp, 0.0), B(0.0, kd, 0.0)};
  const post::RateGyro<> gyro{.bias = B(0.0, bias, 0.0)};
  const post::FlightControlSystem<4, double, post::RateGyro<>> control(law, pitch_jets(thrust, arm, 1e-3),
                                                                       pitch_mixing(), gyro);
  const auto result = simulator(control).run({hold(10.0, 1e-3)});
  CHECK(result.final.variables.attitude_error == doctest::Approx(kd * bias / kp).epsilon(1e-4));

  // Noise: the deviation asked for, held over each sample, the same at every call.
  const post::RateGyro<> noisy{.noise = B(1e-3, 2e-3, 3e-3), .sample_period = 0.01, .seed = 7};
  const int n = 20000;
  std::array<double, 3> sum{}, squares{};
  for (int k = 0; k < n; ++k) {
    const B m = noisy(0.01 * k + 0.005, B());
    CHECK(noisy(0.01 * k + 0.009, B()).components() == m.components());
    for (int i = 0; i < 3; ++i) {
      sum[i] += m.components()[i];
      squares[i] += m.components()[i] * m.components()[i];
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double sigma = 1e-3 * (i + 1);
    CHECK(std::abs(sum[i] / n) < 4.0 * sigma / std::sqrt(n));
    CHECK(std::sqrt(squares[i] / n) == doctest::Approx(sigma).epsilon(0.03));  // 4 deviations of the estimate's
  }
  // A sample period too short for the time to index is an error, not an overflow.
  const post::RateGyro<> fine{.sample_period = 1e-300};
  CHECK_THROWS_WITH_AS(fine(1.0, B()), doctest::Contains("past 2^62"), post::DomainError);
  // A noisy run is reproducible, and another seed flies another run.
  using Noisy = post::FlightControlSystem<4, double, post::RateGyro<>>;
  const auto fly = [&](std::uint64_t seed) {
    const post::RateGyro<> g{.noise = B(0.0, 1e-3, 0.0), .sample_period = 0.01, .seed = seed};
    return simulator(Noisy(law, pitch_jets(thrust, arm, 1e-3), pitch_mixing(), g)).run({hold(2.0, 1e-3)}).final.state;
  };
  CHECK(fly(3).attitude == fly(3).attitude);
  CHECK(fly(3).attitude != fly(4).attitude);
}

TEST_CASE("the counter-based draws are uniform in (0, 1) and depend on seed and counter alone") {
  CHECK(post::counter_uniform(1, 2) == post::counter_uniform(1, 2));
  CHECK(post::counter_uniform(1, 2) != post::counter_uniform(2, 2));
  double lowest = 1.0, highest = 0.0, mean = 0.0;
  for (std::uint64_t k = 0; k < 100000; ++k) {
    const double u = post::counter_uniform(42, k);
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
    mean += u / 100000.0;
  }
  CHECK(lowest > 0.0);
  CHECK(highest < 1.0);
  CHECK(std::abs(mean - 0.5) < 4.0 * std::sqrt(1.0 / 12.0 / 100000.0));
}

TEST_CASE("a surface's deflection is the dictionary variable its moment coefficient term reads") {
  // C_m = C_m_delta delta_e with the elevator held at its trim, 5 deg; flying through air.
  const double cm_delta = -0.01, trim = 0.0872664626;
  using Air = post::UsStandard1962<>;
  using Flown =
      post::RigidBodySimulator<Air, post::PointMassGravity<>, post::NoWind<>, Models, post::FlightControlSystem<1>>;
  const post::FlightControlSystem<1> control(
      {B(), B()}, {post::Effector<>{post::ControlSurface::elevator, {.minimum = -0.5, .maximum = 0.5}, trim}},
      Dynamic::Zero(1, 3));
  Stage glider = spacecraft();
  glider.moments =
      post::AerodynamicMoments<>(10.0, {2.0, 1.0, 2.0}, B(), {},
                                 {post::CoefficientTerm<>{post::Table<0>(cm_delta), {}, "elevator_deflection"}}, {});
  const Flown flown(kEarth, Air(), post::LaunchSite<>{0.0, 0.0, 10000.0, 0.0, 200.0},
                    post::PointMassGravity<>(kEarth.gravitational_parameter), post::NoWind<>(),
                    post::RigidBodyStart<>{}, control);
  auto phase = hold(0.1, 0.01);
  phase.stage = glider;
  const auto result = flown.run({phase});
  const auto& first = result.samples.front().variables;
  CHECK(first.elevator_deflection == doctest::Approx(trim).epsilon(1e-15));
  CHECK(first.aileron_deflection == 0.0);
  CHECK(first.pitch_moment_coefficient == doctest::Approx(cm_delta * trim).epsilon(1e-15));
  CHECK(std::isnan(first.reaction_control_thrust) == false);
}

/// A 15 t rocket of 100 kN (Isp 300 s) whose engine's gimbal point is 5 m behind the centre of
/// mass, pitched `incidence` (rad); I = diag(1e4, 5e4, 5e4) kg m^2.
Stage gimbaled_rocket(double incidence = 0.0) {
  post::RocketEngine<> engine{1.0e5, 300.0, 0.0, incidence};
  engine.gimbal_point = B(-5.0, 0.0, 0.0);
  return {1.0e4, 5.0e3, {engine}, std::nullopt, post::MassProperties<>({}, post::inertia_tensor(1.0e4, 5.0e4, 5.0e4))};
}

TEST_CASE("an engine gimbal held at a deflection flies what the engine pitched by that incidence flies") {
  const double delta = 0.05;
  const post::Actuator<> gimbal_actuator{.minimum = -0.2, .maximum = 0.2};
  const post::FlightControlSystem<1> gimbaled(
      {B(), B()}, {post::Effector<>{post::EngineGimbal{0, post::GimbalAxis::pitch}, gimbal_actuator, delta}},
      Dynamic::Zero(1, 3));
  const post::FlightControlSystem<1> fixed({B(), B()}, {post::Effector<>{post::ControlSurface::flap, {}}},
                                           Dynamic::Zero(1, 3));
  auto burn = hold(10.0, 0.01);
  burn.stage = gimbaled_rocket();
  const auto a = simulator(gimbaled).run({burn});
  burn.stage = gimbaled_rocket(delta);
  const auto b = simulator(fixed).run({burn});
  CHECK((a.final.state.velocity - b.final.state.velocity).norm() < 1e-9 * b.final.state.velocity.norm());
  CHECK((a.final.state.body_rates - b.final.state.body_rates).norm() < 1e-12);
  CHECK(std::abs(b.final.state.body_rates.y()) > 1e-3);  // the deflected thrust does pitch the body
  CHECK(a.final.state.mass == doctest::Approx(b.final.state.mass).epsilon(1e-15));
}

TEST_CASE("thrust vector control under attitude and rate feedback makes the second-order loop its gains say") {
  // M_y = -L F sin(delta) with delta = -u: w_n^2 = L F K_phi / I_yy for small deflections.
  const double thrust = 1.0e5, arm = 5.0, iyy = 5.0e4, wn = 2.0, zeta = 0.7, phi0 = 0.01;
  const double power = arm * thrust / iyy;
  const post::AttitudeRateLaw<> law{B(0.0, wn * wn / power, 0.0), B(0.0, 2.0 * zeta * wn / power, 0.0)};
  Dynamic mixing(1, 3);
  mixing << 0.0, -1.0, 0.0;
  const post::FlightControlSystem<1> tvc(
      law,
      {post::Effector<>{post::EngineGimbal{0, post::GimbalAxis::pitch},
                        {.time_constant = 1e-3, .rate_limit = 1.0, .minimum = -0.1, .maximum = 0.1}}},
      mixing);
  auto burn = hold(4.0, 2e-4);
  burn.stage = gimbaled_rocket();
  const auto result = simulator(tvc, {.pitch = phi0}).run({burn});
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  double worst = 0.0;
  for (const auto& s : result.samples) {
    const double t = s.variables.time;
    const double expected = phi0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(s.variables.attitude_error - std::abs(expected)));
  }
  MESSAGE("largest departure from the ideal loop: " << worst / phi0 << " of the step");
  CHECK(worst < 2.0 * wn * 1e-3 * phi0);  // the actuator's lag w_n tau and sin(delta) ~ delta
  CHECK(worst > 0.0);
}

TEST_CASE("bad flight control input is refused with the item named") {
  const auto jets = pitch_jets(10.0, 1.0, 1e-3);
  const post::AttitudeRateLaw<> law{B(1, 1, 1), B(1, 1, 1)};
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<4>(law, jets, Dynamic::Zero(3, 4)),
                       doctest::Contains("the mixing matrix is 3 x 4 for 4 effectors"), post::InputError);
  auto bad = jets;
  bad[2].actuator.rate_limit = -1.0;
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<4>(law, bad, pitch_mixing()),
                       doctest::Contains("effector 3's actuator has"), post::InputError);
  bad = jets;
  bad[0].actuator.maximum = 2.0;
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<4>(law, bad, pitch_mixing()),
                       doctest::Contains("effector 1 is a reaction jet whose actuator's stops leave [0, 1]"),
                       post::InputError);
  bad = jets;
  bad[1].trim = 1.5;
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<4>(law, bad, pitch_mixing()),
                       doctest::Contains("effector 2's trim 1.5 is outside"), post::InputError);
  bad = jets;
  std::get<Jet>(bad[3].drives).thrust = 0.0;
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<4>(law, bad, pitch_mixing()),
                       doctest::Contains("effector 4 (a reaction jet) has thrust 0"), post::InputError);
  const post::Effector<> elevator{post::ControlSurface::elevator, {}};
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<2>(law, {elevator, elevator}, Dynamic::Zero(2, 3)),
                       doctest::Contains("effector 2 drives the elevator_deflection that effector 1 drives"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(
      post::FlightControlSystem<1>(post::AttitudeRateLaw<>{B(kInf, 0, 0), B()}, {elevator}, Dynamic::Zero(1, 3)),
      doctest::Contains("gains are not finite"), post::InputError);
  CHECK_THROWS_WITH_AS((post::FlightControlSystem<1, double, post::RateGyro<>>(
                           law, {elevator}, Dynamic::Zero(1, 3), post::RateGyro<>{.noise = B(-1.0, 0.0, 0.0)})),
                       doctest::Contains("the rate gyro has"), post::InputError);
  const post::Effector<> pitch_gimbal{post::EngineGimbal{0, post::GimbalAxis::pitch}, {}};
  CHECK_THROWS_WITH_AS(post::FlightControlSystem<2>(law, {pitch_gimbal, pitch_gimbal}, Dynamic::Zero(2, 3)),
                       doctest::Contains("effector 2 gimbals engine 1 about the axis that effector 1 does"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(
      post::FlightControlSystem<1>(law, {post::Effector<>{post::EngineGimbal{15, post::GimbalAxis::pitch}, {}}},
                                   Dynamic::Zero(1, 3)),
      doctest::Contains("at most 15 engines"), post::InputError);
  auto burn = hold(1.0, 0.01);
  burn.stage = gimbaled_rocket();
  CHECK_THROWS_WITH_AS(
      simulator(post::FlightControlSystem<1>(law, {post::Effector<>{post::EngineGimbal{1, post::GimbalAxis::yaw}, {}}},
                                             Dynamic::Zero(1, 3)))
          .run({burn}),
      doctest::Contains("gimbals engine 2, which the phase's stage does not have"), post::InputError);
  const post::Actuator<> unordered{.minimum = 1.0, .maximum = -1.0};
  CHECK_THROWS_WITH_AS(unordered.validate("the flap's actuator"), doctest::Contains("stops [1, -1]"), post::InputError);
}
