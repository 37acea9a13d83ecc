#pragma once
// POST's sample case (Utilization Manual; the seed's Example 1): a Space-Shuttle-type two-stage
// ascent, as transcribed in ../shared/reference/post-sample-ascent.json (TiborVoelcker/post,
// utils/example.json). SI units; pitch rates in deg/s as given, converted below. This is input
// data, shared by examples/sample_ascent.cpp, the tests and the benchmarks, in any scalar type `T`
// and for any model set `Models` that has rockets, lift/drag tables, polynomial steering and RK4.

#include <post/planet.hpp>
#include <post/trajectory.hpp>

#include <numbers>
#include <vector>

#include "compiled_once.hpp"

namespace sample_ascent {

/// Inertial Euler pitch as a polynomial in the time since the phase's event, rates in deg/s,
/// deg/s^2, deg/s^3; the constant term carries over from the previous phase.
template <post::Scalar T = double>
post::SteeringPolynomial<T> pitch_rates(double rate, double quadratic, double cubic) {
  const T deg = post::kRadiansPerDegree<T>;
  return {std::nullopt, {T(rate) * deg, T(quadratic) * deg, T(cubic) * deg}};
}

/// first_stage.
template <post::Scalar T = double, class Models = post::AllModels>
post::Stage<T, Models> first_stage() {
  const std::vector<T> drag_alpha{-0.34906585, -0.0872664626, 0, 0.0872664626, 0.34906585};
  const std::vector<T> drag_mach{0, 0.5, 0.7, 0.8, 1, 1.2, 1.5, 2.0, 3, 5, 7, 10};
  const std::vector<T> lift_alpha{-0.34906585, 0, 0.0872664626, 0.34906585};
  const std::vector<T> lift_mach{0, 0.5, 0.7, 0.8, 1, 1.2, 1.5, 2.0, 3, 5, 7, 10};
  return {
      809336.355,
      1020129.31,
      {post::RocketEngine<T>{24340670.3, 439.0, 21.5999568}},
      post::LiftDragAerodynamics<T>(
          T(418.06368),
          post::Table<2, T>({drag_alpha, drag_mach},
                            {1.456, 1.585, 1.598, 1.242, 3.157, 2.996, 1.816, 1.301, 0.85,  0.482, 0.382, 0.396,
                             0.263, 0.338, 0.11,  0.302, 0.69,  0.671, 0.563, 0.48,  0.383, 0.256, 0.212, 0.21,
                             0.18,  0.18,  0.2,   0.251, 0.495, 0.502, 0.485, 0.456, 0.391, 0.272, 0.231, 0.231,
                             0.263, 0.338, 0.11,  0.302, 0.69,  0.671, 0.563, 0.48,  0.383, 0.256, 0.212, 0.21,
                             1.456, 1.585, 1.598, 1.242, 3.157, 2.996, 1.816, 1.301, 0.85,  0.482, 0.382, 0.396}),
          post::Table<2, T>({lift_alpha, lift_mach},
                            {-1.01, -1.025, -0.99, -0.815, -1.08, -1.11, -0.895, -0.788, -0.635, -0.48, -0.43, -0.43,
                             0.015, 0.04,   0.01,  -0.045, 0.08,  0.038, -0.02,  -0.108, -0.145, -0.15, -0.15, -0.15,
                             0.545, 0.75,   0.53,  0.365,  0.69,  0.638, 0.43,   0.242,  0.11,   0.025, 0.0,   0.0,
                             2.135, 2.24,   2.09,  1.595,  2.52,  2.438, 1.78,   1.292,  0.875,  0.55,  0.45,  0.45}))};
}

/// second_stage.
template <post::Scalar T = double, class Models = post::AllModels>
post::Stage<T, Models> second_stage() {
  const std::vector<T> drag_alpha{-0.34906585, -0.0698131701, 0, 0.0872664626, 0.174532925, 0.34906585, 0.523598776};
  const std::vector<T> drag_mach{0, 0.2, 0.6, 0.8, 0.9, 1.3, 1.5, 2, 2.48, 3, 3.9, 40};
  const std::vector<T> lift_alpha{-0.34906585, -0.0698131701, 0, 0.0872664626, 0.174532925, 0.34906585, 0.523598776};
  const std::vector<T> lift_mach{0, 0.2, 0.6, 0.8, 0.9, 1.3, 1.5, 2, 2.48, 3, 3.9, 40};
  return {140741.158,
          366956.252,
          {post::RocketEngine<T>{6365405.55, 459.0, 14.3572358}},
          post::LiftDragAerodynamics<T>(
              T(449.650714),
              post::Table<2, T>(
                  {drag_alpha, drag_mach},
                  {0.024, 0.024, 0.026, 0.028, 0.035, 0.93,  0.122, 0.116, 0.1,   0.092, 0.082, 0.03,  0.024, 0.024,
                   0.026, 0.028, 0.035, 0.93,  0.122, 0.116, 0.1,   0.092, 0.082, 0.03,  0.026, 0.026, 0.026, 0.024,
                   0.036, 0.092, 0.118, 0.106, 0.091, 0.082, 0.074, 0.022, 0.042, 0.042, 0.04,  0.042, 0.076, 0.124,
                   0.142, 0.124, 0.098, 0.088, 0.079, 0.033, 0.076, 0.076, 0.08,  0.1,   0.13,  0.194, 0.192, 0.165,
                   0.127, 0.114, 0.095, 0.057, 0.36,  0.36,  0.362, 0.44,  0.41,  0.39,  0.36,  0.32,  0.242, 0.224,
                   0.216, 0.238, 0.36,  0.36,  0.36,  0.44,  0.41,  0.39,  0.36,  0.32,  0.44,  0.418, 0.4,   0.3}),
              post::Table<2, T>(
                  {lift_alpha, lift_mach},
                  {-0.07, -0.08, -0.12, -0.12, -0.12, -0.12, -0.12, -0.13, -0.14, -0.12, -0.1, -0.14, -0.07, -0.08,
                   -0.12, -0.12, -0.12, -0.12, -0.12, -0.13, -0.14, -0.12, -0.1,  -0.14, 0.08, 0.08,  0.08,  0.06,
                   0.06,  0.07,  0.04,  0.0,   -0.02, -0.03, -0.04, 0.03,  0.29,  0.29,  0.29, 0.28,  0.28,  0.3,
                   0.24,  0.17,  0.12,  0.09,  0.08,  0.21,  0.5,   0.6,   0.49,  0.48,  0.52, 0.52,  0.41,  0.33,
                   0.25,  0.2,   0.15,  0.4,   0.94,  0.94,  0.92,  0.9,   0.94,  0.89,  0.75, 0.68,  0.67,  0.65,
                   0.62,  0.76,  0.94,  0.94,  0.92,  0.9,   0.94,  0.89,  0.75,  0.68,  0.67, 0.65,  0.62,  0.76}))};
}

/// Launch at geocentric latitude 28.5 deg, longitude 279.4 deg, azimuth 90 deg, on the pad.
template <post::Scalar T = double>
post::LaunchSite<T> launch_site() {
  const T deg = post::kRadiansPerDegree<T>;
  return {T(28.5) * deg, T(279.4) * deg, T(0), T(90.0) * deg};
}

/// The eleven phases: stage 1 to depletion, a 7 s coast without engines, stage 2 to depletion.
/// The pitch rates are POST's converged optimum of Example 1; 29.41995 m/s^2 is the 3 g limit.
template <post::Scalar T = double, class Models = post::AllModels>
std::vector<post::PhaseInput<T, Models>> phases() {
  const auto pitch_rates = [](double rate) { return sample_ascent::pitch_rates<T>(rate, 0, 0); };
  return {
      {.name = "1",
       .stage = first_stage<T, Models>(),
       .pitch = pitch_rates(0),
       .step = 5.0,
       .max_acceleration = -1.0,
       .end = {"time", 15.0}},
      {.name = "2", .pitch = pitch_rates(-0.40295911), .end = {"time", 25.0}},
      {.name = "3", .pitch = pitch_rates(-0.45585362), .end = {"time", 40.0}},
      {.name = "4", .pitch = pitch_rates(-0.167888963), .end = {"time", 60.0}},
      {.name = "5", .pitch = pitch_rates(-0.677243251), .max_acceleration = 29.41995, .end = {"time", 120.0}},
      {.name = "6", .pitch = pitch_rates(-0.287672429), .end = {"time", 150.0}},
      {.name = "7", .pitch = pitch_rates(-0.0685708451), .step = 10.0, .end = {"propellant_mass", 0.0}},
      {.name = "8",
       .engines = std::vector<typename Models::template engine<T>>{},
       .max_acceleration = -1.0,
       .end = {"time_since_event", 7.0}},
      {.name = "9",
       .stage = second_stage<T, Models>(),
       .pitch = pitch_rates(-0.130635729),
       .step = 20.0,
       .max_acceleration = 29.41995,
       .end = {"time_since_event", 100.0}},
      {.name = "10", .pitch = pitch_rates(-0.116711775), .end = {"time_since_event", 150.0}},
      {.name = "11", .end = {"propellant_mass", 0.0}},
  };
}

/// The simulator of the case: POST's spherical Earth (point-mass gravity: it has no harmonics)
/// and its Table IV-1 1962 atmosphere.
template <post::Scalar T = double, class Models = post::AllModels>
using SimulatorOf =
    post::Simulator<post::PostStandard1962<T>, post::PointMassGravity<T>, post::NoWind<T>, post::NoGuidance, Models>;
using Simulator = SimulatorOf<>;
static_assert(std::same_as<Simulator, example::AscentSimulator>);

template <post::Scalar T = double, class Models = post::AllModels>
SimulatorOf<T, Models> simulator() {
  const auto earth = post::planets::spherical_earth<T>();
  return {earth, post::PostStandard1962<T>(), launch_site<T>(),
          post::PointMassGravity<T>(earth.gravitational_parameter)};
}

/// The model set the case needs and no more: rockets, lift/drag tables, polynomial steering, no
/// heating, RK4. A simulator of this set keeps no dispatch among models.
using Models =
    post::ModelSet<post::Engines<post::RocketEngine>, post::Aerodynamics<post::LiftDragAerodynamics>,
                   post::Steering<post::SteeringPolynomial>, post::HeatRates<>, post::Integrators<post::FixedStepRk4>>;

}  // namespace sample_ascent
