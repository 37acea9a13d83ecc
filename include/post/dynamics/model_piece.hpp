#pragma once
/// \file
/// \brief Which smooth piece of the right-hand side a state lies in, for the adaptive
/// integrators that end their steps where it changes.

#include <array>
#include <cstddef>
#include <optional>

#include "post/core/one_of.hpp"
#include "post/core/scalar.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"
#include "post/vehicle/rocket_engine.hpp"
#include "post/vehicle/steering.hpp"

namespace post {

/// \brief The piece: the atmosphere's layer (for atmospheres that tell), the (alpha, Mach)
/// intervals of lift/drag tables, whether the acceleration limit throttles, each channel's
/// steering-table interval or whether its turn at a rate has arrived, the throttle table's
/// interval, and the rockets' thrust and Isp tables' intervals. Within a piece the equations are
/// smooth.
using ModelPiece = std::array<std::ptrdiff_t, 11>;

/// \brief The piece of the dictionary `v` (an evaluation's) under `active` in `atmosphere`.
template <Scalar T, class Models, class Atmosphere>
ModelPiece model_piece(const Atmosphere& atmosphere, const PhaseData<T, Models>& active, const FlightVariables<T>& v) {
  ModelPiece key{};
  if constexpr (requires { atmosphere.piece(v.altitude); }) {
    key[0] = static_cast<std::ptrdiff_t>(atmosphere.piece(v.altitude));
  }
  if constexpr (Models::template has_aerodynamic_model<LiftDragAerodynamics<T>, T>) {
    if (active.stage.aerodynamics) {
      if (const auto* tables = model_if<LiftDragAerodynamics<T>>(*active.stage.aerodynamics)) {
        const auto drag = tables->drag().piece(v.angle_of_attack, v.mach);
        const auto lift = tables->lift().piece(v.angle_of_attack, v.mach);
        key[1] = drag[0];
        key[2] = drag[1];
        key[3] = lift[0];
        key[4] = lift[1];
      }
    }
  }
  key[5] = v.throttle < T(1);
  for (int c = 0; c < 3; ++c) {
    const auto& channel = active.channel[c];
    if (const auto* table = model_if<SteeringTable<T>>(channel.law)) {
      key[6 + c] = table->table.piece(v.*channel.argument)[0];
    } else {
      key[6 + c] = channel.arrived(v.*channel.argument);
    }
  }
  if (active.throttle) key[9] = active.throttle->table.piece(v.*active.throttle->argument)[0];
  if constexpr (Models::template has_engine<RocketEngine<T>, T>) {
    // The rockets' tables' intervals, hashed into one slot.
    std::size_t rockets = 0;
    for (std::size_t i = 0; i < active.tabulated_rocket_count; ++i) {
      const auto& tabulated = active.tabulated_rockets[i];
      const auto* engine = model_if<RocketEngine<T>>(active.stage.engines[tabulated.engine]);
      const auto mix = [&](const std::optional<PerformanceTable<T>>& table, FlightVariable<T> argument) {
        if (argument) rockets = rockets * 1000003u + static_cast<std::size_t>(table->table.piece(v.*argument)[0] + 1);
      };
      mix(engine->vacuum_thrust_table, tabulated.thrust_argument);
      mix(engine->specific_impulse_table, tabulated.impulse_argument);
    }
    key[10] = static_cast<std::ptrdiff_t>(rockets);
  }
  return key;
}

}  // namespace post
