#pragma once
/// \file
/// \brief Laplace's method for coast arcs (seed eq. 31): the two-body state after a time, or after
/// a change of true anomaly, from the f and g functions.

#include <cmath>
#include <numbers>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/orbit/conic_state.hpp"

namespace post {

namespace detail {

/// Stumpff's functions `c2(z) = (1 - cos sqrt z) / z` and `c3(z) = (sqrt z - sin sqrt z) / sqrt z^3`
/// (and their hyperbolic forms for z < 0), by their series near 0.
template <Scalar T>
void stumpff(const T& z, T& c2, T& c3) {
  using std::abs;
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  if (abs(z) < T(1e-3)) {
    c2 = T(1) / T(2) - z * (T(1) / T(24) - z * (T(1) / T(720) - z / T(40320)));
    c3 = T(1) / T(6) - z * (T(1) / T(120) - z * (T(1) / T(5040) - z / T(362880)));
  } else if (z > T(0)) {
    const T s = sqrt(z);
    c2 = (T(1) - cos(s)) / z;
    c3 = (s - sin(s)) / (z * s);
  } else {
    const T s = sqrt(-z);
    c2 = (T(1) - cosh(s)) / z;
    c3 = (sinh(s) - s) / (-z * s);
  }
}

}  // namespace detail

/// \brief The two-body state a time `dt` (s, either sign) after `start`, for the gravitational
/// parameter `mu` (m^3/s^2): Laplace's f and g functions, `r = f r0 + g v0`, `v = fdot r0 + gdot v0`,
/// in the universal anomaly chi (sqrt(a) times the change in eccentric anomaly on an ellipse,
/// sqrt(-a) times that in hyperbolic anomaly on a hyperbola), which Newton's iteration finds from
/// the universal form of Kepler's equation
/// `sqrt(mu) dt = (r0.v0 / sqrt(mu)) chi^2 c2 + (1 - r0 / a) chi^3 c3 + r0 chi`, `z = chi^2 / a`
/// (Bate, Mueller and White, Fundamentals of Astrodynamics, 1971, section 4.4). Elliptic,
/// parabolic and hyperbolic arcs alike.
template <Frame F, Scalar T>
ConicState<F, T> kepler_propagate(const ConicState<F, T>& start, const T& mu, const T& dt) {
  using std::abs;
  using std::sqrt;
  const Vector3<F, T>& r0 = start.position;
  const Vector3<F, T>& v0 = start.velocity;
  const T r0_norm = r0.norm();
  if (!(mu > T(0)) || !(r0_norm > T(0))) {
    throw InputError("Kepler propagation needs mu > 0 and a position off the center", "check the state and mu");
  }
  const T sqrt_mu = sqrt(mu);
  const T alpha = T(2) / r0_norm - v0.squared_norm() / mu;  // 1/a
  const T sigma0 = dot(r0, v0) / sqrt_mu;
  // A first guess of the right size: exact for a circle, and the time times the mean speed in chi.
  T chi = sqrt_mu * dt * (alpha > T(0) ? alpha : T(1) / r0_norm);
  T c2{}, c3{}, r{};
  for (int iteration = 0;; ++iteration) {
    const T z = alpha * chi * chi;
    detail::stumpff(z, c2, c3);
    const T chi2 = chi * chi;
    const T time = sigma0 * chi2 * c2 + (T(1) - alpha * r0_norm) * chi2 * chi * c3 + r0_norm * chi;
    r = sigma0 * chi * (T(1) - z * c3) + (T(1) - alpha * r0_norm) * chi2 * c2 + r0_norm;
    const T step = (time - sqrt_mu * dt) / r;
    chi -= step;
    if (abs(step) <= T(1e-13) * (abs(chi) + sqrt(r0_norm))) {
      detail::stumpff(alpha * chi * chi, c2, c3);
      break;
    }
    if (iteration == 60) {
      std::ostringstream problem;
      problem << "Kepler's equation did not converge for dt = " << dt << " s (last correction " << step << ")";
      throw DomainError(problem.str(), "split the coast into shorter arcs");
    }
  }
  const T z = alpha * chi * chi;
  const T chi2 = chi * chi;
  r = sigma0 * chi * (T(1) - z * c3) + (T(1) - alpha * r0_norm) * chi2 * c2 + r0_norm;
  const T f = T(1) - chi2 / r0_norm * c2;
  const T g = dt - chi2 * chi / sqrt_mu * c3;
  const T f_dot = sqrt_mu / (r * r0_norm) * chi * (z * c3 - T(1));
  const T g_dot = T(1) - chi2 / r * c2;
  return {r0 * f + v0 * g, r0 * f_dot + v0 * g_dot};
}

/// \brief The time (s) from `start` until the true anomaly has grown by `dnu` (rad, >= 0; more
/// than 2 pi passes whole revolutions on an ellipse), for the steps in true anomaly of seed
/// Table 9. Throws `DomainError` where the conic does not reach that anomaly (past the
/// asymptote of a hyperbola or parabola) and for a rectilinear orbit.
template <Frame F, Scalar T>
T time_of_true_anomaly_change(const ConicState<F, T>& start, const T& mu, const T& dnu) {
  using std::atan;
  using std::atan2;
  using std::cos;
  using std::floor;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  using std::tan;
  const Vector3<F, T>& r0 = start.position;
  const Vector3<F, T>& v0 = start.velocity;
  const Vector3<F, T> h = cross(r0, v0);
  const T h2 = h.squared_norm();
  if (!(h2 > T(0)) || !(dnu >= T(0))) {
    throw DomainError("a step in true anomaly needs a non-rectilinear orbit and a non-negative change",
                      "use steps in time for this arc");
  }
  const T p = h2 / mu;
  const Vector3<F, T> e_vector = cross(v0, h) / mu - r0.normalized();
  const T e = e_vector.norm();
  // The true anomaly from the eccentricity vector (from the ascending direction on a circle).
  const Vector3<F, T> reference = e > T(1e-12) ? e_vector / e : r0.normalized();
  const Vector3<F, T> normal = h / sqrt(h2);
  const T nu0 = atan2(dot(cross(reference, r0), normal), dot(reference, r0));
  const T nu1 = nu0 + dnu;
  const T two_pi = T(2) * std::numbers::pi_v<double>;
  if (e < T(1) - T(1e-10)) {
    const T a = p / (T(1) - e * e);
    const T n = sqrt(mu / (a * a * a));
    const auto mean_anomaly = [&](const T& nu) {
      const T revolutions = floor((nu + std::numbers::pi_v<double>) / two_pi);
      const T wrapped = nu - revolutions * two_pi;
      const T E = T(2) * atan(sqrt((T(1) - e) / (T(1) + e)) * tan(wrapped / T(2)));
      return E - e * sin(E) + revolutions * two_pi;
    };
    return (mean_anomaly(nu1) - mean_anomaly(nu0)) / n;
  }
  const T limit = e > T(1) ? std::acos(-T(1) / e) : T(std::numbers::pi_v<double>);
  if (!(nu1 < limit)) {
    std::ostringstream problem;
    problem << "the true anomaly " << nu1 << " rad lies beyond the asymptote (" << limit << " rad) of the conic";
    throw DomainError(problem.str(), "step in time past the asymptote");
  }
  if (e > T(1) + T(1e-10)) {
    const T a = p / (e * e - T(1));
    const T n = sqrt(mu / (a * a * a));
    const auto mean_anomaly = [&](const T& nu) {
      const T H = T(2) * std::atanh(sqrt((e - T(1)) / (e + T(1))) * tan(nu / T(2)));
      return e * sinh(H) - H;
    };
    return (mean_anomaly(nu1) - mean_anomaly(nu0)) / n;
  }
  // Parabola: Barker's equation, t = sqrt(p^3 / mu) (D + D^3 / 3) / 2 with D = tan(nu / 2).
  const auto barker = [&](const T& nu) {
    const T D = tan(nu / T(2));
    return sqrt(p * p * p / mu) * (D + D * D * D / T(3)) / T(2);
  };
  return barker(nu1) - barker(nu0);
}

}  // namespace post
