#pragma once
// What `post run` asks of the flight of a problem, and the simulators it is flown by: one per
// choice of planet models a deck can make, each compiled in a file of its own (run_*.cpp).

#include <cstddef>
#include <string>

#include "post/core/units.hpp"
#include "post/io/deck_run.hpp"

namespace post_program {

/// What the command line asks of a run.
struct RunSettings {
  bool json = false;
  post::UnitSystem units = post::UnitSystem::english;
  /// A CSV of the final trajectory, or empty; a PNG of it (and, without `profile`, its CSV
  /// beside it as FILE.png.csv), or empty. Problems after the first write FILE_2.csv, ...
  std::string profile;
  std::string plot;
  std::size_t threads = 1;
};

/// What a run of one problem gives, for the JSON document.
struct RunOutcome {
  std::string json;  ///< the problem's JSON object
};

/// Problem `problem` (0-based) over POST's 1962 atmosphere and point-mass gravity (run_spherical.cpp).
RunOutcome run_spherical(const post::DeckRun& run, std::size_t problem, const RunSettings& settings);
/// Problem `problem` over POST's 1962 atmosphere and the planet's zonal gravity (run_oblate.cpp).
RunOutcome run_oblate(const post::DeckRun& run, std::size_t problem, const RunSettings& settings);

/// Problem `problem` over the simulator its planet models select.
inline RunOutcome run_deck_problem(const post::DeckRun& run, std::size_t problem, const RunSettings& settings) {
  return run.trajectory.gravity == post::DeckGravity::point_mass ? run_spherical(run, problem, settings)
                                                                 : run_oblate(run, problem, settings);
}

}  // namespace post_program
