// The dual number against the derivatives of its functions in closed form, and flown through the
// whole sample ascent (tables, the 1962 atmosphere, gravity, rockets, throttling to 3 g, pitch
// polynomials, time and depletion events, staging): its gradient of the burnout state with
// respect to the eight pitch rates and the first stage's structure equals symmetric differences
// in double (to 1e-6) and Richardson-extrapolated ones in long double with the events located
// to 1e-10 (to 1e-8: the high-precision reference).

#include <post/core/dual.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <doctest/doctest.h>

#include "../examples/sample_ascent_case.hpp"

namespace {

using D1 = post::Dual<1>;
static_assert(post::Scalar<D1>);

/// The derivative at `x` of `f` flown in `Dual<1>`.
template <class F>
double derivative(const F& f, double x) {
  return f(D1::seeded(x, 0)).d[0];
}

constexpr std::size_t kInputs = 9;
using D9 = post::Dual<kInputs>;
/// The phases whose pitch rates are inputs (Example 1's controls), then the first stage's structure.
constexpr std::array<std::size_t, 8> kPitchPhases{1, 2, 3, 4, 5, 6, 8, 9};

/// The sample ascent with input `i` moved by `delta` (rad/s for a pitch rate, kg for the
/// structure), or seeded in all directions when `T` is the dual number.
template <class T>
std::vector<post::PhaseInput<T, sample_ascent::Models>> phases(std::size_t moved = kInputs, T delta = T(0)) {
  auto phases = sample_ascent::phases<T, sample_ascent::Models>();
  for (std::size_t i = 0; i < kInputs; ++i) {
    T& input = i < 8 ? post::model_if<post::SteeringPolynomial<T>>(*phases[kPitchPhases[i]].pitch)->coefficients[0]
                     : phases[0].stage->structure_mass;
    if constexpr (std::same_as<T, D9>) {
      input = D9::seeded(input.value, i);
    } else {
      if (i == moved) input += delta;
    }
  }
  return phases;
}

/// Burnout altitude, inertial speed, flight-path angle, mass and time.
template <class Variables>
auto burnout(const Variables& b) {
  return std::array{b.altitude, b.inertial_speed, b.inertial_flight_path_angle, b.mass, b.time};
}

/// The symmetric differences of the burnout in input `i` at `h` and `2 h` in the scalar `T`,
/// flown by `simulator` with `options`.
template <class T, class Simulator>
auto differences(const Simulator& simulator, std::size_t i, T h, const post::SimulationOptions& options = {}) {
  const auto flown = [&](T delta) { return burnout(simulator.run(phases<T>(i, delta), options).final.variables); };
  const auto plus = flown(h), minus = flown(-h), plus2 = flown(T(2) * h), minus2 = flown(T(-2) * h);
  std::array<std::array<T, 3>, 5> d{};  // D(h), D(2h), |f(u + h)| per output
  for (std::size_t k = 0; k < d.size(); ++k)
    d[k] = {(plus[k] - minus[k]) / (T(2) * h), (plus2[k] - minus2[k]) / (T(4) * h),
            plus[k] < T(0) ? -plus[k] : plus[k]};
  return d;
}

}  // namespace

TEST_CASE("the dual number's functions have their derivatives in closed form") {
  const double x = 0.37;
  CHECK(derivative([](D1 a) { return sqrt(a); }, x) == doctest::Approx(0.5 / std::sqrt(x)).epsilon(1e-15));
  CHECK(derivative([](D1 a) { return exp(a) * sin(a); }, x) ==
        doctest::Approx(std::exp(x) * (std::sin(x) + std::cos(x))).epsilon(1e-15));
  CHECK(derivative([](D1 a) { return atan2(a * a, D1(1.0) - a); }, x) ==
        doctest::Approx((2.0 * x * (1.0 - x) + x * x) / (std::pow(1.0 - x, 2) + std::pow(x, 4))).epsilon(1e-14));
  CHECK(derivative([](D1 a) { return pow(a, a); }, x) ==
        doctest::Approx(std::pow(x, x) * (std::log(x) + 1.0)).epsilon(1e-14));
  CHECK(derivative([](D1 a) { return pow(a, D1(3.0)); }, 0.0) == 0.0);
  CHECK(derivative([](D1 a) { return asin(a) + acos(a); }, x) == doctest::Approx(0.0));
  CHECK(derivative([](D1 a) { return atanh(tanh(a)); }, x) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(derivative([](D1 a) { return hypot(a, D1(2.0)); }, x) ==
        doctest::Approx(x / std::hypot(x, 2.0)).epsilon(1e-15));
  CHECK(derivative([](D1 a) { return fmod(a * 10.0, D1(1.0)); }, x) == doctest::Approx(10.0));
  // A direction that does not move the argument gives no derivative, even where f' is infinite.
  CHECK(sqrt(D1(0.0)).d[0] == 0.0);
  CHECK(isfinite(sqrt(D1(0.0))));
  CHECK(D1(2.0) < D1(3.0));
  CHECK(static_cast<double>(D1::seeded(4.0, 0)) == 4.0);
}

TEST_CASE("the sample ascent's burnout gradient, flown in dual numbers, equals symmetric differences") {
  const auto dual = sample_ascent::simulator<D9, sample_ascent::Models>().run(phases<D9>());
  REQUIRE(dual.termination.empty());
  const auto exact = burnout(dual.final.variables);
  const auto in_double = sample_ascent::simulator<double, sample_ascent::Models>();
  const auto in_long_double = sample_ascent::simulator<long double, sample_ascent::Models>();
  post::SimulationOptions tight;
  tight.event_tolerance = 1e-10;
  CHECK(burnout(in_double.run(phases<double>()).final.variables)[0] == exact[0].value);
  const auto nominal = phases<double>();
  for (std::size_t i = 0; i < kInputs; ++i) {
    const double u = i < 8
                         ? post::model_if<post::SteeringPolynomial<>>(*nominal[kPitchPhases[i]].pitch)->coefficients[0]
                         : nominal[0].stage->structure_mass;
    const double h = i < 8 ? 2e-6 : 20.0;
    const auto plain = differences<double>(in_double, i, h);
    const auto precise = differences<long double>(in_long_double, i, i < 8 ? 1e-7L : 1.0L, tight);
    for (std::size_t k = 0; k < exact.size(); ++k) {
      const double d = exact[k].d[i];
      // Richardson: (4 D(h) - D(2h)) / 3, error O(h^4).
      const auto in_double_reference = (4.0 * plain[k][0] - plain[k][1]) / 3.0;
      const auto reference = static_cast<double>((4.0L * precise[k][0] - precise[k][1]) / 3.0L);
      INFO("input ", i, ", burnout output ", k, ": dual ", d, ", double differences ", in_double_reference,
           ", long double ", reference);
      // In double, a difference's own rounding (10 ulp of the output over the step) bounds it too;
      // the burnout time is left out there: the event's location to 1e-8 of its criterion in each
      // run moves it by some 1e-5 of its derivative over these steps.
      const double noise = 10.0 * std::numeric_limits<double>::epsilon() * plain[k][2] / h;
      if (k != 4) CHECK(std::abs(d - in_double_reference) <= 1e-6 * std::abs(in_double_reference) + noise);
      // In long double, to 1e-8, or 1e-11 of the output over the input where the derivative is 0
      // (the burnout mass, the structure left when the propellant runs out).
      CHECK(std::abs(d - reference) <= 1e-8 * std::abs(reference) + 1e-11 * precise[k][2] / std::abs(u));
    }
  }
}
