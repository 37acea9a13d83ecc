#pragma once
/// \file
/// \brief The anomalies of a conic of eccentricity e and Kepler's equation for every conic:
/// eccentric anomaly E on an ellipse, hyperbolic anomaly H on a hyperbola, parabolic anomaly
/// D = tan(nu/2) on a parabola, and the mean anomaly M each gives (Vallado, Fundamentals of
/// Astrodynamics and Applications, 2013, sections 2.2-2.3: algorithms 2-5).

#include <cmath>
#include <numbers>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"

namespace post {

/// \brief The kind of conic an eccentricity makes; a parabola is e = 1 exactly.
enum class ConicKind { ellipse, parabola, hyperbola };

template <Scalar T>
ConicKind conic_kind(const T& eccentricity) {
  if (eccentricity < T(1)) return ConicKind::ellipse;
  return eccentricity == T(1) ? ConicKind::parabola : ConicKind::hyperbola;
}

namespace detail {

template <Scalar T>
void require_eccentricity(const T& e) {
  using std::isfinite;
  if (!(e >= T(0) && isfinite(e))) {
    std::ostringstream problem;
    problem << "the eccentricity is " << e;
    throw InputError(problem.str(), "give an eccentricity >= 0");
  }
}

/// The root of the increasing function `f` (with derivative `df`) between `lo` and `hi`, where it
/// changes sign: Newton's iteration from `x`, bisecting whenever a step would leave the bracket.
template <Scalar T, class F, class DF>
T bracketed_newton(const F& f, const DF& df, T lo, T hi, T x) {
  using std::abs;
  for (int k = 0; k < 200; ++k) {
    const T fx = f(x);
    if (fx == T(0)) return x;
    (fx < T(0) ? lo : hi) = x;
    T next = x - fx / df(x);
    if (!(next > lo && next < hi)) next = T(0.5) * (lo + hi);
    if (abs(next - x) <= T(4.0 * std::numeric_limits<double>::epsilon()) * (T(1) + abs(next))) return next;
    x = next;
  }
  return x;
}

/// `angle` (rad) as whole revolutions times 2 pi plus a remainder in [0, 2 pi).
template <Scalar T>
struct Revolutions {
  T whole;
  T remainder;

  explicit Revolutions(const T& angle) {
    using std::floor;
    whole = floor(angle / T(2.0 * std::numbers::pi)) * T(2.0 * std::numbers::pi);
    remainder = angle - whole;
  }
};

}  // namespace detail

/// \brief The true anomaly `nu` (rad) in (-pi, pi] on an open conic, in [0, 2 pi) on an ellipse.
template <Scalar T>
T normalized_true_anomaly(const T& eccentricity, const T& nu) {
  using std::fmod;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  T a = fmod(nu, T(two_pi));
  if (a < T(0)) a += T(two_pi);
  if (eccentricity >= T(1) && a > T(std::numbers::pi)) a -= T(two_pi);
  return a;
}

/// \brief E, H or D (rad, rad, dimensionless) at true anomaly `nu` (rad) on a conic of
/// eccentricity `e`: tan(E/2) = sqrt((1 - e)/(1 + e)) tan(nu/2), tanh(H/2) = sqrt((e - 1)/(e + 1))
/// tan(nu/2), D = tan(nu/2). E is in [0, 2 pi) for nu in [0, 2 pi). Throws `DomainError` for a
/// true anomaly an open conic does not reach (beyond its asymptotes, where 1 + e cos nu <= 0).
template <Scalar T>
T eccentric_anomaly(const T& e, const T& nu) {
  using std::atan2;
  using std::atanh;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tan;
  detail::require_eccentricity(e);
  const T n = normalized_true_anomaly(e, nu);
  switch (conic_kind(e)) {
    case ConicKind::ellipse:
      return T(2) * atan2(sqrt(T(1) - e) * sin(n / T(2)), sqrt(T(1) + e) * cos(n / T(2)));
    case ConicKind::parabola:
    case ConicKind::hyperbola:
      if (!(T(1) + e * cos(n) > T(0))) {
        std::ostringstream problem;
        problem << "the true anomaly " << nu << " rad is beyond the asymptotes of a conic of eccentricity " << e;
        throw DomainError(problem.str(), "give a true anomaly with 1 + e cos(nu) > 0");
      }
      if (e == T(1)) return tan(n / T(2));
      return T(2) * atanh(sqrt((e - T(1)) / (e + T(1))) * tan(n / T(2)));
  }
  return T(0);
}

/// \brief The mean anomaly at `anomaly` (E, H or D of `eccentric_anomaly`) on a conic of
/// eccentricity `e`: Kepler's equation M = E - e sin E, M = e sinh H - H, or Barker's
/// M = D + D^3/3. The time since periapsis is M / n, with n = sqrt(mu / |a|^3), or
/// n = 2 sqrt(mu / p^3) on a parabola.
template <Scalar T>
T mean_anomaly(const T& e, const T& anomaly) {
  using std::sin;
  using std::sinh;
  switch (conic_kind(e)) {
    case ConicKind::ellipse:
      return anomaly - e * sin(anomaly);
    case ConicKind::parabola:
      return anomaly + anomaly * anomaly * anomaly / T(3);
    case ConicKind::hyperbola:
      return e * sinh(anomaly) - anomaly;
  }
  return T(0);
}

/// \brief Kepler's equation solved: the E, H or D whose mean anomaly is `M` (rad; any value on an
/// ellipse, whose E is then in the same revolution). Safeguarded Newton on the ellipse's and the
/// hyperbola's equations (each increasing, so bracketed: convergent for every e), Cardano's root
/// of Barker's cubic on the parabola. Near e = 1 the ellipse's and hyperbola's forms lose
/// precision as eps / |1 - e| (their anomalies vanish with the mean motion); the state is
/// still found through `conic_state` from the true anomaly.
template <Scalar T>
T anomaly_from_mean(const T& e, const T& M) {
  using std::abs;
  using std::asinh;
  using std::cbrt;
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  detail::require_eccentricity(e);
  switch (conic_kind(e)) {
    case ConicKind::ellipse: {
      const detail::Revolutions<T> turns(M);
      const T& m = turns.remainder;
      const auto f = [&](const T& E) { return E - e * sin(E) - m; };
      const auto df = [&](const T& E) { return T(1) - e * cos(E); };
      const T start = m < T(std::numbers::pi) ? m + e / T(2) : m - e / T(2);
      return turns.whole + detail::bracketed_newton(f, df, T(0), T(2.0 * std::numbers::pi), start);
    }
    case ConicKind::parabola: {
      // D^3 + 3 D - 3 M = 0; D(-M) = -D(M) avoids the cancellation for M < 0.
      const T m = abs(M);
      const T s = cbrt(T(1.5) * m + sqrt(T(2.25) * m * m + T(1)));
      const T d = s - T(1) / s;
      return M < T(0) ? -d : d;
    }
    case ConicKind::hyperbola: {
      // e sinh H - H is increasing; its root for M > 0 lies in [asinh(M/e), asinh(M/(e - 1))].
      const T m = abs(M);
      const auto f = [&](const T& H) { return e * sinh(H) - H - m; };
      const auto df = [&](const T& H) { return e * cosh(H) - T(1); };
      const T lo = asinh(m / e), hi = asinh(m / (e - T(1)));
      const T h = m == T(0) ? T(0) : detail::bracketed_newton(f, df, lo, hi, lo);
      return M < T(0) ? -h : h;
    }
  }
  return T(0);
}

/// \brief The true anomaly (rad) at E, H or D (`anomaly`) on a conic of eccentricity `e`, the
/// inverse of `eccentric_anomaly`: in the revolution of E on an ellipse, in (-pi, pi) otherwise.
template <Scalar T>
T true_anomaly_from(const T& e, const T& anomaly) {
  using std::atan;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  switch (conic_kind(e)) {
    case ConicKind::ellipse: {
      const detail::Revolutions<T> turns(anomaly);
      const T half = turns.remainder / T(2);
      return turns.whole + T(2) * atan2(sqrt(T(1) + e) * sin(half), sqrt(T(1) - e) * cos(half));
    }
    case ConicKind::parabola:
      return T(2) * atan(anomaly);
    case ConicKind::hyperbola:
      return T(2) * atan(sqrt((e + T(1)) / (e - T(1))) * tanh(anomaly / T(2)));
  }
  return T(0);
}

}  // namespace post
