#pragma once
/// \file
/// \brief The options that bound a run.

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "post/core/error.hpp"

namespace post {

/// \brief Options of a run.
struct SimulationOptions {
  double max_time = 1.0e5;          ///< s; reaching it before the last event is an error
  double event_tolerance = 1.0e-8;  ///< |criterion - value| at an event, in the criterion's SI unit
  /// Altitude bounds, m: reaching one ends the run there, located like an event, with the reason
  /// in `SimulationResult::termination`. The lower bound is the surface by default (impact), 1 mm
  /// below it so that a start on the surface is above it despite rounding; -infinity flies
  /// through the ground, where the models have no meaning.
  double min_altitude = -1.0e-3;
  double max_altitude = std::numeric_limits<double>::infinity();
  std::size_t max_steps = 10'000'000;  ///< per phase; more is an error

  /// \brief Throws `InputError` for a time limit or tolerance that is not positive and finite, or
  /// unordered altitude bounds.
  const SimulationOptions& validate() const {
    if (!(max_time > 0.0 && std::isfinite(max_time) && event_tolerance > 0.0 && std::isfinite(event_tolerance) &&
          min_altitude < max_altitude && max_steps > 0)) {
      throw InputError("the simulation options are not usable (max_time " + std::to_string(max_time) +
                           " s, event_tolerance " + std::to_string(event_tolerance) + ", altitude bounds [" +
                           std::to_string(min_altitude) + ", " + std::to_string(max_altitude) + "] m)",
                       "give a positive finite max_time and event_tolerance, min_altitude < max_altitude, "
                       "and max_steps > 0");
    }
    return *this;
  }
};

}  // namespace post
