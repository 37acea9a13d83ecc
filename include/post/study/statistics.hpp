#pragma once
/// \file
/// \brief The statistics of a study's output: mean, standard deviation, extremes and the
/// percentiles a dispersion analysis reports.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "post/core/error.hpp"

namespace post {

/// \brief The percentiles a summary gives: 1, 50, 99 and 99.87 (the 3-sigma one-sided level).
inline constexpr std::array<double, 4> kSummaryPercentiles{1.0, 50.0, 99.0, 99.87};

/// \brief A summary of `count` values: the sample mean and standard deviation (n - 1), the
/// extremes, and the percentiles `kSummaryPercentiles`.
struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double deviation = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  std::array<double, 4> percentiles{};
};

/// \brief The `q`-th percentile (0 to 100) of the sorted values `sorted`: linear between the
/// order statistics at `h = (n - 1) q / 100` (Hyndman and Fan's definition 7).
inline double percentile(const std::vector<double>& sorted, double q) {
  const double h = static_cast<double>(sorted.size() - 1) * q / 100.0;
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

/// \brief The summary of `values` (of the output `name`, for messages); throws `InputError` for
/// none, or for a value that is not finite (a failed run's output must be left out by the caller,
/// who knows why it failed).
inline Summary summarize(std::vector<double> values, const std::string& name) {
  if (values.empty()) throw InputError("no values of '" + name + "' to summarize", "summarize a study of runs");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError("the value " + std::to_string(i) + " of '" + name + "' is not finite",
                       "leave the runs that failed out of the summary, and report them");
    }
  }
  Summary s;
  s.count = values.size();
  double sum = 0.0;
  for (const double v : values)
    sum += v;
  s.mean = sum / static_cast<double>(s.count);
  double squares = 0.0;
  for (const double v : values)
    squares += (v - s.mean) * (v - s.mean);
  s.deviation = s.count > 1 ? std::sqrt(squares / static_cast<double>(s.count - 1)) : 0.0;
  std::sort(values.begin(), values.end());
  s.minimum = values.front();
  s.maximum = values.back();
  for (std::size_t k = 0; k < kSummaryPercentiles.size(); ++k)
    s.percentiles[k] = percentile(values, kSummaryPercentiles[k]);
  return s;
}

/// \brief The fraction of `values` for which `meets(value)` holds.
template <class Predicate>
double fraction_meeting(const std::vector<double>& values, const Predicate& meets) {
  if (values.empty()) return 0.0;
  return static_cast<double>(std::count_if(values.begin(), values.end(), meets)) / static_cast<double>(values.size());
}

}  // namespace post
