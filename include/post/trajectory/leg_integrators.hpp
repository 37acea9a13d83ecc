#pragma once
/// \file
/// \brief The integrators' loops over a leg (leg.hpp), one per choice of integrate/
/// integrator_choice.hpp: RK4 with the phase's step, Encke's and Laplace's methods in time or
/// true anomaly (with their steps retaken to an event), and the adaptive pairs and Adams (their
/// steps end at the model's pieces, events are found on the dense output).

#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude.hpp"
#include "post/integrate/adams.hpp"
#include "post/integrate/adaptive_runge_kutta.hpp"
#include "post/integrate/encke.hpp"
#include "post/integrate/integrator_choice.hpp"
#include "post/integrate/kepler.hpp"
#include "post/integrate/rk4.hpp"
#include "post/trajectory/leg.hpp"

namespace post {

namespace detail {

/// Fixed (non-adaptive) steps to the next event: `nominal()` gives each step, shortened to land
/// on criteria in time and on the time limit, and `advance(t, x, h)` takes it; a step that
/// brackets another criterion is retaken to the event time the secant iteration finds.
template <class Leg, class Nominal, class Advance>
LegEnd fly_steps(Leg& leg, const Nominal& nominal, const Advance& advance) {
  using T = typename Leg::T;
  using State = typename Leg::State;
  while (true) {
    count_step(leg);
    // The last step before the time limit ends on it.
    using std::min;
    const auto [h, landing] = landing_step(leg, min(T(nominal()), T(T(leg.options.max_time) - leg.t)));
    if (!(leg.t + h > leg.t)) {
      std::ostringstream problem;
      problem << "the step of " << h << " s no longer advances the time";
      throw DomainError(problem.str(), "give the phase a longer step");
    }
    const T t = leg.t;
    const State x = leg.x;
    const auto retaken = [&](const T& c) { return advance(t, x, c); };
    if (const auto stop = finish_step(leg, h, landing, advance(t, x, h), retaken)) return *stop;
  }
}

/// The step of a conic integrator: `step` seconds, or the time to the next `true_anomaly_step`.
template <Scalar T, class State>
T conic_step(const State& x, const T& mu, double step, double true_anomaly_step) {
  if (!(true_anomaly_step > 0.0)) return T(step);
  return time_of_true_anomaly_change(ConicState<Eci, T>{x.position, x.velocity}, mu, T(true_anomaly_step));
}

/// Throws `InputError` when the conic integrator `method` is asked to fly a heating phase: it
/// integrates only the motion.
template <class Data>
void require_no_heating(const Data& active, const char* method) {
  if (active.heats) {
    throw InputError(std::string(method) + " integrates only the motion, and the phase computes a heat load",
                     "give the phase NoHeating, or a Runge-Kutta or Adams integrator");
  }
}

/// Throws `InputError` when the phase steers by body rates: `method` moves only the position and
/// velocity, not the attitude the state integrates.
template <class Data>
void require_no_body_rates(const Data& active, const char* method) {
  if (active.attitude == AttitudeAngles::body_rates) {
    throw InputError(std::string(method) +
                         " moves only the position and velocity, and the phase steers by body "
                         "rates, whose attitude the state integrates",
                     "give the phase a Runge-Kutta or Adams integrator");
  }
}

/// Throws `DomainError` unless the motion at (t, x) under the right-hand side `rhs` is two-body:
/// no mass flow, and an acceleration within 1e-9 of the planet's point-mass field.
template <Scalar T, class Rhs, class State>
void require_two_body(const Rhs& rhs, const T& mu, const T& t, const State& x) {
  const State d = rhs(t, x);
  const T r = x.position.norm();
  const Vector3<Eci, T> two_body = x.position * (-mu / (r * r * r));
  const T departure = (d.velocity - two_body).norm();
  if (!(d.mass == T(0)) || !(departure <= T(1e-9) * two_body.norm())) {
    std::ostringstream problem;
    problem << "Laplace's method integrates two-body motion, but the acceleration departs from it by " << departure
            << " m/s^2 and the mass flow is " << -d.mass << " kg/s";
    ErrorLocation where;
    where.time = to_double(t);
    throw DomainError(problem.str(), "use Encke's method or another integrator for perturbed or powered flight", where);
  }
}

/// Throws `InputError` when Encke's method would fly a coast with aerodynamics in a simulator
/// that integrates the velocity losses: it could not tell the drag loss from gravity's.
template <class Data, class State>
void require_no_drag_split(const Data& active, const State&) {
  if constexpr (requires(State x) { x.losses.ideal_velocity; }) {
    if (active.stage.aerodynamics) {
      throw InputError(
          "Encke's method does not split a coast's velocity losses between drag and gravity, and the "
          "stage has aerodynamics",
          "give the phase a Runge-Kutta or Adams integrator, or a stage without aerodynamics");
    }
  }
}

/// The velocity losses after a conic coast from `from` to `to` over a planet turning at `rate`:
/// all of the change of speed is gravity's, in each frame (vehicle/velocity_losses.hpp).
template <class State, Scalar T>
void coast_losses(const State& from, State& to, const T& rate) {
  if constexpr (requires { to.losses.ideal_velocity; }) {
    const Vector3<Eci, T> w{T(0), T(0), rate};
    to.losses.gravity_loss += from.velocity.norm() - to.velocity.norm();
    to.losses.relative_gravity_loss +=
        (from.velocity - cross(w, from.position)).norm() - (to.velocity - cross(w, to.position)).norm();
  }
}

template <class Method>
AdaptiveRungeKutta<Method> integrator_for(const AdaptiveIntegration<Method>& choice) {
  return AdaptiveRungeKutta<Method>(choice.control);
}
inline AdamsPredictorCorrector integrator_for(const AdamsIntegration& choice) {
  return AdamsPredictorCorrector(choice.control);
}

}  // namespace detail

/// \brief RK4 with the phase's step `step` (s) to the next event.
template <class Leg, Scalar T>
LegEnd fly_leg(Leg& leg, const FixedStepRk4&, const T& step) {
  using State = typename Leg::State;
  const auto rhs = leg.derivative();
  return detail::fly_steps(
      leg, [&] { return step; }, [&](const T& t, const State& x, const T& h) { return rk4_step(rhs, t, x, h); });
}

/// \brief Encke's method over a coast to the next event (steps in time or in true anomaly), with
/// the phase's total acceleration as the perturbed motion.
template <class Leg, class Method, Scalar T>
LegEnd fly_leg(Leg& leg, const EnckeIntegration<Method>& choice, const T&) {
  using State = typename Leg::State;
  const auto rhs = leg.derivative();
  if (!(rhs(leg.t, leg.x).mass == T(0))) {
    throw InputError("Encke's method integrates coasts, and the phase's engines burn",
                     "give the phase no engines, or another integrator");
  }
  detail::require_no_heating(leg.active, "Encke's method");
  detail::require_no_body_rates(leg.active, "Encke's method");
  detail::require_no_drag_split(leg.active, leg.x);
  if (!(choice.step > 0.0) || !(choice.true_anomaly_step >= 0.0)) {
    throw InputError("Encke's method needs a positive step (s) and a non-negative true-anomaly step (rad)",
                     "give EnckeIntegration a step > 0");
  }
  const T mu = leg.dynamics.planet().gravitational_parameter;
  const State start = leg.x;
  const EnckeStep<Method, T> encke{mu};
  const auto acceleration = [&](const T& time, const Vector3<Eci, T>& r, const Vector3<Eci, T>& v) {
    State y = start;
    y.position = r;
    y.velocity = v;
    return rhs(time, y).velocity;
  };
  const auto advance = [&](const T& t, const State& x, const T& h) {
    const ConicState<Eci, T> end = encke.step(acceleration, t, ConicState<Eci, T>{x.position, x.velocity}, h);
    State y = x;
    y.position = end.position;
    y.velocity = end.velocity;
    detail::coast_losses(x, y, leg.dynamics.planet().rotation_rate);
    return y;
  };
  const auto nominal = [&] { return detail::conic_step(leg.x, mu, choice.step, choice.true_anomaly_step); };
  return detail::fly_steps(leg, nominal, advance);
}

/// \brief Laplace's method over an unperturbed coast to the next event: exact two-body steps in
/// time or in true anomaly. Each step's end is checked to be two-body motion still.
template <class Leg, Scalar T>
LegEnd fly_leg(Leg& leg, const LaplaceIntegration& choice, const T&) {
  using State = typename Leg::State;
  if (!(choice.step > 0.0) || !(choice.true_anomaly_step >= 0.0)) {
    throw InputError("Laplace's method needs a positive step (s) and a non-negative true-anomaly step (rad)",
                     "give LaplaceIntegration a step > 0");
  }
  detail::require_no_heating(leg.active, "Laplace's method");
  detail::require_no_body_rates(leg.active, "Laplace's method");
  const T mu = leg.dynamics.planet().gravitational_parameter;
  const auto rhs = leg.derivative();
  const auto advance = [&](const T& t, const State& x, const T& h) {
    detail::require_two_body(rhs, mu, t, x);
    const ConicState<Eci, T> end = kepler_propagate(ConicState<Eci, T>{x.position, x.velocity}, mu, h);
    State y = x;
    y.position = end.position;
    y.velocity = end.velocity;
    detail::coast_losses(x, y, leg.dynamics.planet().rotation_rate);
    return y;
  };
  const auto nominal = [&] { return detail::conic_step(leg.x, mu, choice.step, choice.true_anomaly_step); };
  return detail::fly_steps(leg, nominal, advance);
}

/// \brief An adaptive integrator (a pair or Adams) to the next event: its steps land on criteria
/// in time and end where the model changes piece, and in a step that brackets another criterion
/// the secant iteration runs on the step's dense output (no step is retaken).
template <class Leg, class Choice, Scalar T>
requires requires(const Choice& choice) {
  detail::integrator_for(choice);
}
LegEnd fly_leg(Leg& leg, const Choice& choice, const T&) {
  using State = typename Leg::State;
  const auto rhs = leg.derivative();
  const auto piece_of = [&](const T& time, const State& state) { return leg.piece(time, state); };
  auto integrator = detail::integrator_for(choice);
  const T max_time = T(leg.options.max_time);
  auto session = integrator.begin(rhs, leg.t, leg.x, max_time, piece_of);
  while (true) {
    detail::count_step(leg);
    const auto [due, landing] = detail::landing_step(leg, T(max_time - leg.t));
    const bool landed = integrator.advance(rhs, session, T(leg.t + due), piece_of);
    const auto step = integrator.last_step(rhs, session);
    const T t0 = leg.t;
    const auto dense = [&](const T& c) { return step.at(T(t0 + c)); };
    if (const auto stop = finish_step(leg, T(session.t - t0), landed ? landing : std::nullopt, session.x, dense)) {
      return *stop;
    }
  }
}

}  // namespace post
