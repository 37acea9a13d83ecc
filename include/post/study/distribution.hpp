#pragma once
/// \file
/// \brief The distributions of a dispersion study's inputs: normal, uniform, truncated normal
/// and tabulated, each drawn through its quantile function from a probability in (0, 1).

#include <boost/math/special_functions/erf.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "post/core/error.hpp"

namespace post {

/// \brief The standard normal distribution function `Phi(z) = erfc(-z / sqrt 2) / 2`.
inline double standard_normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

/// \brief Its inverse, `Phi^-1(p) = -sqrt 2 erfc^-1(2 p)`, for p in (0, 1).
inline double standard_normal_quantile(double p) {
  return -std::numbers::sqrt2 * boost::math::erfc_inv(2.0 * p);
}

/// \brief A normal distribution of mean `mean` and standard deviation `deviation` (>= 0).
struct Normal {
  double mean = 0.0;
  double deviation = 1.0;
};

/// \brief A uniform distribution on [`low`, `high`].
struct Uniform {
  double low = 0.0;
  double high = 1.0;
};

/// \brief A normal distribution of mean `mean` and deviation `deviation` before truncation,
/// restricted to [`low`, `high`] (drawn by inverting the truncated distribution function).
struct TruncatedNormal {
  double mean = 0.0;
  double deviation = 1.0;
  double low = -1.0;
  double high = 1.0;
};

/// \brief A tabulated distribution: its distribution function through the points
/// (`values[i]`, `probabilities[i]`), linear between them, from probability 0 at the first value
/// to 1 at the last (values increasing, probabilities non-decreasing).
struct TabulatedDistribution {
  std::vector<double> values;
  std::vector<double> probabilities;
};

/// \brief The distribution of one dispersed input.
using Distribution = std::variant<Normal, Uniform, TruncatedNormal, TabulatedDistribution>;

/// \brief Throws `InputError` naming the input `which` for a distribution that cannot be drawn
/// from: a negative or non-finite deviation, unordered bounds, a truncation that leaves no
/// probability, a table that is not a distribution function.
inline void validate(const Distribution& distribution, const std::string& which) {
  const auto refuse = [&](const std::string& problem, const std::string& fix) {
    throw InputError(which + ": " + problem, fix);
  };
  const auto text = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  if (const auto* n = std::get_if<Normal>(&distribution)) {
    if (!(std::isfinite(n->mean) && std::isfinite(n->deviation) && n->deviation >= 0.0))
      refuse("a normal distribution of mean " + text(n->mean) + " and deviation " + text(n->deviation),
             "give a finite mean and a deviation >= 0");
  } else if (const auto* u = std::get_if<Uniform>(&distribution)) {
    if (!(std::isfinite(u->low) && std::isfinite(u->high) && u->low <= u->high))
      refuse("a uniform distribution on [" + text(u->low) + ", " + text(u->high) + "]",
             "give finite bounds, low <= high");
  } else if (const auto* t = std::get_if<TruncatedNormal>(&distribution)) {
    const bool finite =
        std::isfinite(t->mean) && std::isfinite(t->deviation) && std::isfinite(t->low) && std::isfinite(t->high);
    if (!(finite && t->deviation > 0.0 && t->low < t->high))
      refuse("a truncated normal distribution of mean " + text(t->mean) + " and deviation " + text(t->deviation) +
                 " on [" + text(t->low) + ", " + text(t->high) + "]",
             "give a finite mean, a deviation > 0 and finite bounds, low < high");
    const double mass = standard_normal_cdf((t->high - t->mean) / t->deviation) -
                        standard_normal_cdf((t->low - t->mean) / t->deviation);
    if (!(mass > 1e-12))
      refuse("a truncated normal distribution keeps a probability of " + text(mass) + " of its normal",
             "move the bounds toward the mean (within some 7 deviations)");
  } else {
    const auto& table = std::get<TabulatedDistribution>(distribution);
    const std::size_t count = table.values.size();
    bool ok = count >= 2 && table.probabilities.size() == count && table.probabilities.front() == 0.0 &&
              table.probabilities.back() == 1.0;
    for (std::size_t i = 0; ok && i < count; ++i) {
      ok = std::isfinite(table.values[i]) && std::isfinite(table.probabilities[i]) &&
           (i == 0 || (table.values[i] > table.values[i - 1] && table.probabilities[i] >= table.probabilities[i - 1]));
    }
    if (!ok)
      refuse("a tabulated distribution of " + std::to_string(count) + " values and " +
                 std::to_string(table.probabilities.size()) + " probabilities that is not a distribution function",
             "give at least two increasing values with non-decreasing probabilities from 0 to 1");
  }
}

/// \brief The value of probability `p` (in (0, 1)) of `distribution`: its quantile function.
inline double quantile(const Distribution& distribution, double p) {
  if (const auto* n = std::get_if<Normal>(&distribution)) return n->mean + n->deviation * standard_normal_quantile(p);
  if (const auto* u = std::get_if<Uniform>(&distribution)) return u->low + (u->high - u->low) * p;
  if (const auto* t = std::get_if<TruncatedNormal>(&distribution)) {
    const double a = standard_normal_cdf((t->low - t->mean) / t->deviation);
    const double b = standard_normal_cdf((t->high - t->mean) / t->deviation);
    const double x = t->mean + t->deviation * standard_normal_quantile(a + p * (b - a));
    return x < t->low ? t->low : x > t->high ? t->high : x;  // rounding at the tails only
  }
  const auto& table = std::get<TabulatedDistribution>(distribution);
  std::size_t i = 1;
  while (i + 1 < table.values.size() && table.probabilities[i] < p)
    ++i;
  const double p0 = table.probabilities[i - 1], p1 = table.probabilities[i];
  const double w = p1 > p0 ? (p - p0) / (p1 - p0) : 0.0;
  return table.values[i - 1] + w * (table.values[i] - table.values[i - 1]);
}

}  // namespace post
