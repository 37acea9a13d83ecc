// Explicit Runge-Kutta methods: their measured order on the two-body problem, and the adaptive
// pairs against Hairer's published DOPRI5 run of the Arenstorf orbit
// (../shared/reference/README.md, section 5).

#include <post/integrate/adams.hpp>
#include <post/integrate/adaptive_runge_kutta.hpp>
#include <post/integrate/cooper_verner8.hpp>
#include <post/integrate/dop853.hpp>
#include <post/integrate/dormand_prince54.hpp>
#include <post/integrate/explicit_runge_kutta.hpp>
#include <post/integrate/fehlberg78.hpp>
#include <post/integrate/rk4.hpp>

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include "support/orbits.hpp"

namespace {

using post::test::two_body;
using post::test::two_body_start;
using post::test::Vector4;

/// The restricted three-body problem of the Arenstorf orbit (HNW I, eq. 0.1).
constexpr double kMu = 0.012277471;
Vector4 arenstorf(double, const Vector4& y) {
  const double mu1 = 1.0 - kMu;
  const double d1 = std::pow((y[0] + kMu) * (y[0] + kMu) + y[1] * y[1], 1.5);
  const double d2 = std::pow((y[0] - mu1) * (y[0] - mu1) + y[1] * y[1], 1.5);
  return {y[2], y[3], y[0] + 2.0 * y[3] - mu1 * (y[0] + kMu) / d1 - kMu * (y[0] - mu1) / d2,
          y[1] - 2.0 * y[2] - mu1 * y[1] / d1 - kMu * y[1] / d2};
}
const Vector4 kArenstorfStart{0.994, 0.0, 0.0, -2.00158510637908252240537862224};
constexpr double kArenstorfPeriod = 17.0652165601579625588917206249;

/// The error after one period of the orbit of eccentricity e with n fixed steps.
template <class Stepper>
double fixed_step_error(const Stepper& stepper, int n, double e) {
  const double h = 2.0 * std::numbers::pi / n;
  Vector4 x = two_body_start(e);
  for (int i = 0; i < n; ++i)
    x = stepper.step(two_body, i * h, x, h);
  return (x - two_body_start(e)).norm();
}

/// log2 of the error ratio when the step is halved: the measured order.
template <class Stepper>
double measured_order(const Stepper& stepper, int n, double e = 0.5) {
  return std::log2(fixed_step_error(stepper, n, e) / fixed_step_error(stepper, 2 * n, e));
}

}  // namespace

TEST_CASE("fixed-step methods converge at their order on the two-body problem") {
  CHECK(measured_order(post::FixedStep<post::ClassicalRungeKutta4>{}, 800) == doctest::Approx(4.0).epsilon(0.02));
  CHECK(measured_order(post::FixedStep<post::DormandPrince54>{}, 1600) == doctest::Approx(5.0).epsilon(0.03));
}

TEST_CASE("the tableau form of RK4 is the classical step") {
  const Vector4 x = two_body_start(0.3);
  const Vector4 tableau = post::FixedStep<post::ClassicalRungeKutta4>{}.step(two_body, 0.0, x, 0.1);
  const Vector4 classical = post::rk4_step(two_body, 0.0, x, 0.1);
  CHECK((tableau - classical).norm() < 1e-15);
}

TEST_CASE("DOPRI5 on the Arenstorf orbit takes Hairer's 1429 evaluations and closes the orbit") {
  // Hairer's dopri5.f, rtol = atol = 1e-7, h0 = 1e-4: 1429 evaluations, 238 steps, 21 rejected.
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-7;
  control.initial_step = 1e-4;
  post::AdaptiveRungeKutta<post::DormandPrince54> dopri5(control);
  const Vector4 end = dopri5.integrate(arenstorf, 0.0, kArenstorfStart, kArenstorfPeriod);
  CHECK(dopri5.stats().evaluations == 1429);
  CHECK(dopri5.stats().accepted + dopri5.stats().rejected == 238);
  CHECK(dopri5.stats().rejected == 21);
  CHECK((end - kArenstorfStart).head<2>().norm() < 1e-2);
}

TEST_CASE("adaptive integration keeps the global error proportional to its tolerance, both ways") {
  // Two orbits of e = 0.5: the local error is controlled, the global error is a modest multiple of
  // the tolerance at every tolerance (here 380 to 590), and a round trip returns to the start.
  for (const double tolerance : {1e-6, 1e-9, 1e-12}) {
    CAPTURE(tolerance);
    post::StepControl control;
    control.relative_tolerance = control.absolute_tolerance = tolerance;
    post::AdaptiveRungeKutta<post::DormandPrince54> dopri5(control);
    const Vector4 forward = dopri5.integrate(two_body, 0.0, two_body_start(0.5), 4.0 * std::numbers::pi);
    CHECK((forward - two_body_start(0.5)).norm() < 1000.0 * tolerance);
    const Vector4 back = dopri5.integrate(two_body, 4.0 * std::numbers::pi, forward, 0.0);
    CHECK((back - two_body_start(0.5)).norm() < 5000.0 * tolerance);
  }
}

TEST_CASE("DOPRI5's dense output is fourth order inside each step") {
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-10;
  post::AdaptiveRungeKutta<post::DormandPrince54> dopri5(control);
  double worst = 0.0;
  const double e = 0.0;  // a circle: x(t) = (cos t, sin t)
  dopri5.integrate(two_body, 0.0, two_body_start(e), 2.0 * std::numbers::pi, [&](const auto& step) {
    for (const double theta : {0.25, 0.5, 0.75}) {
      const double t = step.t0 + theta * (step.t1 - step.t0);
      const Vector4 x = step.at(t);
      worst = std::max(worst, std::hypot(x[0] - std::cos(t), x[1] - std::sin(t)));
    }
  });
  CHECK(worst < 1e-8);
  CHECK(worst > 0.0);
}

TEST_CASE("unusable step controls are rejected") {
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 0.0;
  CHECK_THROWS_WITH_AS(post::AdaptiveRungeKutta<post::DormandPrince54>{control}, doctest::Contains("not both 0"),
                       post::InputError);
  control = {};
  control.min_factor = 2.0;
  CHECK_THROWS_AS(post::AdaptiveRungeKutta<post::DormandPrince54>{control}, post::InputError);
}

TEST_CASE("the eighth-order methods converge at their order") {
  // On the circular orbit, whose error is smooth in h and far above rounding at 20 and 40 steps.
  CHECK(measured_order(post::FixedStep<post::CooperVerner8>{}, 20, 0.0) == doctest::Approx(8.0).epsilon(0.05));
  CHECK(measured_order(post::FixedStep<post::Dop853>{}, 20, 0.0) == doctest::Approx(8.0).epsilon(0.05));
  CHECK(measured_order(post::FixedStep<post::Fehlberg78>{}, 20, 0.0) == doctest::Approx(8.0).epsilon(0.05));
}

TEST_CASE("DOP853 and RKF78 close the Arenstorf orbit, with fewer evaluations than DOPRI5 at a tight tolerance") {
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-10;
  post::AdaptiveRungeKutta<post::Dop853> dop853(control);
  post::AdaptiveRungeKutta<post::Fehlberg78> rkf78(control);
  post::AdaptiveRungeKutta<post::DormandPrince54> dopri5(control);
  const Vector4 a = dop853.integrate(arenstorf, 0.0, kArenstorfStart, kArenstorfPeriod);
  const Vector4 b = rkf78.integrate(arenstorf, 0.0, kArenstorfStart, kArenstorfPeriod);
  const Vector4 c = dopri5.integrate(arenstorf, 0.0, kArenstorfStart, kArenstorfPeriod);
  // The orbit is sensitive: the period is closed to about 1e4 times the tolerance.
  for (const Vector4* end : {&a, &b, &c})
    CHECK((*end - kArenstorfStart).head<2>().norm() < 1e-5);
  CHECK(dop853.stats().evaluations < 0.6 * static_cast<double>(dopri5.stats().evaluations));
  CHECK(rkf78.stats().evaluations < 0.6 * static_cast<double>(dopri5.stats().evaluations));
}

TEST_CASE("dense output: DOP853 is seventh order inside its steps, RKF78's Hermite interpolant third") {
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-12;
  const auto worst_error = [&](auto integrator) {
    double worst = 0.0;
    integrator.integrate(two_body, 0.0, two_body_start(0.0), 2.0 * std::numbers::pi, [&](const auto& step) {
      const double t = 0.5 * (step.t0 + step.t1);
      const Vector4 x = step.at(t);
      worst = std::max(worst, std::hypot(x[0] - std::cos(t), x[1] - std::sin(t)));
    });
    return std::pair{worst, integrator.stats().evaluations};
  };
  const auto [dop853_error, dop853_evaluations] = worst_error(post::AdaptiveRungeKutta<post::Dop853>(control));
  CHECK(dop853_error < 1e-10);
  const auto [rkf78_error, rkf78_evaluations] = worst_error(post::AdaptiveRungeKutta<post::Fehlberg78>(control));
  CHECK(rkf78_error < 1e-4);
  CHECK(rkf78_error > 1e3 * dop853_error);
}

TEST_CASE("steps that end where the right-hand side changes piece keep the method's accuracy") {
  // x = (tau, y), tau' = 1, y' = cos tau before tau = 1/3 and 2 cos tau after: a jump in y'.
  using Vector2 = Eigen::Matrix<double, 2, 1>;
  const auto f = [](double, const Vector2& x) { return Vector2(1.0, (x[0] < 1.0 / 3.0 ? 1.0 : 2.0) * std::cos(x[0])); };
  const auto piece = [](double, const Vector2& x) { return x[0] < 1.0 / 3.0; };
  const double exact = std::sin(1.0 / 3.0) + 2.0 * (std::sin(1.0) - std::sin(1.0 / 3.0));
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-12;
  control.initial_step = 0.1;
  post::AdaptiveRungeKutta<post::DormandPrince54> dopri5(control);
  double closest = 1.0;  // the distance of the nearest step end to the jump
  const Vector2 tracked = dopri5.integrate(
      f, 0.0, Vector2(0.0, 0.0), 1.0,
      [&](const auto& step) { closest = std::min(closest, std::abs(step.t1 - 1.0 / 3.0)); }, piece);
  const auto tracked_rejections = dopri5.stats().rejected;
  CHECK(std::abs(tracked[1] - exact) < 1e-10);
  // A step ends at the jump, to rounding, and the step after it goes on at full length.
  CHECK(closest < 1e-15);
  // Without the pieces the controller gropes for the jump with rejected steps.
  dopri5.integrate(f, 0.0, Vector2(0.0, 0.0), 1.0);
  CHECK(dopri5.stats().rejected >= tracked_rejections + 10);
}

TEST_CASE(
    "across a change of piece every integrator's steps are contiguous and their dense output exact to tolerance") {
  // The problem above; each step's dense output at its middle against y(t) = sin t before the
  // jump and sin(1/3) + 2 (sin t - sin(1/3)) after it.
  using Vector2 = Eigen::Matrix<double, 2, 1>;
  const auto f = [](double, const Vector2& x) { return Vector2(1.0, (x[0] < 1.0 / 3.0 ? 1.0 : 2.0) * std::cos(x[0])); };
  const auto piece = [](double, const Vector2& x) { return x[0] < 1.0 / 3.0; };
  const auto exact = [](double t) {
    return t < 1.0 / 3.0 ? std::sin(t) : std::sin(1.0 / 3.0) + 2.0 * (std::sin(t) - std::sin(1.0 / 3.0));
  };
  post::StepControl control;
  control.relative_tolerance = control.absolute_tolerance = 1e-11;
  control.initial_step = 0.1;
  const auto check = [&](auto integrator) {
    double end = 0.0, worst = 0.0;
    std::size_t gaps = 0, steps = 0;
    integrator.integrate(
        f, 0.0, Vector2(0.0, 0.0), 1.0,
        [&](const auto& step) {
          gaps += step.t0 != end;
          end = step.t1;
          ++steps;
          const double middle = 0.5 * (step.t0 + step.t1);
          worst = std::max(worst, std::abs(step.at(middle)[1] - exact(middle)));
        },
        piece);
    CHECK(gaps == 0);
    CHECK(end == 1.0);
    CHECK(steps > 3);
    CHECK(worst < 1e-9);
  };
  check(post::AdaptiveRungeKutta<post::DormandPrince54>(control));
  check(post::AdaptiveRungeKutta<post::Dop853>(control));
  check(post::AdamsPredictorCorrector(control));
}
