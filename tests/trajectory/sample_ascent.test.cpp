// POST's sample ascent (the seed's Example 1) against POST's own printout and its optimum.

#include <post/core/units.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../examples/sample_ascent_case.hpp"
#include "support/approx.hpp"

using post::Dimension;
using post::UnitSystem;
using post::test::relative_error;

namespace {

double si(double english, Dimension d) {
  return post::to_si(english, d, UnitSystem::english);
}

const post::SimulationResult<>& flight() {
  static const post::SimulationResult<> kFlight = sample_ascent::simulator().run(sample_ascent::phases());
  return kFlight;
}

const post::TrajectorySample<>& at(double time) {
  for (const auto& s : flight().samples)
    if (s.variables.time == time) return s;
  FAIL("no sample at t = " << time);
  return flight().samples.front();
}

struct Printout {
  double weight_lb;
  Eigen::Vector3d position_ft, velocity_fps;
  double altitude_ft, mach, dynamic_pressure_psf, thrust_lbf, sensed_fps2;
};

void check(const post::TrajectorySample<>& s, const Printout& p) {
  const auto& v = s.variables;
  const Eigen::Vector3d r = s.state.position.components() / 0.3048;
  const Eigen::Vector3d u = s.state.velocity.components() / 0.3048;
  // Weight to 1e-6, position to 1e-7, velocity to 1e-5 (relative to the vector's magnitude, and
  // per component where it is not zero): the issue asks 1e-6 and 1e-5 of a faithful re-creation.
  CHECK(relative_error(v.weight, si(p.weight_lb, Dimension::weight)) < 1e-6);
  // 1e-7 of |r| is 2 ft, a tenth of a percent of the 20 000 ft flown in 15 s (measured: 1e-8).
  CHECK((r - p.position_ft).norm() / p.position_ft.norm() < 1e-7);
  CHECK((u - p.velocity_fps).norm() / p.velocity_fps.norm() < 1e-5);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(relative_error(r[i], p.position_ft[i]) < 1e-7);
    if (p.velocity_fps[i] != 0.0) CHECK(relative_error(u[i], p.velocity_fps[i]) < 1e-5);
  }
  CHECK(relative_error(v.thrust, si(p.thrust_lbf, Dimension::weight)) < 1e-6);
  CHECK(relative_error(v.sensed_acceleration, si(p.sensed_fps2, Dimension::acceleration)) < 1e-5);
  if (p.altitude_ft > 1.0) {
    CHECK(relative_error(v.altitude, si(p.altitude_ft, Dimension::length)) < 1e-5);
    CHECK(relative_error(v.mach, p.mach) < 1e-5);
    CHECK(relative_error(v.dynamic_pressure, si(p.dynamic_pressure_psf, Dimension::pressure)) < 1e-5);
  }
}

}  // namespace

TEST_CASE("the sample ascent matches POST's printout at t = 0 and t = 15 s") {
  // ../shared/reference/post-sample-ascent.md. POST prints weight in lb (pound-mass times g0 in
  // pound-force), so the weight compares as mass.
  check(at(0.0), {4033281.12,
                  {3.00354800e6, -1.81429627e7, 9.98490063e6},
                  {1.32300480e3, 2.19022024e2, 0.0},
                  -4.77e-7,
                  0.0,
                  0.0,
                  4979979.64,
                  39.7259353});
  // The transcribed y position at 15 s, -1.81404764e7 ft, is inconsistent with POST's own
  // altitude (it gives 931.58 ft, not the printed 933.310129 ft); with the digit 8 for 6,
  // -1.81404784e7 ft, the printed position gives 933.318 ft. The corrected value is used.
  check(at(15.0), {3846310.74,
                   {3.02352433e6, -1.81404784e7, 9.98534136e6},
                   {1.34110394e3, 1.07998292e2, 6.10765341e1},
                   933.310129,
                   0.116179831,
                   19.3297185,
                   4996348.38,
                   41.6607773});
}

TEST_CASE("with POST's optimal pitch rates the ascent reaches POST's burnout targets") {
  // Example 1's constraints at burnout, met by POST's converged solution: h = 303 805 ft,
  // V_I = 25 853 ft/s, gamma_I = 0; its burnout weight converged to 310 300 lb (seed Table 13,
  // printed to 4 digits). Measured here: h 304 215 ft (+1.35e-3: POST's throttling and event
  // details are not all public), V_I 25 852.5 ft/s, gamma_I 0.003 deg, W 310 281 lb.
  const auto& burnout = flight().final.variables;
  CHECK(relative_error(burnout.altitude, si(303805.0, Dimension::length)) < 2e-3);
  CHECK(relative_error(burnout.inertial_speed, si(25853.0, Dimension::speed)) < 1e-4);
  CHECK(std::abs(burnout.inertial_flight_path_angle) < 0.01 * std::numbers::pi / 180.0);
  CHECK(relative_error(burnout.weight, si(310300.0, Dimension::weight)) < 2e-4);
  CHECK(burnout.propellant_mass == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(flight().events.size() == 10);
}

TEST_CASE("a rerun from a phase's start equals the full run to the last bit") {
  const auto simulator = sample_ascent::simulator();
  auto phases = sample_ascent::phases();
  const auto same = simulator.rerun_from(flight(), 5, phases);
  CHECK(same.final.state.position == flight().final.state.position);
  CHECK(same.final.state.velocity == flight().final.state.velocity);
  CHECK(same.final.state.mass == flight().final.state.mass);
  CHECK(same.samples.size() == flight().samples.size());
  CHECK(same.events.size() == flight().events.size());
  // A control that enters at phase 6 (its pitch rate): restart there instead of from the pad.
  phases[5].pitch = sample_ascent::pitch_rates(-0.29, 0.0, 0.0);
  const auto full = simulator.run(phases);
  const auto restarted = simulator.rerun_from(flight(), 5, phases);
  CHECK(restarted.final.state.position == full.final.state.position);
  CHECK(restarted.final.state.velocity == full.final.state.velocity);
  CHECK(restarted.final.variables.time == full.final.variables.time);
  CHECK(!(full.final.state.position == flight().final.state.position));
  CHECK_THROWS_AS(simulator.rerun_from(flight(), 11, phases), post::InputError);
}

TEST_CASE("the sample ascent in long double agrees with double to 1e-9 at burnout") {
  // The same inputs, every operation of the simulator in long double: the double run's rounding
  // (about 1e-16 per step over some 200 steps and ten event iterations) is the difference.
  const auto wide = sample_ascent::simulator<long double>().run(sample_ascent::phases<long double>());
  const auto& narrow = flight().final;
  const auto& burnout = wide.final;
  const auto close = [](long double a, double b) {
    return std::abs(static_cast<double>(a) - b) <= 1e-9 * std::max(1.0, std::abs(b));
  };
  CHECK(wide.samples.size() == flight().samples.size());
  CHECK(wide.events.size() == flight().events.size());
  CHECK(close(burnout.variables.time, narrow.variables.time));
  CHECK(close(burnout.state.mass, narrow.state.mass));
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(close(burnout.state.position[i], narrow.state.position[i]));
    CHECK(close(burnout.state.velocity[i], narrow.state.velocity[i]));
  }
  CHECK(close(burnout.variables.altitude, narrow.variables.altitude));
  CHECK(close(burnout.variables.inertial_speed, narrow.variables.inertial_speed));
  CHECK(close(burnout.variables.inertial_flight_path_angle, narrow.variables.inertial_flight_path_angle));
  // Not the double run itself: the long double one carries more digits.
  CHECK(burnout.state.position[0] != static_cast<long double>(narrow.state.position[0]));
}

TEST_CASE("the statically composed sample ascent flies the general simulator's trajectory to the bit") {
  // The model set of the case alone (rockets, lift/drag tables, polynomial steering, RK4) leaves
  // no dispatch in the equations; the arithmetic is the general simulator's.
  const auto fixed = sample_ascent::simulator<double, sample_ascent::Models>().run(
      sample_ascent::phases<double, sample_ascent::Models>());
  REQUIRE(fixed.samples.size() == flight().samples.size());
  for (std::size_t k = 0; k < fixed.samples.size(); ++k) {
    const auto& a = fixed.samples[k];
    const auto& b = flight().samples[k];
    CAPTURE(k);
    CHECK(a.state.position == b.state.position);
    CHECK(a.state.velocity == b.state.velocity);
    CHECK(a.state.mass == b.state.mass);
    for (const auto& info : post::kFlightVariableInfo<>) {
      CAPTURE(info.name);
      if (std::isnan(b.variables.*info.field)) {
        CHECK(std::isnan(a.variables.*info.field));
      } else {
        CHECK(a.variables.*info.field == b.variables.*info.field);
      }
    }
  }
  CHECK(fixed.events.size() == flight().events.size());
}
