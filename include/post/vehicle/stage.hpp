#pragma once
/// \file
/// \brief A vehicle stage: structure, propellant, engines and aerodynamics.

#include <optional>
#include <variant>
#include <vector>

#include "post/core/scalar.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/coefficient_aerodynamics.hpp"
#include "post/vehicle/engine.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"

namespace post {

/// \brief A vehicle stage: its structure, its propellant and what acts on it. Mass is
/// `structure + propellant remaining`; a new stage at an event jettisons the old one whole, and a
/// phase's jettison drops part of the structure (seed eq. 7).
template <Scalar T>
struct Stage {
  T structure_mass{};              ///< kg
  T propellant_mass{};             ///< kg at the stage's start (W_p^1 of seed eqs. 8 and 10)
  std::vector<Engine<T>> engines;  ///< at most 15
  /// Lift/drag tables in (alpha, Mach), or coefficient sums in any variables; none: no force.
  std::optional<std::variant<LiftDragAerodynamics<T>, CoefficientAerodynamics>> aerodynamics;
};

}  // namespace post
