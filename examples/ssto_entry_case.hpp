#pragma once
// The seed's Example 2, a single-stage-to-orbit vehicle's entry (Figures 31 and 32): from
// 400 000 ft to 50 000 ft, it flies at the heat-rate limit, then at the sensed-acceleration limit,
// then departs from it on a bank schedule that gives the crossrange. Two runs solve it: run 1
// iterates the pull-out bank angle so that the heat rate peaks at its limit (Q = Q_max when
// Qdot = 0, seed eq. 40); run 2, from run 1's result, maximizes the time on the g-boundary subject
// to the crossrange, with the departure time and three bank angles as controls. Shared by
// examples/ssto_entry.cpp and tests/optimize/ssto_entry.test.cpp.
//
// Everything below is read from the deck (Figure 32) unless marked "Our choice"; the example's
// README lists those choices and the readings of the scan's damaged numbers.

#include <post/core/row_wise_table.hpp>
#include <post/optimize.hpp>
#include <post/planet.hpp>
#include <post/trajectory.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "compiled_once.hpp"
#include "english_units.hpp"

namespace ssto_entry {

const post::UnitSystem kEnglish = post::UnitSystem::english;
const double kFoot = post::to_si(1.0, post::Dimension::length, kEnglish);  // m
using example::english::kNauticalMile;
const double kG0 = post::UnitConstants{}.standard_gravity;                                // m/s^2
const double kDegree = post::kRadiansPerDegree<double>;                                   // rad
const double kBtuPerFt2S = post::to_si(1.0, post::Dimension::heat_rate, kEnglish);        // W/m^2
const double kBtuPerFt2S2 = post::to_si(1.0, post::Dimension::heat_rate_rate, kEnglish);  // W/(m^2 s)
const double kBtuPerFt2 = post::to_si(1.0, post::Dimension::heat_load, kEnglish);         // J/m^2
const double kSquareFoot = kFoot * kFoot;                                                 // m^2
const double kPoundMass = post::UnitConstants{}.kilograms_per_pound_mass;                 // kg

/// The deck's heat-rate limit (its desired-value table GDF3T) and acceleration limit (ASMG).
constexpr double kMaxHeatRateBtu = 100.0;  // BTU/(ft^2 s)
constexpr double kMaxSensedAccelG = 1.4;   // g
/// The crossrange the vehicle must reach at 50 000 ft: the seed's text (C_R - 1100 nmi = 0); the
/// deck's DEPVAL reads -1200. Negative: to the left of the entry heading (range_reference.hpp).
constexpr double kCrossrangeNmi = -1100.0;

/// The deck's Earth: J2 only, with its own mu, rotation rate and radii.
inline post::Planet<double> earth() {
  return {.name = "Example 2 Earth",
          .equatorial_radius = 20925722.0 * kFoot,
          .polar_radius = 20855560.0 * kFoot,
          .gravitational_parameter = 1.4076469e16 * kFoot * kFoot * kFoot,
          .j2 = 1.0827e-3,
          .j3 = 0.0,
          .j4 = 0.0,
          .rotation_rate = 7.292115e-5};
}

/// The entry interface: 400 000 ft over (0, 0) with the deck's inertial speed 25 600 ft/s,
/// flight-path angle -0.8 deg and azimuth 90 deg, converted to the planet-relative velocity the
/// simulator starts from by subtracting the surface's velocity `omega r cos(latitude)` east.
inline post::LaunchSite<> entry_interface() {
  const post::Planet<double> planet = earth();
  const double latitude = 0.0, altitude = 400000.0 * kFoot;
  const double v = 25600.0 * kFoot, gamma = -0.8 * kDegree, azimuth = 90.0 * kDegree;
  const double radius = planet.ellipsoid().surface_radius(latitude) + altitude;
  const double north = v * std::cos(gamma) * std::cos(azimuth);
  const double east = v * std::cos(gamma) * std::sin(azimuth) - planet.rotation_rate * radius * std::cos(latitude);
  const double up = v * std::sin(gamma);
  const double horizontal = std::hypot(north, east);
  return {.geocentric_latitude = latitude,
          .longitude = 0.0,
          .altitude = altitude,
          .azimuth = azimuth,
          .relative_speed = std::hypot(horizontal, up),
          .relative_flight_path_angle = std::atan2(up, horizontal),
          .relative_heading = std::atan2(east, north)};
}

/// The deck's atmosphere option is the 1962 U.S. Standard (to 700 km, above the 400 000 ft start).
using Simulator = example::EntrySimulator;

inline Simulator simulator() {
  return {earth(), post::UsStandard1962<>(), entry_interface()};
}

/// The gross weight HGTSG = 523 076 lb and reference area SREF = 12 120 ft^2.
const double kMass = 523076.0 * kPoundMass;           // kg
const double kReferenceArea = 12120.0 * kSquareFoot;  // m^2

/// Above Mach 5: the deck's one-dimensional hypersonic tables CDT and CLT in Mach (at its 30 deg
/// angle of attack), as tables of one angle-of-attack breakpoint.
inline post::Stage<> hypersonic_stage() {
  const std::vector<double> alpha{30.0 * kDegree};
  const post::Table<2> drag({alpha, {4.0, 4.5, 5.0, 5.5, 6.5, 8.0, 10.0, 30.0, 100.0}},
                            {0.430, 0.420, 0.410, 0.400, 0.390, 0.383, 0.375, 0.340, 0.340});
  const post::Table<2> lift({alpha, {4.0, 4.7, 5.5, 6.5, 7.5, 8.5, 10.0, 30.0}},
                            {0.622, 0.600, 0.585, 0.570, 0.560, 0.550, 0.540, 0.520});
  return {kMass, 0.0, {}, post::LiftDragAerodynamics<>(kReferenceArea, drag, lift)};
}

/// A deck table whose Mach breakpoints differ from row to row (rows in angle of attack, deg), on
/// the union of the breakpoints (post::row_wise_table: exactly POST's row-wise interpolation).
inline post::Table<2> on_common_mach_grid(std::vector<post::TableRow<>> rows) {
  for (post::TableRow<>& row : rows)
    row.second *= kDegree;
  return post::row_wise_table(rows);
}

/// Below Mach 5: the deck's CDT and CLT in Mach and angle of attack (15 Mach points in each of 14
/// rows, -90 to 90 deg). Damaged readings, corrected as the README lists: C_D .105 for "-105",
/// .102 for "-102", .170 for "- 170", .882 for "- 882", .747 for ".0747", .132 for ".182" (12 deg,
/// Mach 3); C_L Mach 1.60 for "1.t0" (4 deg), .523 for ".573" (16 deg, Mach 1.6), .528 for "-528".
inline post::Stage<> supersonic_stage() {
  const std::vector<double> m1{0.0, 0.2, 0.6, 0.7, 0.8, 0.9, 1.1, 1.2, 1.3, 1.4, 1.6, 2.0, 5.0, 10.0, 30.0};
  const std::vector<double> m2{0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.5, 2.0, 3.0, 4.0, 6.0, 10.0, 30.0};
  const std::vector<post::TableRow<>> drag{
      {-90.0, m1, {.030, .030, .030, .033, .039, .050, .105, .122, .130, .125, .112, .100, .069, .050, .028}},
      {0.0, m1, {.030, .030, .030, .033, .039, .050, .105, .122, .130, .125, .112, .100, .069, .050, .028}},
      {4.0, m1, {.042, .042, .042, .045, .050, .067, .130, .142, .145, .141, .128, .110, .070, .050, .028}},
      {8.0,
       {0.0, 0.2, 0.5, 0.6, 0.75, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.8, 3.0, 5.0, 30.0},
       {.055, .055, .055, .060, .070, .080, .112, .150, .168, .170, .168, .142, .103, .072, .040}},
      {12.0,
       {0.0, 0.2, 0.5, 0.65, 0.7, 0.8, 0.9, 1.05, 1.3, 1.5, 2.0, 3.0, 5.0, 10.0, 30.0},
       {.075, .075, .093, .112, .123, .175, .218, .234, .228, .210, .171, .132, .100, .083, .060}},
      {16.0,
       {0.0, 0.2, 0.5, 0.65, 0.75, 0.85, 0.95, 1.0, 1.2, 1.5, 2.5, 3.5, 5.0, 10.0, 30.0},
       {.102, .103, .150, .183, .250, .305, .325, .330, .325, .295, .202, .163, .140, .120, .090}},
      {20.0,
       {0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 2.0, 3.0, 5.0, 30.0},
       {.170, .170, .210, .272, .340, .397, .427, .440, .441, .432, .392, .323, .238, .190, .132}},
      {24.0,
       {0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.9, 1.0, 1.3, 1.6, 2.0, 2.5, 3.0, 5.0, 30.0},
       {.260, .260, .320, .400, .466, .535, .572, .575, .542, .492, .421, .347, .312, .270, .190}},
      {28.0,
       {0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.6, 2.0, 2.5, 3.0, 5.0, 30.0},
       {.375, .375, .452, .555, .618, .682, .722, .735, .730, .638, .563, .471, .420, .355, .290}},
      {32.0, m2, {.510, .510, .596, .713, .841, .882, .897, .890, .818, .720, .544, .490, .453, .431, .388}},
      {36.0, m2, {.650, .650, .747, .860, .978, 1.020, 1.038, 1.032, .963, .865, .682, .618, .580, .550, .490}},
      {40.0, m2, {.786, .786, .871, .995, 1.101, 1.136, 1.152, 1.150, 1.090, 1.010, .863, .777, .711, .675, .610}},
      {44.0, m2, {.911, .911, 1.000, 1.115, 1.205, 1.232, 1.248, 1.245, 1.195, 1.125, 1.007, .932, .858, .805, .722}},
      {90.0, m2, {.911, .911, 1.000, 1.115, 1.205, 1.232, 1.248, 1.245, 1.195, 1.125, 1.007, .932, .858, .805, .722}},
  };
  const std::vector<double> l1{0.0, 0.2, 0.9, 1.0, 1.1, 1.2, 1.6, 1.7, 2.0, 2.5, 3.0, 4.0, 6.0, 10.0, 30.0};
  const std::vector<double> l2{0.0, 0.2, 0.6, 0.8, 1.0, 1.2, 1.5, 1.8, 2.0, 2.5, 3.0, 4.0, 6.0, 10.0, 30.0};
  const std::vector<post::TableRow<>> lift{
      {-90.0, l1, {.065, .065, .052, .037, .020, .020, .052, .052, .046, .018, .000, -.013, -.021, -.028, -.028}},
      {0.0, l1, {.065, .065, .052, .037, .020, .020, .052, .052, .046, .018, .000, -.013, -.021, -.028, -.028}},
      {4.0,
       {0.0, 0.2, 0.8, 0.9, 1.0, 1.2, 1.25, 1.45, 1.6, 1.9, 2.7, 3.3, 4.5, 10.0, 30.0},
       {.220, .220, .220, .217, .200, .162, .162, .163, .180, .161, .094, .070, .050, .027, .005}},
      {8.0,
       {0.0, 0.2, 0.8, 0.9, 1.0, 1.2, 1.3, 1.6, 2.0, 3.0, 4.0, 4.5, 7.5, 10.0, 30.0},
       {.384, .384, .382, .378, .362, .305, .294, .280, .250, .160, .130, .120, .100, .088, .055}},
      {12.0,
       {0.0, 0.2, 0.8, 0.9, 1.0, 1.1, 1.8, 2.0, 2.4, 2.6, 3.1, 3.7, 4.8, 10.0, 30.0},
       {.530, .530, .530, .525, .490, .463, .372, .350, .300, .278, .230, .200, .180, .155, .125}},
      {16.0,
       {0.0, 0.2, 0.5, 0.9, 1.0, 1.2, 1.6, 1.8, 2.0, 2.8, 3.3, 4.0, 6.0, 10.0, 30.0},
       {.660, .660, .650, .628, .608, .568, .523, .484, .455, .347, .310, .285, .255, .233, .188}},
      {20.0, l2, {.760, .760, .732, .719, .693, .667, .622, .579, .547, .478, .430, .382, .343, .308, .240}},
      {24.0, l2, {.838, .835, .808, .790, .770, .751, .718, .677, .646, .569, .528, .483, .441, .400, .313}},
      {28.0, l2, {.906, .900, .872, .860, .842, .825, .797, .760, .735, .675, .632, .573, .530, .491, .423}},
      {32.0, l2, {.970, .961, .930, .917, .900, .880, .860, .838, .820, .765, .720, .670, .626, .584, .534}},
      {36.0, l2, {1.020, 1.010, .978, .961, .949, .933, .910, .890, .877, .840, .808, .761, .717, .670, .577}},
      {40.0, l2, {1.055, 1.042, 1.015, 1.001, .990, .979, .962, .947, .934, .910, .882, .842, .794, .752, .663}},
      {44.0, l2, {1.070, 1.060, 1.037, 1.027, 1.018, 1.010, .998, .987, .980, .961, .942, .910, .867, .821, .740}},
      {90.0, l2, {1.070, 1.060, 1.037, 1.027, 1.018, 1.010, .998, .987, .980, .961, .942, .910, .867, .821, .740}},
  };
  return {kMass,
          0.0,
          {},
          post::LiftDragAerodynamics<>(kReferenceArea, on_common_mach_grid(drag), on_common_mach_grid(lift))};
}

/// The angle of attack ALPHAT in Mach: 30 deg above Mach 5, 20 deg from Mach 4 to 2, 10 deg
/// below Mach 1.
inline post::SteeringTable<> angle_of_attack() {
  const std::vector<double> mach{0.0, 1.0, 2.0, 4.0, 5.0, 100.0};
  std::vector<double> alpha{10.0, 10.0, 20.0, 20.0, 30.0, 30.0};
  for (double& a : alpha)
    a *= kDegree;
  return {post::Table<1>(mach, alpha), "mach"};
}

/// The ten thermal-protection panels: areas ARP (ft^2), heat ratios HRAT, and the unit weight
/// table WUA1T (lb/ft^2) times its multiplier 1.25. WUA1T is given in the logarithm of the panel's
/// heat load (BTU/ft^2) and in a time of 1 500, 1 800 or 2 700 s. Our choice: the 1 800 s row,
/// the one nearest the entry's duration, with its breakpoints e^5.858 ... e^10.463 BTU/ft^2
/// interpolated linearly in the heat load (POST interpolates in its logarithm).
inline std::vector<post::ThermalProtectionPanel<>> tps_panels() {
  const std::vector<double> areas_ft2{3288.0, 2955.0, 803.0, 1844.0, 297.0, 1408.0, 980.0, 240.0, 140.0, 0.0};
  const std::vector<double> ratios{0.06, 0.17, 0.43, 0.78, 0.97, 1.12, 1.62, 2.5, 3.5, 0.0};
  const std::vector<double> log_heat{5.858, 6.908, 8.294, 9.21, 9.903, 10.463};
  const std::vector<double> unit_weight{0.50, 0.91, 1.47, 1.85, 2.20, 2.48};
  const double lb_per_ft2 = kPoundMass / kSquareFoot;
  std::vector<double> heat, unit_mass;
  for (std::size_t i = 0; i < log_heat.size(); ++i) {
    heat.push_back(std::exp(log_heat[i]) * kBtuPerFt2);
    unit_mass.push_back(1.25 * unit_weight[i] * lb_per_ft2);
  }
  std::vector<double> areas;
  for (const double a : areas_ft2)
    areas.push_back(a * kSquareFoot);
  return post::thermal_protection_panels(areas, ratios,
                                         std::vector<post::Table<1>>(areas.size(), post::Table<1>(heat, unit_mass)));
}

/// The stagnation-point heat rate by Chapman's equation with the deck's 1 ft nose radius (RN).
inline post::Aeroheating<> heating() {
  post::ChapmanHeating<> chapman;
  chapman.nose_radius = 1.0 * kFoot;
  return {.rate = chapman, .indicator_factor = {}, .panels = tps_panels()};
}

inline post::SteeringPolynomial<> hold(double angle) {
  return {angle, {}};
}
inline post::SteeringPolynomial<> hold_carried() {
  return {};
}
inline post::SteeringToEvent<> bank_to(double angle) {
  return {angle};
}

inline post::TimeReference<double> reset() {
  return {0.0, {}};
}

/// The deck's pull-out bank angle, DBANK of its event 20 (deg): the value POST's run 1 converged
/// to, and our run 1's guess.
constexpr double kPullOutBankDeg = -71.1220821;

/// Run 1's phases, to the heat rate's peak: entry banked -90 deg (BNKANG) to 325 000 ft; a
/// 10 s roll to the pull-out bank angle phi_d (piecewise-linear steering on TIMRF1); then phi_d
/// held until Qdot = 0 (`heat_rate_rate` = 0). Our choice: the deck's criteria of its events 35
/// and 40 (VELAD, and a special variable SPECV1 whose definition the scan does not give) are
/// replaced by this heat-rate peak, where seed eq. 40 states the pull-out condition.
inline std::vector<post::PhaseInput<>> pull_out_phases() {
  std::vector<post::PhaseInput<>> phases(3);
  phases[0] = {.name = "entry",
               .stage = hypersonic_stage(),
               .attitude = post::AttitudeAngles::aerodynamic,
               .pitch = angle_of_attack(),
               .yaw = hold(0.0),
               .roll = hold(-90.0 * kDegree),
               .step = 20.0,
               .heating = heating(),
               .end = {"altitude", 325000.0 * kFoot}};
  phases[1] = {.name = "roll_out", .roll = bank_to(kPullOutBankDeg * kDegree), .step = 2.0};
  phases[1].time_references[0] = reset();
  phases[1].time_references[1] = reset();
  phases[1].end = {"time_reference_1", 10.0};
  phases[2] = {.name = "pull_out", .roll = hold_carried(), .end = {"heat_rate_rate", 0.0}};
  return phases;
}

/// Bank feedback (seed eq. 23) on `variable` toward the constant `desired` (SI), with the
/// deck's nominal bank profile GNOM3T in VELR (ft/s) and its limits GNMN3T = -180 deg and
/// GNMX3T = 0.
inline post::SteeringFeedback<> bank_feedback(const std::string& variable, double desired, double displacement_gain,
                                              const std::string& rate_variable, double rate_gain) {
  std::vector<double> speed{0.0, 12000.0, 13500.0, 15500.0, 18500.0, 24000.0, 30000.0};
  std::vector<double> bank{-70.0, -70.0, -20.0, -20.0, -45.0, -70.0, -70.0};
  for (double& v : speed)
    v *= kFoot;
  for (double& b : bank)
    b *= kDegree;
  return {.nominal = post::Table<1>(speed, bank),
          .nominal_variable = "relative_speed",
          .variable = variable,
          .desired = post::Table<1>(std::vector<double>{0.0}, std::vector<double>{desired}),
          .desired_variable = "time_reference_1",
          .displacement_gain = displacement_gain,
          .rate_variable = rate_variable,
          .desired_rate = {},
          .rate_gain = rate_gain,
          .min_angle = -180.0 * kDegree,
          .max_angle = 0.0};
}

/// The heat-rate limit: bank feedback on the heat rate toward 100 BTU/(ft^2 s) with the deck's
/// KDG(3) = 20 deg per BTU/(ft^2 s) and KRG(3) = 300 deg per BTU/(ft^2 s^2) on its rate.
inline post::SteeringFeedback<> heat_rate_feedback() {
  return bank_feedback("heat_rate", kMaxHeatRateBtu * kBtuPerFt2S, 20.0 * kDegree / kBtuPerFt2S, "heat_rate_rate",
                       300.0 * kDegree / kBtuPerFt2S2);
}

/// The acceleration limit: bank feedback on the sensed acceleration toward 1.4 g with
/// KDG(3) = 200 deg/g and KRG(3) = 3 000 deg per g/s on its rate. Our choice: the sign of KDG,
/// which the scan lost ("= =200"), is the one that unbanks as the load rises, as the heat-rate
/// law's +20 does.
inline post::SteeringFeedback<> acceleration_feedback() {
  return bank_feedback("sensed_acceleration", kMaxSensedAccelG * kG0, 200.0 * kDegree / kG0, "sensed_acceleration_rate",
                       3000.0 * kDegree / kG0);
}

/// The deck's bank angles of its departure schedule (DBANK at events 60, 70, 75), deg, and its
/// guess of the departure time (U of CRITR at event 60), s.
constexpr double kDepartureBankDeg[3] = {-26.7182816, -23.6650460, -11.1222061};
constexpr double kDepartureTimeS = 100.0;

/// Run 2's phases after the pull-out: heat-rate feedback to 1.4 g; acceleration feedback for
/// T_D seconds (TIMRF3 from the g-boundary); four 20 s legs of piecewise-linear bank to phi_1,
/// phi_2, phi_3 and 0; zero bank to Mach 5; then the supersonic tables to 50 000 ft. The deck's
/// roving events at 102 000 and 90 000 ft change only its print and TPS inputs, given here from
/// the start. Our choice: the departure starts from the bank the feedback left, where the deck
/// sets BNKANG = -70 deg.
inline std::vector<post::PhaseInput<>> closed_loop_phases() {
  std::vector<post::PhaseInput<>> phases(9);
  phases[0] = {.name = "heat_rate_limit", .roll = heat_rate_feedback()};
  phases[0].time_references[0] = phases[0].time_references[2] = reset();
  phases[0].end = {"sensed_acceleration", kMaxSensedAccelG * kG0};
  phases[1] = {.name = "g_limit", .roll = acceleration_feedback()};
  phases[1].time_references[0] = phases[1].time_references[2] = reset();
  phases[1].end = {"time_reference_3", kDepartureTimeS};
  const char* legs[4] = {"departure_1", "departure_2", "departure_3", "departure_4"};
  for (std::size_t k = 0; k < 4; ++k) {
    phases[2 + k] = {.name = legs[k], .roll = bank_to(k < 3 ? kDepartureBankDeg[k] * kDegree : 0.0)};
    phases[2 + k].time_references[2] = reset();
    phases[2 + k].end = {"time_reference_3", 20.0};
  }
  phases[6] = {.name = "glide", .roll = hold(0.0), .step = 5.0, .end = {"mach", 5.0}};
  phases[7] = {.name = "supersonic", .stage = supersonic_stage(), .step = 2.0, .end = {"altitude", 90000.0 * kFoot}};
  phases[8] = {.name = "terminal", .end = {"altitude", 50000.0 * kFoot}};
  return phases;
}

/// Run 1: phi_d (deg) such that the heat rate at its peak is Q_max.
inline post::SearchFormulation pull_out_search() {
  post::SearchFormulation search;
  search.controls = {{.name = "pull_out_bank_deg",
                      .handle = post::control::SteeringTarget{"roll_out", post::SteeringChannel::roll},
                      .initial = kPullOutBankDeg,
                      .perturbation = 0.001,
                      .unit = kDegree}};
  search.targets = {{.variable = "heat_rate", .value = kMaxHeatRateBtu * kBtuPerFt2S, .tolerance = 0.01 * kBtuPerFt2S}};
  return search;
}

/// Run 2: maximize the time on the g-boundary (TIMRF1 at the departure, the deck's OPTVAR) over
/// phi_1, phi_2, phi_3 and T_D, subject to the crossrange at 50 000 ft, within 5 nmi (DEPTL).
/// Our choice: phi_1..3 <= 0 (the feedback laws' upper limit GNMX3T), as the controls' upper
/// bounds; without them the search reverses the bank.
inline post::SearchFormulation departure_search() {
  post::SearchFormulation search;
  const char* legs[3] = {"departure_1", "departure_2", "departure_3"};
  for (std::size_t k = 0; k < 3; ++k) {
    search.controls.push_back({.name = "bank_" + std::to_string(k + 1) + "_deg",
                               .handle = post::control::SteeringTarget{legs[k], post::SteeringChannel::roll},
                               .initial = kDepartureBankDeg[k],
                               .perturbation = 0.001,
                               .unit = kDegree,
                               .upper = 0.0});
  }
  search.controls.push_back({.name = "departure_time_s",
                             .handle = post::control::EndValue{"g_limit"},
                             .initial = kDepartureTimeS,
                             .perturbation = 0.01});
  search.targets = {
      {.variable = "crossrange", .value = kCrossrangeNmi * kNauticalMile, .tolerance = 5.0 * kNauticalMile}};
  search.objective =
      post::Objective{.variable = "time_reference_1", .at = {"departure_1"}, .sense = post::Objective::Sense::maximize};
  return search;
}

inline post::SearchOptions options() {
  post::SearchOptions options;
  options.max_iterations = 40;
  options.cost_tolerance = 0.01;
  options.control_tolerance = 1e-4;
  return options;
}

/// \brief The study: run 1 (the pull-out), then run 2 from its converged bank angle with the
/// closed-loop phases added and the departure search (ssto_entry_study.cpp).
std::vector<post::RunRecord> study(const Simulator& flight, const post::SearchOptions& settings = options());

}  // namespace ssto_entry
