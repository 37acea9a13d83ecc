#pragma once
/// \file
/// \brief One attitude channel in force: its law and what the law needs, resolved at the event
/// that set it, and the angle it commands (seed eqs. 20-23).

#include <algorithm>
#include <array>
#include <cmath>

#include "post/core/one_of.hpp"
#include "post/core/scalar.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/steering.hpp"

namespace post {

/// \brief A channel's law in force with its resolved argument (a dictionary field), the angle
/// and argument at the event that set it, and the slope of a piecewise-linear law.
/// \tparam Law the channel's law: the `OneOf` of a model set's laws and the constant polynomial
template <Scalar T, class Law>
struct SteeringInForce {
  Law law = SteeringPolynomial<T>{};
  FlightVariable<T> argument = &FlightVariables<T>::time_since_event;
  T start_angle{};     ///< rad: c0 of a polynomial, c1 of a piecewise-linear law
  T start_argument{};  ///< y1 of a piecewise-linear law, the event's time since of a reorientation
  T slope{};           ///< (c2 - c1) / (y2 - y1) of a piecewise-linear law, +-rate of a reorientation
  /// A feedback law's nominal argument, F_a, desired argument and Fdot_a (null: no rate term).
  std::array<FlightVariable<T>, 4> feedback{};
  bool zero = true;  ///< a polynomial that is 0 throughout (an unused channel)

  /// \brief The channel's angle (rad) given the variables known before the attitude.
  T angle(const FlightVariables<T>& known) const {
    if (zero) return T(0);
    const T y = known.*argument;
    if (const auto* p = model_if<SteeringPolynomial<T>>(law)) return p->angle(start_angle, y);
    if (const auto* table = model_if<SteeringTable<T>>(law)) return table->table(y);
    if (const auto* f = model_if<SteeringFeedback<T>>(law)) {
      return f->angle(known.*feedback[0], known.*feedback[1], known.*feedback[2],
                      feedback[3] ? known.*feedback[3] : T(0));
    }
    const T swept = start_angle + slope * (y - start_argument);
    if (const auto* turn = model_if<SteeringAtRate<T>>(law)) return arrived(y) ? turn->target : swept;
    return swept;
  }

  /// \brief True when a reorientation at a rate has reached its target at `y`, the time since
  /// the event.
  bool arrived(const T& y) const {
    using std::abs;
    const auto* turn = model_if<SteeringAtRate<T>>(law);
    return turn && !(abs(turn->target - start_angle) > turn->rate * (y - start_argument));
  }

  /// \brief The angle without a feedback law's feedback terms: its nominal profile c1, within
  /// its limits; any other law's angle.
  T nominal_angle(const FlightVariables<T>& known) const {
    if (const auto* f = model_if<SteeringFeedback<T>>(law)) {
      return std::clamp(f->nominal(known.*feedback[0]), f->min_angle, f->max_angle);
    }
    return angle(known);
  }
};

}  // namespace post
