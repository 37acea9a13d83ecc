#pragma once
/// \file
/// \brief Encke's method with the reference conic rectified at every step (seed eq. 32).

#include <array>
#include <cstddef>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/integrate/explicit_runge_kutta.hpp"
#include "post/integrate/kepler.hpp"

namespace post {

/// \brief The deviation (dr, dv) from the reference conic that Encke's method integrates.
template <Frame F, Scalar T = double>
struct ConicDeviation {
  Vector3<F, T> position;
  Vector3<F, T> velocity;

  friend ConicDeviation operator+(const ConicDeviation& a, const ConicDeviation& b) {
    return {a.position + b.position, a.velocity + b.velocity};
  }
  friend ConicDeviation operator*(const ConicDeviation& a, const T& factor) {
    return {a.position * factor, a.velocity * factor};
  }
};

/// \brief One step of Encke's method as 3D POST uses it: the reference conic is the osculating
/// one at the step's start (rectified every step), followed by Laplace's method
/// (`kepler_propagate`), and the deviation from it, zero at the start, is integrated by the
/// fixed-step method `M` from `d(dr)/dt = dv`, `d(dv)/dt = a(t, r2 + dr, v2 + dv) - g2(r2)`, with
/// `a` the total acceleration and `g2` the two-body one on the conic (the difference taken
/// directly, without the Q-series). The seed's scan prints `g2(r2 + dr)`; subtracting the
/// two-body acceleration at the conic is what makes `r2 + dr` the exact motion, and is used. For
/// small perturbations (oblateness, drag, low thrust) the deviation is small and smooth, so steps
/// can be much longer than for the total motion (Cowell).
template <RungeKuttaMethod M, Scalar T = double>
struct EnckeStep {
  T mu;  ///< of the two-body reference, m^3/s^2

  /// \brief The state a step `h` (s) after `x` at time `t`, for the total acceleration
  /// `acceleration(t, r, v)` (m/s^2).
  template <class Acceleration, Frame F>
  ConicState<F, T> step(const Acceleration& acceleration, const T& t, const ConicState<F, T>& x, const T& h) const {
    constexpr std::size_t S = M::tableau.stages;
    using Deviation = ConicDeviation<F, T>;
    // The reference at each stage time; stages at equal nodes share one propagation.
    std::array<ConicState<F, T>, S> conic;
    for (std::size_t i = 0; i < S; ++i) {
      const double c = M::tableau.c[i];
      std::size_t same = i;
      for (std::size_t j = 0; j < i; ++j)
        if (M::tableau.c[j] == c) same = j;
      conic[i] = same < i ? conic[same] : (c == 0.0 ? x : kepler_propagate(x, mu, T(T(c) * h)));
    }
    std::size_t stage = 0;
    const auto deviation_rate = [&](const T& tau, const Deviation& d) {
      const ConicState<F, T>& reference = conic[stage++];
      const T r2 = reference.position.norm();
      const Vector3<F, T> two_body = reference.position * (-mu / (r2 * r2 * r2));
      return Deviation{d.velocity,
                       acceleration(tau, reference.position + d.position, reference.velocity + d.velocity) - two_body};
    };
    std::array<Deviation, S> k;
    k[0] = deviation_rate(t, Deviation{});
    runge_kutta_stages<M>(deviation_rate, t, Deviation{}, h, k);
    const Deviation d = runge_kutta_solution<M>(Deviation{}, h, k);
    std::size_t at_end = S;
    for (std::size_t i = 0; i < S; ++i)
      if (M::tableau.c[i] == 1.0) at_end = i;
    const ConicState<F, T> end = at_end < S ? conic[at_end] : kepler_propagate(x, mu, h);
    return {end.position + d.position, end.velocity + d.velocity};
  }
};

}  // namespace post
