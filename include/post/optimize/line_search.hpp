#pragma once
/// \file
/// \brief The one-dimensional search of the gradient methods (seed, "One-Dimensional Search"):
/// a safeguarded parabolic minimization along a ray.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace post {

/// \brief The best point found along a ray by `line_minimum`, and its step and value.
template <class Point>
struct LineMinimum {
  std::optional<Point> point;
  double alpha = 0.0;
  double value = std::numeric_limits<double>::infinity();
};

/// \brief Minimizes phi(alpha) on (0, longest] from phi(0) = `phi_0` and phi'(0) = `slope` < 0:
/// the first trial at `alpha_1`; while the trials go downhill past the last, the step grows (by
/// the parabola's minimum, at most 4 times); once the minimum is bracketed, parabolas through
/// the best three points refine it until a refinement gains less than 1 % of the descent so far.
/// `evaluate(alpha)` returns an optional point (none: the trial failed, as if infinite) and
/// `value(point)` its phi. At most `max_trials` evaluations.
template <class Evaluate, class Value>
auto line_minimum(double phi_0, double slope, double alpha_1, double longest, const Evaluate& evaluate,
                  const Value& value, int max_trials = 8) {
  using Point = typename std::decay_t<decltype(evaluate(alpha_1))>::value_type;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // The best point so far (the start, without a point, until a trial beats it) and the bracket
  // around it: (a, fa) below, (b, fb) above.
  LineMinimum<Point> best{std::nullopt, 0.0, phi_0};
  double a = 0.0, fa = phi_0, b = kInfinity, fb = kInfinity;
  const auto take = [&](double alpha) {
    auto point = evaluate(alpha);
    const double phi = point ? value(*point) : kInfinity;
    if (phi < best.value) {
      if (best.alpha < alpha) {
        a = best.alpha;
        fa = best.value;
      } else {
        b = best.alpha;
        fb = best.value;
      }
      best = {std::move(point), alpha, phi};
    } else if (alpha > best.alpha) {
      b = alpha;
      fb = phi;
    } else {
      a = alpha;
      fa = phi;
    }
  };
  take(std::min(alpha_1, longest));
  for (int trial = 1; trial < max_trials; ++trial) {
    double next;
    if (!best.point) {
      // Uphill (or failed) at b: the parabola through the start, its slope and b, within [0.05, 0.5] b.
      const double curvature = std::isfinite(fb) ? 2.0 * (fb - phi_0 - slope * b) / (b * b) : 0.0;
      next = curvature > 0.0 ? std::clamp(-slope / curvature, 0.05 * b, 0.5 * b) : 0.25 * b;
    } else if (!std::isfinite(b)) {
      // Still downhill at the best: extrapolate by the parabola through the start, its slope and
      // the best, within [1.5, 4] times the best step and the limit.
      if (best.alpha >= longest) break;
      const double curvature = 2.0 * (best.value - phi_0 - slope * best.alpha) / (best.alpha * best.alpha);
      next = curvature > 0.0 ? -slope / curvature : 4.0 * best.alpha;
      next = std::min(std::clamp(next, 1.5 * best.alpha, 4.0 * best.alpha), longest);
    } else {
      // Bracketed: the parabola through (a, fa), the best and (b, fb), kept inside the bracket.
      const double x2 = best.alpha, f2 = best.value;
      const double p = (x2 - a) * (x2 - a) * (f2 - fb) - (x2 - b) * (x2 - b) * (f2 - fa);
      const double q = (x2 - a) * (f2 - fb) - (x2 - b) * (f2 - fa);
      next = q != 0.0 && std::isfinite(fb) ? x2 - 0.5 * p / q : 0.5 * (x2 + b);
      const double width = b - a;
      if (!(next > a + 0.1 * width && next < b - 0.1 * width) || std::abs(next - x2) < 1e-3 * width) {
        next = 0.5 * (x2 + (x2 - a > b - x2 ? a : b));  // bisect the larger side
      }
    }
    const double before = best.value;
    take(next);
    if (best.point && std::isfinite(b) && before - best.value <= 0.01 * (phi_0 - best.value)) break;
  }
  return best;
}

}  // namespace post
