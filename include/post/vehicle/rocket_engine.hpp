#pragma once
/// \file
/// \brief A rocket engine: vacuum thrust, nozzle exit area and vacuum specific impulse (seed
/// Table 7), the thrust and specific impulse constants or tables of a dictionary variable.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/planet/geopotential.hpp"
#include "post/vehicle/thrust_direction.hpp"

namespace post {

/// \brief A rocket's vacuum thrust (N) or vacuum specific impulse (s) as a 1-D table of the
/// dictionary variable `variable`, known before the attitude (seed Table 9; POST's thrust and Isp
/// tables): a solid motor's trace in time, a specific impulse in altitude.
template <Scalar T>
struct PerformanceTable {
  Table<1, T> table;
  std::string variable;
};

/// \brief A rocket's vacuum thrust (N) and full-throttle mass flow (kg/s) at one point.
template <Scalar T>
struct RocketPerformance {
  T vacuum_thrust{};
  T mass_flow{};
};

/// \brief A rocket engine (seed Table 7): `T = eta (T_vac - p A_e)` and mass flow
/// `m_dot = eta T_vac / (g0 Isp_vac)`, with `eta` the throttle and `p` the ambient pressure,
/// acting along the direction of its pitch and yaw incidence (gimbal) angles dp, dy (seed eq. 14).
/// A table given for T_vac or Isp_vac replaces the constant, which is then not used.
template <Scalar T>
struct RocketEngine {
  T vacuum_thrust{};                                          ///< T_vac, N
  T vacuum_specific_impulse{};                                ///< Isp_vac, s
  T exit_area{};                                              ///< A_e, m^2
  T pitch_incidence{};                                        ///< dp, rad
  T yaw_incidence{};                                          ///< dy, rad
  std::optional<PerformanceTable<T>> vacuum_thrust_table;     ///< T_vac, N: >= 0 at its breakpoints
  std::optional<PerformanceTable<T>> specific_impulse_table;  ///< Isp_vac, s: > 0 at its breakpoints
  /// The thrust's point of application (its gimbal point) in the vehicle reference frame, m:
  /// 6DOF's thrust moment is `(r_e - r_cg) x F_e`.
  Vector3<Body, T> gimbal_point;

  /// \brief True when the thrust or the specific impulse is a table.
  bool tabulated() const { return vacuum_thrust_table || specific_impulse_table; }

  /// \brief The unit thrust direction in body axes (seed eq. 14).
  Vector3<Body, T> direction() const { return thrust_direction(pitch_incidence, yaw_incidence); }

  /// \brief Thrust (N) at ambient pressure `pressure` (Pa) and throttle `throttle` (0 to 1), of
  /// the constants.
  T thrust(const T& pressure, const T& throttle) const { return throttle * (vacuum_thrust - pressure * exit_area); }

  /// \brief Propellant mass flow (kg/s, positive) at throttle `throttle`, of the constants.
  T mass_flow(const T& throttle) const {
    return throttle * vacuum_thrust / (T(kStandardGravity) * vacuum_specific_impulse);
  }

  /// \brief The vacuum thrust and full-throttle flow with the dictionary `known`, the tables read
  /// at the fields `thrust_argument` and `impulse_argument` (null: the constant). A table
  /// extrapolated to a negative thrust or a specific impulse not above 0 is a `DomainError`.
  template <class Variables, class Field>
  RocketPerformance<T> performance(const Variables& known, Field thrust_argument, Field impulse_argument) const {
    const T thrust = thrust_argument ? vacuum_thrust_table->table(known.*thrust_argument) : vacuum_thrust;
    const T impulse =
        impulse_argument ? specific_impulse_table->table(known.*impulse_argument) : vacuum_specific_impulse;
    if (!(thrust >= T(0) && impulse > T(0))) {
      std::ostringstream problem;
      problem << "the rocket's tables give a vacuum thrust of " << thrust << " N and a specific impulse of " << impulse
              << " s";
      throw DomainError(problem.str(),
                        "give tables that stay within their values' ranges, or clamp them at their ends");
    }
    return {thrust, thrust / (T(kStandardGravity) * impulse)};
  }

  /// \brief Throws `InputError` unless thrust and Isp are positive (a thrust table's values not
  /// negative) and the exit area is not negative.
  const RocketEngine& validate() const {
    using std::isfinite;
    const auto check = [](const PerformanceTable<T>& t, bool zero_allowed, const char* what, const char* unit) {
      for (const T& value : t.table.values()) {
        if (!(isfinite(value) && (value > T(0) || (zero_allowed && value == T(0))))) {
          std::ostringstream problem;
          problem << "the rocket's " << what << " table in " << t.variable << " has the value " << value << " " << unit;
          throw InputError(problem.str(),
                           std::string("give ") + what + " values " + (zero_allowed ? ">= 0" : "> 0") + " in " + unit);
        }
      }
    };
    if (vacuum_thrust_table) check(*vacuum_thrust_table, true, "vacuum thrust", "N");
    if (specific_impulse_table) check(*specific_impulse_table, false, "specific impulse", "s");
    if (!((vacuum_thrust_table || (T(0) < vacuum_thrust && isfinite(vacuum_thrust))) &&
          (specific_impulse_table || (T(0) < vacuum_specific_impulse && isfinite(vacuum_specific_impulse))) &&
          !(exit_area < T(0)) && isfinite(exit_area) && isfinite(pitch_incidence) && isfinite(yaw_incidence) &&
          gimbal_point.components().allFinite())) {
      std::ostringstream problem;
      problem << "engine with vacuum thrust " << vacuum_thrust << " N, Isp " << vacuum_specific_impulse
              << " s, exit area " << exit_area << " m^2 and incidences " << pitch_incidence << ", " << yaw_incidence
              << " rad, gimbal point (" << gimbal_point.x() << ", " << gimbal_point.y() << ", " << gimbal_point.z()
              << ") m";
      throw InputError(problem.str() + " is not usable",
                       "give a positive vacuum thrust and Isp, a non-negative exit area, finite incidences and a "
                       "finite gimbal point");
    }
    return *this;
  }
};

}  // namespace post
