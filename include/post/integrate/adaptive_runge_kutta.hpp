#pragma once
/// \file
/// \brief Embedded Runge-Kutta pairs with automatic step-size control and dense output.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/integrate/error_norm.hpp"
#include "post/integrate/explicit_runge_kutta.hpp"
#include "post/integrate/session.hpp"
#include "post/integrate/step_control.hpp"

namespace post {

/// \brief A method with a continuous extension: `M::interpolate(theta, h, x0, x1, k, f1, extra)`
/// with `M::dense_stages` extra stages from `M::dense_extra_stages` when there are any.
template <class M>
concept DenseOutputMethod = RungeKuttaMethod<M> && requires {
  M::dense_stages;
};

/// \brief An accepted step as an observer sees it: its ends, the stages, the derivative `f1` at
/// the end and, for methods with a continuous extension, the state anywhere inside it (the extra
/// stages some need are evaluated on the first call, and counted).
template <RungeKuttaMethod M, class Time, class State, class Rhs>
class AcceptedStep {
 public:
  AcceptedStep(const Time& start, const Time& end, const State& x_start, const State& x_end,
               const std::array<State, M::tableau.stages>& stages, const State& f_end, const Rhs& f,
               IntegrationStats& stats)
      : t0(start), t1(end), x0(x_start), x1(x_end), k(stages), f1(f_end), f_(f), stats_(stats) {
    extra_.fill(x_start);  // placeholders until the extra stages are evaluated
  }

  Time t0;
  Time t1;
  const State& x0;
  const State& x1;
  const std::array<State, M::tableau.stages>& k;
  const State& f1;

  /// \brief The state at `t` in [t0, t1] from the method's dense output.
  State at(const Time& t) const requires DenseOutputMethod<M> {
    const Time h = t1 - t0;
    if constexpr (M::dense_stages > 0) {
      if (!have_extra_) {
        extra_ = M::dense_extra_stages(f_, t0, h, x0, k, f1);
        have_extra_ = true;
        stats_.evaluations += M::dense_stages;
      }
      return M::interpolate(Time((t - t0) / h), h, x0, x1, k, f1, extra_);
    } else {
      return M::interpolate(Time((t - t0) / h), h, x0, x1, k, f1, std::array<State, 0>{});
    }
  }

 private:
  static constexpr std::size_t extra_stages() {
    if constexpr (DenseOutputMethod<M>) {
      return M::dense_stages;
    } else {
      return 0;
    }
  }

  const Rhs& f_;
  IntegrationStats& stats_;
  mutable bool have_extra_ = false;
  mutable std::array<State, extra_stages()> extra_;
};

/// \brief Integrates with the embedded pair `M` (Hairer, Norsett and Wanner, Solving ODEs I,
/// section II.4): the error estimate of each step, measured by `error_norm`, is kept at or under
/// 1 by the step-size controller `h_new = h fac` with `fac = safety err^(-1/q + 0.75 beta)
/// err_previous^beta` within [min_factor, max_factor] (q the lower order plus one); a rejected
/// step is retried shorter and the step after a rejection does not grow. Either direction of
/// time works. The time is the scalar type the session begins with (double, long double, ...);
/// the error estimates and the controller's factors are doubles.
template <RungeKuttaMethod M>
requires(M::tableau.embedded_order > 0) class AdaptiveRungeKutta {
 public:
  using method = M;
  static constexpr std::size_t stages = M::tableau.stages;

  explicit AdaptiveRungeKutta(StepControl control = {}) : control_(control.validate()) {}

  /// \brief Where an integration is: the current point and its derivative, the last accepted
  /// step (for its dense output) and what the controller carries to the next step. `Key` is the
  /// type of the piece function's value.
  template <class Time, class State, class Key>
  struct Session {
    Time t{};  ///< the current time, the end of the last step
    State x;   ///< the state there
    State f;   ///< dx/dt there: the first stage of the next step
    Time t_previous{};
    State x_previous;
    State f_end;                  ///< dx/dt at the end of the last step, in its piece (for the dense output)
    std::array<State, stages> k;  ///< the stages of the last step
    Time h{};                     ///< the next step to try, signed
    double previous_error = 1e-4;
    bool after_rejection = false;
    Key piece{};
    bool cutting = false;  ///< the attempt in hand ends just before a change of piece,
    Time beyond{};         ///< and this is the first time found in the next piece,
    State across;          ///< with the dense output's state there;
    Time resume{};         ///< the step that found the change, to go on with after it
  };

  /// \brief A session at (t0, x0) heading for t1 (which sets the direction and bounds the first
  /// step), with the piece function `piece` when the right-hand side is piecewise smooth.
  template <class Rhs, class State, class Time, class Piece = NoPieces>
  auto begin(const Rhs& f, const Time& t0, const State& x0, const Time& t1, const Piece& piece = {}) {
    Session<Time, State, std::decay_t<decltype(piece(t0, x0))>> s;
    s.t = s.t_previous = t0;
    s.x = s.x_previous = s.across = x0;
    s.f = s.f_end = f(t0, x0);
    ++stats_.evaluations;
    const double direction = t1 >= t0 ? 1.0 : -1.0;
    s.h = Time(direction * (control_.initial_step > 0.0 ? control_.initial_step : initial_step(f, t0, x0, s.f, t1)));
    s.piece = piece(t0, x0);
    return s;
  }

  /// \brief Advances `s` by one accepted step toward `t_limit`, never past it: a step that would
  /// reach it (or come within 1 % of it) lands on it exactly. Returns true when it did.
  template <class Rhs, class Time, class State, class Key, class Piece = NoPieces>
  bool advance(const Rhs& f, Session<Time, State, Key>& s, const Time& t_limit, const Piece& piece = {}) {
    using std::abs;
    constexpr bool tracks_pieces = !std::same_as<Piece, NoPieces>;
    static_assert(!tracks_pieces || DenseOutputMethod<M>, "locating pieces needs the method's dense output");
    const double direction = t_limit >= s.t ? 1.0 : -1.0;
    const double atol = control_.absolute_tolerance, rtol = control_.relative_tolerance;
    const double beta = control_.beta.value_or(default_beta());
    const double min_factor = control_.min_factor.value_or(default_min_factor());
    const double max_factor = control_.max_factor.value_or(default_max_factor());
    const double exponent = 1.0 / error_order() - 0.75 * beta;
    for (std::size_t attempts = 0;; ++attempts) {
      if (attempts >= control_.max_steps) {
        fail("made " + std::to_string(control_.max_steps) + " attempts at one step", s.t);
      }
      Time h = Time(direction) * std::min(Time(abs(s.h)), Time(control_.max_step));
      bool last = false;
      if (!s.cutting && Time(direction) * (s.t + Time(1.01) * h - t_limit) >= Time(0)) {
        h = t_limit - s.t;
        last = true;
      }
      if (!(s.t + h != s.t)) fail("the step became too small for the time to advance", s.t);
      std::array<State, stages>& k = s.k;
      k[0] = s.f;
      runge_kutta_stages<M>(f, s.t, s.x, h, k);
      stats_.evaluations += stages - 1;
      const State x1 = runge_kutta_solution<M>(s.x, h, k);
      const Time t_next = last ? t_limit : Time(s.t + h);
      if constexpr (tracks_pieces) {
        // A step that leaves the piece is cut where its dense output leaves it, and tried again.
        if (!(piece(t_next, x1) == s.piece)) {
          const State f_end = end_derivative(f, t_next, x1, k);
          const AcceptedStep<M, Time, State, Rhs> attempt(s.t, t_next, s.x, x1, k, f_end, f, stats_);
          const auto [inside, outside] = change_of_piece(attempt, piece, s.piece);
          if (inside != s.t) {
            if (!s.cutting) s.resume = h;
            s.cutting = true;
            s.beyond = outside;
            s.across = attempt.at(outside);
            s.h = inside - s.t;
            continue;
          }
        }
      }
      const double error = error_of(h, k, s.x, x1, atol, rtol);
      if (!std::isfinite(error)) fail("the error estimate is not finite", s.t);
      const double grow = std::pow(error, exponent);
      if (!(error <= 1.0)) {
        ++stats_.rejected;
        s.h = h / Time(std::min(1.0 / min_factor, grow / control_.safety));
        s.after_rejection = true;
        s.cutting = false;
        continue;
      }
      ++stats_.accepted;
      const double factor =
          std::clamp(grow / std::pow(s.previous_error, beta) / control_.safety, 1.0 / max_factor, 1.0 / min_factor);
      s.previous_error = std::max(error, 1e-4);
      Time h_next = h / Time(factor);
      if (s.after_rejection) h_next = Time(direction) * std::min(Time(abs(h_next)), Time(abs(h)));
      s.after_rejection = false;
      s.f_end = end_derivative(f, t_next, x1, k);
      State f_next = s.f_end;
      if constexpr (tracks_pieces) {
        s.piece = piece(t_next, x1);
        if (s.cutting) {
          // The next step starts at the change, with the derivative of the piece after it (at
          // the first point of that piece the bisection found).
          f_next = f(s.beyond, s.across);
          ++stats_.evaluations;
          s.piece = piece(s.beyond, s.across);
          h_next = s.resume;
          s.cutting = false;
        }
      }
      s.t_previous = s.t;
      s.x_previous = s.x;
      s.t = t_next;
      s.x = x1;
      s.f = f_next;
      s.h = h_next;
      return last;
    }
  }

  /// \brief The last accepted step of `s`, with its dense output; valid until `s` advances.
  template <class Rhs, class Time, class State, class Key>
  AcceptedStep<M, Time, State, Rhs> last_step(const Rhs& f, const Session<Time, State, Key>& s) {
    return AcceptedStep<M, Time, State, Rhs>(s.t_previous, s.t, s.x_previous, s.x, s.k, s.f_end, f, stats_);
  }

  /// \brief x(t1) from x(t0) = x0, calling `observe(step)` with each `AcceptedStep`.
  template <class Rhs, class State, class Time, class Observer>
  State integrate(const Rhs& f, const Time& t0, const State& x0, const Time& t1, Observer&& observe) {
    return integrate(f, t0, x0, t1, observe, NoPieces{});
  }

  /// \brief The same, with `piece(t, x)` naming the smooth piece of the right-hand side (an
  /// equality-comparable value, e.g. the intervals of its tables): where a step ends in another
  /// piece, the change is located on the dense output by bisection and the step is cut to end
  /// there, so no step straddles a kink or jump and the method keeps its order.
  template <class Rhs, class State, class Time, class Observer, class Piece>
  State integrate(const Rhs& f, const Time& t0, const State& x0, const Time& t1, Observer&& observe,
                  const Piece& piece) {
    stats_ = {};
    return integrate_by_session(*this, control_, f, t0, x0, t1, observe, piece);
  }

  /// \brief x(t1) from x(t0) = x0.
  template <class Rhs, class State, class Time>
  State integrate(const Rhs& f, const Time& t0, const State& x0, const Time& t1) {
    return integrate(f, t0, x0, t1, [](const auto&) {});
  }

  const IntegrationStats& stats() const { return stats_; }
  const StepControl& control() const { return control_; }

 private:
  /// The derivative at the end (t1, x1) of a step: its last stage for a first-same-as-last method,
  /// else an evaluation (counted).
  template <class Rhs, class State, class Time>
  State end_derivative(const Rhs& f, const Time& t1, const State& x1, const std::array<State, stages>& k) {
    if constexpr (M::tableau.first_same_as_last) {
      return k[stages - 1];
    } else {
      ++stats_.evaluations;
      return f(t1, x1);
    }
  }

  // The method's recommended controller settings, where it gives them.
  static constexpr double default_beta() {
    if constexpr (requires { M::pi_beta; }) return M::pi_beta;
    return 0.0;
  }
  static constexpr double default_min_factor() {
    if constexpr (requires { M::min_factor; }) return M::min_factor;
    return 0.2;
  }
  static constexpr double default_max_factor() {
    if constexpr (requires { M::max_factor; }) return M::max_factor;
    return 10.0;
  }

  /// The power of h the error estimate behaves as: the method's, or the lower order plus one.
  static constexpr double error_order() {
    if constexpr (requires { M::error_order; }) {
      return M::error_order;
    } else {
      return std::min(M::tableau.order, M::tableau.embedded_order) + 1;
    }
  }

  template <class State, class Time>
  static double error_of(const Time& h, const std::array<State, stages>& k, const State& x0, const State& x1,
                         double atol, double rtol) {
    if constexpr (requires { M::error_estimate(h, k, x0, x1, atol, rtol); }) {
      return M::error_estimate(h, k, x0, x1, atol, rtol);
    } else {
      return error_norm(runge_kutta_error<M>(h, k), x0, x1, atol, rtol);
    }
  }

  /// Hairer's HINIT: a first step from the sizes of x0, f0 and an estimate of the second
  /// derivative, so that the first error is about the tolerance.
  template <class Rhs, class State, class Time>
  double initial_step(const Rhs& f, const Time& t0, const State& x0, const State& f0, const Time& t1) {
    const double atol = control_.absolute_tolerance, rtol = control_.relative_tolerance;
    const double size_f = error_norm(f0, x0, x0, atol, rtol);
    const double size_x = error_norm(x0, x0, x0, atol, rtol);
    double h = (size_f <= 1e-10 || size_x <= 1e-10) ? 1e-6 : 0.01 * size_x / size_f;
    h = std::min({h, control_.max_step, std::abs(to_double(Time(t1 - t0)))});
    const double direction = t1 > t0 ? 1.0 : -1.0;
    const State x1 = x0 + f0 * Time(direction * h);
    const State f1 = f(Time(t0 + Time(direction * h)), x1);
    ++stats_.evaluations;
    const double second = error_norm(State(f1 - f0), x0, x0, atol, rtol) / h;
    const double size = std::max(second, size_f);
    const double order = M::tableau.order;
    const double h1 = size <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / size, 1.0 / order);
    return std::min({100.0 * h, h1, control_.max_step});
  }

  template <class Time>
  [[noreturn]] static void fail(const std::string& problem, const Time& t) {
    throw_integration_failure("the adaptive integration", problem, to_double(t));
  }

  StepControl control_;
  IntegrationStats stats_;
};

}  // namespace post
