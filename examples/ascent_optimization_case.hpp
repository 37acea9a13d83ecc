#pragma once
// The seed's Example 1 as a search: maximize the burnout weight of POST's sample ascent subject
// to h = 303 805 ft, V_I = 25 853 ft/s and gamma_I = 0 at burnout, with the eight pitch rates
// and the launch mass as controls (the seed's $SEARCH of Figure 29). Staging is a jettison of
// the first stage's dry mass (Staging::keep_mass), so that a change of the launch mass carries
// one to one to the burnout weight, as the seed explains. Shared by examples/ascent_optimization.cpp,
// tests/optimize/ascent_optimization.test.cpp and benchmarks/optimizer_ratios.cpp.

#include <post/optimize.hpp>

#include <array>
#include <string>
#include <vector>

#include "english_units.hpp"
#include "sample_ascent_case.hpp"

namespace ascent_optimization {

using namespace example::english;
const double kDegree = post::kRadiansPerDegree<double>;  // rad

/// The phases whose pitch rates are controls.
constexpr std::array<const char*, 8> kPitchPhases{"2", "3", "4", "5", "6", "7", "9", "10"};

/// The sample ascent with staging by jettison: at phase 9 the first stage's dry mass (its
/// structure less the whole second stage) is dropped and the second stage's propellant loaded.
template <post::Scalar T = double, class Models = post::AllModels>
std::vector<post::PhaseInput<T, Models>> phases() {
  auto phases = sample_ascent::phases<T, Models>();
  const post::Stage<T, Models> first = sample_ascent::first_stage<T, Models>();
  const post::Stage<T, Models> second = sample_ascent::second_stage<T, Models>();
  post::PhaseInput<T, Models>& staging = phases[8];
  staging.staging = post::Staging::keep_mass;
  staging.jettison_mass = first.structure_mass - (second.structure_mass + second.propellant_mass);
  return phases;
}

/// A guess as far off as POST's (P2 >= 1e7): every optimal pitch rate rounded to one
/// significant figure, and a launch mass of 4 000 000 lb (33 281 lb below the sample's).
inline std::vector<double> far_guess() {
  return {-0.4, -0.5, -0.2, -0.7, -0.3, -0.07, -0.1, -0.1, 4.0e6};
}

/// A start near POST's (seed Table 13: W_BO 308 000 lb, P2 4e7): POST's optimal pitch rates to two
/// significant figures and the launch weight that burns out at 308 000 lb (P2 2.1e6 here).
inline std::vector<double> near_post_guess() {
  return {-0.40, -0.46, -0.17, -0.68, -0.29, -0.069, -0.13, -0.12, 4.031e6};
}

/// The $SEARCH block: controls (pitch rates in deg/s, launch mass in lb), the three burnout
/// targets with the tolerances of seed eq. 38, and the burnout weight maximized.
inline post::SearchFormulation formulation(const std::vector<double>& guess = far_guess()) {
  post::SearchFormulation search;
  for (std::size_t i = 0; i < kPitchPhases.size(); ++i) {
    const std::string phase = kPitchPhases[i];
    search.controls.push_back({.name = "pitch_rate_" + phase + "_deg_s",
                               .handle = post::control::SteeringCoefficient{phase, post::SteeringChannel::pitch, 1},
                               .initial = guess[i],
                               .perturbation = 1e-5,
                               .unit = kDegree,
                               .scale = 0.1});
  }
  search.controls.push_back({.name = "launch_weight_lb",
                             .handle = post::control::LaunchMass{},
                             .initial = guess[8],
                             .perturbation = 2.0,
                             .unit = kPoundMass,
                             .scale = 2.0e4});
  search.targets = {
      {.variable = "altitude", .value = 303805.0 * kFoot, .tolerance = 100.0 * kFoot},
      {.variable = "inertial_speed", .value = 25853.0 * kFoot, .tolerance = 0.1 * kFoot},
      {.variable = "inertial_flight_path_angle", .value = 0.0, .tolerance = 0.001 * kDegree},
  };
  search.objective = post::Objective{.variable = "weight", .sense = post::Objective::Sense::maximize};
  return search;
}

/// The search's tolerances: converged when two iteration pairs change the burnout weight by less
/// than 1 lb and the scaled controls by less than 0.01 (0.001 deg/s, 200 lb).
inline post::SearchOptions options(std::size_t threads = 1) {
  post::SearchOptions options;
  options.max_iterations = 60;
  options.cost_tolerance = 1.0 * kPoundForce;
  options.control_tolerance = 1e-2;
  options.threads = threads;
  return options;
}

using Problem = post::TrajectoryProblem<sample_ascent::Simulator>;

/// \brief The search: the projected gradient method from the problem's initial controls,
/// reporting each iteration to `progress` when given (compiled once: example::optimize).
inline post::SearchResult solve(const Problem& problem, const post::SearchOptions& settings,
                                example::Progress progress = nullptr) {
  return example::optimize(problem, settings, progress);
}

}  // namespace ascent_optimization
