#pragma once
/// \file
/// \brief A phase's aeroheating (seed Table 2 and "Aeroheating"): its heat-rate model
/// (heat_rate.hpp), the heating indicator's integrand, and the thermal-protection panels whose
/// mass the heat load sizes.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/one_of.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/core/units.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/model_set.hpp"
#include "post/vehicle/variable_table.hpp"

namespace post {

/// \brief One panel of the thermal-protection model (seed, "Aeroheating"): its area, the ratio of
/// its heat load to the computed one, and its mass per unit area against its heat load.
template <Scalar T>
struct ThermalProtectionPanel {
  T area{};               ///< A_i, m^2
  T heat_ratio = T(1);    ///< the panel's heat load over the computed heat load
  Table<1, T> unit_mass;  ///< W_uA,i, kg/m^2, against the panel's heat load, J/m^2
};

/// \brief The ten-panel model's input as POST takes it, parallel lists: the panels, or an
/// `InputError` naming the lists whose sizes differ.
template <Scalar T = double>
std::vector<ThermalProtectionPanel<T>> thermal_protection_panels(const std::vector<T>& areas,
                                                                 const std::vector<T>& heat_ratios,
                                                                 const std::vector<Table<1, T>>& unit_masses) {
  if (areas.size() != heat_ratios.size() || areas.size() != unit_masses.size()) {
    throw InputError("the thermal-protection panels have " + std::to_string(areas.size()) + " areas, " +
                         std::to_string(heat_ratios.size()) + " heat ratios and " + std::to_string(unit_masses.size()) +
                         " unit-mass tables",
                     "give one area, heat ratio and unit-mass table per panel");
  }
  std::vector<ThermalProtectionPanel<T>> panels;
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
/// \tparam Models the model set (model_set.hpp) whose heat-rate models `rate` may hold
template <Scalar T, class Models>
struct Aeroheating {
  typename Models::template heat_rate<T> rate = NoHeating<T>{};
  std::optional<VariableTable<T>> indicator_factor;
  std::vector<ThermalProtectionPanel<T>> panels;

  /// \brief True when the model computes a heat rate (it is not `NoHeating`).
  bool heats() const { return model_if<NoHeating<T>>(rate) == nullptr; }

  T heat_rate(const FlightVariables<T>& v) const {
    return visit_model([&](const auto& model) { return model.rate(v); }, rate);
  }
  T indicator_rate(const FlightVariables<T>& v) const {
    const T f = indicator_factor ? (*indicator_factor)(v) : T(1);
    return v.dynamic_pressure * v.atmosphere_speed * f;
  }
  T tps_mass(const T& heat_load) const {
    T mass{};
    for (const ThermalProtectionPanel<T>& panel : panels)
      mass += panel.unit_mass(panel.heat_ratio * heat_load) * panel.area;
    return mass;
  }

  /// \brief True when a table of the model reads `field`.
  bool uses(FlightVariable<T> field) const {
    if (indicator_factor && indicator_factor->uses(field)) return true;
    if (const auto* c = model_if<ChapmanHeating<T>>(rate)) return c->scale && c->scale->uses(field);
    if (const auto* t = model_if<TableHeating<T>>(rate)) return t->table.uses(field);
    return false;
  }

  /// \brief Throws `InputError` for a non-positive nose radius or reference, a missing user
  /// correlation, a table that reads a variable computed after the attitude or the heat rate
  /// itself, or a panel with a negative area or ratio.
  const Aeroheating& validate() const {
    using std::isfinite;
    if (const auto* c = model_if<ChapmanHeating<T>>(rate)) {
      if (!(c->nose_radius > T(0) && c->coefficient > T(0) && c->reference_speed > T(0) &&
            c->reference_density > T(0) && isfinite(c->nose_radius) && isfinite(c->density_exponent) &&
            isfinite(c->velocity_exponent))) {
        throw InputError(
            "Chapman's equation needs a positive nose radius, coefficient and references, and finite "
            "exponents",
            "give the nose radius in m");
      }
    }
    if (const auto* u = model_if<UserHeating<T>>(rate); u && !u->correlation) {
      throw InputError("the user heat-rate correlation is not given", "point UserHeating at a function");
    }
    for (const FlightVariableInfo<T>& info : kFlightVariableInfo<T>) {
      if ((!info.before_attitude || info.field == &FlightVariables<T>::heat_rate ||
           info.field == &FlightVariables<T>::tps_mass) &&
          uses(info.field)) {
        throw InputError(
            "an aeroheating table reads '" + std::string(info.name) + "', which is computed after the heat rate",
            "use variables known before the attitude (Mach, altitude, velocity, density, ...)");
      }
    }
    for (std::size_t i = 0; i < panels.size(); ++i) {
      if (!(panels[i].area >= T(0) && panels[i].heat_ratio >= T(0))) {
        throw InputError("thermal-protection panel " + std::to_string(i + 1) + " has a negative area or heat ratio",
                         "give areas in m^2 and ratios >= 0");
      }
    }
    return *this;
  }
};

}  // namespace post
