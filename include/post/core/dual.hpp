#pragma once
/// \file
/// \brief A forward-mode dual number with `N` derivative directions, `a + sum_i a_i e_i` with
/// `e_i e_j = 0`: flown through a trajectory in place of `double`, it carries the exact
/// derivatives of every computed value with respect to `N` seeded inputs (one run for a whole
/// gradient). A `Scalar` (core/scalar.hpp): the functions the library calls are found by ADL.

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <ostream>

namespace post {

/// \brief `value` and the derivatives `d[i]` of it along the seeded directions i. The
/// comparisons read the value only; `static_cast<double>` drops the derivatives.
template <std::size_t N>
struct Dual {
  double value = 0.0;
  std::array<double, N> d{};

  constexpr Dual() = default;
  constexpr Dual(double v) : value(v) {}  // constants convert implicitly, as in the models' formulas
  constexpr Dual(double v, const std::array<double, N>& derivatives) : value(v), d(derivatives) {}
  /// The input `v` seeded along direction `i`: its derivative there is 1.
  static constexpr Dual seeded(double v, std::size_t i) {
    Dual x(v);
    x.d[i] = 1.0;
    return x;
  }
  constexpr explicit operator double() const { return value; }

  /// `f(value) + f'(value) (this - value)`: the chain rule of a function of one argument. A
  /// direction along which this does not change gives no change, even where `f'` is infinite
  /// (the speed `sqrt(v.v)` of a vehicle at rest).
  constexpr Dual chain(double f, double slope) const {
    Dual r(f);
    for (std::size_t i = 0; i < N; ++i)
      r.d[i] = d[i] == 0.0 ? 0.0 : slope * d[i];
    return r;
  }

  constexpr Dual& operator+=(const Dual& b) {
    value += b.value;
    for (std::size_t i = 0; i < N; ++i)
      d[i] += b.d[i];
    return *this;
  }
  constexpr Dual& operator-=(const Dual& b) {
    value -= b.value;
    for (std::size_t i = 0; i < N; ++i)
      d[i] -= b.d[i];
    return *this;
  }
  constexpr Dual& operator*=(const Dual& b) { return *this = *this * b; }
  constexpr Dual& operator/=(const Dual& b) { return *this = *this / b; }

  friend constexpr Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend constexpr Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend constexpr Dual operator-(const Dual& a) { return a.chain(-a.value, -1.0); }
  friend constexpr Dual operator*(const Dual& a, const Dual& b) {
    Dual r(a.value * b.value);
    for (std::size_t i = 0; i < N; ++i)
      r.d[i] = a.d[i] * b.value + a.value * b.d[i];
    return r;
  }
  friend constexpr Dual operator/(const Dual& a, const Dual& b) {
    const double q = a.value / b.value;
    Dual r(q);
    for (std::size_t i = 0; i < N; ++i)
      r.d[i] = (a.d[i] - q * b.d[i]) / b.value;
    return r;
  }

  friend constexpr bool operator==(const Dual& a, const Dual& b) { return a.value == b.value; }
  friend constexpr auto operator<=>(const Dual& a, const Dual& b) { return a.value <=> b.value; }

  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.value);
    return a.chain(s, 0.5 / s);
  }
  friend Dual cbrt(const Dual& a) {
    const double c = std::cbrt(a.value);
    return a.chain(c, 1.0 / (3.0 * c * c));
  }
  friend Dual exp(const Dual& a) {
    const double e = std::exp(a.value);
    return a.chain(e, e);
  }
  friend Dual log(const Dual& a) { return a.chain(std::log(a.value), 1.0 / a.value); }
  friend Dual log10(const Dual& a) { return a.chain(std::log10(a.value), 1.0 / (a.value * std::log(10.0))); }
  /// `a^b`; where `b` carries no derivative, `b a^(b-1)` (defined at a = 0 for b >= 1).
  friend Dual pow(const Dual& a, const Dual& b) {
    const double p = std::pow(a.value, b.value);
    Dual r = a.chain(p, b.value * std::pow(a.value, b.value - 1.0));
    bool constant_exponent = true;
    for (std::size_t i = 0; i < N; ++i)
      constant_exponent = constant_exponent && b.d[i] == 0.0;
    if (!constant_exponent) {
      const double l = std::log(a.value);
      for (std::size_t i = 0; i < N; ++i)
        r.d[i] += p * l * b.d[i];
    }
    return r;
  }
  friend Dual sin(const Dual& a) { return a.chain(std::sin(a.value), std::cos(a.value)); }
  friend Dual cos(const Dual& a) { return a.chain(std::cos(a.value), -std::sin(a.value)); }
  friend Dual tan(const Dual& a) {
    const double t = std::tan(a.value);
    return a.chain(t, 1.0 + t * t);
  }
  friend Dual asin(const Dual& a) { return a.chain(std::asin(a.value), 1.0 / std::sqrt(1.0 - a.value * a.value)); }
  friend Dual acos(const Dual& a) { return a.chain(std::acos(a.value), -1.0 / std::sqrt(1.0 - a.value * a.value)); }
  friend Dual atan(const Dual& a) { return a.chain(std::atan(a.value), 1.0 / (1.0 + a.value * a.value)); }
  friend Dual sinh(const Dual& a) { return a.chain(std::sinh(a.value), std::cosh(a.value)); }
  friend Dual cosh(const Dual& a) { return a.chain(std::cosh(a.value), std::sinh(a.value)); }
  friend Dual tanh(const Dual& a) {
    const double t = std::tanh(a.value);
    return a.chain(t, 1.0 - t * t);
  }
  friend Dual asinh(const Dual& a) {
    return a.chain(std::asinh(a.value), 1.0 / std::sqrt(1.0 + a.value * a.value));
  }
  friend Dual acosh(const Dual& a) {
    return a.chain(std::acosh(a.value), 1.0 / std::sqrt(a.value * a.value - 1.0));
  }
  friend Dual atanh(const Dual& a) { return a.chain(std::atanh(a.value), 1.0 / (1.0 - a.value * a.value)); }
  /// `atan2(y, x)`: its derivative `(x dy - y dx) / (x^2 + y^2)`.
  friend Dual atan2(const Dual& y, const Dual& x) {
    const double r2 = x.value * x.value + y.value * y.value;
    Dual r(std::atan2(y.value, x.value));
    for (std::size_t i = 0; i < N; ++i)
      r.d[i] = (x.value * y.d[i] - y.value * x.d[i]) / r2;
    return r;
  }
  friend Dual hypot(const Dual& x, const Dual& y) {
    const double h = std::hypot(x.value, y.value);
    Dual r(h);
    for (std::size_t i = 0; i < N; ++i)
      r.d[i] = h > 0.0 ? (x.value * x.d[i] + y.value * y.d[i]) / h : 0.0;
    return r;
  }
  friend Dual abs(const Dual& a) { return a.value < 0.0 ? -a : a; }
  friend Dual fabs(const Dual& a) { return abs(a); }
  /// Piecewise constant: no derivative.
  friend Dual floor(const Dual& a) { return Dual(std::floor(a.value)); }
  friend Dual ceil(const Dual& a) { return Dual(std::ceil(a.value)); }
  friend Dual round(const Dual& a) { return Dual(std::round(a.value)); }
  /// `a - n b` with `n` the whole quotient, which carries no derivative.
  friend Dual fmod(const Dual& a, const Dual& b) { return a - std::trunc(a.value / b.value) * b; }
  friend Dual min(const Dual& a, const Dual& b) { return b.value < a.value ? b : a; }
  friend Dual max(const Dual& a, const Dual& b) { return a.value < b.value ? b : a; }
  friend bool isnan(const Dual& a) { return std::isnan(a.value); }
  friend bool isinf(const Dual& a) { return std::isinf(a.value); }
  friend bool isfinite(const Dual& a) {
    bool finite = std::isfinite(a.value);
    for (std::size_t i = 0; i < N; ++i)
      finite = finite && std::isfinite(a.d[i]);
    return finite;
  }
  friend std::ostream& operator<<(std::ostream& out, const Dual& a) { return out << a.value; }
};

/// \brief Whether `T` is a `Dual`: code that must treat derivatives apart (an event's time,
/// found by iteration) asks this.
template <class T>
inline constexpr bool is_dual = false;
template <std::size_t N>
inline constexpr bool is_dual<Dual<N>> = true;

}  // namespace post

/// Eigen's traits of a dual number: a real, signed, non-integer scalar costing about N + 1
/// doubles to read and add, 2N + 1 multiplications to multiply.
template <std::size_t N>
struct Eigen::NumTraits<post::Dual<N>> : Eigen::NumTraits<double> {
  using Real = post::Dual<N>;
  using NonInteger = post::Dual<N>;
  using Nested = post::Dual<N>;
  using Literal = post::Dual<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = static_cast<int>(N) + 1,
    AddCost = static_cast<int>(N) + 1,
    MulCost = 2 * static_cast<int>(N) + 1
  };
};
