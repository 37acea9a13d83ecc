#pragma once
/// \file
/// \brief A variable-step, variable-order Adams predictor-corrector (orders 1 to 12) in the
/// modified-divided-difference form of Shampine and Gordon.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/integrate/error_norm.hpp"
#include "post/integrate/session.hpp"
#include "post/integrate/step_control.hpp"

namespace post {

/// \brief The Adams-Bashforth-Moulton method of L. F. Shampine and M. K. Gordon, Computer
/// Solution of Ordinary Differential Equations: the Initial Value Problem (Freeman, 1975),
/// chapters 5-7 (their subroutines STEP and INTRP), the formulation of Krogh's variable-order
/// methods that POST's predictor-corrector follows:
/// - a PECE step: the order-k Adams-Bashforth predictor, an evaluation, the order-k+1
///   Adams-Moulton corrector (local extrapolation) and an evaluation;
/// - modified divided differences phi_i, so a change of step needs no restart or smoothing: the
///   integration coefficients g_i are recomputed from the past step sizes psi_i;
/// - the local errors the step would have at orders k-2, k-1, k and (after it) k+1 are estimated
///   as if the step had been constant, and the order is lowered when the lower orders' errors are
///   no larger (the differences no longer decrease: the higher order would be less stable) and
///   raised when the higher one's is smaller;
/// - a start at order 1 with a small step, the order raised and the step doubled every step until
///   an estimate says otherwise (the starting phase);
/// - a failed step is retried at half the step, at order 1 after three failures;
/// - the step is doubled only when the error would stay within the tolerance, kept when it is
///   within it, and otherwise reduced by the asymptotic factor (within [1/2, 0.9]);
/// - dense output from the differences (INTRP) anywhere in the last step.
/// Errors are scaled root-mean-square norms as in `error_norm` (Shampine and Gordon use the
/// unscaled Euclidean sum), and the step ends exactly at the requested time. Two evaluations per
/// step. The time, the steps and the integration coefficients are in the scalar type the session
/// begins with (double, long double, ...); the error estimates are doubles.
class AdamsPredictorCorrector {
 public:
  static constexpr int max_order = 12;

  /// \brief What the dense output needs: the differences after the last step, the step sizes and order.
  /// Indices are 1-based as in Shampine and Gordon.
  template <class Time, class State>
  struct History {
    std::array<State, 15> phi{};
    std::array<Time, 14> psi{};
    int kold = 0;
  };

  explicit AdamsPredictorCorrector(StepControl control = {}) : control_(control.validate()) {}

  /// \brief The workspace of Shampine and Gordon's STEP (1-based arrays as theirs).
  template <class Time, class State>
  struct Work {
    History<Time, State> history;
    std::array<Time, 14> alpha{}, beta{}, sig{}, g{}, v{}, w{};
    State x{}, yp{}, p{};  // the state, its derivative, the prediction
    Time t{}, h{}, hold{};
    int k = 1, ns = 0;
    bool start = true, phase1 = true;
    std::optional<State> start_derivative;  // for a restart: dx/dt on the far side of a change
  };

  /// \brief A step as an observer sees it: its ends and the state anywhere inside it.
  template <class Time, class State>
  class Step {
   public:
    Time t0;
    Time t1;
    const State& x1;

    /// \brief The state at `t` in [t0, t1]: the order-k interpolating polynomial of the
    /// differences (Shampine and Gordon's INTRP).
    State at(const Time& t) const { return owner_.interpolate(t, t1, x1, work_); }

   private:
    friend class AdamsPredictorCorrector;
    template <class Work>
    Step(const Time& start, const Time& end, const State& x, const AdamsPredictorCorrector& owner, const Work& work)
        : t0(start), t1(end), x1(x), owner_(owner), work_(work.history) {}
    const AdamsPredictorCorrector& owner_;
    const History<Time, State>& work_;
  };

  /// \brief Where an integration is: Shampine and Gordon's workspace (the current point `t`, `x`,
  /// the differences and step history), the start of the last step and the current piece.
  template <class Time, class State, class Key = bool>
  struct Session : Work<Time, State> {
    Time t_previous{};
    Key piece{};
  };

  /// \brief A session at (t0, x0) heading for t1, which bounds the first step; `piece` names the
  /// smooth pieces of the right-hand side, as for `AdaptiveRungeKutta::begin`.
  template <class Rhs, class State, class Time, class Piece = NoPieces>
  auto begin(const Rhs&, const Time& t0, const State& x0, const Time& t1, const Piece& piece = {}) const {
    Session<Time, State, std::decay_t<decltype(piece(t0, x0))>> s;
    s.t = s.t_previous = t0;
    s.x = x0;
    s.h = t1 - t0;
    s.piece = piece(t0, x0);
    return s;
  }

  /// \brief Advances `s` by one step toward `t_limit`, never past it; returns true when it landed
  /// on it. Where the step ends in another piece, the change is located on the interpolating
  /// polynomial and the step is retaken to end just before it; when the retaken step lands there,
  /// the method restarts at order 1 with the derivative of the new piece (a multistep method
  /// cannot difference across a kink), and when its error test shortens it, the next step heads
  /// for the change again. Either way one step is taken, so `last_step` covers all of it.
  template <class Rhs, class Time, class State, class Key, class Piece = NoPieces>
  bool advance(const Rhs& f, Session<Time, State, Key>& s, const Time& t_limit, const Piece& piece = {}) {
    using std::abs;
    const Time remaining = t_limit - s.t;
    if (abs(remaining) <= Time(4.0 * kRound<Time>) * abs(s.t)) {
      // Too close to the end for a step: extrapolate (Shampine and Gordon's DE does the same).
      s.t_previous = s.t;
      s.x = s.x + f(s.t, s.x) * remaining;
      ++stats_.evaluations;
      s.t = t_limit;
      s.start = true;
      return true;
    }
    if (abs(s.h) > abs(remaining)) s.h = remaining;
    s.h = copy_sign(std::min(Time(abs(s.h)), Time(control_.max_step)), remaining);
    const Session<Time, State, Key> before = s;
    bool landed = step_toward(f, s, t_limit);
    if constexpr (!std::same_as<Piece, NoPieces>) {
      if (!(piece(s.t, s.x) == s.piece)) {
        const Step<Time, State> view = last_step(f, s);
        const auto [inside, outside] = change_of_piece(view, piece, s.piece);
        const State across = view.at(outside);
        if (inside != before.t) {
          s = before;
          s.h = inside - s.t;
          landed = false;  // the change lies before t_limit
          if (!step_toward(f, s, inside)) return false;
        }
        s.start = true;
        s.start_derivative = f(outside, across);
        ++stats_.evaluations;
        s.piece = piece(outside, across);
      }
    }
    return landed;
  }

  /// \brief The last step of `s`, with its dense output; valid until `s` advances.
  template <class Rhs, class Time, class State, class Key>
  Step<Time, State> last_step(const Rhs&, const Session<Time, State, Key>& s) const {
    return Step<Time, State>(s.t_previous, s.t, s.x, *this, s);
  }

  /// \brief x(t1) from x(t0) = x0, calling `observe(step)` after each step.
  template <class Rhs, class State, class Time, class Observer>
  State integrate(const Rhs& f, const Time& t0, const State& x0, const Time& t1, Observer&& observe) {
    return integrate(f, t0, x0, t1, observe, NoPieces{});
  }

  /// \brief The same, restarting where the right-hand side changes piece (`advance`).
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
  /// \brief The order of the last step.
  int order() const { return last_order_; }

 private:
  /// The unit roundoff of the time's type (of double for a type without `numeric_limits`).
  template <class Time>
  static constexpr double kRound = std::numeric_limits<Time>::is_specialized
                                       ? static_cast<double>(std::numeric_limits<Time>::epsilon())
                                       : std::numeric_limits<double>::epsilon();

  /// `|x|` with the sign of `y`.
  template <class Time>
  static Time copy_sign(const Time& x, const Time& y) {
    using std::abs;
    if constexpr (std::is_floating_point_v<Time>) {
      return std::copysign(x, y);
    } else {
      return y < Time(0) ? Time(-abs(x)) : Time(abs(x));
    }
  }

  /// One step of `s` from its current point, which ends on `t_end` when it comes within rounding
  /// of it; returns whether it did.
  template <class Rhs, class Time, class State, class Key>
  bool step_toward(const Rhs& f, Session<Time, State, Key>& s, const Time& t_end) {
    using std::abs;
    s.t_previous = s.t;
    step(f, s);
    if (!(abs(t_end - s.t) <= Time(4.0 * kRound<Time>) * abs(t_end))) return false;
    s.t = t_end;
    return true;
  }
  // Shampine and Gordon's gstr(i) = |gamma*_i|, the error constants of the corrector, and 2^i.
  static constexpr std::array<double, 14> kErrorConstant{0.0,    0.5,     0.0833,  0.0417,  0.0264,  0.0188,  0.0143,
                                                         0.0114, 0.00936, 0.00789, 0.00679, 0.00592, 0.00524, 0.00468};

  /// The scaled RMS norm of `v` with weights from `y`.
  template <class State>
  double norm(const State& v, const State& y) const {
    return error_norm(v, y, y, control_.absolute_tolerance, control_.relative_tolerance);
  }

  /// One successful step of Shampine and Gordon's STEP (blocks 0-4), in the scaled norm where
  /// the tolerance is 1.
  template <class Rhs, class Time, class State>
  void step(const Rhs& f, Work<Time, State>& w) {
    using std::abs;
    auto& phi = w.history.phi;
    auto& psi = w.history.psi;
    auto& alpha = w.alpha;
    auto& beta = w.beta;
    auto& sig = w.sig;
    auto& g = w.g;
    auto& v = w.v;
    auto& wv = w.w;
    auto& k = w.k;
    auto& kold = w.history.kold;
    const double eps = 1.0, p5eps = 0.5;
    const double round = 2.0 * kRound<Time> * norm(w.x, w.x);
    if (p5eps < round) {
      fail(
          "asks for more accuracy than its scalar type gives (double precision for a double) (raise the tolerances to "
          "at least " +
              std::to_string(2.0 * round) + " times)",
          w.t);
    }
    if (w.start) {
      // Block 0: the first derivative, the first step from it, order 1.
      if (w.start_derivative) {
        w.yp = *w.start_derivative;
        w.start_derivative.reset();
      } else {
        w.yp = f(w.t, w.x);
        ++stats_.evaluations;
      }
      phi[1] = w.yp;
      phi[2] = w.yp * 0.0;
      const double size = norm(w.yp, w.x);
      Time absh = abs(w.h);
      if (eps < to_double(Time(Time(16.0 * size) * w.h * w.h))) absh = Time(0.25 * std::sqrt(eps / size));
      w.h = copy_sign(std::max(absh, Time(Time(4.0 * kRound<Time>) * abs(w.t))), w.h);
      w.hold = Time(0);
      k = 1;
      kold = 0;
      w.start = false;
      w.phase1 = true;
      g[1] = Time(1);
      g[2] = Time(0.5);
      sig[1] = Time(1);
    }
    int failures = 0;
    while (true) {
      // Block 1: the coefficients; those that depend only on unchanged steps are kept.
      const int kp1 = k + 1, kp2 = k + 2, km1 = k - 1, km2 = k - 2;
      if (w.h != w.hold) w.ns = 0;
      if (w.ns <= kold) ++w.ns;
      const int ns = w.ns, nsp1 = ns + 1;
      if (k >= ns) {
        beta[ns] = Time(1);
        alpha[ns] = Time(1) / Time(ns);
        Time temp1 = w.h * Time(ns);
        sig[nsp1] = Time(1);
        for (int i = nsp1; i <= k; ++i) {
          const Time temp2 = psi[i - 1];
          psi[i - 1] = temp1;
          beta[i] = beta[i - 1] * psi[i - 1] / temp2;
          temp1 = temp2 + w.h;
          alpha[i] = w.h / temp1;
          sig[i + 1] = Time(i) * alpha[i] * sig[i];
        }
        psi[k] = temp1;
        if (ns <= 1) {
          for (int iq = 1; iq <= k; ++iq) {
            v[iq] = Time(1) / Time(iq * (iq + 1));
            wv[iq] = v[iq];
          }
        } else {
          if (k > kold) {
            v[k] = Time(1) / Time(k * kp1);
            for (int j = 1; j <= ns - 2; ++j) {
              const int i = k - j;
              v[i] = v[i] - alpha[j + 1] * v[i + 1];
            }
          }
          for (int iq = 1; iq <= kp1 - ns; ++iq) {
            v[iq] = v[iq] - alpha[ns] * v[iq + 1];
            wv[iq] = v[iq];
          }
          g[nsp1] = wv[1];
        }
        for (int i = ns + 2; i <= kp1; ++i) {
          for (int iq = 1; iq <= kp2 - i; ++iq)
            wv[iq] = wv[iq] - alpha[i - 1] * wv[iq + 1];
          g[i] = wv[1];
        }
      }
      // Block 2: predict, evaluate, and estimate the errors at orders k, k-1 and k-2.
      for (int i = nsp1; i <= k; ++i)
        phi[i] = phi[i] * beta[i];
      phi[kp2] = phi[kp1];
      phi[kp1] = phi[kp1] * 0.0;
      State sum = phi[1] * 0.0;
      for (int j = 1; j <= k; ++j) {
        const int i = kp1 - j;
        sum = sum + phi[i] * g[i];
        phi[i] = phi[i] + phi[i + 1];
      }
      w.p = w.x + sum * w.h;
      const Time xold = w.t;
      w.t = w.t + w.h;
      const Time absh = abs(w.h);
      const double absh_value = to_double(absh);
      w.yp = f(w.t, w.p);
      ++stats_.evaluations;
      const State change = w.yp - phi[1];
      double erkm2 = 0.0, erkm1 = 0.0;
      if (km2 > 0) {
        erkm2 = absh_value * to_double(sig[km1]) * kErrorConstant[km2] * norm(State(phi[km1] + change), w.x);
      }
      if (km2 >= 0) erkm1 = absh_value * to_double(sig[k]) * kErrorConstant[km1] * norm(State(phi[k] + change), w.x);
      const double change_norm = absh_value * norm(change, w.x);
      const double err = change_norm * to_double(Time(g[k] - g[kp1]));
      double erk = change_norm * to_double(sig[kp1]) * kErrorConstant[k];
      int knew = k;
      if (km2 > 0 && std::max(erkm1, erkm2) <= erk) knew = km1;
      if (km2 == 0 && erkm1 <= 0.5 * erk) knew = km1;
      if (!(err <= eps)) {
        // Block 3: a failed step. Restore x, phi and psi; halve the step (at order 1 from the
        // third failure on, then by the optimal factor).
        if (!std::isfinite(err)) fail("met a non-finite error estimate", xold);
        ++stats_.rejected;
        w.phase1 = false;
        w.t = xold;
        for (int i = 1; i <= k; ++i)
          phi[i] = (phi[i] - phi[i + 1]) * Time(Time(1) / beta[i]);
        for (int i = 2; i <= k; ++i)
          psi[i - 1] = psi[i] - w.h;
        ++failures;
        double factor = 0.5;
        if (failures > 3 && p5eps < 0.25 * erk) factor = std::sqrt(p5eps / erk);
        if (failures >= 3) knew = 1;
        w.h = w.h * Time(factor);
        k = knew;
        if (abs(w.h) < Time(4.0 * kRound<Time>) * abs(w.t))
          fail("needed a step too small for the time to advance", w.t);
        continue;
      }
      // Block 4: a successful step. Correct, evaluate, update the differences, and choose the
      // order and step of the next one.
      ++stats_.accepted;
      kold = k;
      w.hold = w.h;
      w.x = w.p + change * Time(w.h * g[kp1]);
      w.yp = f(w.t, w.x);
      ++stats_.evaluations;
      phi[kp1] = w.yp - phi[1];
      phi[kp2] = phi[kp1] - phi[kp2];
      for (int i = 1; i <= k; ++i)
        phi[i] = phi[i] + phi[kp1];
      double erkp1 = 0.0;
      if (knew == km1 || k == max_order) w.phase1 = false;
      bool raise = w.phase1, lower = false;
      if (!w.phase1 && knew == km1) {
        lower = true;
      } else if (!w.phase1 && kp1 <= ns) {
        erkp1 = absh_value * kErrorConstant[kp1] * norm(phi[kp2], w.x);
        if (k == 1) {
          raise = erkp1 < 0.5 * erk;
        } else if (erkm1 <= std::min(erk, erkp1)) {
          lower = true;
        } else {
          raise = erkp1 < erk && k != max_order;
        }
      }
      if (raise) {
        k = kp1;
        erk = erkp1;
      } else if (lower) {
        k = km1;
        erk = erkm1;
      }
      Time hnew = w.h + w.h;
      if (!w.phase1 && p5eps < erk * std::pow(2.0, k + 1)) {
        hnew = w.h;
        if (p5eps < erk) {
          const double r = std::pow(p5eps / erk, 1.0 / (k + 1));
          hnew = copy_sign(
              std::max(Time(absh * Time(std::max(0.5, std::min(0.9, r)))), Time(Time(4.0 * kRound<Time>) * abs(w.t))),
              w.h);
        }
      }
      w.h = hnew;
      last_order_ = kold;
      return;
    }
  }

  /// Shampine and Gordon's INTRP: the state at `t` from the differences after the step that
  /// ended at (`x`, `y`).
  template <class Time, class State>
  State interpolate(const Time& t, const Time& x, const State& y, const History<Time, State>& history) const {
    const auto& phi = history.phi;
    const auto& psi = history.psi;
    const Time hi = t - x;
    const int ki = history.kold + 1;
    std::array<Time, 14> wv{}, g{};
    for (int i = 1; i <= ki; ++i)
      wv[i] = Time(1) / Time(i);
    g[1] = Time(1);
    Time term{};
    for (int j = 2; j <= ki; ++j) {
      const Time gamma = (hi + term) / psi[j - 1];
      const Time eta = hi / psi[j - 1];
      for (int i = 1; i <= ki + 1 - j; ++i)
        wv[i] = gamma * wv[i] - eta * wv[i + 1];
      g[j] = wv[1];
      term = psi[j - 1];
    }
    State sum = phi[1] * 0.0;
    for (int j = 1; j <= ki; ++j) {
      const int i = ki + 1 - j;
      sum = sum + phi[i] * g[i];
    }
    return y + sum * hi;
  }

  template <class Time>
  [[noreturn]] static void fail(const std::string& problem, const Time& t) {
    throw_integration_failure("the Adams integration", problem, to_double(t));
  }

  StepControl control_;
  IntegrationStats stats_;
  int last_order_ = 0;
};

}  // namespace post
