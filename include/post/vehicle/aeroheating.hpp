#pragma once
/// \file
/// \brief Aeroheating (seed Table 2 and "Aeroheating"): the heat rate by Chapman's equation,
/// modified Chapman, a turbulent form, a table or a user correlation; the heating indicator
/// integrand; and the thermal-protection panels whose mass the heat load sizes.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/table.hpp"
#include "post/core/units.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/variable_table.hpp"

namespace post {

/// \brief Chapman's equation (seed, "Aeroheating"):
/// `q = K C / sqrt(R_N) (rho / rho_SL)^a (V_R / V_c)^b`, laminar with POST's defaults
/// C = 17 600 BTU/(ft^2 s) ft^0.5, a = 0.5, b = 3.15, V_c = 26 000 ft/s and
/// rho_SL = 0.0023769 slug/ft^3 (here in SI). The turbulent form is the same shape with other
/// exponents and coefficient, given as inputs. K is 1, or (modified Chapman) a table of up to
/// three dictionary variables known before the attitude.
struct ChapmanHeating {
  double nose_radius = 0.0;  ///< R_N, m
  /// C, W/m^2 m^0.5: 17 600 BTU/(ft^2 s) ft^0.5
  double coefficient = to_si(17600.0, Dimension::heat_rate, UnitSystem::english) *
                       std::sqrt(to_si(1.0, Dimension::length, UnitSystem::english));
  double density_exponent = 0.5;                                                         ///< a
  double velocity_exponent = 3.15;                                                       ///< b
  double reference_speed = to_si(26000.0, Dimension::speed, UnitSystem::english);        ///< V_c, m/s
  double reference_density = to_si(0.0023769, Dimension::density, UnitSystem::english);  ///< rho_SL, kg/m^3
  std::optional<VariableTable> scale;                                                    ///< K; none: 1

  /// \brief The heat rate (W/m^2) for the dictionary `v`.
  double rate(const FlightVariables& v) const {
    const double k = scale ? (*scale)(v) : 1.0;
    return k * coefficient / std::sqrt(nose_radius) * std::pow(v.density / reference_density, density_exponent) *
           std::pow(v.relative_speed / reference_speed, velocity_exponent);
  }
};

/// \brief The heat rate (W/m^2) as a table of up to three dictionary variables known before the
/// attitude (seed Table 2, option 2).
struct TableHeating {
  VariableTable table;
  double rate(const FlightVariables& v) const { return table(v); }
};

/// \brief A heat rate correlation the user supplies, such as POST's maximum-centerline option,
/// whose MINIVER curve fits (seed, "Aeroheating") are not public: a function of the dictionary
/// (variables known before the attitude) returning W/m^2. It is called through a plain function
/// pointer, once per evaluation of the equations of motion in a heating phase.
struct UserHeating {
  double (*correlation)(const FlightVariables&) = nullptr;
  double rate(const FlightVariables& v) const { return correlation(v); }
};

/// \brief No heat rate (the default): the heat load and indicator stay constant.
struct NoHeating {
  double rate(const FlightVariables&) const { return 0.0; }
};

using HeatRateModel = std::variant<NoHeating, ChapmanHeating, TableHeating, UserHeating>;

/// \brief One panel of the thermal-protection model (seed, "Aeroheating"): its area, the ratio of
/// its heat load to the computed one, and its mass per unit area against its heat load.
struct ThermalProtectionPanel {
  double area = 0.0;        ///< A_i, m^2
  double heat_ratio = 1.0;  ///< the panel's heat load over the computed heat load
  Table<1> unit_mass;       ///< W_uA,i, kg/m^2, against the panel's heat load, J/m^2
};

/// \brief The ten-panel model's input as POST takes it, parallel lists: the panels, or an
/// `InputError` naming the lists whose sizes differ.
inline std::vector<ThermalProtectionPanel> thermal_protection_panels(const std::vector<double>& areas,
                                                                     const std::vector<double>& heat_ratios,
                                                                     const std::vector<Table<1>>& unit_masses) {
  if (areas.size() != heat_ratios.size() || areas.size() != unit_masses.size()) {
    throw InputError("the thermal-protection panels have " + std::to_string(areas.size()) + " areas, " +
                         std::to_string(heat_ratios.size()) + " heat ratios and " + std::to_string(unit_masses.size()) +
                         " unit-mass tables",
                     "give one area, heat ratio and unit-mass table per panel");
  }
  std::vector<ThermalProtectionPanel> panels;
  for (std::size_t i = 0; i < areas.size(); ++i)
    panels.push_back({areas[i], heat_ratios[i], unit_masses[i]});
  return panels;
}

/// \brief A phase's aeroheating: the heat rate model, the heating indicator's integrand
/// `q V_A f` (seed: `Q_I = integral of q V_A dt` at zero angle of attack; `indicator_factor` is
/// POST's angle-of-attack variant f, a table, or 1), and the thermal-protection panels, whose
/// mass `W_TPS = sum W_uA,i(ratio_i Q) A_i` is the dictionary's `tps_mass` for the heat load Q
/// so far. The TPS mass is an output for sizing (a target, an objective, or the structure of a
/// next run); it does not change the mass the trajectory flies.
struct Aeroheating {
  HeatRateModel rate = NoHeating{};
  std::optional<VariableTable> indicator_factor;
  std::vector<ThermalProtectionPanel> panels;

  double heat_rate(const FlightVariables& v) const {
    return std::visit([&](const auto& model) { return model.rate(v); }, rate);
  }
  double indicator_rate(const FlightVariables& v) const {
    const double f = indicator_factor ? (*indicator_factor)(v) : 1.0;
    return v.dynamic_pressure * v.atmosphere_speed * f;
  }
  double tps_mass(double heat_load) const {
    double mass = 0.0;
    for (const ThermalProtectionPanel& panel : panels)
      mass += panel.unit_mass(panel.heat_ratio * heat_load) * panel.area;
    return mass;
  }

  /// \brief True when a table of the model reads `field`.
  bool uses(double FlightVariables::*field) const {
    if (indicator_factor && indicator_factor->uses(field)) return true;
    if (const auto* c = std::get_if<ChapmanHeating>(&rate)) return c->scale && c->scale->uses(field);
    if (const auto* t = std::get_if<TableHeating>(&rate)) return t->table.uses(field);
    return false;
  }

  /// \brief Throws `InputError` for a non-positive nose radius or reference, a missing user
  /// correlation, a table that reads a variable computed after the attitude or the heat rate
  /// itself, or a panel with a negative area or ratio.
  const Aeroheating& validate() const {
    if (const auto* c = std::get_if<ChapmanHeating>(&rate)) {
      if (!(c->nose_radius > 0.0 && c->coefficient > 0.0 && c->reference_speed > 0.0 && c->reference_density > 0.0 &&
            std::isfinite(c->nose_radius) && std::isfinite(c->density_exponent) &&
            std::isfinite(c->velocity_exponent))) {
        throw InputError(
            "Chapman's equation needs a positive nose radius, coefficient and references, and finite "
            "exponents",
            "give the nose radius in m");
      }
    }
    if (const auto* u = std::get_if<UserHeating>(&rate); u && !u->correlation) {
      throw InputError("the user heat-rate correlation is not given", "point UserHeating at a function");
    }
    for (const FlightVariableInfo& info : kFlightVariableInfo) {
      if ((!info.before_attitude || info.field == &FlightVariables::heat_rate ||
           info.field == &FlightVariables::tps_mass) &&
          uses(info.field)) {
        throw InputError(
            "an aeroheating table reads '" + std::string(info.name) + "', which is computed after the heat rate",
            "use variables known before the attitude (Mach, altitude, velocity, density, ...)");
      }
    }
    for (std::size_t i = 0; i < panels.size(); ++i) {
      if (!(panels[i].area >= 0.0 && panels[i].heat_ratio >= 0.0)) {
        throw InputError("thermal-protection panel " + std::to_string(i + 1) + " has a negative area or heat ratio",
                         "give areas in m^2 and ratios >= 0");
      }
    }
    return *this;
  }
};

}  // namespace post
