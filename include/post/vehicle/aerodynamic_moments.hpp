#pragma once
/// \file
/// \brief The aerodynamic moment coefficients C_l, C_m, C_n (seed "Aerodynamics": roll, pitch,
/// yaw) as sums of table terms, their reference lengths and moment reference point.

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/coefficient_sum.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief The reference lengths of the moment coefficients (m): POST's DREFR, DREFP and DREFY
/// (the roll and yaw moments' span b, the pitch moment's chord c). They also scale the
/// nondimensional rates `p b / 2V`, `q c / 2V`, `r b / 2V` that damping terms multiply.
template <Scalar T>
struct ReferenceLengths {
  T roll{};
  T pitch{};
  T yaw{};
};

/// \brief Aerodynamic moments: `M_ref = q S (b C_l, c C_m, b C_n)` (N m, body axes) about the
/// moment reference point, each coefficient a sum of `CoefficientTerm`s (the force coefficients'
/// machinery: tables in any dictionary variables with mnemonic multipliers). A rate-damping term
/// is a term whose multiplier is a nondimensional rate: `C_lp p b/2V` is the table C_lp with
/// multiplier "nondimensional_roll_rate"; a control-deflection term multiplies a deflection.
/// The 6DOF equations move the moment to the centre of mass: `M_cg = M_ref + (r_ref - r_cg) x F_A`.
template <Scalar T>
class AerodynamicMoments {
 public:
  /// \param reference_area S (m^2), normally the force coefficients' own
  /// \param lengths b, c, b (m)
  /// \param reference_point the moment reference point in the vehicle reference frame (m)
  AerodynamicMoments(const T& reference_area, const ReferenceLengths<T>& lengths,
                     const Vector3<Body, T>& reference_point, std::vector<CoefficientTerm<T>> roll,
                     std::vector<CoefficientTerm<T>> pitch, std::vector<CoefficientTerm<T>> yaw)
      : reference_area_(reference_area),
        lengths_(lengths),
        reference_point_(reference_point),
        coefficients_({std::move(roll), std::move(pitch), std::move(yaw)},
                      {"the roll moment coefficient", "the pitch moment coefficient", "the yaw moment coefficient"}) {
    validate();
  }

  const T& reference_area() const { return reference_area_; }
  const ReferenceLengths<T>& lengths() const { return lengths_; }
  const Vector3<Body, T>& reference_point() const { return reference_point_; }

  /// \brief C_l, C_m, C_n for the dictionary `known`.
  std::array<T, 3> coefficients(const FlightVariables<T>& known) const { return coefficients_(known); }

  /// \brief The moment (N m, body axes) about the reference point of coefficients `c` at dynamic
  /// pressure `dynamic_pressure` (Pa).
  Vector3<Body, T> moment(const std::array<T, 3>& c, const T& dynamic_pressure) const {
    const T qs = dynamic_pressure * reference_area_;
    return {qs * lengths_.roll * c[0], qs * lengths_.pitch * c[1], qs * lengths_.yaw * c[2]};
  }

  /// \brief True when a term's argument or multiplier is the dictionary field `variable`.
  bool uses(FlightVariable<T> variable) const { return coefficients_.uses(variable); }

  /// \brief Sets the table multiplier of term `term` of moment coefficient `coefficient` (0: C_l,
  /// 1: C_m, 2: C_n).
  void set_multiplier(std::size_t coefficient, std::size_t term, const T& multiplier) {
    coefficients_.set_multiplier(coefficient, term, multiplier);
  }

 private:
  void validate() const {
    using std::isfinite;
    const auto positive = [](const T& v) { return isfinite(v) && v > T(0); };
    if (!positive(reference_area_) || !positive(lengths_.roll) || !positive(lengths_.pitch) ||
        !positive(lengths_.yaw)) {
      std::ostringstream problem;
      problem << "the moment coefficients' reference area " << reference_area_ << " m^2 or lengths (roll "
              << lengths_.roll << ", pitch " << lengths_.pitch << ", yaw " << lengths_.yaw
              << " m) are not positive and finite";
      throw InputError(problem.str(), "give S in m^2 and POST's DREFR, DREFP, DREFY (or LREF for all three) in m");
    }
    if (!reference_point_.components().allFinite()) {
      throw InputError("the moment reference point is not finite", "give it in m, in the vehicle reference frame");
    }
  }

  T reference_area_;
  ReferenceLengths<T> lengths_;
  Vector3<Body, T> reference_point_;
  CoefficientTriple<T> coefficients_;
};

}  // namespace post
