#pragma once
// The seed's Example 3: a Transtage-class upper stage from a park orbit to a near-geostationary
// orbit with two finite burns, maximizing its final weight (seed Figures 33-34, eq. 41). Shared by
// examples/transtage_transfer.cpp and its compiled-once search (compiled_once/orbit_optimization.cpp).
//
// From the seed's deck: the phase sequence and its events (coast to the first equatorial crossing,
// coast to the burn's start, reorientation, propellant settling on 206.83 lbf, a 3 s start-up and
// the main burn of 16 000 lbf at 53.04167091 lb/s, coast to the apoapsis by true anomaly, the same
// sequence again with the 43 lb ACS propellant jettisoned, then a coast to the fourth equatorial
// crossing, an ascending one); relative Euler angles with the yaw measured from the inertial
// velocity's azimuth; the nine controls of eq. 41; the five targets with the deck's tolerances;
// the Krogh (Adams) integrator in the coasts.
//
// Not in the seed's scan, so chosen here and documented as ours (docs/orbit.md, "Example 3"):
// the booster burnout state (a 100 n mi circular park orbit inclined 28.6 deg, at 483.893 s, its
// node placed so that the target longitude lies near the optimum's), the Transtage's weights
// (29 000 lb at burnout, 23 500 lb of it propellant: a first burn near the deck's 322 s), the
// settling jets' Isp (230 s), the reorientation's length (60 s, a constant-rate turn:
// piecewise-linear steering to the burn's attitude) and the second maneuver's phases, which
// mirror the first's. The semi-major axis target reads "13893648 ft" in the scan, with a digit
// lost: 138 936 480 ft (42 348.8 km, 0.4 % above the geostationary radius) is the value that makes
// the deck's orbit near-geostationary. The Earth is POST's Smithsonian model (J2-J4); the park
// orbit's 185 km is above any atmosphere this flight would feel over its hours there, so none
// is modelled.

#include <post/optimize.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/presets.hpp>

#include <string>
#include <vector>

#include "compiled_once.hpp"
#include "english_units.hpp"

namespace transtage_transfer {

using namespace example::english;
const double kDegree = post::kRadiansPerDegree<double>;  // rad

constexpr double kBurnoutTime = 483.893;            // s, the booster's burnout (seed, Example 3)
constexpr double kSettlingThrust = 206.83;          // lbf (the deck's TVC1T in the settling phases)
constexpr double kSettlingSpecificImpulse = 230.0;  // s (assumed: the scan lost the settling flow)
constexpr double kMainThrust = 16000.0;             // lbf (the deck's TVC1T in the main burns)
constexpr double kMainFlow = 53.04167091;           // lb/s (the deck's flow, 16 000 lb / 302 s)
constexpr double kAcsJettison = 43.0;               // lb of ACS propellant (the deck's WJETT at event 265)
constexpr double kStructureWeight = 5500.0;         // lb (assumed: the stage's dry weight and the payload)
constexpr double kPropellantWeight = 23500.0;       // lb (assumed)
constexpr double kSettlingTime = 15.0;              // s (the deck's TDURP at event 147)

using Simulator = example::OrbitSimulator;
using Problem = example::OrbitProblem;
using Phase = post::PhaseInput<double, example::OrbitModels>;
using Engines = std::vector<example::OrbitModels::engine<double>>;

inline post::Planet<> planet() {
  return post::planets::smithsonian();
}

/// The booster's burnout: a circular park orbit of 100 n mi over the equatorial radius, inclined
/// 28.6 deg, 60 deg before its descending node (so the first equatorial crossing comes first and the
/// first burn, near the ascending node, half an orbit later).
inline post::LaunchSite<> burnout() {
  post::LaunchSite<> site;
  site.time = kBurnoutTime;
  const double radius = planet().equatorial_radius + 100.0 * kNauticalMile;
  site.elements = post::ConicElements<double>{radius, 0.0, 28.6 * kDegree, 331.82 * kDegree, 0.0, 120.0 * kDegree};
  return site;
}

inline Simulator simulator() {
  return Simulator(planet(), post::NoAtmosphere<>(), burnout());
}

inline post::RocketEngine<> settling_jets() {
  return {.vacuum_thrust = kSettlingThrust * kPoundForce, .vacuum_specific_impulse = kSettlingSpecificImpulse};
}
inline post::RocketEngine<> main_engine() {
  return {.vacuum_thrust = kMainThrust * kPoundForce, .vacuum_specific_impulse = kMainThrust / kMainFlow};
}

/// The Krogh-style Adams integrator of the coasts.
inline post::AdamsIntegration coasting() {
  return {.control = {.relative_tolerance = 1e-12, .absolute_tolerance = 1e-6, .initial_step = 200.0}};
}

/// A phase's steering: the channel holds the angle it has (a polynomial whose constant term is
/// carried), turning at `rate` rad/s.
inline post::SteeringPolynomial<> hold(double rate = 0.0) {
  return {.coefficients = {rate, 0.0, 0.0}};
}

/// One maneuver's phases, as the deck's events 140-150 (and 260-280): reorientation at a constant
/// rate to the burn's pitch and yaw, propellant settling for 15 s, the main engine's 3 s start-up
/// and its steady burn of `burn_time` s with `pitch_rate` rad/s, ending at shutdown. `suffix`
/// numbers the maneuver.
inline std::vector<Phase> maneuver(const std::string& suffix, double pitch, double yaw, double pitch_rate,
                                   double burn_time, double jettison = 0.0) {
  Phase reorient{.name = "reorient_" + suffix,
                 .attitude = post::AttitudeAngles::relative_euler_velocity_yaw,
                 .pitch = post::SteeringToEvent<>{pitch},
                 .yaw = post::SteeringToEvent<>{yaw},
                 .integrator = post::FixedStepRk4{},
                 .step = 2.0,
                 .end = {"time_since_event", 60.0}};
  Phase settle{.name = "settle_" + suffix,
               .engines = Engines{settling_jets()},
               .pitch = hold(),
               .yaw = hold(),
               .end = {"time_since_event", kSettlingTime}};
  if (jettison > 0.0) settle.jettison_mass = jettison;
  Phase start_up{.name = "start_up_" + suffix, .engines = Engines{main_engine()}, .end = {"time_since_event", 3.0}};
  Phase burn{.name = "burn_" + suffix, .pitch = hold(pitch_rate), .step = 1.0, .end = {"time_since_event", burn_time}};
  return {reorient, settle, start_up, burn};
}

/// The park orbit's coasts: to the first equatorial crossing (the deck's event 125, latitude 0),
/// then to the first burn's start at argument of latitude `burn_start` (rad).
inline std::vector<Phase> park_coasts(double burn_start) {
  const post::Stage<double, example::OrbitModels> transtage{.structure_mass = kStructureWeight * kPoundMass,
                                                            .propellant_mass = kPropellantWeight * kPoundMass};
  return {
      {.name = "coast_to_equator", .stage = transtage, .integrator = coasting(), .end = {"geocentric_latitude", 0.0}},
      {.name = "coast_to_burn_1", .end = {"argument_of_latitude", burn_start}}};
}

/// The coast after the second burn to the final event, the deck's event 300: the fourth
/// equatorial crossing (the first is the park orbit's, the second and third come near the burns),
/// an ascending one, where the longitude is the node's.
inline Phase final_coast() {
  return {.name = "coast_to_fourth_crossing",
          .engines = Engines{},
          .integrator = coasting(),
          .end = {"argument_of_latitude", 0.0}};
}

/// The phases of `lists`, one list after the other.
template <class... Lists>
std::vector<Phase> joined(const Lists&... lists) {
  std::vector<Phase> phases;
  (phases.insert(phases.end(), lists.begin(), lists.end()), ...);
  return phases;
}

/// The guess of the finite-burn controls, in the deck's units: the first burn's start (argument of
/// latitude, deg), pitch and yaw (deg), pitch rate (deg/s) and length (s); the second burn's
/// start (true anomaly, deg), pitch, yaw (deg) and length (s). Rounded from a targeted run.
inline std::vector<double> guess() {
  return {-17.0, -3.5, 8.0, -0.06, 317.0, 179.0, 1.0, -38.0, 101.0};
}

/// The seed's phases (Figure 34) from the controls `u` of `guess()`.
inline std::vector<Phase> phases(const std::vector<double>& u = guess()) {
  const std::vector<Phase> coast_to_apoapsis{{.name = "coast_to_apoapsis",
                                              .engines = Engines{},
                                              .integrator = coasting(),
                                              .end = {"true_anomaly", u[5] * kDegree}}};
  return joined(park_coasts(u[0] * kDegree), maneuver("1", u[1] * kDegree, u[2] * kDegree, u[3] * kDegree, u[4]),
                coast_to_apoapsis, maneuver("2", u[6] * kDegree, u[7] * kDegree, 0.0, u[8], kAcsJettison * kPoundMass),
                std::vector<Phase>{final_coast()});
}

/// The same transfer with two impulsive burns at the main engine's Isp (seed Table 9, form 2), as
/// the seed suggests for a first estimate. Its controls, in the deck's units: the first burn's
/// argument of latitude (deg), speed change (ft/s), pitch and yaw from the inertial velocity (deg),
/// then the second burn's true anomaly (deg), speed change, pitch and yaw.
inline std::vector<double> impulsive_guess() {
  return {0.0, 8000.0, 0.0, 3.0, 180.0, 5900.0, 0.0, -25.0};
}

inline std::vector<Phase> impulsive_phases(const std::vector<double>& u = impulsive_guess()) {
  const auto impulse = [&](std::size_t first) {
    return post::ImpulsiveBurn<>{.delta_v = u[first] * kFoot,
                                 .specific_impulse = kMainThrust / kMainFlow,
                                 .pitch = u[first + 1] * kDegree,
                                 .yaw = u[first + 2] * kDegree};
  };
  Phase second = final_coast();
  second.name = "impulse_2";
  second.jettison_mass = kAcsJettison * kPoundMass;
  second.impulse = impulse(5);
  const std::vector<Phase> burns{{.name = "impulse_1", .impulse = impulse(1), .end = {"true_anomaly", u[4] * kDegree}},
                                 second};
  return joined(park_coasts(u[0] * kDegree), burns);
}

/// The five orbital targets at the final crossing with the deck's tolerances, and the final
/// weight maximized (seed eq. 41).
inline void set_goals(post::SearchFormulation& search) {
  search.targets = {
      {.variable = "semi_major_axis", .value = 138936480.0 * kFoot, .tolerance = 10000.0 * kFoot},
      {.variable = "eccentricity", .value = 0.03, .tolerance = 1e-4},
      {.variable = "inclination", .value = 5.0 * kDegree, .tolerance = 0.01 * kDegree},
      {.variable = "argument_of_periapsis", .value = 180.0 * kDegree, .tolerance = 0.01 * kDegree},
      {.variable = "longitude", .value = 58.96 * kDegree, .tolerance = 0.01 * kDegree},
  };
  search.objective = post::Objective{.variable = "weight", .sense = post::Objective::Sense::maximize};
}

/// A control's row: name, handle, perturbation, unit and scale (in its unit).
struct ControlRow {
  const char* name;
  post::ControlHandle handle;
  double perturbation, unit, scale;
};

inline post::SearchFormulation search_over(const std::vector<ControlRow>& rows, const std::vector<double>& u) {
  post::SearchFormulation search;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    search.controls.push_back({.name = rows[j].name,
                               .handle = rows[j].handle,
                               .initial = u[j],
                               .perturbation = rows[j].perturbation,
                               .unit = rows[j].unit,
                               .scale = rows[j].scale});
  }
  set_goals(search);
  return search;
}

/// The $SEARCH block of the finite burns: the nine controls of seed eq. 41 from `u`.
inline post::SearchFormulation formulation(const std::vector<double>& u = guess()) {
  using post::SteeringChannel;
  namespace control = post::control;
  return search_over(
      {
          {"burn_1_start_deg", control::EndValue{"coast_to_burn_1"}, 1e-4, kDegree, 10.0},
          {"burn_1_pitch_deg", control::SteeringTarget{"reorient_1", SteeringChannel::pitch}, 1e-4, kDegree, 10.0},
          {"burn_1_yaw_deg", control::SteeringTarget{"reorient_1", SteeringChannel::yaw}, 1e-4, kDegree, 10.0},
          {"burn_1_pitch_rate_deg_s", control::SteeringCoefficient{"burn_1", SteeringChannel::pitch, 1}, 1e-6, kDegree,
           0.02},
          {"burn_1_time_s", control::EndValue{"burn_1"}, 1e-3, 1.0, 20.0},
          {"burn_2_start_deg", control::EndValue{"coast_to_apoapsis"}, 1e-4, kDegree, 10.0},
          {"burn_2_pitch_deg", control::SteeringTarget{"reorient_2", SteeringChannel::pitch}, 1e-4, kDegree, 10.0},
          {"burn_2_yaw_deg", control::SteeringTarget{"reorient_2", SteeringChannel::yaw}, 1e-4, kDegree, 10.0},
          {"burn_2_time_s", control::EndValue{"burn_2"}, 1e-3, 1.0, 20.0},
      },
      u);
}

/// The $SEARCH block of the impulsive burns: eight controls from `u`.
inline post::SearchFormulation impulsive_formulation(const std::vector<double>& u = impulsive_guess()) {
  namespace control = post::control;
  using Value = control::Impulse::Value;
  return search_over(
      {
          {"burn_1_start_deg", control::EndValue{"coast_to_burn_1"}, 1e-4, kDegree, 10.0},
          {"burn_1_delta_v_ft_s", control::Impulse{"impulse_1", Value::amount}, 1e-3, kFoot, 300.0},
          {"burn_1_pitch_deg", control::Impulse{"impulse_1", Value::pitch}, 1e-4, kDegree, 10.0},
          {"burn_1_yaw_deg", control::Impulse{"impulse_1", Value::yaw}, 1e-4, kDegree, 10.0},
          {"burn_2_start_deg", control::EndValue{"impulse_1"}, 1e-4, kDegree, 10.0},
          {"burn_2_delta_v_ft_s", control::Impulse{"impulse_2", Value::amount}, 1e-3, kFoot, 300.0},
          {"burn_2_pitch_deg", control::Impulse{"impulse_2", Value::pitch}, 1e-4, kDegree, 10.0},
          {"burn_2_yaw_deg", control::Impulse{"impulse_2", Value::yaw}, 1e-4, kDegree, 10.0},
      },
      u);
}

/// The search's tolerances: converged when the final weight changes by less than 0.1 lb.
inline post::SearchOptions options() {
  post::SearchOptions options;
  options.max_iterations = 60;
  options.cost_tolerance = 0.1 * kPoundForce;
  options.control_tolerance = 1e-3;
  return options;
}

/// The simulation's options: room for the flight's 11 hours.
inline post::SimulationOptions simulation_options() {
  post::SimulationOptions options;
  options.max_time = 4.0e5;
  return options;
}

}  // namespace transtage_transfer
