#pragma once
// Targeting an entry to a landing site (the seed's Table 4, targeting row): a lifting glider
// enters at 400 000 ft and 7.4 km/s over the central Pacific and glides at a constant 40 deg
// angle of attack and zero bank to 100 000 ft over the site; Newton-Raphson finds the entry
// flight-path angle and heading that bring it there. The vehicle is representative, not a
// published one: 90 t, 250 m^2, C_L = C_D = 0.84 (L/D = 1, a Space-Shuttle-like hypersonic L/D).
// Shared by examples/entry_targeting.cpp and tests/optimize/entry_targeting.test.cpp.

#include <post/optimize.hpp>
#include <post/planet.hpp>
#include <post/trajectory.hpp>

#include <vector>

#include "compiled_once.hpp"

namespace entry_targeting {

const double kDegree = post::kRadiansPerDegree<double>;  // rad

/// The entry interface: 5 deg N, 160 deg W, 400 000 ft, 7.4 km/s relative; the flight-path angle
/// and heading are the controls' initial guess.
inline post::LaunchSite<> entry_interface(double flight_path_deg = -1.2, double heading_deg = 45.0) {
  return {.geocentric_latitude = 5.0 * kDegree,
          .longitude = -160.0 * kDegree,
          .altitude = 121920.0,
          .relative_speed = 7400.0,
          .relative_flight_path_angle = flight_path_deg * kDegree,
          .relative_heading = heading_deg * kDegree};
}

using Simulator = example::EntrySimulator;

/// A spherical Earth with the 1962 standard atmosphere (vacuum above its range).
inline Simulator simulator() {
  return {post::planets::spherical_earth(), post::UsStandard1962<>(post::AboveRange::vacuum), entry_interface()};
}

/// One gliding phase from the entry interface to 100 000 ft.
inline std::vector<post::PhaseInput<>> phases() {
  const post::Table<2> coefficient({std::vector<double>{0.0}, std::vector<double>{0.0}}, {0.84});
  return {{.name = "glide",
           .stage = post::Stage<>{90000.0, 0.0, {}, post::LiftDragAerodynamics<>(250.0, coefficient, coefficient)},
           .attitude = post::AttitudeAngles::aerodynamic,
           .pitch = post::SteeringPolynomial<>{40.0 * kDegree, {}},
           .roll = post::SteeringPolynomial<>{0.0, {}},
           .step = 2.0,
           .end = {"altitude", 30480.0}}};
}

/// The landing site's geocentric latitude and longitude (deg): the terminal area over which the
/// glide must end.
constexpr double kSiteLatitudeDeg = 40.0, kSiteLongitudeDeg = -70.0;

/// Targets within 0.001 deg (about 110 m); controls in deg from the guess.
inline post::SearchFormulation formulation(double flight_path_deg = -1.2, double heading_deg = 45.0) {
  post::SearchFormulation search;
  search.controls = {
      {.name = "entry_flight_path_deg",
       .handle = post::control::Start{&post::LaunchSite<>::relative_flight_path_angle},
       .initial = flight_path_deg,
       .perturbation = 1e-5,
       .unit = kDegree},
      {.name = "entry_heading_deg",
       .handle = post::control::Start{&post::LaunchSite<>::relative_heading},
       .initial = heading_deg,
       .perturbation = 1e-5,
       .unit = kDegree},
  };
  search.targets = {
      {.variable = "geocentric_latitude", .value = kSiteLatitudeDeg * kDegree, .tolerance = 1e-3 * kDegree},
      {.variable = "longitude", .value = kSiteLongitudeDeg * kDegree, .tolerance = 1e-3 * kDegree},
  };
  return search;
}

using Problem = post::TrajectoryProblem<Simulator>;

/// \brief The targeting: Newton-Raphson from the problem's initial controls, reporting each
/// iteration to `progress` when given (compiled once: example::target).
inline post::SearchResult solve(const Problem& problem, const post::SearchOptions& settings,
                                example::Progress progress = nullptr) {
  return example::target(problem, settings, progress);
}

}  // namespace entry_targeting
