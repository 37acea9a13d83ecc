#pragma once
/// \file
/// \brief Zonal gravity: point mass plus J2, J3, J4 (seed eq. 1).

#include <cmath>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/planet/detail/gravity_domain.hpp"

namespace post {

/// \brief The gravitational field of an axisymmetric planet truncated after J4.
///
/// The acceleration is seed eq. 1, with `R = R_E / r`, `Z = z / r`, `J = 3/2 J2`,
/// `H = 5/2 J3`, `D = -35/8 J4`:
/// ```
/// G_x = -mu x / r^3 P,   G_y = -mu y / r^3 P,
/// P   = 1 + J R^2 (1 - 5 Z^2) + H R^3 / r (3 - 7 Z^2) z + D R^4 (9 Z^4 - 6 Z^2 + 3/7),
/// G_z = -mu / r^3 [ (1 + J R^2 (3 - 5 Z^2)) z + H R^3 / r (6 z^2 - 7 z^2 Z^2 - 3/5 r^2)
///                   + D R^4 (15/7 - 10 Z^2 + 9 Z^4) z ].
/// ```
/// It is the gradient of `potential`. With J2 = J3 = J4 = 0 it is the point mass. It is an
/// exterior field: evaluated closer to the centre than R_E / 2 it throws `DomainError`. The field is
/// the same in every planet-centered frame whose z axis is the spin axis (ECI and ECR).
template <Scalar T>
class ZonalGravity {
 public:
  /// \param gravitational_parameter mu, m^3/s^2
  /// \param equatorial_radius the reference radius R_E of the harmonics, m
  /// \param j2, j3, j4 unnormalized zonal harmonics (dimensionless)
  ZonalGravity(const T& gravitational_parameter, const T& equatorial_radius, const T& j2 = T(0), const T& j3 = T(0),
               const T& j4 = T(0))
      : mu_(gravitational_parameter), radius_(equatorial_radius), j2_(j2), j3_(j3), j4_(j4) {
    using std::isfinite;
    if (!(isfinite(mu_) && T(0) < mu_ && isfinite(radius_) && T(0) < radius_ && isfinite(j2_) && isfinite(j3_) &&
          isfinite(j4_))) {
      std::ostringstream problem;
      problem << "gravity constants mu = " << mu_ << " m^3/s^2, R_E = " << radius_ << " m, J2 = " << j2_
              << ", J3 = " << j3_ << ", J4 = " << j4_ << " are not usable";
      throw InputError(problem.str(), "give a positive mu and reference radius and finite harmonics");
    }
  }

  const T& gravitational_parameter() const { return mu_; }
  const T& reference_radius() const { return radius_; }
  const T& j2() const { return j2_; }
  const T& j3() const { return j3_; }
  const T& j4() const { return j4_; }

  /// \brief Gravitational acceleration (m/s^2) at position `r` (m), both in frame `F` (seed eq. 1).
  template <PolarAxisFrame F>
  Vector3<F, T> acceleration(const Vector3<F, T>& r) const {
    using std::sqrt;
    const T r2 = r.squared_norm();
    detail::require_outside(r2, deepest_r2(), "zonal gravity");
    const T r1 = sqrt(r2);
    const T Z = r.z() / r1;
    const T Z2 = Z * Z;
    const T R = radius_ / r1;
    const T R2 = R * R;
    const T R3 = R2 * R;
    const T R4 = R2 * R2;
    const T J = T(1.5) * j2_;
    const T H = T(2.5) * j3_;
    const T D = T(-35.0 / 8.0) * j4_;
    const T mu_r3 = mu_ / (r2 * r1);
    // H R^3 / r (3 - 7 Z^2) z = H R^3 (3 - 7 Z^2) Z, and
    // H R^3 / r (6 z^2 - 7 z^2 Z^2 - 3/5 r^2) = H R^3 r (6 Z^2 - 7 Z^4 - 3/5).
    const T P = T(1) + J * R2 * (T(1) - T(5) * Z2) + H * R3 * (T(3) - T(7) * Z2) * Z +
                D * R4 * (T(9) * Z2 * Z2 - T(6) * Z2 + T(3.0 / 7.0));
    const T radial = -mu_r3 * P;
    const T gz =
        -mu_r3 * ((T(1) + J * R2 * (T(3) - T(5) * Z2)) * r.z() + H * R3 * r1 * (T(6) * Z2 - T(7) * Z2 * Z2 - T(0.6)) +
                  D * R4 * (T(15.0 / 7.0) - T(10) * Z2 + T(9) * Z2 * Z2) * r.z());
    return Vector3<F, T>(radial * r.x(), radial * r.y(), gz);
  }

  /// \brief Gravitational potential (m^2/s^2, positive, so that the acceleration is its gradient)
  /// `U = mu / r [1 - J2 R^2 P2(Z) - J3 R^3 P3(Z) - J4 R^4 P4(Z)]` with the Legendre
  /// polynomials `P2 = (3Z^2 - 1)/2`, `P3 = (5Z^3 - 3Z)/2`, `P4 = (35Z^4 - 30Z^2 + 3)/8`.
  template <PolarAxisFrame F>
  T potential(const Vector3<F, T>& r) const {
    detail::require_outside(r.squared_norm(), deepest_r2(), "zonal gravity");
    const T r1 = r.norm();
    const T Z = r.z() / r1;
    const T Z2 = Z * Z;
    const T R = radius_ / r1;
    const T p2 = (T(3) * Z2 - T(1)) / T(2);
    const T p3 = (T(5) * Z2 - T(3)) * Z / T(2);
    const T p4 = (T(35) * Z2 * Z2 - T(30) * Z2 + T(3)) / T(8);
    return mu_ / r1 * (T(1) - R * R * (j2_ * p2 + R * (j3_ * p3 + R * j4_ * p4)));
  }

 private:
  /// The series is the field outside the planet; it is evaluated down to half the reference
  /// radius (a trajectory that the altitude bound lets below the surface still flies), not deeper,
  /// where no exterior expansion applies.
  T deepest_r2() const { return T(0.25) * radius_ * radius_; }

  T mu_;
  T radius_;
  T j2_;
  T j3_;
  T j4_;
};

}  // namespace post
