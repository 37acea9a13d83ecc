#pragma once
/// \file
/// \brief A control actuator: a first- or second-order lag from its command to its position,
/// with position stops and a rate limit, its two states integrated with the vehicle's.

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief The order of an actuator's lag.
enum class ActuatorOrder {
  first,   ///< `d' = (c - d) / tau`
  second,  ///< `d'' = w^2 (c - d) - 2 zeta w d'`
};

/// \brief The rates of an actuator's two states: its position and its rate.
template <Scalar T>
struct ActuatorRates {
  T position{};
  T rate{};
};

/// \brief An actuator (a surface's hydraulics, a jet's valve) moving its position `d` toward
/// its command `c`, first order `d' = (c - d) / tau` or second order
/// `d'' = w^2 (c - d) - 2 zeta w d'`. Its stops `[minimum, maximum]` bound the command (the
/// actuator is driven against a stop, not past it; a second-order one that reaches a stop moving
/// outward stays there while its rate decays) and its speed is at most `rate_limit` (the first-order
/// rate is cut there; a second-order one stops accelerating outward at it). Positions in the units
/// of what it drives: rad for a surface, the firing level in [0, 1] for a jet.
template <Scalar T>
struct Actuator {
  ActuatorOrder order = ActuatorOrder::first;
  T time_constant = T(0.05);                                  ///< tau, s (first order)
  T natural_frequency = T(30);                                ///< w, rad/s (second order)
  T damping_ratio = T(0.7);                                   ///< zeta (second order)
  T rate_limit = T(std::numeric_limits<double>::infinity());  ///< |d'| at most, units/s
  T minimum = T(-std::numeric_limits<double>::infinity());    ///< the lower stop
  T maximum = T(std::numeric_limits<double>::infinity());     ///< the upper stop

  /// \brief Throws `InputError`, naming the actuator as `which`, unless its lag is positive, its
  /// rate limit positive and its stops ordered.
  const Actuator& validate(const std::string& which) const {
    using std::isfinite;
    using std::isnan;
    const bool lag = order == ActuatorOrder::first ? isfinite(time_constant) && time_constant > T(0)
                                                   : isfinite(natural_frequency) && natural_frequency > T(0) &&
                                                         isfinite(damping_ratio) && damping_ratio > T(0);
    if (!lag || isnan(rate_limit) || !(rate_limit > T(0)) || isnan(minimum) || isnan(maximum) || !(minimum < maximum)) {
      std::ostringstream problem;
      problem << which << " has time constant " << time_constant << " s (first order), natural frequency "
              << natural_frequency << " rad/s and damping ratio " << damping_ratio << " (second order), rate limit "
              << rate_limit << " and stops [" << minimum << ", " << maximum << "]";
      throw InputError(problem.str(),
                       "give its order's lag positive (time constant, or natural frequency and damping ratio), a rate "
                       "limit above zero and a minimum below the maximum");
    }
    return *this;
  }

  /// \brief The command `c` within the stops.
  T stopped(const T& c) const { return c < minimum ? minimum : c > maximum ? maximum : c; }

  /// \brief The rates of the position `d` and rate `v` under command `c`.
  ActuatorRates<T> rates(const T& c, const T& d, const T& v) const {
    const T target = stopped(c);
    if (order == ActuatorOrder::first) return {limited((target - d) / time_constant), T(0)};
    const T w = natural_frequency;
    T acceleration = w * (w * (target - d) - T(2) * damping_ratio * v);
    if ((v >= rate_limit && acceleration > T(0)) || (v <= -rate_limit && acceleration < T(0))) acceleration = T(0);
    const bool at_stop = (d >= maximum && v > T(0)) || (d <= minimum && v < T(0));
    return {at_stop ? T(0) : v, acceleration};
  }

 private:
  T limited(const T& rate) const { return rate > rate_limit ? rate_limit : rate < -rate_limit ? -rate_limit : rate; }
};

}  // namespace post
