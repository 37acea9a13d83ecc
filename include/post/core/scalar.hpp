#pragma once
/// \file
/// \brief The scalar concept every post template is parameterized on.

#include <cmath>
#include <concepts>
#include <numbers>

namespace post {

/// \brief A real number type the library can compute with: `double` (the default), `float`,
/// `long double`, or a user type such as the dual number `Dual<N>` (core/dual.hpp).
///
/// Valid expressions: the four arithmetic operators, `<` and `==`, and construction from a
/// `double` constant. The library also calls, unqualified after `using std::sqrt;` and so on (so
/// a user type supplies them by argument-dependent lookup): `sqrt`, `exp`, `log`, `pow`, `sin`,
/// `cos`, `atan2`, `hypot`, `floor`, `abs`, `isnan`, `isfinite`; error messages print values with
/// `operator<<`; the decisions that take no derivative (step sizes, error norms, the times in
/// error messages) read a value through `static_cast<double>` (`to_double`). A user type used in
/// Eigen expressions also needs an `Eigen::NumTraits` specialization.
template <class T>
concept Scalar = std::copy_constructible<T> && std::constructible_from<T, double> && requires(T a, T b) {
  { a + b } -> std::convertible_to<T>;
  { a - b } -> std::convertible_to<T>;
  { a* b } -> std::convertible_to<T>;
  { a / b } -> std::convertible_to<T>;
  { -a } -> std::convertible_to<T>;
  { a < b } -> std::convertible_to<bool>;
  { a == b } -> std::convertible_to<bool>;
};

/// \brief The value of `x` as a `double`, for the decisions that take no derivative.
template <Scalar T>
double to_double(const T& x) {
  return static_cast<double>(x);
}

/// \brief Pi in the scalar type `T`.
template <Scalar T>
inline const T kPi = T(std::numbers::pi);

/// \brief Radians per degree in the scalar type `T`.
template <Scalar T>
inline const T kRadiansPerDegree = T(std::numbers::pi / 180.0);

/// \brief `x` squared.
template <Scalar T>
constexpr T square(const T& x) {
  return x * x;
}

}  // namespace post
