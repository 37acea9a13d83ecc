#pragma once
/// \file
/// \brief The heat-rate models of aeroheating (seed Table 2 and "Aeroheating"): Chapman's
/// equation, modified Chapman, a turbulent form, a table, a user correlation, or none.

#include <cmath>
#include <optional>

#include "post/core/scalar.hpp"
#include "post/core/units.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/variable_table.hpp"

namespace post {

/// \brief Chapman's equation (seed, "Aeroheating"):
/// `q = K C / sqrt(R_N) (rho / rho_SL)^a (V_R / V_c)^b`, laminar with POST's defaults
/// C = 17 600 BTU/(ft^2 s) ft^0.5, a = 0.5, b = 3.15, V_c = 26 000 ft/s and
/// rho_SL = 0.0023769 slug/ft^3 (here in SI). The turbulent form is the same shape with other
/// exponents and coefficient, given as inputs. K is 1, or (modified Chapman) a table of up to
/// three dictionary variables known before the attitude.
template <Scalar T>
struct ChapmanHeating {
  T nose_radius{};  ///< R_N, m
  /// C, W/m^2 m^0.5: 17 600 BTU/(ft^2 s) ft^0.5
  T coefficient = T(to_si(17600.0, Dimension::heat_rate, UnitSystem::english) *
                    std::sqrt(to_si(1.0, Dimension::length, UnitSystem::english)));
  T density_exponent = T(0.5);                                                         ///< a
  T velocity_exponent = T(3.15);                                                       ///< b
  T reference_speed = T(to_si(26000.0, Dimension::speed, UnitSystem::english));        ///< V_c, m/s
  T reference_density = T(to_si(0.0023769, Dimension::density, UnitSystem::english));  ///< rho_SL, kg/m^3
  std::optional<VariableTable<T>> scale;                                               ///< K; none: 1

  /// \brief The heat rate (W/m^2) for the dictionary `v`.
  T rate(const FlightVariables<T>& v) const {
    using std::pow;
    using std::sqrt;
    const T k = scale ? (*scale)(v) : T(1);
    return k * coefficient / sqrt(nose_radius) * pow(v.density / reference_density, density_exponent) *
           pow(v.relative_speed / reference_speed, velocity_exponent);
  }
};

/// \brief The heat rate (W/m^2) as a table of up to three dictionary variables known before the
/// attitude (seed Table 2, option 2).
template <Scalar T>
struct TableHeating {
  VariableTable<T> table;
  T rate(const FlightVariables<T>& v) const { return table(v); }
};

/// \brief A heat rate correlation the user supplies, such as POST's maximum-centerline option,
/// whose MINIVER curve fits (seed, "Aeroheating") are not public: a function of the dictionary
/// (variables known before the attitude) returning W/m^2. It is called through a plain function
/// pointer, once per evaluation of the equations of motion in a heating phase.
template <Scalar T>
struct UserHeating {
  T (*correlation)(const FlightVariables<T>&) = nullptr;
  T rate(const FlightVariables<T>& v) const { return correlation(v); }
};

/// \brief No heat rate (the default): the heat load and indicator stay constant.
template <Scalar T>
struct NoHeating {
  T rate(const FlightVariables<T>&) const { return T(0); }
};

}  // namespace post
