#pragma once
/// \file
/// \brief The classical elements of a conic from a position and velocity and back, with the
/// quantities they give (apses, period, energy, anomalies, times to the apses), for every conic
/// and robust at circular and equatorial orbits (Vallado, Fundamentals of Astrodynamics and
/// Applications, 2013, algorithms 9 and 10, written with atan2 throughout).
///
/// Angles are measured about the orbit's angular momentum h = r x v in the frame's equator (its
/// x-y plane, x the reference direction). Where an angle is undefined the convention is
/// Vallado's: an equatorial orbit (sin i below 1e-11) has no node, so the ascending node is 0 and
/// the argument of periapsis is measured from the x axis (the longitude of periapsis); a circular
/// orbit (e below 1e-11) has no periapsis, so the argument of periapsis is 0 and the true anomaly
/// is measured from the node (the argument of latitude) or, if also equatorial, from the x axis
/// (the true longitude). The state from the elements follows the same conventions, so the round
/// trip is exact to rounding everywhere.

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/orbit/anomalies.hpp"
#include "post/orbit/conic_state.hpp"

namespace post {

/// Below this eccentricity an orbit is circular for the conventions of the angles.
inline constexpr double kCircularEccentricity = 1e-11;
/// Below this sine of the inclination an orbit is equatorial for the conventions of the angles.
inline constexpr double kEquatorialSine = 1e-11;

/// \brief The classical elements of a conic, sized by the semi-latus rectum (finite on every
/// conic, where the semi-major axis is infinite on a parabola).
template <Scalar T>
struct ConicElements {
  T semi_latus_rectum{};      ///< p = h^2 / mu, m
  T eccentricity{};           ///< e: 0 circle, < 1 ellipse, 1 parabola, > 1 hyperbola
  T inclination{};            ///< i, rad in [0, pi]: the angle from the equator's pole to h
  T ascending_node{};         ///< Omega, rad in [0, 2 pi): the right ascension of the ascending node
  T argument_of_periapsis{};  ///< omega, rad in [0, 2 pi): from the node to the periapsis
  /// nu, rad: from the periapsis to the position, in [0, 2 pi) on an ellipse, (-pi, pi) otherwise.
  T true_anomaly{};

  ConicKind kind() const { return conic_kind(eccentricity); }
  bool circular() const { return eccentricity < T(kCircularEccentricity); }

  /// a = p / (1 - e^2), m: negative on a hyperbola, infinite on a parabola.
  T semi_major_axis() const {
    if (kind() == ConicKind::parabola) return T(std::numeric_limits<double>::infinity());
    return semi_latus_rectum / (T(1) - eccentricity * eccentricity);
  }
  /// r_p = p / (1 + e), m.
  T periapsis_radius() const { return semi_latus_rectum / (T(1) + eccentricity); }
  /// r_a = p / (1 - e), m; infinite on an open conic.
  T apoapsis_radius() const {
    if (kind() != ConicKind::ellipse) return T(std::numeric_limits<double>::infinity());
    return semi_latus_rectum / (T(1) - eccentricity);
  }
  /// r = p / (1 + e cos nu), m.
  T radius() const {
    using std::cos;
    return semi_latus_rectum / (T(1) + eccentricity * cos(true_anomaly));
  }
  /// h = sqrt(mu p), m^2/s.
  T angular_momentum(const T& mu) const {
    using std::sqrt;
    return sqrt(mu * semi_latus_rectum);
  }
  /// The vis-viva energy mu / (2 a) with its sign, -mu (1 - e^2) / (2 p), J/kg.
  T specific_energy(const T& mu) const {
    return -mu * (T(1) - eccentricity * eccentricity) / (T(2) * semi_latus_rectum);
  }
  /// The speed of a circular orbit at the current radius, sqrt(mu / r), m/s.
  T circular_speed(const T& mu) const {
    using std::sqrt;
    return sqrt(mu / radius());
  }
  /// The mean motion n = sqrt(mu / |a|^3), or 2 sqrt(mu / p^3) on a parabola, rad/s.
  T mean_motion(const T& mu) const {
    using std::abs;
    using std::sqrt;
    if (kind() == ConicKind::parabola)
      return T(2) * sqrt(mu / (semi_latus_rectum * semi_latus_rectum * semi_latus_rectum));
    const T a = abs(semi_major_axis());
    return sqrt(mu / (a * a * a));
  }
  /// The period 2 pi / n, s; infinite on an open conic.
  T period(const T& mu) const {
    if (kind() != ConicKind::ellipse) return T(std::numeric_limits<double>::infinity());
    return T(2.0 * std::numbers::pi) / mean_motion(mu);
  }
  /// E, H or D at the true anomaly (anomalies.hpp).
  T eccentric_anomaly() const { return post::eccentric_anomaly(eccentricity, true_anomaly); }
  /// M at the true anomaly: in [0, 2 pi) on an ellipse, negative before periapsis otherwise.
  T mean_anomaly() const { return post::mean_anomaly(eccentricity, eccentric_anomaly()); }
  /// The time since the last periapsis, M / n, s: in [0, period) on an ellipse, negative before
  /// the periapsis on an open conic.
  T time_since_periapsis(const T& mu) const { return mean_anomaly() / mean_motion(mu); }
  /// The time to the next periapsis, s (0 at it); infinite on an open conic past it.
  T time_to_periapsis(const T& mu) const {
    const T since = time_since_periapsis(mu);
    if (kind() != ConicKind::ellipse) return since <= T(0) ? -since : T(std::numeric_limits<double>::infinity());
    return since == T(0) ? T(0) : period(mu) - since;
  }
  /// The time to the next apoapsis, s (0 at it); infinite on an open conic.
  T time_to_apoapsis(const T& mu) const {
    if (kind() != ConicKind::ellipse) return T(std::numeric_limits<double>::infinity());
    const T half = period(mu) / T(2), since = time_since_periapsis(mu);
    return since <= half ? half - since : half + period(mu) - since;
  }
};

namespace detail {

/// The angle (rad, [0, 2 pi)) from `from` to `to` about the unit normal `normal`.
template <Frame F, Scalar T>
T angle_about(const Vector3<F, T>& from, const Vector3<F, T>& to, const Vector3<F, T>& normal) {
  using std::atan2;
  T angle = atan2(dot(cross(from, to), normal), dot(from, to));
  if (angle < T(0)) angle += T(2.0 * std::numbers::pi);
  return angle;
}

template <Scalar T>
void require_gravitational_parameter(const T& mu) {
  using std::isfinite;
  if (!(mu > T(0) && isfinite(mu))) {
    std::ostringstream problem;
    problem << "the gravitational parameter is " << mu << " m^3/s^2";
    throw InputError(problem.str(), "give a positive gravitational parameter (the Earth's: 3.986004418e14 m^3/s^2)");
  }
}

}  // namespace detail

/// \brief The elements of the conic through `state` about a body of gravitational parameter `mu`
/// (m^3/s^2): h = r x v, the eccentricity vector e = ((v^2 - mu/r) r - (r.v) v) / mu, the node
/// vector n = z x h, and the angles between them (the conventions of the file's comment).
/// Throws `InputError` for a state that is not finite or a mu that is not positive, and
/// `DomainError` for a rectilinear orbit (r parallel to v), whose plane is undefined.
template <Frame F, Scalar T>
ConicElements<T> conic_elements(const ConicState<F, T>& state, const T& mu) {
  using std::atan2;
  using std::sqrt;
  detail::require_gravitational_parameter(mu);
  const Vector3<F, T>&r = state.position, &v = state.velocity;
  if (!(r.components().allFinite() && v.components().allFinite()))
    throw InputError("the position or velocity is not finite", "give finite m and m/s");
  const T radius = r.norm();
  const Vector3<F, T> h = cross(r, v);
  const T h_norm = h.norm();
  if (!(h_norm > T(0)) || !(h_norm > T(1e-14) * radius * v.norm())) {
    throw DomainError("the orbit is rectilinear (the position is parallel to the velocity): it has no plane",
                      "give a state with a velocity across the radius");
  }
  const Vector3<F, T> normal = h / h_norm;
  const Vector3<F, T> e_vector = (r * (v.squared_norm() - mu / radius) - v * dot(r, v)) / mu;
  ConicElements<T> el;
  el.semi_latus_rectum = h_norm * h_norm / mu;
  el.eccentricity = e_vector.norm();
  const T node_norm = sqrt(h.x() * h.x() + h.y() * h.y());
  el.inclination = atan2(node_norm, h.z());
  const bool equatorial = node_norm < T(kEquatorialSine) * h_norm;
  // The reference direction in the plane: the ascending node, or the x axis when there is none.
  const Vector3<F, T> node = equatorial ? Vector3<F, T>::unit_x() : Vector3<F, T>(-h.y(), h.x(), T(0));
  el.ascending_node = equatorial ? T(0) : detail::angle_about(Vector3<F, T>::unit_x(), node, Vector3<F, T>::unit_z());
  // The periapsis direction, or the reference direction when there is none.
  const Vector3<F, T> periapsis = el.circular() ? node : e_vector;
  el.argument_of_periapsis = el.circular() ? T(0) : detail::angle_about(node, periapsis, normal);
  el.true_anomaly = normalized_true_anomaly(el.eccentricity, detail::angle_about(periapsis, r, normal));
  return el;
}

/// \brief The position and velocity on the conic `el` (frame `F`) about a body of gravitational
/// parameter `mu` (m^3/s^2): the perifocal r = p / (1 + e cos nu) (cos nu, sin nu, 0) and
/// v = sqrt(mu / p) (-sin nu, e + cos nu, 0) turned by R3(-Omega) R1(-i) R3(-omega). Throws
/// `InputError` for elements out of their ranges, and `DomainError` for a true anomaly beyond an
/// open conic's asymptotes.
template <Frame F = Eci, Scalar T>
ConicState<F, T> conic_state(const ConicElements<T>& el, const T& mu) {
  using std::cos;
  using std::isfinite;
  using std::sin;
  using std::sqrt;
  detail::require_gravitational_parameter(mu);
  detail::require_eccentricity(el.eccentricity);
  const auto refuse = [](const char* field, const T& value, const char* fix) {
    std::ostringstream problem;
    problem << "ConicElements::" << field << " is " << value;
    throw InputError(problem.str(), fix);
  };
  if (!(el.semi_latus_rectum > T(0) && isfinite(el.semi_latus_rectum)))
    refuse("semi_latus_rectum", el.semi_latus_rectum, "give a positive p = a (1 - e^2) in m");
  if (!(el.inclination >= T(0) && el.inclination <= T(std::numbers::pi)))
    refuse("inclination", el.inclination, "give an inclination in [0, pi] rad");
  for (const auto& [field, value] :
       {std::pair{"ascending_node", el.ascending_node}, std::pair{"argument_of_periapsis", el.argument_of_periapsis},
        std::pair{"true_anomaly", el.true_anomaly}}) {
    if (!isfinite(value)) refuse(field, value, "give a finite angle in rad");
  }
  const T cos_nu = cos(el.true_anomaly), sin_nu = sin(el.true_anomaly);
  const T denominator = T(1) + el.eccentricity * cos_nu;
  if (!(denominator > T(0))) {
    std::ostringstream problem;
    problem << "the true anomaly " << el.true_anomaly << " rad is beyond the asymptotes of a conic of eccentricity "
            << el.eccentricity;
    throw DomainError(problem.str(), "give a true anomaly with 1 + e cos(nu) > 0");
  }
  const T radius = el.semi_latus_rectum / denominator, speed = sqrt(mu / el.semi_latus_rectum);
  const T rp = radius * cos_nu, rq = radius * sin_nu;
  const T vp = -speed * sin_nu, vq = speed * (el.eccentricity + cos_nu);
  // The perifocal axes P (to periapsis) and Q (90 deg ahead) in frame F.
  const T cO = cos(el.ascending_node), sO = sin(el.ascending_node);
  const T co = cos(el.argument_of_periapsis), so = sin(el.argument_of_periapsis);
  const T ci = cos(el.inclination), si = sin(el.inclination);
  const Vector3<F, T> P(cO * co - sO * so * ci, sO * co + cO * so * ci, so * si);
  const Vector3<F, T> Q(-cO * so - sO * co * ci, -sO * so + cO * co * ci, co * si);
  return {P * rp + Q * rq, P * vp + Q * vq};
}

}  // namespace post
