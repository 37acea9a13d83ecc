// The NESC 6-DOF verification check-cases (NASA/TM-2015-218675) against the seven tools'
// agreement at 30 s as ../shared/reference/nesc-6dof-check-cases.md gives it: the tolerances are
// the figures' last digit (half a unit of it) or the tools' spread where the file gives one.

#include <cmath>

#include <doctest/doctest.h>

#include "../../examples/nesc_check_cases_case.hpp"

namespace {

/// |value - expected| <= tolerance, with the numbers in the message.
void near(double value, double expected, double tolerance) {
  CAPTURE(value);
  CAPTURE(expected);
  CHECK(std::abs(value - expected) <= tolerance);
}

}  // namespace

TEST_CASE("case 1, dropped sphere: gravitation from GM and J2 and the translational equations") {
  const auto flown = example::nesc::fly(1);
  const auto& end = flown.points.back();
  REQUIRE(end.time_s == doctest::Approx(30.0));
  REQUIRE(flown.points.size() == 301);
  near(end.altitude_ft, 15598.9, 0.05 + 0.002);
  near(end.v_down_fps, 960.293, 0.0005);
  near(end.v_east_fps, 2.101, 0.0005);
  near(end.longitude_deg, 5.7455e-5, 5e-10);
  near(end.roll_deg, -0.1254, 5e-5);  // the Earth turns under a body that does not rotate
  near(end.mach, 0.9103, 5e-5);
}

TEST_CASE("case 2, tumbling brick: the rotational equations within the majority's 0.003 deg/s and 0.003 deg") {
  const auto flown = example::nesc::fly(2);
  const auto& end = flown.points.back();
  near(end.p_deg_s, 12.618, 0.003);
  near(end.q_deg_s, -17.397, 0.003);
  near(end.r_deg_s, 31.120, 0.003);
  near(end.yaw_deg, -4.289, 0.003);
  near(end.pitch_deg, -3.820, 0.003);
  near(end.roll_deg, -56.151, 0.003);
  // Torque-free: |H| and the kinetic energy as the file gives them, and constant to 1e-9.
  near(flown.angular_momentum_start, 4.35901e-3, 5e-9);
  near(flown.rotational_energy_start, 1.39348e-3, 5e-9);
  CHECK(std::abs(flown.angular_momentum_end / flown.angular_momentum_start - 1.0) < 1e-9);
  CHECK(std::abs(flown.rotational_energy_end / flown.rotational_energy_start - 1.0) < 1e-9);
  // Its translation is case 1's: the rotation does not touch it without aerodynamics.
  const auto dropped = example::nesc::fly(1).points.back();
  CHECK(end.altitude_ft == doctest::Approx(dropped.altitude_ft).epsilon(1e-12));
}

TEST_CASE("case 6, sphere with drag over the turning ellipsoid: inside the tools' spread") {
  const auto flown = example::nesc::fly(6);
  const auto& end = flown.points.back();
  CHECK(end.altitude_ft >= 16283.8);
  CHECK(end.altitude_ft <= 16284.7);
  CHECK(end.v_down_fps >= 863.97);
  CHECK(end.v_down_fps <= 864.11);
  near(end.v_east_fps, 1.843, 0.0005);
  near(end.mach, 0.8212, 5e-5);
  near(end.roll_deg, -0.1254, 5e-5);
}

TEST_CASE("case 3, damped brick: the damping moments only take energy out") {
  const auto flown = example::nesc::fly(3);
  CHECK(flown.rotational_energy_end < 1e-6 * flown.rotational_energy_start);
  for (std::size_t i = 1; i < flown.points.size(); ++i) {
    const auto& a = flown.points[i - 1];
    const auto& b = flown.points[i];
    // p, q, r relative to the inertial frame include the Earth's rate, 0.0042 deg/s, undamped.
    CHECK(b.p_deg_s * b.p_deg_s + b.q_deg_s * b.q_deg_s + b.r_deg_s * b.r_deg_s <=
          a.p_deg_s * a.p_deg_s + a.q_deg_s * a.q_deg_s + a.r_deg_s * a.r_deg_s + 1e-9);
  }
}

TEST_CASE("the cases are defined 1 to 10, and another number is refused") {
  for (int k = example::nesc::kFirstCase; k <= example::nesc::kLastCase; ++k) {
    CAPTURE(k);
    CHECK(example::nesc::fly(k).points.size() == 301);
  }
  CHECK_THROWS_WITH(example::nesc::fly(11), doctest::Contains("no NESC check-case 11"));
}
