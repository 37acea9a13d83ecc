// The seed's Example 6 (sixdof_entry_case.hpp): the Space Shuttle entry in 6DOF from Figure 39's
// deck, its guidance, entry autopilot, effectors, aerodynamics and mass properties.
#include "../sixdof_entry_case.hpp"

#include "../english_units.hpp"

#include <post/dynamics/flight_control_system.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/trajectory/simulation.hpp>
#include <post/vehicle/coefficient_aerodynamics.hpp>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <variant>
#include <vector>

namespace example::sixdof_entry {
namespace {

using english::kFoot;
using english::kPoundForce;
using english::kPoundMass;
using english::kSquareFoot;
const double kSlugFoot2 = english::kUnits.kilograms_per_slug() * kSquareFoot;  // kg m^2
constexpr double kDegree = std::numbers::pi / 180.0;

using Models = post::ModelSet<post::Engines<>, post::Aerodynamics<post::CoefficientAerodynamics>,
                              post::Steering<post::SteeringPolynomial, post::SteeringTable>, post::HeatRates<>,
                              post::Integrators<post::FixedStepRk4>>;
/// Elevator, aileron, and the aft yaw jets firing to yaw right and left.
using Control = post::FlightControlSystem<4>;
using Simulator =
    post::RigidBodySimulator<post::UsStandard1962<>, post::PointMassGravity<>, post::NoWind<>, Models, Control>;
using SteeredSimulator =
    post::Simulator<post::UsStandard1962<>, post::PointMassGravity<>, post::NoWind<>, post::NoGuidance, Models>;
using Stage = post::Stage<double, Models>;
using B = post::Vector3<post::Body>;
using Term = post::CoefficientTerm<>;

/// Figure 39's gravity: MU = 1.407662686e16 ft^3/s^2, RE = 20 902 910 ft, OMEGA = 7.29211515e-5
/// rad/s, a sphere (NPC(16) = 1).
post::Planet<> deck_earth() {
  const double re = 20902910.0 * kFoot, mu = 1.407662686e16 * kFoot * kFoot * kFoot;
  return {"spherical Earth (seed Figure 39: MU, RE, OMEGA)", re, re, mu, 0.0, 0.0, 0.0, 7.29211515e-5};
}

/// Figure 39's initial conditions: ALTITO, GCLAT, LONG, VELR, GAMMAR, AZVELR at TIME = 1500 s, the
/// launch frame's azimuth AZL.
post::LaunchSite<> entry_state() {
  return {.geocentric_latitude = 39.500882 * kDegree,
          .longitude = -121.21400 * kDegree,
          .altitude = 152488.89 * kFoot,
          .azimuth = 153.94194 * kDegree,
          .relative_speed = 8734.5313 * kFoot,
          .relative_flight_path_angle = -0.52896275 * kDegree,
          .relative_heading = 153.94194 * kDegree,
          .time = kStartTime};
}

/// Figure 39's attitude: the relative Euler angles YAWR, PITR, ROLR, at rest relative to the
/// Earth (ROLBD = PITBD = YAWBD = 0).
post::RigidBodyStart<> entry_attitude() {
  return {.angles = post::AttitudeAngles::relative_euler,
          .roll = 56.46 * kDegree,
          .yaw = 178.88212 * kDegree,
          .pitch = 17.370592 * kDegree,
          .rates = post::StartRates::planet_relative};
}

/// The lift and drag of Betts's Shuttle model (Practical Methods for Optimal Control, 2nd ed.,
/// SIAM 2010, sec. 6.1): C_L = -0.20704 + 0.029244 a, C_D = 0.07854 - 0.61592e-2 a + 0.621408e-3 a^2
/// (a in deg), tabulated every 5 deg and interpolated by cubics (exact for these polynomials).
/// The side force C_Y = -0.0175 beta/deg and the moments are a plausible model, not published
/// data: static stability in pitch about the 30 deg trim (C_m_alpha -0.001/deg), in roll and yaw
/// (C_l_beta -0.001/deg, C_n_beta +0.0005/deg), the elevons' effectiveness (C_m_de -0.004/deg,
/// C_l_da 0.001/deg with adverse yaw C_n_da -0.0002/deg) and rate damping (C_lp -0.3, C_mq -2,
/// C_nr -0.5), all about the centre of mass.
Stage orbiter() {
  std::vector<double> alpha, lift, drag;
  for (double a = -10.0; a <= 60.0; a += 5.0) {
    alpha.push_back(a * kDegree);
    lift.push_back(-0.20704 + 0.029244 * a);
    drag.push_back(0.07854 - 0.61592e-2 * a + 0.621408e-3 * a * a);
  }
  const post::TableOptions<> cubic{.interpolation = post::Interpolation::cubic};
  const double area = 2690.0 * kSquareFoot;
  const auto per_degree = [](double c) { return post::Table<0>(c / kDegree); };
  post::CoefficientAerodynamics<> forces(post::CoefficientAxes::wind, area,
                                         {Term{post::Table<1>(alpha, drag, cubic), {"angle_of_attack"}, ""}},
                                         {Term{post::Table<1>(alpha, lift, cubic), {"angle_of_attack"}, ""}},
                                         {Term{per_degree(-0.0175), {}, "sideslip_angle"}});
  post::AerodynamicMoments<> moments(
      area, {78.05666667 * kFoot, 39.5666667 * kFoot, 78.05666667 * kFoot}, B(),
      {Term{per_degree(-0.001), {}, "sideslip_angle"}, Term{per_degree(0.001), {}, "aileron_deflection"},
       Term{post::Table<0>(-0.3), {}, "nondimensional_roll_rate"}},
      {Term{post::Table<0>(0.001 * 30.0), {}, ""}, Term{per_degree(-0.001), {}, "angle_of_attack"},
       Term{per_degree(-0.004), {}, "elevator_deflection"},
       Term{post::Table<0>(-2.0), {}, "nondimensional_pitch_rate"}},
      {Term{per_degree(0.0005), {}, "sideslip_angle"}, Term{per_degree(-0.0002), {}, "aileron_deflection"},
       Term{post::Table<0>(-0.5), {}, "nondimensional_yaw_rate"}});
  // WGTSG = 182 986 lb, of it 1 000 lb the yaw jets' propellant (no engine burns).
  // Inertia of an entry orbiter (plausible, slug ft^2): Ixx 1.0e6, Iyy 7.0e6, Izz 7.3e6, Ixz 1.8e5.
  return {181986.0 * kPoundMass,
          1000.0 * kPoundMass,
          {},
          std::move(forces),
          post::MassProperties<>({}, post::inertia_tensor(1.0e6 * kSlugFoot2, 7.0e6 * kSlugFoot2, 7.3e6 * kSlugFoot2,
                                                          0.0, 1.8e5 * kSlugFoot2, 0.0)),
          std::move(moments)};
}

/// The entry autopilot: attitude and rate feedback per channel, the commanded attitude's rate fed
/// forward (roll and pitch in rad of surface
/// deflection per rad and per rad/s, yaw in jet firing level), each loop's gains from its control
/// power at the start (q = 118 lb/ft^2) for a natural frequency of about 1.5 rad/s in roll and
/// pitch and 0.5 rad/s in yaw, damping 0.7. The elevons through actuators of 50 ms, 20 deg/s
/// (elevator stops -35 and +20 deg, aileron +-10 deg); the aft yaw jets, three of 870 lbf on each
/// side at 33 ft behind the centre of mass, on/off through 50 ms valves (Isp 289 s).
Control entry_autopilot() {
  const post::AttitudeRateLaw<> law{B(1.6, 5.0, 20.0), B(1.5, 5.0, 60.0)};
  const post::Actuator<> elevator{
      .time_constant = 0.05, .rate_limit = 20.0 * kDegree, .minimum = -35.0 * kDegree, .maximum = 20.0 * kDegree};
  const post::Actuator<> aileron{
      .time_constant = 0.05, .rate_limit = 20.0 * kDegree, .minimum = -10.0 * kDegree, .maximum = 10.0 * kDegree};
  const post::Actuator<> valve{.time_constant = 0.05, .minimum = 0.0, .maximum = 1.0};
  const double arm = -33.0 * kFoot, thrust = 3.0 * 870.0 * kPoundForce, isp = 289.0;
  // A jet firing along -y_B at the tail yaws the nose right (+z_B): (r x F)_z = r_x F_y.
  const post::ReactionJet<> yaw_right{B(arm, 0.0, 0.0), B(0.0, -1.0, 0.0), thrust, isp, post::JetFiring::on_off};
  const post::ReactionJet<> yaw_left{B(arm, 0.0, 0.0), B(0.0, 1.0, 0.0), thrust, isp, post::JetFiring::on_off};
  Eigen::MatrixXd mixing(4, 3);
  // Nose up (positive pitch channel) is trailing edge up (negative elevator).
  mixing << 0.0, -1.0, 0.0,  //
      1.0, 0.0, 0.0,         //
      0.0, 0.0, 1.0,         //
      0.0, 0.0, -1.0;
  return Control(law,
                 {post::Effector<>{post::ControlSurface::elevator, elevator},
                  post::Effector<>{post::ControlSurface::aileron, aileron}, post::Effector<>{yaw_right, valve},
                  post::Effector<>{yaw_left, valve}},
                 mixing, post::PerfectRateSensor{}, post::CommandRate::fed_forward);
}

/// The guidance: angle of attack from the deck's 30.4 deg at the start's speed down to 14 deg at
/// the terminal area's, linear in speed; bank from the deck's 52.7 deg right, reversed to the left at 1600 s and
/// back to 40 deg right at 1700 s, at 5 deg/s.
post::SteeringTable<> alpha_schedule() {
  return {post::Table<1>({kTerminalSpeedFps * kFoot, 8734.5313 * kFoot}, {14.0 * kDegree, 30.4 * kDegree}),
          "relative_speed"};
}
post::SteeringTable<> bank_schedule() {
  const double b = 52.7;
  return {post::Table<1>({kStartTime, 1600.0, 1600.0 + 2.0 * b / 5.0, 1700.0, 1700.0 + (b + 40.0) / 5.0, 2000.0},
                         std::vector<double>{b * kDegree, b * kDegree, -b * kDegree, -b * kDegree, 40.0 * kDegree,
                                             40.0 * kDegree}),
          "time"};
}

/// The entry's one phase: the guidance's angles, RK4 at `step`, to the terminal area's speed.
post::PhaseInput<double, Models> entry_phase(double step) {
  return {.name = "entry",
          .stage = orbiter(),
          .attitude = post::AttitudeAngles::aerodynamic,
          .pitch = alpha_schedule(),
          .yaw = post::SteeringPolynomial<>{0.0, {}},
          .roll = bank_schedule(),
          .step = step,
          .end = {"relative_speed", kTerminalSpeedFps * kFoot}};
}

post::SimulationOptions deck_options(double sample_interval) {
  post::SimulationOptions options;
  options.max_time = 2000.0;  // MAXTIM
  options.sample_interval = sample_interval;
  return options;
}

/// A logged point of sample `s` (the yaw jets' signed thrust `yaw_jets`, lbf), the commands from
/// the guidance's `alpha` and `bank` schedules.
template <class Sample>
Point point(const Sample& s, double yaw_jets, const post::SteeringTable<>& alpha, const post::SteeringTable<>& bank) {
  const auto& v = s.variables;
  const double psf = kPoundForce / kSquareFoot;
  return {v.time,
          v.altitude / kFoot,
          v.relative_speed / kFoot,
          v.mach,
          v.dynamic_pressure / psf,
          v.geocentric_latitude / kDegree,
          v.longitude / kDegree,
          v.angle_of_attack / kDegree,
          alpha.table(v.relative_speed) / kDegree,
          v.sideslip_angle / kDegree,
          v.bank_angle / kDegree,
          bank.table(v.time) / kDegree,
          v.body_roll_rate / kDegree,
          v.body_pitch_rate / kDegree,
          v.body_yaw_rate / kDegree,
          v.attitude_error / kDegree,
          v.elevator_deflection / kDegree,
          v.aileron_deflection / kDegree,
          yaw_jets,
          v.weight / kPoundForce};
}

}  // namespace

Flight fly(double step, double sample_interval) {
  const post::Planet<> earth = deck_earth();
  const Control control = entry_autopilot();
  const Simulator simulator(earth, post::UsStandard1962<>(), entry_state(),
                            post::PointMassGravity<>(earth.gravitational_parameter), post::NoWind<>(), entry_attitude(),
                            control);
  const auto result = simulator.run({entry_phase(step)}, deck_options(sample_interval));
  // Effector i's actuator position is state 2 i: the jets' thrust at their valves' positions.
  const auto jet_thrust = [&](const auto& state, std::size_t i) {
    post::JetEffect<> fired;
    std::get<post::ReactionJet<>>(control.effectors()[i].drives).add_to(fired, state.controls[2 * i], B());
    return fired.thrust / kPoundForce;
  };
  Flight flight{{}, static_cast<long>(result.phase_evaluations.back())};
  const post::SteeringTable<> alpha = alpha_schedule(), bank = bank_schedule();
  for (const auto& s : result.samples)
    flight.points.push_back(point(s, jet_thrust(s.state, 2) - jet_thrust(s.state, 3), alpha, bank));
  return flight;
}

Flight fly_steered(double step, double sample_interval) {
  const post::Planet<> earth = deck_earth();
  const SteeredSimulator simulator(earth, post::UsStandard1962<>(), entry_state(),
                                   post::PointMassGravity<>(earth.gravitational_parameter));
  const auto result = simulator.run({entry_phase(step)}, deck_options(sample_interval));
  Flight flight{{}, static_cast<long>(result.phase_evaluations.back())};
  const post::SteeringTable<> alpha = alpha_schedule(), bank = bank_schedule();
  for (const auto& s : result.samples)
    flight.points.push_back(point(s, 0.0, alpha, bank));
  return flight;
}

}  // namespace example::sixdof_entry
