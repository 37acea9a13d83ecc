#pragma once
/// \file
/// \brief A study's output: the CSV of all runs (each run's inputs and outputs) and the JSON
/// summary (per output its statistics, per constraint the fraction of runs meeting it).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "post/core/error.hpp"
#include "post/io/json.hpp"
#include "post/study/monte_carlo.hpp"
#include "post/study/statistics.hpp"

namespace post {

/// \brief One output of a study: its name (with its unit, e.g. "burnout_altitude_m") and its
/// value in each run, in run order.
struct StudyColumn {
  std::string name;
  std::vector<double> values;
};

/// \brief A constraint on a study's output and the fraction of runs that meet it.
struct ConstraintFraction {
  std::string name;
  double fraction = 0.0;
};

/// \brief Writes the CSV of runs `first` to `first + n - 1` of `study` (n the columns' length):
/// a header `run,<inputs>,<outputs>`, then per run its index, its drawn values and its outputs,
/// each the shortest decimal that reads back as the same double, or empty where it is not finite
/// (a failed run's outputs).
template <StudyDesign Study>
void write_study_csv(std::ostream& out, const Study& study, std::uint64_t first,
                     const std::vector<StudyColumn>& columns) {
  const std::size_t n = columns.empty() ? 0 : columns.front().values.size();
  for (const StudyColumn& c : columns) {
    if (c.values.size() != n) {
      throw InputError("the study's output '" + c.name + "' has " + std::to_string(c.values.size()) +
                           " values where the first has " + std::to_string(n),
                       "give every output one value per run");
    }
  }
  out << "run";
  for (const auto& input : study.inputs())
    out << ',' << input.name;
  for (const StudyColumn& c : columns)
    out << ',' << c.name;
  out << '\n';
  for (std::size_t i = 0; i < n; ++i) {
    out << first + i;
    for (const double v : study.draw(first + i))
      out << ',' << json_number(v);
    for (const StudyColumn& c : columns)
      out << ',' << (std::isfinite(c.values[i]) ? json_number(c.values[i]) : "");
    out << '\n';
  }
}

/// \brief Writes the JSON summary of the runs that did not fail (`columns` holds theirs only;
/// `failed` counts the others): `{"runs": n, "failed": f, "outputs": {name: {"mean", "deviation",
/// "minimum", "maximum", "p1", "p50", "p99", "p99_87"}}, "constraints": {name: fraction}}`.
inline void write_study_summary(std::ostream& out, const std::vector<StudyColumn>& columns, std::size_t failed,
                                const std::vector<ConstraintFraction>& constraints = {}) {
  static const char* const percentile_keys[] = {"p1", "p50", "p99", "p99_87"};
  out << "{\"runs\": " << (columns.empty() ? 0 : columns.front().values.size()) << ", \"failed\": " << failed
      << ", \"outputs\": {";
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const Summary s = summarize(columns[k].values, columns[k].name);
    out << (k ? ", " : "") << json_string(columns[k].name) << ": {\"mean\": " << json_number(s.mean)
        << ", \"deviation\": " << json_number(s.deviation) << ", \"minimum\": " << json_number(s.minimum)
        << ", \"maximum\": " << json_number(s.maximum);
    for (std::size_t p = 0; p < s.percentiles.size(); ++p)
      out << ", \"" << percentile_keys[p] << "\": " << json_number(s.percentiles[p]);
    out << '}';
  }
  out << "}, \"constraints\": {";
  for (std::size_t k = 0; k < constraints.size(); ++k)
    out << (k ? ", " : "") << json_string(constraints[k].name) << ": " << json_number(constraints[k].fraction);
  out << "}}\n";
}

}  // namespace post
