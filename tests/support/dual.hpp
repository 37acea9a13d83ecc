#pragma once
// A forward-mode dual number, `value + derivative * epsilon` with epsilon^2 = 0: a user scalar
// type that proves the library is generic in its scalar and yields exact derivatives to check
// models against their defining equations.

#include <cmath>
#include <ostream>

#include <Eigen/Core>

namespace post::test {

struct Dual {
  double value = 0.0;
  double derivative = 0.0;

  Dual() = default;
  Dual(double v) : value(v) {}  // NOLINT(google-explicit-constructor): constants convert
  Dual(double v, double d) : value(v), derivative(d) {}
  explicit operator double() const { return value; }

  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }

  friend Dual operator+(const Dual& a, const Dual& b) { return {a.value + b.value, a.derivative + b.derivative}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.value - b.value, a.derivative - b.derivative}; }
  friend Dual operator-(const Dual& a) { return {-a.value, -a.derivative}; }
  friend Dual operator*(const Dual& a, const Dual& b) {
    return {a.value * b.value, a.derivative * b.value + a.value * b.derivative};
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    return {a.value / b.value, (a.derivative * b.value - a.value * b.derivative) / (b.value * b.value)};
  }
  friend bool operator<(const Dual& a, const Dual& b) { return a.value < b.value; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.value > b.value; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.value <= b.value; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.value >= b.value; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.value == b.value; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.value != b.value; }

  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.value);
    return {s, a.derivative / (2.0 * s)};
  }
  friend Dual exp(const Dual& a) {
    const double e = std::exp(a.value);
    return {e, a.derivative * e};
  }
  friend Dual log(const Dual& a) { return {std::log(a.value), a.derivative / a.value}; }
  friend Dual pow(const Dual& a, const Dual& b) { return exp(b * log(a)); }
  friend Dual sin(const Dual& a) { return {std::sin(a.value), a.derivative * std::cos(a.value)}; }
  friend Dual cos(const Dual& a) { return {std::cos(a.value), -a.derivative * std::sin(a.value)}; }
  friend Dual atan2(const Dual& y, const Dual& x) {
    const double r2 = x.value * x.value + y.value * y.value;
    return {std::atan2(y.value, x.value), (x.value * y.derivative - y.value * x.derivative) / r2};
  }
  friend Dual hypot(const Dual& x, const Dual& y) { return sqrt(x * x + y * y); }
  friend Dual floor(const Dual& a) { return {std::floor(a.value), 0.0}; }
  friend Dual abs(const Dual& a) { return a.value < 0 ? -a : a; }
  friend bool isnan(const Dual& a) { return std::isnan(a.value); }
  friend bool isfinite(const Dual& a) { return std::isfinite(a.value) && std::isfinite(a.derivative); }
  friend std::ostream& operator<<(std::ostream& out, const Dual& a) { return out << a.value; }
};

}  // namespace post::test

template <>
struct Eigen::NumTraits<post::test::Dual> : Eigen::NumTraits<double> {
  using Real = post::test::Dual;
  using NonInteger = post::test::Dual;
  using Nested = post::test::Dual;
  using Literal = post::test::Dual;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 4
  };
};
