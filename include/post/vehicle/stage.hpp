#pragma once
/// \file
/// \brief A vehicle stage: structure, propellant, engines, aerodynamics and, for 6DOF, its mass
/// properties and aerodynamic moments.

#include <optional>
#include <vector>

#include "post/core/scalar.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/aerodynamic_moments.hpp"
#include "post/vehicle/mass_properties.hpp"
#include "post/vehicle/model_set.hpp"

namespace post {

/// \brief A vehicle stage: its structure, its propellant and what acts on it. Mass is
/// `structure + propellant remaining`; a new stage at an event jettisons the old one whole, and a
/// phase's jettison drops part of the structure (seed eq. 7).
/// \tparam Models the model set (model_set.hpp) its engines and aerodynamics are drawn from
template <Scalar T, class Models>
struct Stage {
  T structure_mass{};                                        ///< kg
  T propellant_mass{};                                       ///< kg at the stage's start (W_p^1 of seed eqs. 8 and 10)
  std::vector<typename Models::template engine<T>> engines;  ///< at most 15
  /// Lift/drag tables in (alpha, Mach), or coefficient sums in any variables; none: no force.
  std::optional<typename Models::template aerodynamics<T>> aerodynamics;
  /// The centre of mass and inertia tensor: a rigid-body (6DOF) run needs them; a 3DOF run
  /// reports them in the dictionary.
  std::optional<MassProperties<T>> mass_properties;
  /// The moment coefficients C_l, C_m, C_n; none: no aerodynamic moment. A 6DOF run turns the
  /// body with them; a 3DOF run reports the coefficients in the dictionary (for static trim).
  std::optional<AerodynamicMoments<T>> moments;
};

}  // namespace post
