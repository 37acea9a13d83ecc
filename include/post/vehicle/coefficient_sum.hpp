#pragma once
/// \file
/// \brief An aerodynamic coefficient as a sum of table terms in any dictionary variables, each
/// with a numeric and a mnemonic multiplier (seed eq. 16).

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"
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

/// \brief A coefficient: the sum of its terms, their names resolved once, here. A term may
/// depend on any dictionary variable computed before the forces (not thrust, mass flow, throttle
/// or sensed acceleration).
template <Scalar T>
class CoefficientSum {
 public:
  CoefficientSum() = default;

  /// \param which names the coefficient in messages ("the pitch moment coefficient")
  CoefficientSum(std::vector<CoefficientTerm<T>> terms, const std::string& which) {
    for (std::size_t k = 0; k < terms.size(); ++k) {
      CoefficientTerm<T>& term = terms[k];
      const std::string where = which + ", term " + std::to_string(k + 1);
      terms_.push_back(
          {VariableTable<T>(std::move(term.table), term.arguments, where),
           term.multiplier.empty() ? nullptr : VariableTable<T>::known_before_forces(term.multiplier, where)});
    }
  }

  /// \brief The coefficient's value for the dictionary `known`.
  T operator()(const FlightVariables<T>& known) const {
    T sum{};
    for (const Term& term : terms_)
      sum += term.multiplier ? term.table(known) * (known.*term.multiplier) : term.table(known);
    return sum;
  }

  std::size_t size() const { return terms_.size(); }

  /// \brief True when a term's argument or multiplier is the dictionary field `variable`.
  bool uses(FlightVariable<T> variable) const {
    for (const Term& term : terms_)
      if (term.multiplier == variable || term.table.uses(variable)) return true;
    return false;
  }

  /// \brief Sets the table multiplier of term `term` (counted from 0), as POST's input or the
  /// optimizer does; `which` names the coefficient in the message for a term it does not have.
  void set_multiplier(std::size_t term, const T& multiplier, const std::string& which) {
    if (term >= terms_.size()) {
      throw InputError("there is no term " + std::to_string(term + 1) + " of " + which + " (it has " +
                           std::to_string(terms_.size()) + " terms)",
                       "give one of its terms, counted from 0");
    }
    terms_[term].table.set_multiplier(multiplier);
  }

 private:
  struct Term {
    VariableTable<T> table;
    FlightVariable<T> multiplier = nullptr;
  };

  std::vector<Term> terms_;
};

/// \brief Three coefficients that one model sums together (a force's C_A, C_N, C_Y; a moment's
/// C_l, C_m, C_n), each named for messages.
template <Scalar T>
class CoefficientTriple {
 public:
  CoefficientTriple(std::array<std::vector<CoefficientTerm<T>>, 3> terms, std::array<std::string, 3> names)
      : names_(std::move(names)) {
    for (std::size_t i = 0; i < 3; ++i)
      sums_[i] = CoefficientSum<T>(std::move(terms[i]), names_[i]);
  }

  /// \brief The three values for the dictionary `known`.
  std::array<T, 3> operator()(const FlightVariables<T>& known) const {
    return {sums_[0](known), sums_[1](known), sums_[2](known)};
  }

  /// \brief True when a term's argument or multiplier is the dictionary field `variable`.
  bool uses(FlightVariable<T> variable) const {
    for (const auto& sum : sums_)
      if (sum.uses(variable)) return true;
    return false;
  }

  /// \brief Sets the table multiplier of term `term` of coefficient `coefficient` (0 to 2), as
  /// POST's input or the optimizer does.
  void set_multiplier(std::size_t coefficient, std::size_t term, const T& multiplier) {
    if (coefficient >= 3) {
      throw InputError("there is no coefficient " + std::to_string(coefficient + 1) + " of the three (" + names_[0] +
                           ", " + names_[1] + ", " + names_[2] + ")",
                       "give a coefficient from 0 to 2 and one of its terms");
    }
    sums_[coefficient].set_multiplier(term, multiplier, names_[coefficient]);
  }

 private:
  std::array<std::string, 3> names_;
  std::array<CoefficientSum<T>, 3> sums_;
};

}  // namespace post
