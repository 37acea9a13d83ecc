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
#include "post/trajectory/flight_variables.hpp"
#include "post/vehicle/aerodynamic_force.hpp"

namespace post {

/// \brief One term of a coefficient: a constant, 1-D, 2-D or 3-D table of the dictionary
/// variables `arguments` (names or POST short names, one per table dimension), times the
/// table's multiplier and, when `multiplier` names a dictionary variable, times its value (POST's
/// mnemonic multiplier: `C_A = C_A0(M) + C_A_alpha(M) alpha` is two terms, the second with
/// multiplier "angle_of_attack").
struct CoefficientTerm {
  std::variant<Table<0>, Table<1>, Table<2>, Table<3>> table;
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
class CoefficientAerodynamics {
 public:
  /// \param first C_A or C_D; \param second C_N or C_L; \param side C_Y (may be empty)
  CoefficientAerodynamics(CoefficientAxes axes, double reference_area, std::vector<CoefficientTerm> first,
                          std::vector<CoefficientTerm> second, std::vector<CoefficientTerm> side = {})
      : axes_(axes), reference_area_(validated_reference_area(reference_area)) {
    coefficients_[0] = resolve(std::move(first), "the first coefficient");
    coefficients_[1] = resolve(std::move(second), "the second coefficient");
    coefficients_[2] = resolve(std::move(side), "the side coefficient");
  }

  double reference_area() const { return reference_area_; }

  /// \brief The coefficients' values (C_A or C_D, C_N or C_L, C_Y) for the dictionary `known`.
  std::array<double, 3> coefficients(const FlightVariables& known) const {
    std::array<double, 3> c{};
    for (std::size_t i = 0; i < 3; ++i) {
      for (const Term& term : coefficients_[i])
        c[i] += term.value(known);
    }
    return c;
  }

  /// \brief Force (N) in body axes for the dictionary `known` (angle of attack, dynamic pressure
  /// and every term's arguments set).
  Vector3<Body> force(const FlightVariables& known) const {
    const auto [first, second, side] = coefficients(known);
    const AxialNormal<double> body = axes_ == CoefficientAxes::lift_drag
                                         ? axial_normal_from_lift_drag(first, second, known.angle_of_attack)
                                         : AxialNormal<double>{first, second};
    return aerodynamic_force(known.dynamic_pressure, reference_area_, body, side);
  }

  /// \brief True when a term's argument or multiplier is the dictionary field `variable`.
  bool uses(double FlightVariables::*variable) const {
    for (const auto& terms : coefficients_) {
      for (const Term& term : terms) {
        if (term.multiplier == variable ||
            std::find(term.argument.begin(), term.argument.end(), variable) != term.argument.end())
          return true;
      }
    }
    return false;
  }

  /// \brief Sets the table multiplier of term `term` of coefficient `coefficient` (0: C_A or
  /// C_D, 1: C_N or C_L, 2: C_Y), as POST's input or the optimizer does.
  void set_multiplier(std::size_t coefficient, std::size_t term, double multiplier) {
    if (coefficient >= 3 || term >= coefficients_[coefficient].size()) {
      throw InputError("there is no term " + std::to_string(term + 1) + " of aerodynamic coefficient " +
                           std::to_string(coefficient + 1) + " (it has " +
                           std::to_string(coefficient < 3 ? coefficients_[coefficient].size() : 0) + " terms)",
                       "give a coefficient from 0 to 2 and one of its terms");
    }
    std::visit([&](auto& table) { table.set_multiplier(multiplier); }, coefficients_[coefficient][term].table);
  }

 private:
  struct Term {
    std::variant<Table<0>, Table<1>, Table<2>, Table<3>> table;
    std::array<double FlightVariables::*, 3> argument{};
    double FlightVariables::*multiplier = nullptr;

    double value(const FlightVariables& v) const {
      const double table_value = std::visit(
          [&](const auto& t) {
            constexpr std::size_t n = std::decay_t<decltype(t)>::dimensions;
            if constexpr (n == 0)
              return t();
            else if constexpr (n == 1)
              return t(v.*argument[0]);
            else if constexpr (n == 2)
              return t(v.*argument[0], v.*argument[1]);
            else
              return t(v.*argument[0], v.*argument[1], v.*argument[2]);
          },
          table);
      return multiplier ? table_value * (v.*multiplier) : table_value;
    }
  };

  static double FlightVariables::*field(const std::string& name, const std::string& where) {
    const FlightVariableInfo& info = find_flight_variable(name);
    const auto f = info.field;
    if (f == &FlightVariables::thrust || f == &FlightVariables::mass_flow || f == &FlightVariables::throttle ||
        f == &FlightVariables::sensed_acceleration || f == &FlightVariables::relative_speed_rate ||
        f == &FlightVariables::relative_flight_path_angle_rate) {
      throw InputError(where + " depends on '" + name + "', which is computed from the aerodynamic force",
                       "use a variable known before the forces (Mach, angle of attack, altitude, ...)");
    }
    return f;
  }

  static std::vector<Term> resolve(std::vector<CoefficientTerm> terms, const std::string& which) {
    std::vector<Term> resolved;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      CoefficientTerm& term = terms[k];
      const std::string where = which + ", term " + std::to_string(k + 1);
      const std::size_t dimensions =
          std::visit([](const auto& t) { return std::decay_t<decltype(t)>::dimensions; }, term.table);
      if (term.arguments.size() != dimensions) {
        throw InputError(where + " names " + std::to_string(term.arguments.size()) + " arguments for a " +
                             std::to_string(dimensions) + "-D table",
                         "name one dictionary variable per table dimension");
      }
      Term r{std::move(term.table), {}, nullptr};
      for (std::size_t a = 0; a < dimensions; ++a)
        r.argument[a] = field(term.arguments[a], where);
      if (!term.multiplier.empty()) r.multiplier = field(term.multiplier, where);
      resolved.push_back(std::move(r));
    }
    return resolved;
  }

  CoefficientAxes axes_;
  double reference_area_;
  std::array<std::vector<Term>, 3> coefficients_;
};

}  // namespace post
