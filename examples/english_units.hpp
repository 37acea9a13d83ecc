#pragma once
// The English units the seed's decks are written in, as constants for the examples' case
// headers: post::UnitConstants' (core/units.hpp), and the international nautical mile.

#include <post/core/units.hpp>

namespace example::english {

inline constexpr post::UnitConstants kUnits{};
inline constexpr double kFoot = kUnits.meters_per_foot;                // m
inline constexpr double kSquareFoot = kFoot * kFoot;                   // m^2
inline constexpr double kPoundMass = kUnits.kilograms_per_pound_mass;  // kg
inline constexpr double kStandardGravity = kUnits.standard_gravity;    // m/s^2
inline constexpr double kPoundForce = kPoundMass * kStandardGravity;   // N
inline constexpr double kNauticalMile = 1852.0;                        // m, exact

}  // namespace example::english
