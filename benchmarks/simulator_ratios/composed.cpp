// The composed side of simulator_ratios: the library's simulators, flown step by step with RK4
// over their right-hand sides (the first stage of the sample ascent, a torque-free rigid body).

#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory.hpp>

#include <algorithm>
#include <array>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "../../examples/sample_ascent_case.hpp"
#include "cases.hpp"

namespace sim_bench {
namespace {

constexpr double kPitchRate = -0.4 * 3.14159265358979323846 / 180.0;  // rad/s

/// A simulator with its first phase's data in force and its initial state.
template <class Simulator>
struct Case {
  Simulator simulator;
  typename Simulator::PhaseData phase;
  typename Simulator::State start;
};

/// The first stage of the sample ascent in the simulator of model set `Models`.
template <class Models>
const Case<sample_ascent::SimulatorOf<double, Models>>& ascent() {
  static const auto instance = [] {
    Case<sample_ascent::SimulatorOf<double, Models>> c{sample_ascent::simulator<double, Models>(), {}, {}};
    c.phase = c.simulator.first_phase({.stage = sample_ascent::first_stage<double, Models>(),
                                       .pitch = post::SteeringPolynomial<>{0.0, {kPitchRate, 0.0, 0.0}},
                                       .end = {"time", kSteps * kStep3}},
                                      c.start);
    return c;
  }();
  return instance;
}

/// No engines, aerodynamics or heating: the rigid body moves under gravity alone.
using RigidModels =
    post::ModelSet<post::Engines<>, post::Aerodynamics<>, post::HeatRates<>, post::Integrators<post::FixedStepRk4>>;
using RigidSimulator =
    post::RigidBodySimulator<post::NoAtmosphere<>, post::PointMassGravity<>, post::NoWind<>, RigidModels>;

Eigen::Matrix3d inertia() {
  Eigen::Matrix3d i;
  i << 1200.0, -50.0, 30.0, -50.0, 2000.0, -20.0, 30.0, -20.0, 2600.0;
  return i;
}

/// A body off its principal axes, turning mostly about its intermediate axis, in a 400 km orbit.
const Case<RigidSimulator>& rigid() {
  static const auto instance = [] {
    const auto earth = post::planets::spherical_earth();
    Case<RigidSimulator> c{
        RigidSimulator(earth, post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 4.0e5, 0.5, 7000.0, 0.0, 1.0},
                       post::PointMassGravity<>(earth.gravitational_parameter), post::NoWind<>(),
                       post::RigidBodyStart<>{.body_rates = post::Vector3<post::Body>(0.05, 0.6, -0.08)}),
        {},
        {}};
    c.phase = c.simulator.first_phase(
        {.stage =
             post::Stage<double, RigidModels>{1000.0, 0.0, {}, std::nullopt, post::MassProperties<>({}, inertia())},
         .end = {"time", kSteps * kStep6}},
        c.start);
    return c;
  }();
  return instance;
}

Ascent to_array(const post::State3<>& s) {
  return {s.position.x(), s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z(), s.mass};
}
post::State3<> from_array(const Ascent& a) {
  return {post::Vector3<post::Eci>(a[0], a[1], a[2]), post::Vector3<post::Eci>(a[3], a[4], a[5]), a[6]};
}

template <class Simulator>
typename Simulator::State rk4_loop(const Case<Simulator>& c, double step) {
  const auto rhs = [&](double t, const typename Simulator::State& x) { return c.simulator.derivative(c.phase, t, x); };
  typename Simulator::State x = c.start;
  for (int k = 0; k < kSteps; ++k)
    x = post::rk4_step(rhs, k * step, x, step);
  return x;
}

}  // namespace

AscentData ascent_data() {
  static const post::PostStandard1962<> atmosphere;
  const auto& c = ascent<sample_ascent::Models>();
  const auto planet = post::planets::spherical_earth();
  const auto& engine = c.phase.stage.engines.front();
  AscentData d{planet.gravitational_parameter,
               planet.equatorial_radius,
               planet.polar_radius,
               planet.rotation_rate,
               {},
               kPitchRate,
               &atmosphere,
               &*c.phase.stage.aerodynamics,
               engine.vacuum_thrust,
               engine.exit_area,
               engine.mass_flow(1.0)};
  const auto C = c.simulator.dynamics().environment().launch_frame().matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      d.launch[i][j] = C(i, j);
  return d;
}

Ascent ascent_start() {
  return to_array(ascent<sample_ascent::Models>().start);
}
Ascent composed_ascent() {
  return to_array(rk4_loop(ascent<sample_ascent::Models>(), kStep3));
}
Ascent composed_general_ascent() {
  return to_array(rk4_loop(ascent<post::AllModels>(), kStep3));
}

Ascent odeint_ascent() {
  const auto& c = ascent<sample_ascent::Models>();
  boost::numeric::odeint::runge_kutta4<Ascent> stepper;
  const auto system = [&](const Ascent& x, Ascent& dx, double t) {
    dx = to_array(c.simulator.derivative(c.phase, t, from_array(x)));
  };
  Ascent x = to_array(c.start);
  for (int k = 0; k < kSteps; ++k)
    stepper.do_step(system, x, k * kStep3, kStep3);
  return x;
}

RigidData rigid_data() {
  RigidData d{post::planets::spherical_earth().gravitational_parameter, {}, {}};
  const Eigen::Matrix3d i = inertia(), inverse = i.inverse();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      d.inertia[r][k] = i(r, k);
      d.inverse[r][k] = inverse(r, k);
    }
  }
  return d;
}

Rigid rigid_start() {
  const auto c = rigid().start.components();
  Rigid a{};
  std::copy(c.begin(), c.end(), a.begin());
  return a;
}

Rigid composed_rigid() {
  const auto c = rk4_loop(rigid(), kStep6).components();
  Rigid a{};
  std::copy(c.begin(), c.end(), a.begin());
  return a;
}

}  // namespace sim_bench
