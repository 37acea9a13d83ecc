#pragma once
/// \file
/// \brief Output of a run: a print block of chosen dictionary variables at a print interval and
/// at both sides of every event, a profile (CSV) of any variables, and a phase summary, in
/// English or metric units.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/units.hpp"
#include "post/planet/geopotential.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief What to print: dictionary variables (names or POST short names), the unit system and
/// its constants, and the print interval (s; 0 prints every sample). Print times are the samples
/// at multiples of the interval, so give an interval that the phases' steps divide.
struct PrintBlock {
  std::vector<std::string> variables;
  UnitSystem units = UnitSystem::english;
  UnitConstants constants{};
  double interval = 0.0;
};

namespace detail {

/// The dictionary entries of `names`, resolved once.
template <Scalar T>
std::vector<const FlightVariableInfo<T>*> resolve(const std::vector<std::string>& names) {
  if (names.empty()) throw InputError("the print block names no variables", "list the variables to print");
  std::vector<const FlightVariableInfo<T>*> entries;
  entries.reserve(names.size());
  for (const auto& name : names)
    entries.push_back(&find_flight_variable<T>(name));
  return entries;
}

template <Scalar T>
double in_units(const FlightVariables<T>& v, const FlightVariableInfo<T>& entry, const PrintBlock& block) {
  return from_si(to_double(v.*entry.field), entry.dimension, block.units, block.constants);
}

}  // namespace detail

/// \brief Writes `block` for `result`: a header of names and units, then a row at the first sample
/// at or after each print time, the first sample's time plus a multiple of the interval (the
/// integration is not interrupted to print),
/// two rows per event (`-`: the data of the phase that ends, `+`: of the one that starts), and the
/// final state.
template <Scalar T, class State>
void write_print_block(std::ostream& out, const SimulationResult<T, State>& result, const PrintBlock& block) {
  if (!(block.interval >= 0.0) || !std::isfinite(block.interval)) {
    throw InputError("the print interval " + std::to_string(block.interval) + " s is not usable",
                     "give a print interval >= 0 s (0 prints every sample)");
  }
  const auto entries = detail::resolve<T>(block.variables);
  const auto saved_flags = out.flags();
  const auto saved_precision = out.precision();
  std::vector<int> width;
  for (const auto* entry : entries)
    width.push_back(std::max<int>(16, static_cast<int>(entry->name.size()) + 2));
  constexpr int kLabel = 10;
  out << std::setw(kLabel) << "";
  for (std::size_t i = 0; i < entries.size(); ++i)
    out << std::setw(width[i]) << entries[i]->name;
  out << '\n' << std::setw(kLabel) << "";
  for (std::size_t i = 0; i < entries.size(); ++i)
    out << std::setw(width[i]) << unit_symbol(entries[i]->dimension, block.units);
  out << '\n';
  const auto row = [&](std::string_view label, const FlightVariables<T>& v) {
    out << std::setw(kLabel) << label << std::setprecision(10);
    for (std::size_t i = 0; i < entries.size(); ++i)
      out << std::setw(width[i]) << detail::in_units(v, *entries[i], block);
    out << '\n';
  };
  std::size_t next_event = 0;
  const double first = result.samples.empty() ? 0.0 : to_double(result.samples.front().variables.time);
  double printed_up_to = -std::numeric_limits<double>::infinity();  // the last print time passed
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    const auto& v = result.samples[k].variables;
    bool printed = false;
    while (next_event < result.events.size() && result.events[next_event].before.variables.time == v.time) {
      const auto& e = result.events[next_event++];
      row("ev " + e.name + " -", e.before.variables);
      row("ev " + e.name + " +", e.after.variables);
      printed = true;
    }
    // The print times are first + n * interval; print the first sample at or after each.
    const double time = to_double(v.time);
    const double due =
        block.interval > 0.0 ? first + std::floor((time - first) / block.interval) * block.interval : time;
    if (k + 1 == result.samples.size()) {
      row("end", v);
    } else if (!printed && due > printed_up_to) {
      row("", v);
    }
    printed_up_to = std::max(printed_up_to, due);
  }
  out.flags(saved_flags);
  out.precision(saved_precision);
}

/// \brief Writes a CSV profile of `variables` at every sample: a header `name [unit]`, then rows.
template <Scalar T, class State>
void write_profile(std::ostream& out, const SimulationResult<T, State>& result, const PrintBlock& block) {
  const auto entries = detail::resolve<T>(block.variables);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    out << (i ? "," : "") << entries[i]->name << " [" << unit_symbol(entries[i]->dimension, block.units) << ']';
  }
  const auto saved_precision = out.precision();
  out << '\n' << std::setprecision(12);
  for (const auto& s : result.samples) {
    for (std::size_t i = 0; i < entries.size(); ++i)
      out << (i ? "," : "") << detail::in_units(s.variables, *entries[i], block);
    out << '\n';
  }
  out.precision(saved_precision);
}

/// \brief Writes one line per phase: its name, start and end time (s), duration (s), and the
/// mass at its start and end in `units`.
template <Scalar T, class State>
void write_phase_summary(std::ostream& out, const SimulationResult<T, State>& result,
                         UnitSystem units = UnitSystem::english, const UnitConstants& constants = {}) {
  const auto saved_flags = out.flags();
  const auto saved_precision = out.precision();
  const auto mass = [&](const T& kg) {
    return from_si(to_double(kg) * kStandardGravity, Dimension::weight, units, constants);
  };
  out << std::setw(8) << "phase" << std::setw(14) << "start, s" << std::setw(14) << "end, s" << std::setw(14)
      << "duration, s" << std::setw(20) << (units == UnitSystem::english ? "weight start, lb" : "weight start, N")
      << std::setw(20) << (units == UnitSystem::english ? "weight end, lb" : "weight end, N") << '\n';
  for (std::size_t k = 0; k < result.phase_starts.size(); ++k) {
    const auto& start = result.phase_starts[k].variables;
    const auto& end = k + 1 < result.phase_starts.size() ? result.events[result.phase_event[k + 1]].before.variables
                                                         : result.final.variables;
    const std::string& name = result.phase_names[k];
    out << std::setw(8) << name << std::fixed << std::setprecision(4) << std::setw(14) << start.time << std::setw(14)
        << end.time << std::setw(14) << end.time - start.time << std::setprecision(2) << std::setw(20)
        << mass(start.mass) << std::setw(20) << mass(end.mass) << '\n'
        << std::defaultfloat;
  }
  out.flags(saved_flags);
  out.precision(saved_precision);
}

}  // namespace post
