#pragma once
/// \file
/// \brief Typed unit quaternions for attitude, and their kinematics.

#include <cmath>

#include <Eigen/Core>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief The transformation from frame `From` to frame `To` as a unit quaternion
/// `q = (q0, q1, q2, q3)`, scalar first: frame `To` is frame `From` turned by the angle `a`
/// about the unit axis `n` (components in `From`), with `q0 = cos(a/2)`,
/// `(q1, q2, q3) = n sin(a/2)`.
///
/// Its direction-cosine matrix is the one of the formulation (POST 6DOF, Kuipers):
/// ```
/// C = [ q0²+q1²-q2²-q3²   2(q1q2+q0q3)      2(q1q3-q0q2)
///       2(q1q2-q0q3)      q0²-q1²+q2²-q3²   2(q2q3+q0q1)
///       2(q1q3+q0q2)      2(q2q3-q0q1)      q0²-q1²-q2²+q3² ]
/// ```
/// and composition is `q_a_c = q_b_c ⊗ q_a_b` (Hamilton product), the same transformation as
/// `C_a_c = C_a_b C_b_c`.
template <Frame To, Frame From, Scalar T>
class Quaternion {
 public:
  using Coefficients = Eigen::Matrix<T, 4, 1>;

  /// \brief The identity.
  Quaternion() : q_(T(1), T(0), T(0), T(0)) {}
  Quaternion(const T& q0, const T& q1, const T& q2, const T& q3) : q_(q0, q1, q2, q3) {}
  /// \brief Wraps coefficients (scalar first); call `normalized()` if they may not be unit.
  explicit Quaternion(const Coefficients& coefficients) : q_(coefficients) {}

  /// \brief Frame `To` is `From` turned by `angle` (rad) about `axis` (components in `From`;
  /// normalized here, so any non-zero length will do).
  static Quaternion from_axis_angle(const Vector3<From, T>& axis, const T& angle) {
    using std::cos;
    using std::sin;
    const Vector3<From, T> n = axis.normalized();
    const T s = sin(angle / T(2));
    return Quaternion(cos(angle / T(2)), n.x() * s, n.y() * s, n.z() * s);
  }

  /// \brief The quaternion of a direction-cosine matrix (Shepperd's method: the largest of the
  /// four squared components is taken first, so it is accurate for every attitude). The result
  /// has `q0 >= 0`.
  static Quaternion from_rotation(const Rotation<To, From, T>& rotation) {
    using std::sqrt;
    const auto& C = rotation.matrix();
    const T trace = C(0, 0) + C(1, 1) + C(2, 2);
    const T candidates[4] = {trace, C(0, 0), C(1, 1), C(2, 2)};
    int largest = 0;
    for (int i = 1; i < 4; ++i) {
      if (candidates[largest] < candidates[i]) largest = i;
    }
    Coefficients q;
    if (largest == 0) {
      const T q0 = sqrt(T(1) + trace) / T(2);
      q << q0, (C(1, 2) - C(2, 1)) / (T(4) * q0), (C(2, 0) - C(0, 2)) / (T(4) * q0), (C(0, 1) - C(1, 0)) / (T(4) * q0);
    } else {
      const int i = largest - 1;
      const int j = (i + 1) % 3;
      const int k = (i + 2) % 3;
      const T qi = sqrt(T(1) + T(2) * C(i, i) - trace) / T(2);
      q[0] = (C(j, k) - C(k, j)) / (T(4) * qi);
      q[1 + i] = qi;
      q[1 + j] = (C(i, j) + C(j, i)) / (T(4) * qi);
      q[1 + k] = (C(i, k) + C(k, i)) / (T(4) * qi);
      if (q[0] < T(0)) q = -q;
    }
    return Quaternion(q);
  }

  const T& q0() const { return q_[0]; }
  const T& q1() const { return q_[1]; }
  const T& q2() const { return q_[2]; }
  const T& q3() const { return q_[3]; }
  const Coefficients& coefficients() const { return q_; }

  T norm() const { return q_.norm(); }
  /// \brief This quaternion scaled to unit norm; throws `DomainError` for a zero or non-finite one.
  Quaternion normalized() const {
    using std::isfinite;
    const T length = norm();
    if (!(T(0) < length && isfinite(length))) {
      throw DomainError("cannot normalize a quaternion of norm 0 or not finite",
                        "check the attitude's source (an integrated quaternion that collapsed?)",
                        ErrorLocation::in_model("quaternion"));
    }
    return Quaternion(Coefficients(q_ / length));
  }

  /// \brief The inverse transformation (the conjugate of a unit quaternion).
  Quaternion<From, To, T> inverse() const { return Quaternion<From, To, T>(q_[0], -q_[1], -q_[2], -q_[3]); }

  /// \brief The direction-cosine matrix, `C_to_from` (formula in the class documentation).
  Rotation<To, From, T> to_rotation() const {
    const T q0 = q_[0], q1 = q_[1], q2 = q_[2], q3 = q_[3];
    typename Rotation<To, From, T>::Matrix C;
    C << q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, T(2) * (q1 * q2 + q0 * q3), T(2) * (q1 * q3 - q0 * q2),
        T(2) * (q1 * q2 - q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, T(2) * (q2 * q3 + q0 * q1),
        T(2) * (q1 * q3 + q0 * q2), T(2) * (q2 * q3 - q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
    return Rotation<To, From, T>(C);
  }

  /// \brief The rate of change of this quaternion when frame `To` turns relative to `From` with
  /// angular velocity `omega` (rad/s, components in `To`; for the attitude `q_body_eci` these are
  /// the body rates p, q, r): `dq/dt = 1/2 q ⊗ (0, omega)` (POST 6DOF attitude kinematics).
  Coefficients derivative(const Vector3<To, T>& omega) const {
    const T p = omega.x(), q = omega.y(), r = omega.z();
    return Coefficients((-q_[1] * p - q_[2] * q - q_[3] * r) / T(2), (q_[0] * p + q_[2] * r - q_[3] * q) / T(2),
                        (q_[0] * q + q_[3] * p - q_[1] * r) / T(2), (q_[0] * r + q_[1] * q - q_[2] * p) / T(2));
  }

  /// \brief `q_a_c = q_b_c ⊗ q_a_b`: the transformation `From_inner -> From -> To`.
  template <Frame Inner>
  friend Quaternion<To, Inner, T> operator*(const Quaternion& outer, const Quaternion<From, Inner, T>& inner) {
    return Quaternion<To, Inner, T>(hamilton(inner.coefficients(), outer.coefficients()));
  }

  /// \brief Rotates components from `From` into `To` (the same as `to_rotation() * v`).
  friend Vector3<To, T> operator*(const Quaternion& q, const Vector3<From, T>& v) { return q.to_rotation() * v; }

 private:
  static Coefficients hamilton(const Coefficients& a, const Coefficients& b) {
    Coefficients p;
    p << a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    return p;
  }

  Coefficients q_;
};

}  // namespace post
