#pragma once
/// \file
/// \brief The vacuum impact point of a conic (seed Table 10, "analytic impact calculations"):
/// where and when a body on the conic next descends through a given altitude above an oblate
/// planet's surface.

#include <cmath>
#include <numbers>
#include <optional>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/orbit/anomalies.hpp"
#include "post/orbit/conic_elements.hpp"
#include "post/planet/ellipsoid.hpp"

namespace post {

/// \brief Where a conic descends through the impact altitude: its true anomaly there (rad), the
/// time to it (s), the position there (m, in the conic's frame) and the speed (m/s).
template <Scalar T>
struct ConicImpact {
  T true_anomaly{};
  T time{};
  Vector3<Eci, T> position;
  T speed{};
};

/// \brief The next descent of the conic `el` (about a body of gravitational parameter `mu`,
/// m^3/s^2) through `altitude` (m) above `ellipsoid`, radially as POST measures altitude: the
/// true anomaly on the descending branch where r(nu) = r_s(phi(nu)) + altitude, with the
/// geocentric latitude sin(phi) = sin(i) sin(omega + nu), by fixed-point iteration on the
/// radius (the surface radius varies slowly with nu: each pass gains the flattening's factor);
/// the time from Kepler's equation. None when the conic does not descend through it ahead:
/// its periapsis is above it, or the body is already below it.
template <Scalar T>
std::optional<ConicImpact<T>> vacuum_impact(const ConicElements<T>& el, const T& mu, const Ellipsoid<T>& ellipsoid,
                                            const T& altitude = T(0)) {
  using std::abs;
  using std::acos;
  using std::asin;
  using std::sin;
  using std::sqrt;
  const T e = el.eccentricity, p = el.semi_latus_rectum;
  const bool ellipse = el.kind() == ConicKind::ellipse;
  const auto surface = [&](const T& nu) {
    return ellipsoid.surface_radius(asin(sin(el.inclination) * sin(el.argument_of_periapsis + nu))) + altitude;
  };
  const auto descending = [&](const T& radius) -> std::optional<T> {
    // r = p / (1 + e cos nu): cos nu = (p / r - 1) / e, on the descending branch (after the
    // apoapsis of an ellipse, before the periapsis of an open conic).
    if (!(e > T(0))) return std::nullopt;
    const T c = (p / radius - T(1)) / e;
    if (!(abs(c) <= T(1))) return std::nullopt;
    const T nu = acos(c);
    return ellipse ? T(2.0 * std::numbers::pi) - nu : -nu;
  };
  // Already below: no descent through it ahead.
  if (!(el.radius() > surface(el.true_anomaly))) return std::nullopt;
  std::optional<T> nu = descending(surface(el.true_anomaly));
  for (int pass = 0; nu && pass < 20; ++pass) {
    const std::optional<T> next = descending(surface(*nu));
    if (!next) return std::nullopt;
    const bool converged = abs(*next - *nu) <= T(1e-15) * T(2.0 * std::numbers::pi);
    nu = next;
    if (converged) break;
  }
  if (!nu) return std::nullopt;
  const T now = normalized_true_anomaly(e, el.true_anomaly);
  // Ahead: on an ellipse the descending branch lies in (pi, 2 pi); an open conic must not have
  // passed its periapsis' far side.
  if (!(*nu >= now)) return std::nullopt;
  ConicElements<T> at = el;
  at.true_anomaly = *nu;
  ConicImpact<T> impact;
  impact.true_anomaly = *nu;
  impact.time = (at.mean_anomaly() - el.mean_anomaly()) / el.mean_motion(mu);
  impact.position = conic_state<Eci>(at, mu).position;
  impact.speed = sqrt(mu * (T(2) / at.radius() - (T(1) - e * e) / p));
  return impact;
}

}  // namespace post
