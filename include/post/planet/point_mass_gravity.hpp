#pragma once
/// \file
/// \brief The gravity of a spherical planet, `g = -mu r / |r|^3`.

#include <cmath>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/planet/detail/gravity_domain.hpp"

namespace post {

/// \brief Point-mass gravity: seed eq. 1 with J2 = J3 = J4 = 0, at a fraction of its cost. A
/// simulator of a spherical planet takes it as its gravity model.
template <Scalar T>
class PointMassGravity {
 public:
  /// \param gravitational_parameter mu, m^3/s^2
  explicit PointMassGravity(const T& gravitational_parameter) : mu_(gravitational_parameter) {
    using std::isfinite;
    if (!(T(0) < mu_ && isfinite(mu_))) {
      std::ostringstream problem;
      problem << "gravitational parameter " << mu_ << " m^3/s^2 is not usable";
      throw InputError(problem.str(), "give a positive, finite mu");
    }
  }

  const T& gravitational_parameter() const { return mu_; }

  /// \brief `-mu r / |r|^3` (m/s^2) at `r` (m), frame `F`: the field of a point mass, or of a
  /// sphere outside it, defined everywhere but at the centre (`DomainError` there).
  template <PolarAxisFrame F>
  Vector3<F, T> acceleration(const Vector3<F, T>& r) const {
    using std::sqrt;
    const T r2 = r.squared_norm();
    detail::require_outside(r2, T(0), "point-mass gravity");
    return r * (-mu_ / (r2 * sqrt(r2)));
  }

  /// \brief `mu / |r|` (m^2/s^2).
  template <PolarAxisFrame F>
  T potential(const Vector3<F, T>& r) const {
    detail::require_outside(r.squared_norm(), T(0), "point-mass gravity");
    return mu_ / r.norm();
  }

 private:
  T mu_;
};

}  // namespace post
