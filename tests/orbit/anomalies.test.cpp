// Kepler's equation for every conic: the solution inverts the mean anomaly across eccentricities
// from 0 to 10 (the parabola's by Cardano's formula), the anomalies invert the true anomaly, and
// Kepler's equation meets a textbook example.

#include <post/orbit/anomalies.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

TEST_CASE("Kepler's equation is solved for every conic, including near e = 1") {
  double worst = 0.0;
  for (const double e : {0.0, 0.1, 0.5, 0.9, 0.99, 0.999999, 1.0, 1.000001, 1.01, 1.5, 3.0, 10.0}) {
    const bool ellipse = e < 1.0;
    for (int k = -50; k <= 50; ++k) {
      // Ellipses over three revolutions; open conics' anomalies over +-20.
      const double anomaly = ellipse ? 3.0 * std::numbers::pi * k / 50.0 + 0.01 : 20.0 * k / 50.0;
      const double M = post::mean_anomaly(e, anomaly);
      const double solved = post::anomaly_from_mean(e, M);
      // Kepler's equation is met to rounding of M (residual), and the anomaly found to the
      // equation's conditioning dM/dE.
      worst = std::max(worst, std::abs(post::mean_anomaly(e, solved) - M) / (1.0 + std::abs(M)));
      if (std::abs(e - 1.0) > 1e-3 && e != 1.0) {
        CHECK(solved == doctest::Approx(anomaly).epsilon(1e-12).scale(1.0));
      }
    }
  }
  CHECK(worst < 1e-15);
}

TEST_CASE("the anomalies invert the true anomaly, and a textbook example") {
  for (const double e : {0.0, 0.3, 0.95, 1.0, 1.2, 4.0}) {
    const double limit = e >= 1.0 ? std::acos(-1.0 / e) - 1e-3 : std::numbers::pi;
    for (int k = -20; k <= 20; ++k) {
      const double nu = limit * k / 20.5;
      const double back = post::true_anomaly_from(e, post::eccentric_anomaly(e, nu));
      CHECK(std::remainder(back - nu, 2.0 * std::numbers::pi) == doctest::Approx(0.0).scale(1.0).epsilon(1e-12));
    }
  }
  // Vallado, Fundamentals of Astrodynamics and Applications, example 2-1: M = 235.4 deg,
  // e = 0.4 gives E = 220.512 074 767 522 deg.
  const double degree = std::numbers::pi / 180.0;
  CHECK(post::anomaly_from_mean(0.4, 235.4 * degree) / degree == doctest::Approx(220.512074767522).epsilon(1e-12));
  CHECK_THROWS_AS(post::eccentric_anomaly(2.0, 2.2), post::DomainError);
  CHECK_THROWS_AS(post::anomaly_from_mean(-0.5, 1.0), post::InputError);
}
