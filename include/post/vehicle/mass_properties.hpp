#pragma once
/// \file
/// \brief A stage's mass properties for 6DOF flight (seed "Mass properties", eqs. 11-12 and
/// Figure 14): the centre of mass and the inertia tensor, constant or tables of the vehicle's mass.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief The inertia tensor of seed eq. 12 from the moments and products of inertia of seed
/// eq. 11 (kg m^2, about the centre of mass, body axes): the products enter with a minus sign,
/// `I_xy = integral of x y dm` giving the element `-I_xy`.
template <Scalar T>
Eigen::Matrix<T, 3, 3> inertia_tensor(const T& ixx, const T& iyy, const T& izz, const T& ixy = T(0),
                                      const T& ixz = T(0), const T& iyz = T(0)) {
  Eigen::Matrix<T, 3, 3> inertia;
  inertia << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
  return inertia;
}

/// \brief The mass properties at one vehicle mass: the centre of mass in the vehicle reference
/// frame (m; its axes parallel to the body axes, its origin where the user puts it, as seed
/// Figure 14's body reference frame) and the inertia tensor about the centre of mass (kg m^2,
/// body axes, `inertia_tensor`).
template <Scalar T>
struct MassPoint {
  T mass{};  ///< kg, the vehicle's gross mass at which the others hold
  Vector3<Body, T> center_of_mass;
  Eigen::Matrix<T, 3, 3> inertia = Eigen::Matrix<T, 3, 3>::Identity();
};

/// \brief What the rotational equations read at a mass: the centre of mass (m, vehicle reference
/// frame), the inertia tensor (kg m^2), its inverse and its derivative in mass (m^2), so that
/// `I' = dI/dm dm/dt` (seed eq. 27).
template <Scalar T>
struct MassPropertiesAt {
  Vector3<Body, T> center_of_mass;
  Eigen::Matrix<T, 3, 3> inertia;
  Eigen::Matrix<T, 3, 3> inverse_inertia;
  Eigen::Matrix<T, 3, 3> inertia_per_mass;
  bool varies = false;  ///< false where `inertia_per_mass` is zero
};

/// \brief A stage's centre of mass and inertia tensor: one `MassPoint` (constant), or a table of
/// them in the vehicle's gross mass, interpolated linearly and holding the end values outside
/// (POST's tables against gross weight, seed: "Generally, the center of gravity coordinates and
/// the elements of the inertia matrix are input as tables with gross weight as the independent
/// variable"). Each point's inertia must be symmetric and positive definite and satisfy the
/// triangle inequalities of a physical body (`I_xx + I_yy >= I_zz` and its permutations of the
/// principal moments); the masses must increase strictly.
template <Scalar T>
class MassProperties {
 public:
  /// \brief Constant mass properties.
  MassProperties(const Vector3<Body, T>& center_of_mass, const Eigen::Matrix<T, 3, 3>& inertia)
      : MassProperties(std::vector<MassPoint<T>>{{T(0), center_of_mass, inertia}}) {}

  /// \brief A table of mass properties in the gross mass.
  explicit MassProperties(std::vector<MassPoint<T>> points) : points_(std::move(points)) {
    validate();
    for (const MassPoint<T>& p : points_)
      held_.push_back({p.center_of_mass, p.inertia, p.inertia.inverse(), Eigen::Matrix<T, 3, 3>::Zero(), false});
  }

  const std::vector<MassPoint<T>>& points() const { return points_; }

  /// \brief The properties at gross mass `mass` (kg). The table's intervals are closed above,
  /// `(m_i-1, m_i]`: at a breakpoint the interval below it holds, where the mass of a burning
  /// vehicle goes, so that a step that starts there takes the slope it flies through.
  /// Constant (held) properties are returned from the table itself; interpolated ones are built
  /// in `scratch`, which the result then refers to.
  [[gnu::always_inline]] const MassPropertiesAt<T>& at(const T& mass, MassPropertiesAt<T>& scratch) const {
    const std::size_t k = interval(mass);
    if (k == 0) return held_.front();
    if (k == points_.size()) return held_.back();
    const MassPoint<T>& a = points_[k - 1];
    const MassPoint<T>& b = points_[k];
    const T span = b.mass - a.mass;
    const T w = (mass - a.mass) / span;
    scratch.center_of_mass =
        Vector3<Body, T>(a.center_of_mass.components() * (T(1) - w) + b.center_of_mass.components() * w);
    scratch.inertia = a.inertia * (T(1) - w) + b.inertia * w;
    scratch.inverse_inertia = scratch.inertia.inverse();
    scratch.inertia_per_mass = (b.inertia - a.inertia) / span;
    scratch.varies = true;
    return scratch;
  }

  /// \brief The properties at gross mass `mass` (kg), as a value.
  MassPropertiesAt<T> at(const T& mass) const {
    MassPropertiesAt<T> scratch;
    return at(mass, scratch);
  }

  /// \brief The interval of the table `mass` lies in (0 at or below the first point, n above the
  /// last): the properties are smooth within one, and integrators end steps at a change.
  int piece(const T& mass) const { return static_cast<int>(interval(mass)); }

 private:
  /// The index of the first point at or above `mass` (its size above the last); 0 for a constant.
  [[gnu::always_inline]] std::size_t interval(const T& mass) const {
    if (points_.size() == 1 || !(mass > points_.front().mass)) return 0;
    return static_cast<std::size_t>(std::lower_bound(points_.begin(), points_.end(), mass,
                                                     [](const MassPoint<T>& p, const T& m) { return p.mass < m; }) -
                                    points_.begin());
  }

  void validate() const {
    using std::isfinite;
    if (points_.empty()) {
      throw InputError("the mass properties have no points", "give one MassPoint (constant) or a table of them");
    }
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const MassPoint<T>& p = points_[k];
      const std::string which = "mass properties point " + std::to_string(k + 1);
      if (points_.size() > 1 && !(isfinite(p.mass) && p.mass > T(0))) {
        std::ostringstream problem;
        problem << which << " is at mass " << p.mass << " kg";
        throw InputError(problem.str(), "give each point's gross mass, positive and finite, in kg");
      }
      if (k > 0 && !(p.mass > points_[k - 1].mass)) {
        std::ostringstream problem;
        problem << which << "'s mass " << p.mass << " kg does not exceed the point before's, " << points_[k - 1].mass
                << " kg";
        throw InputError(problem.str(), "list the points in strictly increasing mass");
      }
      if (!p.center_of_mass.components().allFinite()) {
        throw InputError(which + "'s centre of mass is not finite", "give it in m, in the vehicle reference frame");
      }
      require_physical_inertia(p.inertia, which);
    }
  }

  static void require_physical_inertia(const Eigen::Matrix<T, 3, 3>& inertia, const std::string& which) {
    const bool finite = inertia.allFinite();
    const T scale = finite ? inertia.cwiseAbs().maxCoeff() : T(0);
    const bool symmetric = finite && (inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= T(1e-12) * scale;
    bool physical = symmetric && scale > T(0);
    if (physical) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<T, 3, 3>> principal(inertia, Eigen::EigenvaluesOnly);
      const auto& m = principal.eigenvalues();  // ascending
      physical = m[0] > T(0) && m[0] + m[1] >= m[2] * (T(1) - T(1e-12));
    }
    if (!physical) {
      std::ostringstream problem;
      problem << which << ": the inertia tensor [" << inertia.row(0) << "; " << inertia.row(1) << "; " << inertia.row(2)
              << "] kg m^2 is not finite, symmetric and positive definite with principal moments that satisfy "
                 "the triangle inequality";
      throw InputError(problem.str(),
                       "give the inertia about the centre of mass in body axes, in kg m^2 (inertia_tensor builds "
                       "it from I_xx, I_yy, I_zz and the products of seed eq. 11)");
    }
  }

  std::vector<MassPoint<T>> points_;
  std::vector<MassPropertiesAt<T>> held_;
};

/// \brief The rotational kinetic energy `omega . I omega / 2` (J) of body rates `omega` (rad/s).
template <Scalar T>
T rotational_energy(const Eigen::Matrix<T, 3, 3>& inertia, const Vector3<Body, T>& omega) {
  return omega.components().dot(inertia * omega.components()) / T(2);
}

}  // namespace post
