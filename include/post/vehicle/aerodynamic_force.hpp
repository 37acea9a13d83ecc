#pragma once
/// \file
/// \brief What every aerodynamic model shares: lift and drag resolved into body axes (seed
/// eq. 15), the body-axis force (seed eq. 17) and the check of the reference area.

#include <cmath>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"

namespace post {

/// \brief Axial and normal force coefficients.
template <Scalar T>
struct AxialNormal {
  T axial;
  T normal;
};

/// \brief `C_A = C_D cos(alpha) - C_L sin(alpha)`, `C_N = C_D sin(alpha) + C_L cos(alpha)` (seed eq. 15;
/// alpha in rad).
template <Scalar T>
AxialNormal<T> axial_normal_from_lift_drag(const T& drag, const T& lift, const T& alpha) {
  using std::cos;
  using std::sin;
  const T c = cos(alpha);
  const T s = sin(alpha);
  return {drag * c - lift * s, drag * s + lift * c};
}

/// \brief `F_B = q S (-C_A, C_Y, -C_N)` (N, body axes; seed eq. 17) at dynamic pressure `q` (Pa)
/// on reference area `S` (m^2).
template <Scalar T>
Vector3<Body, T> aerodynamic_force(const T& dynamic_pressure, const T& reference_area, const AxialNormal<T>& c,
                                   const T& side = T(0)) {
  const T qs = dynamic_pressure * reference_area;
  return {-qs * c.axial, qs * side, -qs * c.normal};
}

/// \brief `F_B = q S (-C_D x_w + C_Y y_w - C_L z_w)` (N, body axes): the wind axes' unit vectors
/// in body axes at angle of attack `alpha` and sideslip `beta` (rad) are the columns of
/// `C_body_wind = R2(alpha) R3(-beta)`: `x_w = (cos a cos b, sin b, sin a cos b)` along the
/// air-relative velocity, `y_w = (-cos a sin b, cos b, -sin a sin b)`, `z_w = (-sin a, 0, cos a)`.
template <Scalar T>
Vector3<Body, T> wind_axes_force(const T& dynamic_pressure, const T& reference_area, const T& drag, const T& lift,
                                 const T& side, const T& alpha, const T& beta) {
  using std::cos;
  using std::sin;
  const T qs = dynamic_pressure * reference_area;
  const T ca = cos(alpha), sa = sin(alpha), cb = cos(beta), sb = sin(beta);
  return {qs * (-drag * ca * cb - side * ca * sb + lift * sa), qs * (-drag * sb + side * cb),
          qs * (-drag * sa * cb - side * sa * sb - lift * ca)};
}

/// \brief Throws `InputError` unless the reference area (m^2) is positive and finite.
template <Scalar T>
const T& validated_reference_area(const T& reference_area) {
  using std::isfinite;
  if (!(T(0) < reference_area && isfinite(reference_area))) {
    std::ostringstream problem;
    problem << "aerodynamic reference area " << reference_area << " m^2 is not positive and finite";
    throw InputError(problem.str(), "give the reference area S in m^2");
  }
  return reference_area;
}

}  // namespace post
