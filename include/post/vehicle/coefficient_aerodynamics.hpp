#pragma once
/// \file
/// \brief Aerodynamic force coefficients as sums of table terms in any dictionary variables (seed
/// eqs. 15-17).

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/aerodynamic_force.hpp"
#include "post/vehicle/coefficient_sum.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/variable_table.hpp"

namespace post {

/// \brief The axes the coefficients are given in.
enum class CoefficientAxes {
  axial_normal,  ///< C_A, C_N, C_Y: forces along -x_B, -z_B and y_B
  lift_drag,     ///< C_D, C_L, C_Y: resolved by seed eq. 15, C_A = C_D cos a - C_L sin a, C_N = C_D sin a + C_L cos a
  /// C_D, C_L, C_Y in the wind axes, sideslip included: `F_B = q S C_body_wind (-C_D, C_Y, -C_L)`
  /// with `C_body_wind = R2(alpha) R3(-beta)`, so the drag opposes the air-relative velocity
  /// whatever the attitude (a tumbling body). Equal to `lift_drag` at zero sideslip.
  wind,
};

/// \brief Aerodynamics from three coefficients, each a sum of `CoefficientTerm`s (seed eq. 16),
/// and a reference area: `F_B = q S (-C_A, C_Y, -C_N)` (seed eq. 17). Names are resolved once,
/// here; a term may depend on any dictionary variable computed before the forces (not thrust,
/// mass flow, throttle or sensed acceleration).
template <Scalar T>
class CoefficientAerodynamics {
 public:
  /// \param first C_A or C_D; \param second C_N or C_L; \param side C_Y (may be empty)
  CoefficientAerodynamics(CoefficientAxes axes, const T& reference_area, std::vector<CoefficientTerm<T>> first,
                          std::vector<CoefficientTerm<T>> second, std::vector<CoefficientTerm<T>> side = {})
      : axes_(axes),
        reference_area_(validated_reference_area(reference_area)),
        coefficients_({std::move(first), std::move(second), std::move(side)},
                      {"the first coefficient", "the second coefficient", "the side coefficient"}) {}

  const T& reference_area() const { return reference_area_; }

  /// \brief The coefficients' values (C_A or C_D, C_N or C_L, C_Y) for the dictionary `known`.
  std::array<T, 3> coefficients(const FlightVariables<T>& known) const { return coefficients_(known); }

  /// \brief Force (N) in body axes for the dictionary `known` (angle of attack, dynamic pressure
  /// and every term's arguments set).
  Vector3<Body, T> force(const FlightVariables<T>& known) const {
    const auto [first, second, side] = coefficients(known);
    if (axes_ == CoefficientAxes::wind)
      return wind_axes_force(known.dynamic_pressure, reference_area_, first, second, side, known.angle_of_attack,
                             known.sideslip_angle);
    const AxialNormal<T> body = axes_ == CoefficientAxes::lift_drag
                                    ? axial_normal_from_lift_drag(first, second, known.angle_of_attack)
                                    : AxialNormal<T>{first, second};
    return aerodynamic_force(known.dynamic_pressure, reference_area_, body, side);
  }

  CoefficientAxes axes() const { return axes_; }

  /// \brief True when a term's argument or multiplier is the dictionary field `variable`.
  bool uses(FlightVariable<T> variable) const { return coefficients_.uses(variable); }

  /// \brief Sets the table multiplier of term `term` of coefficient `coefficient` (0: C_A or
  /// C_D, 1: C_N or C_L, 2: C_Y), as POST's input or the optimizer does.
  void set_multiplier(std::size_t coefficient, std::size_t term, const T& multiplier) {
    coefficients_.set_multiplier(coefficient, term, multiplier);
  }

 private:
  CoefficientAxes axes_;
  T reference_area_;
  CoefficientTriple<T> coefficients_;
};

}  // namespace post
