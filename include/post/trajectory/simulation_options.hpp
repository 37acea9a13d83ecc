#pragma once
/// \file
/// \brief The options that bound a run.

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>

#include "post/core/error.hpp"

namespace post {

/// \brief Options of a run.
struct SimulationOptions {
  double max_time = 1.0e5;          ///< s; reaching it before the last event is an error
  double event_tolerance = 1.0e-8;  ///< |criterion - value| at an event, in the criterion's SI unit; at most 1
  /// Altitude bounds, m: reaching one ends the run there, located like an event, with the reason
  /// in `SimulationResult::termination`. The lower bound is the surface by default (impact), 1 mm
  /// below it so that a start on the surface is above it despite rounding; -infinity flies
  /// through the ground, where the models have no meaning.
  double min_altitude = -1.0e-3;
  double max_altitude = std::numeric_limits<double>::infinity();
  std::size_t max_steps = 10'000'000;  ///< per phase; more is an error
  /// The samples a run stores (one per step, or per `sample_interval`, and two per event), a
  /// bound on its memory (a 3DOF sample is 1192 bytes: about 1.2 GB by default); more is an error
  /// that names the step.
  std::size_t max_samples = 1'000'000;
  /// s: 0 stores a sample after every step; a positive interval stores a step's sample only when
  /// it is at least this long after the last one stored (the samples at events, a phase's end
  /// among them, are always stored), so a run of many short steps keeps a bounded record.
  double sample_interval = 0.0;
  /// Compute the `OrbitVariables` (the conic, radius, geodetic latitude, azimuths, impact point:
  /// 1-2 us a sample over an oblate planet) at every sample; without it they are NaN in the
  /// samples of a run none of whose event criteria or targets reads one, and computed where a
  /// model reads them.
  bool orbit_variables = false;

  /// \brief Throws `InputError` naming the field and its value for a time limit or tolerance that
  /// is not positive and finite, unordered altitude bounds, a zero count, or a sample interval
  /// that is negative or not finite.
  const SimulationOptions& validate() const {
    const auto refuse = [](const char* field, auto value, const char* fix) {
      std::ostringstream problem;
      problem << "SimulationOptions::" << field << " is " << value;
      throw InputError(problem.str(), fix);
    };
    if (!(max_time > 0.0 && std::isfinite(max_time))) refuse("max_time", max_time, "give a positive finite time in s");
    // The tolerance is absolute, in the criterion's SI unit (s, m, kg, ...): above 1 an event
    // would fire far from its value, a phase end at once.
    if (!(event_tolerance > 0.0 && event_tolerance <= 1.0))
      refuse("event_tolerance", event_tolerance, "give a tolerance in (0, 1] in the criteria's SI units, e.g. 1e-8");
    if (!(min_altitude < max_altitude))
      refuse("min_altitude", min_altitude, "give a lower altitude bound below max_altitude (m)");
    if (max_steps == 0) refuse("max_steps", max_steps, "give a positive number of steps per phase");
    if (max_samples == 0) refuse("max_samples", max_samples, "give a positive number of samples");
    if (!(sample_interval >= 0.0 && std::isfinite(sample_interval)))
      refuse("sample_interval", sample_interval, "give 0 (a sample per step) or a positive finite interval in s");
    return *this;
  }
};

}  // namespace post
