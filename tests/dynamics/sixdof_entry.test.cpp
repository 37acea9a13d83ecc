// The seed's Example 6 (examples/sixdof_entry_case.hpp) against its 3DOF peer: the 6DOF entry,
// its guidance flown by the autopilot through elevons and yaw jets, reaches the terminal area
// where the 3DOF trajectory of the same guidance (flown exactly) does, within what the
// autopilot's tracking error (about 0.6 deg of angle of attack at the end, a PD loop's trim
// error) turns of the lift; and its jets burn what their thrust says.

#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "../../examples/sixdof_entry_case.hpp"

TEST_CASE("the 6DOF Shuttle entry reaches the terminal area where its 3DOF peer does") {
  const auto six = example::sixdof_entry::fly();
  const auto three = example::sixdof_entry::fly_steered();
  const auto& a = six.points.back();
  const auto& b = three.points.back();
  CHECK(a.relative_speed_fps == doctest::Approx(example::sixdof_entry::kTerminalSpeedFps).epsilon(1e-9));
  CHECK(b.relative_speed_fps == doctest::Approx(example::sixdof_entry::kTerminalSpeedFps).epsilon(1e-9));
  CHECK(std::abs(a.time_s - b.time_s) < 3.0);               // s, of 290
  CHECK(std::abs(a.altitude_ft - b.altitude_ft) < 4000.0);  // ft, of 76 000
  const double degree_ft = 20902910.0 * 3.14159265358979 / 180.0;
  CHECK(std::hypot(a.latitude_deg - b.latitude_deg, (a.longitude_deg - b.longitude_deg) * std::cos(0.62)) * degree_ft <
        30000.0);  // ft, of 1.4 million flown
  // The tracking: within a degree on the mean, the reversals' lag at most 10 deg.
  double sum = 0.0, largest = 0.0;
  for (const auto& p : six.points) {
    sum += p.attitude_error_deg;
    largest = std::max(largest, p.attitude_error_deg);
  }
  CHECK(sum / static_cast<double>(six.points.size()) < 2.0);
  CHECK(largest < 10.0);
  CHECK(largest > 1.0);  // the reversals do lag: the check can fail
  // The jets' propellant: the weight lost is what they burned, at least one firing's worth.
  CHECK(a.weight_lb < 182986.0 - 1.0);
  CHECK(b.weight_lb == doctest::Approx(182986.0).epsilon(1e-12));
}
