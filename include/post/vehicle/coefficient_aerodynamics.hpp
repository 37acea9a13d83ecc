#pragma once
/// \file
/// \brief Aerodynamic coefficients as sums of table terms in any dictionary variables, each with
/// a numeric and a mnemonic multiplier (seed eqs. 15-17).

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
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/variable_table.hpp"

namespace post {

/// \brief One term of a coefficient: a constant, 1-D, 2-D or 3-D table of the dictionary
/// variables `arguments` (names or POST short names, one per table dimension), times the
/// table's multiplier and, when `multiplier` names a dictionary variable, times its value (POST's
/// mnemonic multiplier: `C_A = C_A0(M) + C_A_alpha(M) alpha` is two terms, the second with
/// multiplier "angle_of_attack").
template <Scalar T>
struct CoefficientTerm {
  typename VariableTable<T>::Tables table;
  std::vector<std::string> arguments;
  std::string multiplier;
};

/// \brief The axes the coefficients are given in.
enum class CoefficientAxes {
  axial_normal,  ///< C_A, C_N, C_Y: forces along -x_B, -z_B and y_B
  lift_drag,     ///< C_D, C_L, C_Y: resolved by seed eq. 15, C_A = C_D cos a - C_L sin a, C_N = C_D sin a + C_L cos a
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
      : axes_(axes), reference_area_(validated_reference_area(reference_area)) {
    coefficients_[0] = resolve(std::move(first), "the first coefficient");
    coefficients_[1] = resolve(std::move(second), "the second coefficient");
    coefficients_[2] = resolve(std::move(side), "the side coefficient");
  }

  const T& reference_area() const { return reference_area_; }

  /// \brief The coefficients' values (C_A or C_D, C_N or C_L, C_Y) for the dictionary `known`.
  std::array<T, 3> coefficients(const FlightVariables<T>& known) const {
    std::array<T, 3> c{};
    for (std::size_t i = 0; i < 3; ++i) {
      for (const Term& term : coefficients_[i])
        c[i] += term.value(known);
    }
    return c;
  }

  /// \brief Force (N) in body axes for the dictionary `known` (angle of attack, dynamic pressure
  /// and every term's arguments set).
  Vector3<Body, T> force(const FlightVariables<T>& known) const {
    const auto [first, second, side] = coefficients(known);
    const AxialNormal<T> body = axes_ == CoefficientAxes::lift_drag
                                    ? axial_normal_from_lift_drag(first, second, known.angle_of_attack)
                                    : AxialNormal<T>{first, second};
    return aerodynamic_force(known.dynamic_pressure, reference_area_, body, side);
  }

  /// \brief True when a term's argument or multiplier is the dictionary field `variable`.
  bool uses(FlightVariable<T> variable) const {
    for (const auto& terms : coefficients_) {
      for (const Term& term : terms) {
        if (term.multiplier == variable || term.table.uses(variable)) return true;
      }
    }
    return false;
  }

  /// \brief Sets the table multiplier of term `term` of coefficient `coefficient` (0: C_A or
  /// C_D, 1: C_N or C_L, 2: C_Y), as POST's input or the optimizer does.
  void set_multiplier(std::size_t coefficient, std::size_t term, const T& multiplier) {
    if (coefficient >= 3 || term >= coefficients_[coefficient].size()) {
      throw InputError("there is no term " + std::to_string(term + 1) + " of aerodynamic coefficient " +
                           std::to_string(coefficient + 1) + " (it has " +
                           std::to_string(coefficient < 3 ? coefficients_[coefficient].size() : 0) + " terms)",
                       "give a coefficient from 0 to 2 and one of its terms");
    }
    coefficients_[coefficient][term].table.set_multiplier(multiplier);
  }

 private:
  struct Term {
    VariableTable<T> table;
    FlightVariable<T> multiplier = nullptr;

    T value(const FlightVariables<T>& v) const { return multiplier ? table(v) * (v.*multiplier) : table(v); }
  };

  static std::vector<Term> resolve(std::vector<CoefficientTerm<T>> terms, const std::string& which) {
    std::vector<Term> resolved;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      CoefficientTerm<T>& term = terms[k];
      const std::string where = which + ", term " + std::to_string(k + 1);
      resolved.push_back(
          {VariableTable<T>(std::move(term.table), term.arguments, where),
           term.multiplier.empty() ? nullptr : VariableTable<T>::known_before_forces(term.multiplier, where)});
    }
    return resolved;
  }

  CoefficientAxes axes_;
  T reference_area_;
  std::array<std::vector<Term>, 3> coefficients_;
};

}  // namespace post
