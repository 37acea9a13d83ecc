// The classical elements against Vallado's worked examples and a peer program, round trips over
// random states of every kind of conic, the conventions at circular and equatorial orbits, the
// derived quantities against their closed forms and against the universal-variable propagator.

#include <post/integrate/kepler.hpp>
#include <post/orbit.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <doctest/doctest.h>

namespace {

using State = post::ConicState<post::Eci>;
using Vector = post::Vector3<post::Eci>;

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kKm = 1000.0;
// Vallado's Earth, 398 600.4418 km^3/s^2, in m^3/s^2.
constexpr double kMu = 3.986004418e14;

State state_km(double x, double y, double z, double vx, double vy, double vz) {
  return {Vector(x, y, z) * kKm, Vector(vx, vy, vz) * kKm};
}

/// The largest relative difference of the positions (to |r|) and velocities (to |v|).
double difference(const State& a, const State& b) {
  return std::max((a.position - b.position).norm() / b.position.norm(),
                  (a.velocity - b.velocity).norm() / b.velocity.norm());
}

}  // namespace

TEST_CASE("Vallado's example 2-5: the elements of a state (to the digits printed)") {
  // Vallado, Fundamentals of Astrodynamics and Applications, 3rd ed. (2007), example 2-5:
  // r = (6524.834, 6862.875, 6448.296) km, v = (4.901327, 5.533756, -1.976341) km/s.
  const auto el = post::conic_elements(state_km(6524.834, 6862.875, 6448.296, 4.901327, 5.533756, -1.976341), kMu);
  // p = 11 067.790 km, a = 36 127.343 km, e = 0.832 85, i = 87.870 deg, Omega = 227.89 deg,
  // omega = 53.38 deg, nu = 92.335 deg. The inputs are rounded to 1 m and 1 mm/s, which moves a
  // (through the energy) by about 2e-6 of itself.
  CHECK(el.semi_latus_rectum / kKm == doctest::Approx(11067.790).epsilon(1e-6));
  CHECK(el.semi_major_axis() / kKm == doctest::Approx(36127.343).epsilon(3e-6));
  CHECK(el.eccentricity == doctest::Approx(0.83285).epsilon(1e-5));
  CHECK(el.inclination / kDegree == doctest::Approx(87.870).epsilon(1e-5));
  // (Omega and omega printed to two decimals, truncated: 227.898 is printed 227.89.)
  CHECK(std::abs(el.ascending_node / kDegree - 227.89) < 0.01);
  CHECK(std::abs(el.argument_of_periapsis / kDegree - 53.38) < 0.01);
  CHECK(el.true_anomaly / kDegree == doctest::Approx(92.335).epsilon(1e-5));
}

TEST_CASE("Vallado's example 2-6: the state of elements (against a peer program's digits)") {
  // Vallado example 2-6: p = 11 067.790 km, e = 0.832 85, i = 87.87 deg, Omega = 227.89 deg,
  // omega = 53.38 deg, nu = 92.335 deg. The state to 16 digits is OrbitalElements.jl's test value
  // (the CelesTrak companion code's differs from it by 4e-10 of v, hence the tolerance).
  const post::ConicElements<double> el{11067.790 * kKm,  0.83285,         87.87 * kDegree,
                                       227.89 * kDegree, 53.38 * kDegree, 92.335 * kDegree};
  const State s = post::conic_state(el, kMu);
  const State peer = state_km(6525.36812098609, 6861.531834896053, 6449.11861416016, 4.902278646418963,
                              5.533139568361491, -1.975710099535108);
  CHECK(difference(s, peer) < 1e-9);
}

TEST_CASE("random states of every conic round-trip through their elements to 1e-12") {
  std::mt19937_64 bits(20261217);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(bits() >> 11) * 0x1p-53;
  };
  double worst = 0.0, worst_far = 0.0;
  int count = 0;
  for (int k = 0; k < 20000; ++k) {
    post::ConicElements<double> el;
    el.semi_latus_rectum = uniform(6.6e6, 5.0e7);
    // Circles, near circles, ellipses, near parabolas, parabolas and hyperbolas.
    const double kinds[] = {0.0, 1e-13, 1e-9, uniform(0.0, 0.99), uniform(0.99, 0.999999), 1.0, uniform(1.0, 5.0)};
    el.eccentricity = kinds[k % 7];
    // Equatorial (prograde and retrograde), near equatorial, inclined.
    const double inclinations[] = {0.0, std::numbers::pi, 1e-13, std::numbers::pi - 1e-9,
                                   uniform(0.0, std::numbers::pi)};
    el.inclination = inclinations[(k / 7) % 5];
    el.ascending_node = uniform(0.0, 2.0 * std::numbers::pi);
    el.argument_of_periapsis = uniform(0.0, 2.0 * std::numbers::pi);
    // Open conics out to r = 100 p (1 + e cos nu = 0.01).
    const double limit = el.eccentricity >= 1.0 ? std::acos(-0.99 / el.eccentricity) : std::numbers::pi;
    el.true_anomaly = uniform(-limit, limit);
    const State s = post::conic_state(el, kMu);
    const State back = post::conic_state(post::conic_elements(s, kMu), kMu);
    // Far out on an open conic the eccentricity vector's terms cancel (by v^2 r / mu) and the
    // state's sensitivity to the elements grows (as r / p): the round trip loses digits as
    // (r / p)^2 eps, so 1e-12 holds to r = 10 p, 1e-10 to 100 p.
    const bool near = el.radius() <= 10.0 * el.semi_latus_rectum;
    (near ? worst : worst_far) = std::max(near ? worst : worst_far, difference(back, s));
    ++count;
  }
  MESSAGE(count << " states, worst round-trip difference " << worst << " (to r = 10 p), " << worst_far
                << " (beyond, on open conics)");
  CHECK(worst < 1e-12);
  CHECK(worst_far < 1e-10);
}

TEST_CASE("where an angle is undefined, the conventions hold") {
  const double r = 7.0e6, v = std::sqrt(kMu / r);
  // Circular, equatorial, prograde: the true anomaly is the true longitude.
  const double longitude = 2.0;
  const State equatorial{Vector(std::cos(longitude), std::sin(longitude), 0.0) * r,
                         Vector(-std::sin(longitude), std::cos(longitude), 0.0) * v};
  const auto a = post::conic_elements(equatorial, kMu);
  CHECK(a.circular());
  CHECK(a.inclination == 0.0);
  CHECK(a.ascending_node == 0.0);
  CHECK(a.argument_of_periapsis == 0.0);
  CHECK(a.true_anomaly == doctest::Approx(longitude).epsilon(1e-14));
  // Circular, inclined 30 deg with its node on the y axis: the true anomaly is the argument of
  // latitude, from the node.
  const double i = 30.0 * kDegree, u = 1.0;
  const Vector node(0.0, 1.0, 0.0), ahead(-std::cos(i), 0.0, std::sin(i));
  const auto b = post::conic_elements(
      State{(node * std::cos(u) + ahead * std::sin(u)) * r, (ahead * std::cos(u) - node * std::sin(u)) * v}, kMu);
  CHECK(b.inclination == doctest::Approx(i).epsilon(1e-14));
  CHECK(b.ascending_node == doctest::Approx(std::numbers::pi / 2.0).epsilon(1e-14));
  CHECK(b.argument_of_periapsis == 0.0);
  CHECK(b.true_anomaly == doctest::Approx(u).epsilon(1e-13));
  // Elliptic and equatorial: the argument of periapsis is the longitude of periapsis.
  post::ConicElements<double> el{8.0e6, 0.2, 0.0, 1.0, 0.5, 0.25};
  const auto c = post::conic_elements(post::conic_state(el, kMu), kMu);
  CHECK(c.ascending_node == 0.0);
  CHECK(c.argument_of_periapsis == doctest::Approx(1.5).epsilon(1e-13));
  CHECK(c.true_anomaly == doctest::Approx(0.25).epsilon(1e-12));
}

TEST_CASE("the derived quantities: apses, energy, period, vis-viva and the times to the apses") {
  const post::ConicElements<double> el{1.0e7, 0.3, 0.5, 1.0, 2.0, 1.2};
  const double a = 1.0e7 / (1.0 - 0.09);
  CHECK(el.semi_major_axis() == doctest::Approx(a).epsilon(1e-15));
  CHECK(el.periapsis_radius() == doctest::Approx(a * 0.7).epsilon(1e-15));
  CHECK(el.apoapsis_radius() == doctest::Approx(a * 1.3).epsilon(1e-15));
  CHECK(el.specific_energy(kMu) == doctest::Approx(-kMu / (2.0 * a)).epsilon(1e-15));
  CHECK(el.period(kMu) == doctest::Approx(2.0 * std::numbers::pi * std::sqrt(a * a * a / kMu)).epsilon(1e-15));
  const State s = post::conic_state(el, kMu);
  // Vis-viva, v^2 = mu (2/r - 1/a), and h = |r x v|.
  CHECK(s.velocity.squared_norm() == doctest::Approx(kMu * (2.0 / s.position.norm() - 1.0 / a)).epsilon(1e-14));
  CHECK(el.angular_momentum(kMu) == doctest::Approx(cross(s.position, s.velocity).norm()).epsilon(1e-14));
  CHECK(el.radius() == doctest::Approx(s.position.norm()).epsilon(1e-14));
  // Propagated by the universal-variable method (tested against Kepler's problem on its own) for
  // the time to periapsis and to apoapsis, the state is at the apse.
  const auto at_periapsis = post::conic_elements(post::kepler_propagate(s, kMu, el.time_to_periapsis(kMu)), kMu);
  CHECK(std::abs(std::remainder(at_periapsis.true_anomaly, 2.0 * std::numbers::pi)) < 1e-9);
  const auto at_apoapsis = post::conic_elements(post::kepler_propagate(s, kMu, el.time_to_apoapsis(kMu)), kMu);
  CHECK(at_apoapsis.true_anomaly == doctest::Approx(std::numbers::pi).epsilon(1e-9));
  CHECK(el.time_since_periapsis(kMu) + el.time_to_periapsis(kMu) == doctest::Approx(el.period(kMu)).epsilon(1e-14));
  // A hyperbola before periapsis reaches it in -M / n; after it, never again.
  const post::ConicElements<double> incoming{2.0e7, 1.5, 0.5, 1.0, 2.0, -1.0};
  const double t = incoming.time_to_periapsis(kMu);
  CHECK(t > 0.0);
  CHECK(post::conic_elements(post::kepler_propagate(post::conic_state(incoming, kMu), kMu, t), kMu).true_anomaly ==
        doctest::Approx(0.0).epsilon(1e-9).scale(1.0));
  CHECK(std::isinf(post::ConicElements<double>{2.0e7, 1.5, 0.5, 1.0, 2.0, 1.0}.time_to_periapsis(kMu)));
  CHECK(std::isinf(incoming.period(kMu)));
}

TEST_CASE("bad elements and states are refused with the field and value") {
  CHECK_THROWS_WITH_AS(post::conic_elements(State{Vector(7.0e6, 0.0, 0.0), Vector(100.0, 0.0, 0.0)}, kMu),
                       doctest::Contains("rectilinear"), post::DomainError);
  CHECK_THROWS_WITH_AS(post::conic_elements(State{Vector(7.0e6, 0.0, 0.0), Vector(0.0, 7.5e3, 0.0)}, -1.0),
                       doctest::Contains("gravitational parameter is -1"), post::InputError);
  CHECK_THROWS_WITH_AS(post::conic_elements(State{Vector(NAN, 0.0, 0.0), Vector(0.0, 7.5e3, 0.0)}, kMu),
                       doctest::Contains("not finite"), post::InputError);
  CHECK_THROWS_WITH_AS(post::conic_state(post::ConicElements<double>{-1.0, 0.1, 0.0, 0.0, 0.0, 0.0}, kMu),
                       doctest::Contains("semi_latus_rectum is -1"), post::InputError);
  CHECK_THROWS_WITH_AS(post::conic_state(post::ConicElements<double>{7.0e6, 0.1, 4.0, 0.0, 0.0, 0.0}, kMu),
                       doctest::Contains("inclination is 4"), post::InputError);
  CHECK_THROWS_WITH_AS(post::conic_state(post::ConicElements<double>{7.0e6, -0.1, 0.0, 0.0, 0.0, 0.0}, kMu),
                       doctest::Contains("eccentricity is -0.1"), post::InputError);
  // A hyperbola of e = 2 reaches true anomalies within +-120 deg.
  CHECK_THROWS_WITH_AS(post::conic_state(post::ConicElements<double>{7.0e6, 2.0, 0.0, 0.0, 0.0, 2.2}, kMu),
                       doctest::Contains("beyond the asymptotes"), post::DomainError);
}
