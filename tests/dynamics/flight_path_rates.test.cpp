#include <post/dynamics/flight_path_rates.hpp>

#include <cmath>

#include <doctest/doctest.h>

namespace {

using Vec = post::Vector3<post::Eci>;

post::Planet<double> planet(double rotation_rate) {
  return {.equatorial_radius = 6378137.0,
          .polar_radius = 6356752.3,
          .gravitational_parameter = 3.986004418e14,
          .rotation_rate = rotation_rate};
}

// The Earth-relative speed and geocentric flight-path angle, written out independently.
double relative_speed(const post::Planet<double>& p, const Vec& r, const Vec& v) {
  return (v.components() - Eigen::Vector3d(0, 0, p.rotation_rate).cross(r.components())).norm();
}
double relative_flight_path_angle(const post::Planet<double>& p, const Vec& r, const Vec& v) {
  const Eigen::Vector3d v_r = v.components() - Eigen::Vector3d(0, 0, p.rotation_rate).cross(r.components());
  return std::asin(r.components().normalized().dot(v_r.normalized()));
}

}  // namespace

TEST_CASE("on a non-rotating planet the rates under gravity alone are the planar point-mass equations") {
  // dV/dt = -g sin(gamma), d gamma/dt = -(g / V - V / r) cos(gamma), g = mu / r^2.
  const auto p = planet(0.0);
  const double r = 6378137.0 + 30000.0, speed = 2000.0;
  for (const double gamma : {-0.4, 0.0, 0.3, 1.2}) {
    CAPTURE(gamma);
    const Vec position(r, 0.0, 0.0);
    const Vec velocity(speed * std::sin(gamma), 0.0, speed * std::cos(gamma));
    const double g = p.gravitational_parameter / (r * r);
    const Vec gravity(-g, 0.0, 0.0);
    const auto rates = post::flight_path_rates(p, position, velocity, gravity);
    CHECK(rates.relative_speed_rate == doctest::Approx(-g * std::sin(gamma)).epsilon(1e-14));
    CHECK(rates.relative_flight_path_angle_rate ==
          doctest::Approx(-(g / speed - speed / r) * std::cos(gamma)).epsilon(1e-13));
  }
}

TEST_CASE("on the rotating Earth the rates are the derivatives of the relative speed and angle along the motion") {
  // Along r(t) = r + v t + a t^2 / 2, v(t) = v + a t the derivatives at t = 0 involve only v and a;
  // a central difference of step 1 ms is exact to about 1e-9 relative.
  const auto p = planet(7.292115e-5);
  const Vec r(4.1e6, 3.3e6, 3.6e6), v(-2500.0, 3100.0, 900.0), a(-4.0, 12.0, -7.5);
  const auto rates = post::flight_path_rates(p, r, v, a);
  const double h = 1e-3;
  const auto along = [&](double t, auto quantity) { return quantity(p, r + v * t + a * (0.5 * t * t), v + a * t); };
  const auto speed = [](const auto& planet, const Vec& x, const Vec& y) { return relative_speed(planet, x, y); };
  const auto angle = [](const auto& planet, const Vec& x, const Vec& y) {
    return relative_flight_path_angle(planet, x, y);
  };
  CHECK(rates.relative_speed_rate == doctest::Approx((along(h, speed) - along(-h, speed)) / (2 * h)).epsilon(1e-8));
  CHECK(rates.relative_flight_path_angle_rate ==
        doctest::Approx((along(h, angle) - along(-h, angle)) / (2 * h)).epsilon(1e-7));
}

TEST_CASE("at rest on the planet the speed rate is the magnitude of the relative acceleration") {
  const auto p = planet(7.292115e-5);
  const Vec r(6378137.0, 0.0, 0.0);
  const Vec v(0.0, p.rotation_rate * 6378137.0, 0.0);  // turning with the planet
  const Vec a(3.0, 0.0, 4.0);
  const auto rates = post::flight_path_rates(p, r, v, a);
  // dV_R/dt = a - Omega x v = (3 + Omega^2 r, 0, 4).
  const double expected = std::hypot(3.0 + p.rotation_rate * p.rotation_rate * 6378137.0, 4.0);
  CHECK(rates.relative_speed_rate == doctest::Approx(expected).epsilon(1e-14));
  CHECK(rates.relative_flight_path_angle_rate == 0.0);
}
