#pragma once
/// \file
/// \brief Units: SI inside, English or metric at the edges, with adjustable conversion constants.
///
/// Every quantity inside post is SI (m, kg, s, N, Pa, K, rad). Input and output are in one
/// system, English or metric, never mixed (seed, "Input and output in English or metric units").
/// The English-to-SI constants live in `UnitConstants` and can be changed by input, as in POST.

#include <array>
#include <numbers>
#include <string_view>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"

namespace post {

/// \brief English-to-SI conversion constants. The defaults are the exact international
/// definitions (NIST SP 811, 2008); the BTU is the International Table BTU.
struct UnitConstants {
  double meters_per_foot = 0.3048;
  double kilograms_per_pound_mass = 0.45359237;
  /// standard gravity, m/s^2: one pound force is one pound mass times this
  double standard_gravity = 9.80665;
  double kelvins_per_rankine = 5.0 / 9.0;
  double joules_per_btu = 1055.05585262;

  double newtons_per_pound_force() const { return kilograms_per_pound_mass * standard_gravity; }
  /// one slug is one pound force per ft/s^2
  double kilograms_per_slug() const { return newtons_per_pound_force() / meters_per_foot; }
};

/// \brief The unit system of input and output.
enum class UnitSystem { english, metric };

/// \brief Physical dimensions that input and output convert. Angles are degrees at the edges in
/// both systems (as in POST), radians inside.
enum class Dimension {
  dimensionless,
  angle,                      ///< deg | deg
  angular_rate,               ///< deg/s | deg/s
  time,                       ///< s | s
  length,                     ///< ft | m
  area,                       ///< ft^2 | m^2
  volume,                     ///< ft^3 | m^3
  speed,                      ///< ft/s | m/s
  acceleration,               ///< ft/s^2 | m/s^2
  jerk,                       ///< ft/s^3 | m/s^3
  mass,                       ///< slug | kg
  weight,                     ///< lb (force) | N
  weight_flow_rate,           ///< lb/s | N/s
  mass_flow_rate,             ///< slug/s | kg/s
  pressure,                   ///< lb/ft^2 | Pa
  density,                    ///< slug/ft^3 | kg/m^3
  temperature,                ///< degR | K
  heat_rate,                  ///< BTU/(ft^2 s) | W/m^2
  heat_load,                  ///< BTU/ft^2 | J/m^2
  heat_rate_rate,             ///< BTU/(ft^2 s^2) | W/(m^2 s)
  gravitational_parameter,    ///< ft^3/s^2 | m^3/s^2
  specific_energy,            ///< ft^2/s^2 | J/kg (m^2/s^2)
  specific_angular_momentum,  ///< ft^2/s | m^2/s
  moment,                     ///< ft lb | N m
  moment_of_inertia,          ///< slug ft^2 | kg m^2
};

namespace detail {
struct DimensionInfo {
  std::string_view english_symbol;
  std::string_view metric_symbol;
};
inline constexpr std::array<DimensionInfo, 25> kDimensionInfo{{
    {"-", "-"},
    {"deg", "deg"},
    {"deg/s", "deg/s"},
    {"s", "s"},
    {"ft", "m"},
    {"ft^2", "m^2"},
    {"ft^3", "m^3"},
    {"ft/s", "m/s"},
    {"ft/s^2", "m/s^2"},
    {"ft/s^3", "m/s^3"},
    {"slug", "kg"},
    {"lb", "N"},
    {"lb/s", "N/s"},
    {"slug/s", "kg/s"},
    {"lb/ft^2", "Pa"},
    {"slug/ft^3", "kg/m^3"},
    {"degR", "K"},
    {"BTU/(ft^2 s)", "W/m^2"},
    {"BTU/ft^2", "J/m^2"},
    {"BTU/(ft^2 s^2)", "W/(m^2 s)"},
    {"ft^3/s^2", "m^3/s^2"},
    {"ft^2/s^2", "J/kg"},
    {"ft^2/s", "m^2/s"},
    {"ft lb", "N m"},
    {"slug ft^2", "kg m^2"},
}};
}  // namespace detail

/// \brief SI units per one unit of `dimension` in `system` (the factor that converts an input
/// value to SI by multiplication).
inline double si_per_unit(Dimension dimension, UnitSystem system, const UnitConstants& c = {}) {
  if (dimension == Dimension::angle || dimension == Dimension::angular_rate) return kRadiansPerDegree<double>;
  if (system == UnitSystem::metric) return 1.0;
  const double ft = c.meters_per_foot;
  switch (dimension) {
    case Dimension::dimensionless:
    case Dimension::time:
      return 1.0;
    case Dimension::length:
    case Dimension::speed:
    case Dimension::acceleration:
    case Dimension::jerk:
      return ft;
    case Dimension::area:
    case Dimension::specific_energy:
    case Dimension::specific_angular_momentum:
      return ft * ft;
    case Dimension::volume:
    case Dimension::gravitational_parameter:
      return ft * ft * ft;
    case Dimension::mass:
    case Dimension::mass_flow_rate:
      return c.kilograms_per_slug();
    case Dimension::weight:
    case Dimension::weight_flow_rate:
      return c.newtons_per_pound_force();
    case Dimension::pressure:
      return c.newtons_per_pound_force() / (ft * ft);
    case Dimension::density:
      return c.kilograms_per_slug() / (ft * ft * ft);
    case Dimension::temperature:
      return c.kelvins_per_rankine;
    case Dimension::moment:
      return c.newtons_per_pound_force() * ft;
    case Dimension::moment_of_inertia:
      return c.kilograms_per_slug() * ft * ft;
    case Dimension::heat_rate:
    case Dimension::heat_load:
    case Dimension::heat_rate_rate:
      return c.joules_per_btu / (ft * ft);
    case Dimension::angle:
    case Dimension::angular_rate:
      break;
  }
  throw InputError("unknown dimension", "pass one of the enumerators of post::Dimension");
}

/// \brief `value` in `system` units of `dimension`, converted to SI.
inline double to_si(double value, Dimension dimension, UnitSystem system, const UnitConstants& c = {}) {
  return value * si_per_unit(dimension, system, c);
}

/// \brief An SI `value` of `dimension`, converted to `system` units.
inline double from_si(double value, Dimension dimension, UnitSystem system, const UnitConstants& c = {}) {
  return value / si_per_unit(dimension, system, c);
}

/// \brief The printed symbol of `dimension` in `system`, e.g. "ft/s".
inline std::string_view unit_symbol(Dimension dimension, UnitSystem system) {
  const auto index = static_cast<std::size_t>(dimension);
  if (index >= detail::kDimensionInfo.size()) {
    throw InputError("unknown dimension", "pass one of the enumerators of post::Dimension");
  }
  const auto& info = detail::kDimensionInfo[index];
  return system == UnitSystem::english ? info.english_symbol : info.metric_symbol;
}

}  // namespace post
