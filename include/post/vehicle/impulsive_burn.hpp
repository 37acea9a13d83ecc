#pragma once
/// \file
/// \brief An impulsive burn: an instantaneous velocity change at an event (seed Table 9,
/// "instantaneous velocity addition"), sized one of three ways, with the propellant from the
/// rocket equation.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/planet/geopotential.hpp"

namespace post {

/// \brief An instantaneous velocity change at a phase's start event. Its size is one of: a
/// speed change `delta_v`; the propellant burned `propellant` (kg), whose speed change is
/// `dV = g0 Isp ln(m / (m - m_p))` (seed Table 9, form 1); or the inertial speed
/// `target_speed` to reach along the direction. With a specific impulse the propellant of a given
/// speed change is `m_p = m (1 - exp(-dV / (g0 Isp)))` (form 2) and leaves the stage's
/// propellant; without one (0) the mass does not change. The direction (form 3,
/// `v+ = v- + dV u`) is given by two angles from the inertial velocity: `pitch` in the orbit's
/// plane toward the outward radius, `yaw` out of the plane toward the angular momentum r x v.
template <Scalar T>
struct ImpulsiveBurn {
  std::optional<T> delta_v;       ///< m/s, >= 0
  std::optional<T> propellant;    ///< kg, >= 0
  std::optional<T> target_speed;  ///< m/s, inertial
  T specific_impulse{};           ///< s; 0: no propellant (a given speed change only)
  T pitch{};                      ///< rad, above the velocity, in the orbit's plane
  T yaw{};                        ///< rad, out of the plane, toward r x v
};

/// \brief What an impulsive burn did: its speed change (m/s) and the propellant it burned (kg).
template <Scalar T>
struct ImpulseRecord {
  T delta_v{};
  T propellant{};
};

namespace detail {

[[noreturn]] inline void refuse_impulse(const std::string& problem, const std::string& fix) {
  throw InputError("the impulsive burn " + problem, fix);
}

/// The unit direction of `burn` at position `r` and velocity `v` (ECI).
template <Scalar T>
Vector3<Eci, T> impulse_direction(const ImpulsiveBurn<T>& burn, const Vector3<Eci, T>& r, const Vector3<Eci, T>& v) {
  using std::cos;
  using std::sin;
  const Vector3<Eci, T> h = cross(r, v);
  if (!(v.norm() > T(0)) || !(h.norm() > T(0))) {
    refuse_impulse("is aimed from the velocity, but the velocity is zero or along the radius",
                   "burn where the vehicle moves across the radius");
  }
  const Vector3<Eci, T> along = v / v.norm(), normal = h / h.norm();
  const Vector3<Eci, T> up = cross(along, normal);
  return (along * cos(burn.pitch) + up * sin(burn.pitch)) * cos(burn.yaw) + normal * sin(burn.yaw);
}

}  // namespace detail

/// \brief Applies `burn` to the position, velocity and mass of `x` (any state with them), whose
/// stage has `available` kg of propellant. Throws `InputError` for a burn sized not exactly one
/// way, a negative or non-finite size or angle, a propellant burn without a specific impulse, a
/// target speed that the direction cannot reach, and a burn that needs more propellant than
/// the stage has.
template <Scalar T, class State>
ImpulseRecord<T> apply_impulse(const ImpulsiveBurn<T>& burn, State& x, const T& available) {
  using std::exp;
  using std::isfinite;
  using std::log;
  using std::sqrt;
  const int ways = int(bool(burn.delta_v)) + int(bool(burn.propellant)) + int(bool(burn.target_speed));
  if (ways != 1) {
    detail::refuse_impulse("is sized " + std::to_string(ways) + " ways",
                           "give exactly one of delta_v, propellant and target_speed");
  }
  for (const T* value : {&burn.specific_impulse, &burn.pitch, &burn.yaw}) {
    if (!isfinite(*value))
      detail::refuse_impulse("has a specific impulse or an angle that is not finite",
                             "give the specific impulse in s and the angles in rad");
  }
  if (!(burn.specific_impulse >= T(0)))
    detail::refuse_impulse("has a negative specific impulse", "give a specific impulse >= 0 s");
  const T exhaust = T(kStandardGravity) * burn.specific_impulse;
  const Vector3<Eci, T> u = detail::impulse_direction(burn, x.position, x.velocity);
  ImpulseRecord<T> record;
  if (burn.propellant) {
    if (!(*burn.propellant >= T(0) && isfinite(*burn.propellant)))
      detail::refuse_impulse("burns a propellant mass that is negative or not finite", "give it in kg >= 0");
    if (!(exhaust > T(0)))
      detail::refuse_impulse("is sized by its propellant, but has no specific impulse", "give specific_impulse in s");
    record.propellant = *burn.propellant;
  } else {
    if (burn.delta_v) {
      record.delta_v = *burn.delta_v;
    } else {
      // |v + dV u| = V: dV = -u.v + sqrt((u.v)^2 - v^2 + V^2), the root >= 0 where there is one.
      const T V = *burn.target_speed, uv = dot(u, x.velocity);
      const T discriminant = uv * uv - x.velocity.squared_norm() + V * V;
      const T root = discriminant >= T(0) ? -uv + sqrt(discriminant) : T(-1);
      if (!(isfinite(V) && V >= T(0) && root >= T(0))) {
        std::ostringstream problem;
        problem << "cannot reach the speed of " << V << " m/s along its direction from " << x.velocity.norm() << " m/s";
        detail::refuse_impulse(problem.str(), "aim the burn (pitch, yaw) so that the speed is reachable");
      }
      record.delta_v = root;
    }
    if (!(record.delta_v >= T(0) && isfinite(record.delta_v)))
      detail::refuse_impulse("has a speed change that is negative or not finite", "give delta_v in m/s >= 0");
    if (exhaust > T(0)) record.propellant = x.mass * (T(1) - exp(-record.delta_v / exhaust));
  }
  if (!(record.propellant <= available)) {
    std::ostringstream problem;
    problem << "needs " << record.propellant << " kg of propellant, and the stage has " << available << " kg";
    detail::refuse_impulse(problem.str(), "give a smaller speed change, or a stage with more propellant");
  }
  if (burn.propellant) record.delta_v = exhaust * log(x.mass / (x.mass - record.propellant));
  x.velocity = x.velocity + u * record.delta_v;
  x.mass = x.mass - record.propellant;
  return record;
}

}  // namespace post
