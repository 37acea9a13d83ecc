#pragma once
// The seed's Example 5: a Titan IIIC-class launch to a geostationary drift orbit, maximizing the
// payload, solved by decomposition (a master projected gradient over three Newton-Raphson
// subproblems: the ascent, the apogee-raising burn, the circularization and plane change) and
// whole (seed Table 15, Figures 37-38, Tables 16-17). Shared by
// examples/geostationary_decomposition.cpp and its compiled-once searches
// (compiled_once/decomposition.cpp).
//
// From the seed's deck (Figure 38): the spherical Earth (NPC(16) = 1), inertial Euler-angle
// steering in the ascent; the solid stage ("stage 0") of 1 899 300 lbf at 7305 lb/s with a 124 ft^2
// exit area, a 10 s vertical rise, a pitch-over at -1.4 deg/s for 10 s, then -0.3 deg/s to the
// solids' burnout at 122 s, where the atmosphere and aerodynamics are turned off, 145 400 lb is
// jettisoned and the core's first stage (518 500 lbf at 1740 lb/s, 238 380 lb of propellant)
// flies at a pitch rate near -0.29299 deg/s; the apogee-raising and circularization burns flown
// with the thrust referred to the inertial velocity (IGUID(13) = 3); the master problem MP1(1x3)
// of the payload WPLD and the subproblems' target values of the park orbit's inertial speed
// (25 678.998 ft/s at the start) and the transfer orbit's inclination (28.5 deg at the start), with
// the inter-segment constraint on the third stage's propellant, which all three segments burn.
//
// Not in the seed's scan, so chosen here and documented as ours (docs/orbit.md, "Example 5"): the
// weights of the stages above the solids (Titan IIIC-class: a 13 000 lb first-stage structure, a
// second stage of 6 000 lb with 60 000 lb of propellant at 101 000 lbf and 316 s, a Transtage of
// 4 200 lb with 22 950 lb of propellant at Example 3's 16 000 lbf and 53.04 lb/s), the solids'
// drag (an axial coefficient in Mach over the three bodies' 236 ft^2; no lift), the launch from
// 28.5 deg N, 279.4 deg E due east, the subproblems' target lists beyond the ascent's (the scan
// keeps VELI, GCRAD and GAMMAI of SP1 only): SP2 places the transfer orbit's apogee at the
// geostationary altitude over the ascending node (argument of perigee 180 deg) at the master's
// inclination, SP3 circularizes into an equatorial drift orbit 100 n mi below geostationary at
// perigee (a sub-synchronous orbit drifts east, to an eastern-hemisphere slot); and the
// propellant constraint keeps a 200 lb flight-performance reserve, where the seed's W_pr >= 0
// reads a propellant the library never lets go negative (its depletion ends the burn).

#include <post/optimize/decomposition.hpp>
#include <post/planet/presets.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "compiled_once.hpp"
#include "english_units.hpp"

namespace geostationary_decomposition {

using namespace example::english;
const double kDegree = post::kRadiansPerDegree<double>;  // rad

// The deck's (Figure 38).
constexpr double kSolidThrust = 1899300.0;      // lbf, vacuum (TVC1T of stage 0)
constexpr double kSolidFlow = 7305.0;           // lb/s (WD1T)
constexpr double kSolidExitArea = 124.0;        // ft^2 (AE1T)
constexpr double kSolidBurnout = 122.0;         // s (event 30)
constexpr double kSolidJettison = 145400.0;     // lb (WJETT at event 30)
constexpr double kCoreThrust = 518500.0;        // lbf (stage I)
constexpr double kCoreFlow = 1740.0;            // lb/s
constexpr double kCorePropellant = 238380.0;    // lb (WPROPI at event 30)
constexpr double kTranstageThrust = 16000.0;    // lbf (Example 3's deck)
constexpr double kTranstageFlow = 53.04167091;  // lb/s
constexpr double kParkSpeed = 25678.997933142;  // ft/s, the master's start (UM(1))
constexpr double kPayload = 2500.0;             // lb, Table 17's start
constexpr double kTransferInclination = 28.5;   // deg, the master's start (UM(3))
constexpr double kParkAltitude = 80.0;          // n mi, Table 17's park perigee

// Ours (Titan IIIC-class; see the header).
constexpr double kCoreStructure = 13000.0;        // lb
constexpr double kSecondThrust = 101000.0;        // lbf
constexpr double kSecondSpecificImpulse = 316.0;  // s
constexpr double kSecondStructure = 6000.0;       // lb
constexpr double kSecondPropellant = 54000.0;     // lb
constexpr double kTranstageStructure = 3500.0;    // lb
constexpr double kTranstagePropellant = 22950.0;  // lb
constexpr double kReserve = 200.0;                // lb of Transtage propellant kept
constexpr double kDriftBelow = 100.0;             // n mi, the drift orbit's perigee under geostationary
constexpr double kSolidReferenceArea = 236.0;     // ft^2
constexpr double kParkFloor = 50.0;               // n mi, the park coast's lowest altitude

using Simulator = example::AscentSimulator;
using Problem = example::AscentProblem;
using Phase = Simulator::Phase;
using Engines = std::vector<post::AllModels::engine<double>>;
using Stage = post::Stage<double, post::AllModels>;

inline post::Planet<> planet() {
  return post::planets::spherical_earth();
}

/// The geostationary radius of the spherical Earth: (mu / omega^2)^(1/3).
inline double geostationary_radius() {
  const post::Planet<> earth = planet();
  return std::cbrt(earth.gravitational_parameter / (earth.rotation_rate * earth.rotation_rate));
}
inline double geostationary_altitude() {
  return geostationary_radius() - planet().equatorial_radius;
}

/// The flight climbs above the 1962 atmosphere's 700 km table: vacuum there.
inline Simulator simulator() {
  const post::Planet<> earth = planet();
  const post::LaunchSite<> pad{28.5 * kDegree, 279.4 * kDegree, 0.0, 90.0 * kDegree};
  return {earth, post::PostStandard1962<>(post::AboveRange::vacuum), pad,
          post::PointMassGravity<>(earth.gravitational_parameter)};
}

inline post::RocketEngine<> rocket(double thrust_lbf, double flow_lb_s, double exit_area_ft2 = 0.0) {
  return {thrust_lbf * kPoundForce, thrust_lbf / flow_lb_s, exit_area_ft2 * kFoot * kFoot};
}

/// The stages from the top: the Transtage, then each stage carrying those above it as structure
/// (POST's weight model: the stage's own weight and everything it carries).
inline Stage transtage() {
  return {
      kTranstageStructure * kPoundMass, kTranstagePropellant * kPoundMass, {rocket(kTranstageThrust, kTranstageFlow)}};
}
inline Stage second_stage() {
  return {(kSecondStructure + kTranstageStructure + kTranstagePropellant) * kPoundMass,
          kSecondPropellant * kPoundMass,
          {rocket(kSecondThrust, kSecondThrust / kSecondSpecificImpulse)}};
}
inline Stage core_stage() {
  const Stage second = second_stage();
  return {kCoreStructure * kPoundMass + second.structure_mass + second.propellant_mass,
          kCorePropellant * kPoundMass,
          {rocket(kCoreThrust, kCoreFlow)}};
}
/// The solids burn to depletion at 122 s (7305 lb/s for 122 s) and drop 145 400 lb.
inline Stage solid_stage() {
  const Stage core = core_stage();
  const std::vector<double> alpha{-0.35, 0.35};
  const std::vector<double> mach{0.0, 0.6, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0};
  const std::vector<double> drag{0.30, 0.31, 0.36, 0.55, 0.60, 0.52, 0.43, 0.34, 0.26, 0.22};
  std::vector<double> drag_grid = drag;
  drag_grid.insert(drag_grid.end(), drag.begin(), drag.end());
  const double area = kSolidReferenceArea * kFoot * kFoot;
  return {kSolidJettison * kPoundMass + core.structure_mass + core.propellant_mass,
          kSolidFlow * kSolidBurnout * kPoundMass,
          {rocket(kSolidThrust, kSolidFlow, kSolidExitArea)},
          post::LiftDragAerodynamics<>(area, post::Table<2>({alpha, mach}, drag_grid),
                                       post::Table<2>({alpha, mach}, std::vector<double>(drag_grid.size(), 0.0)))};
}

/// A channel's polynomial: `angle` (deg; none: carried) turning at `rate` deg/s.
inline post::SteeringPolynomial<> steer(std::optional<double> angle, double rate = 0.0) {
  return {angle ? std::optional<double>(*angle * kDegree) : std::nullopt, {rate * kDegree, 0.0, 0.0}};
}

/// The Krogh-style Adams integrator of the coasts.
inline post::AdamsIntegration coasting() {
  return {.control = {.relative_tolerance = 1e-12, .absolute_tolerance = 1e-6, .initial_step = 50.0}};
}

/// The guess of the ten controls, in the deck's units (rounded from a targeted run): the ascent's
/// core and second-stage pitch rates (deg/s) and the park-orbit burn's length (s); the
/// apogee-raising burn's start (argument of latitude, deg), yaw from the inertial velocity (deg)
/// and length (s); the circularization's pitch and yaw (deg) and length (s), from the ascending
/// node (the deck's event 300, latitude 0), where SP2 places the apogee.
inline std::vector<double> guess() {
  return {-0.462, 0.128, 27.4, 168.3, 0.0, 293.5, 0.31, 37.1, 104.6};
}

/// The phases of the whole mission from the controls `u` of `guess()`.
inline std::vector<Phase> phases(const std::vector<double>& u = guess()) {
  const auto burn = [&](const char* name, double pitch, double yaw, double length) {
    return Phase{.name = name,
                 .engines = Engines{rocket(kTranstageThrust, kTranstageFlow)},
                 .attitude = post::AttitudeAngles::relative_euler_velocity_yaw,
                 .pitch = steer(pitch),
                 .yaw = steer(yaw),
                 .roll = steer(0.0),
                 .integrator = post::FixedStepRk4{},
                 .step = 2.0,
                 .end = {"time_since_event", length}};
  };
  const auto coast = [](const char* name, const char* variable, double value) {
    return Phase{.name = name, .engines = Engines{}, .integrator = coasting(), .end = {variable, value}};
  };
  return {
      {.name = "vertical_rise",
       .stage = solid_stage(),
       .pitch = steer(std::nullopt),
       .payload_mass = kPayload * kPoundMass,
       .integrator = post::FixedStepRk4{},
       .step = 2.0,
       .end = {"time", 10.0}},
      {.name = "pitch_over", .pitch = steer(std::nullopt, -1.4), .end = {"time", 20.0}},
      {.name = "solids", .pitch = steer(std::nullopt, -0.3), .end = {"propellant_mass", 0.0}},
      {.name = "core", .stage = core_stage(), .pitch = steer(std::nullopt, u[0]), .end = {"propellant_mass", 0.0}},
      {.name = "second", .stage = second_stage(), .pitch = steer(std::nullopt, u[1]), .end = {"propellant_mass", 0.0}},
      {.name = "park_burn", .stage = transtage(), .pitch = steer(std::nullopt), .end = {"time_since_event", u[2]}},
      coast("park_coast", "argument_of_latitude", u[3] * kDegree),
      burn("apogee_raising", 0.0, u[4], u[5]),
      coast("transfer_coast", "geocentric_latitude", 0.0),
      burn("circularization", u[6], u[7], u[8]),
      coast("drift", "time_since_event", 600.0),
  };
}

/// A control's row: name, handle, perturbation, unit and scale (in its unit).
struct ControlRow {
  const char* name;
  post::ControlHandle handle;
  double perturbation, unit, scale;
};

/// The standard formulation's controls (P1's ten): the nine subproblem controls and the payload.
inline std::vector<ControlRow> control_rows() {
  namespace control = post::control;
  using post::SteeringChannel;
  return {
      {"core_pitch_rate_deg_s", control::SteeringCoefficient{"core", SteeringChannel::pitch, 1}, 1e-6, kDegree, 0.1},
      {"second_pitch_rate_deg_s", control::SteeringCoefficient{"second", SteeringChannel::pitch, 1}, 1e-6, kDegree,
       0.1},
      {"park_burn_time_s", control::EndValue{"park_burn"}, 1e-3, 1.0, 10.0},
      {"apogee_burn_start_deg", control::EndValue{"park_coast"}, 1e-4, kDegree, 10.0},
      {"apogee_burn_yaw_deg", control::SteeringCoefficient{"apogee_raising", SteeringChannel::yaw, 0}, 1e-4, kDegree,
       10.0},
      {"apogee_burn_time_s", control::EndValue{"apogee_raising"}, 1e-3, 1.0, 20.0},
      {"circularization_pitch_deg", control::SteeringCoefficient{"circularization", SteeringChannel::pitch, 0}, 1e-4,
       kDegree, 10.0},
      {"circularization_yaw_deg", control::SteeringCoefficient{"circularization", SteeringChannel::yaw, 0}, 1e-4,
       kDegree, 10.0},
      {"circularization_time_s", control::EndValue{"circularization"}, 1e-3, 1.0, 20.0},
      {"payload_lb", control::Payload{"vertical_rise"}, 1e-2, kPoundMass, 1000.0},
  };
}

/// Where the targets are read: the ends of the park burn, the apogee-raising burn and the
/// circularization (the starts of the phases after them).
inline post::EventPoint after(const char* phase) {
  return {.phase = phase};
}

/// The targets in the order the decomposition numbers them: SP1's three (the park orbit's
/// inertial speed, altitude and flight-path angle), SP2's three (the transfer orbit's inclination,
/// apogee altitude and argument of perigee), SP3's three (the drift orbit's apogee and perigee
/// altitudes, its inclination), then the master's two: the propellant reserve and the park
/// coast's floor (with the atmosphere off, the lower the park orbit's perigee the cheaper the
/// apogee-raising burn, down to the ground: the floor keeps it 50 n mi up). The drift orbit's
/// inclination is 0.1 deg, an equality: 0 is the apex of a cone (the inclination's magnitude),
/// which a burn started at the node cannot reach, and SP3's Newton-Raphson needs an equation. Its
/// orbit normal then lies on a 0.1 deg circle about the pole, which the burn's yaw crosses twice:
/// two roots, the one short of the pole the cheaper (7.6 lb of propellant at the optimum). The
/// subproblem finds the root nearest its start: `guess()` starts on the cheaper one, and each
/// master point solves from the last. `whole` leaves out the two
/// whose values the master moves (P1 has no such targets: the speed and inclination are free).
inline std::vector<post::Target> targets(bool whole) {
  using post::Relation;
  const double geo = geostationary_altitude();
  std::vector<post::Target> list{
      {.variable = "inertial_speed", .at = after("park_coast"), .value = kParkSpeed * kFoot, .tolerance = 1.0 * kFoot},
      {.variable = "altitude",
       .at = after("park_coast"),
       .value = kParkAltitude * kNauticalMile,
       .tolerance = 500.0 * kFoot},
      {.variable = "inertial_flight_path_angle", .at = after("park_coast"), .value = 0.0, .tolerance = 0.01 * kDegree},
      {.variable = "inclination",
       .at = after("transfer_coast"),
       .value = kTransferInclination * kDegree,
       .tolerance = 0.01 * kDegree},
      {.variable = "apoapsis_altitude", .at = after("transfer_coast"), .value = geo, .tolerance = 5.0 * kNauticalMile},
      {.variable = "argument_of_periapsis",
       .at = after("transfer_coast"),
       .value = 180.0 * kDegree,
       .tolerance = 0.05 * kDegree},
      {.variable = "apoapsis_altitude", .at = after("drift"), .value = geo, .tolerance = 5.0 * kNauticalMile},
      {.variable = "periapsis_altitude",
       .at = after("drift"),
       .value = geo - kDriftBelow * kNauticalMile,
       .tolerance = 5.0 * kNauticalMile},
      {.variable = "inclination", .at = after("drift"), .value = 0.1 * kDegree, .tolerance = 0.01 * kDegree},
      {.variable = "propellant_mass",
       .at = after("drift"),
       .relation = Relation::at_least,
       .value = kReserve * kPoundMass,
       .tolerance = 1.0 * kPoundMass},
      {.variable = "altitude",
       .over = post::PathSpan{"park_coast", "park_coast"},
       .relation = Relation::at_least,
       .value = kParkFloor * kNauticalMile,
       .tolerance = 0.1 * kNauticalMile},
  };
  if (whole) {
    list.erase(list.begin() + 3);
    list.erase(list.begin());
  }
  return list;
}

/// The $SEARCH block: the ten controls from `u` (of `guess()`, then the payload), the targets,
/// and the payload maximized.
inline post::SearchFormulation formulation(bool whole, const std::vector<double>& u = guess()) {
  post::SearchFormulation search;
  const std::vector<ControlRow> rows = control_rows();
  for (std::size_t j = 0; j < rows.size(); ++j) {
    search.controls.push_back({.name = rows[j].name,
                               .handle = rows[j].handle,
                               .initial = j < u.size() ? u[j] : kPayload,
                               .perturbation = rows[j].perturbation,
                               .unit = rows[j].unit,
                               .scale = rows[j].scale});
  }
  search.targets = targets(whole);
  search.objective = post::Objective{.variable = "payload_weight", .sense = post::Objective::Sense::maximize};
  return search;
}

/// The subproblems' Newton-Raphson: P2 below 1e-8, each target within 0.01 % of its tolerance (the
/// master differentiates through the subproblems' solutions: their residuals are noise there,
/// which the master's perturbations of 1 ft/s, 1 lb and 0.01 deg stand well above).
inline post::SearchOptions subproblem_options() {
  post::SearchOptions options;
  options.max_iterations = 30;
  options.p2_tolerance = 1e-8;
  return options;
}

/// The decomposition of Table 15: SP1 (the ascent: three controls, three targets), SP2 (the
/// apogee-raising burn: three and three), SP3 (the circularization and plane change: three and
/// three), and the master (the seed's MP1(1x3), here 2 x 3): the park speed's and the transfer
/// inclination's target values and the payload, under the propellant reserve and the park floor.
inline post::DecompositionFormulation decomposition() {
  using Kind = post::MasterControl::Kind;
  return {.subproblems = {{"ascent", {0, 1, 2}, {0, 1, 2}},
                          {"apogee_raising", {3, 4, 5}, {3, 4, 5}},
                          {"circularization", {6, 7, 8}, {6, 7, 8}}},
          .master = {{.kind = Kind::target_value, .index = 0, .perturbation = 1.0 * kFoot, .scale = 100.0 * kFoot},
                     {.kind = Kind::control, .index = 9, .perturbation = 1.0, .scale = 1000.0},
                     {.kind = Kind::target_value, .index = 3, .perturbation = 0.01 * kDegree, .scale = kDegree}},
          .subproblem_options = subproblem_options()};
}

/// The master's tolerances: converged when the payload changes by less than 0.1 lb.
inline post::SearchOptions options() {
  post::SearchOptions options;
  options.max_iterations = 40;
  options.cost_tolerance = 0.1 * kPoundForce;
  options.control_tolerance = 1e-3;
  return options;
}

/// The whole problem's: the master's, with steps of at most 0.2 scaled units (2 deg of the burns'
/// yaw). SP3's inclination has two roots about 0.16 deg of yaw apart (`targets`); a longer step
/// from the guess crosses to the dearer one, and the search then converges there (2 790.28 lb with
/// the default step of 1, measured).
inline post::SearchOptions whole_options() {
  post::SearchOptions options = geostationary_decomposition::options();
  options.max_step = 0.2;
  return options;
}

/// Room for the flight's hours.
inline post::SimulationOptions simulation_options() {
  post::SimulationOptions options;
  options.max_time = 1.0e5;
  return options;
}

}  // namespace geostationary_decomposition
