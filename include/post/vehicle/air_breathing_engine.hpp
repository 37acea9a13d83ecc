#pragma once
/// \file
/// \brief Turbojet and ramjet engines (seed Table 7): thrust and fuel flow from tables in Mach
/// number, scaled by the ambient air.

#include <cmath>
#include <sstream>
#include <string>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/thrust_direction.hpp"

namespace post {

/// \brief The ambient air an air-breathing engine works in.
template <Scalar T>
struct EngineConditions {
  T pressure{};          ///< Pa
  T temperature{};       ///< K
  T mach{};              ///< -
  T dynamic_pressure{};  ///< Pa
};

namespace detail {

template <Scalar T>
void require_usable_incidences(const T& pitch_incidence, const T& yaw_incidence, const Vector3<Body, T>& gimbal_point,
                               const std::string& engine) {
  using std::isfinite;
  if (!(isfinite(pitch_incidence) && isfinite(yaw_incidence) && gimbal_point.components().allFinite())) {
    throw InputError(engine + " has non-finite incidence angles or gimbal point",
                     "give finite incidences in rad and the gimbal point in m");
  }
}

}  // namespace detail

/// \brief A turbojet (seed Table 7): thrust `T_J = eta delta (T_J/delta)(M)` and fuel flow
/// `m_dot = sqrt(theta) delta (sfc/sqrt(theta))(M) (T_J/delta)(M)`, i.e. sfc times thrust, with
/// the pressure ratio `delta = p / p_sl` and temperature ratio `theta = T / T_sl`. The corrected
/// thrust table is in N, the corrected specific fuel consumption in kg/s of fuel per N of thrust
/// (1 lb/(lbf h) = 2.8325e-5 kg/(N s)).
template <Scalar T>
struct Turbojet {
  Table<1, T> corrected_thrust;            ///< T_J / delta against Mach number, N
  Table<1, T> corrected_fuel_consumption;  ///< sfc / sqrt(theta) against Mach number, kg/(N s)
  T pitch_incidence{};                     ///< rad
  T yaw_incidence{};                       ///< rad
  T sea_level_pressure = T(101325.0);      ///< p_sl, Pa (U.S. Standard Atmosphere 1962)
  T sea_level_temperature = T(288.15);     ///< T_sl, K
  /// The thrust's point of application (its gimbal point) in the vehicle reference frame, m:
  /// 6DOF's thrust moment is `(r_e - r_cg) x F_e`.
  Vector3<Body, T> gimbal_point;

  Vector3<Body, T> direction() const { return thrust_direction(pitch_incidence, yaw_incidence); }

  /// \brief Thrust (N) in `air` at throttle `throttle`.
  T thrust(const EngineConditions<T>& air, const T& throttle) const {
    return throttle * air.pressure / sea_level_pressure * corrected_thrust(air.mach);
  }

  /// \brief Fuel mass flow (kg/s) in `air` at throttle `throttle`.
  T mass_flow(const EngineConditions<T>& air, const T& throttle) const {
    using std::sqrt;
    return sqrt(air.temperature / sea_level_temperature) * corrected_fuel_consumption(air.mach) * thrust(air, throttle);
  }

  /// \brief Throws `InputError` for a non-positive sea-level reference or non-finite incidences.
  const Turbojet& validate() const {
    using std::isfinite;
    if (!(T(0) < sea_level_pressure && isfinite(sea_level_pressure) && T(0) < sea_level_temperature &&
          isfinite(sea_level_temperature))) {
      std::ostringstream problem;
      problem << "the turbojet's sea-level pressure " << sea_level_pressure << " Pa and temperature "
              << sea_level_temperature << " K are not both positive and finite";
      throw InputError(problem.str(), "give the planet's sea-level pressure and temperature");
    }
    detail::require_usable_incidences(pitch_incidence, yaw_incidence, gimbal_point, "the turbojet");
    return *this;
  }
};

/// \brief A ramjet (seed Table 7): thrust `T_RJ = eta C_T(M) q A` and fuel flow
/// `m_dot = sfc(M) T_RJ`. The seed's Table 7 lost the ramjet's thrust formula in scanning; this
/// is the thrust-coefficient form its text names (thrust coefficient and specific fuel
/// consumption as inputs), with `q` the dynamic pressure and `A` the reference area.
template <Scalar T>
struct Ramjet {
  Table<1, T> thrust_coefficient;  ///< C_T against Mach number
  Table<1, T> fuel_consumption;    ///< sfc against Mach number, kg/(N s)
  T reference_area{};              ///< A, m^2
  T pitch_incidence{};             ///< rad
  T yaw_incidence{};               ///< rad
  /// The thrust's point of application (its gimbal point) in the vehicle reference frame, m:
  /// 6DOF's thrust moment is `(r_e - r_cg) x F_e`.
  Vector3<Body, T> gimbal_point;

  Vector3<Body, T> direction() const { return thrust_direction(pitch_incidence, yaw_incidence); }

  /// \brief Thrust (N) in `air` at throttle `throttle`.
  T thrust(const EngineConditions<T>& air, const T& throttle) const {
    return throttle * thrust_coefficient(air.mach) * air.dynamic_pressure * reference_area;
  }

  /// \brief Fuel mass flow (kg/s) in `air` at throttle `throttle`.
  T mass_flow(const EngineConditions<T>& air, const T& throttle) const {
    return fuel_consumption(air.mach) * thrust(air, throttle);
  }

  /// \brief Throws `InputError` for a reference area that is not positive or non-finite incidences.
  const Ramjet& validate() const {
    using std::isfinite;
    if (!(T(0) < reference_area && isfinite(reference_area))) {
      std::ostringstream problem;
      problem << "the ramjet's reference area " << reference_area << " m^2 is not positive";
      throw InputError(problem.str(), "give the area its thrust coefficient refers to, in m^2");
    }
    detail::require_usable_incidences(pitch_incidence, yaw_incidence, gimbal_point, "the ramjet");
    return *this;
  }
};

}  // namespace post
