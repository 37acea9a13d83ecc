// sample_ascent: POST's sample case, a Space-Shuttle-type two-stage ascent, flown with the
// converged pitch rates of the seed's Example 1 (examples/sample_ascent_case.hpp).
//
// Without arguments it prints the state at t = 0 and 15 s in POST's English units, the event
// table and the burnout state, writes a profile (CSV) and plots (PNG) into the output folder.
// With --json it prints one JSON object: the event table and the burnout state.

#include <post/core/units.hpp>
#include <post/io/print_block.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "example_output.hpp"
#include "sample_ascent_case.hpp"

namespace {

using post::Dimension;
using post::UnitSystem;

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

double english(double si, Dimension dimension) {
  return post::from_si(si, dimension, UnitSystem::english);
}

void print_state(const char* label, const post::TrajectorySample<>& s) {
  const auto& v = s.variables;
  const auto& r = s.state.position;
  const auto& u = s.state.velocity;
  std::printf("%s\n  weight %.2f lb, altitude %.6f ft, Mach %.9f, dynamic pressure %.7f lb/ft^2\n", label,
              english(v.weight, Dimension::weight), english(v.altitude, Dimension::length), v.mach,
              english(v.dynamic_pressure, Dimension::pressure));
  std::printf("  position ECI (%.8e, %.8e, %.8e) ft\n  velocity ECI (%.8e, %.8e, %.8e) ft/s\n",
              english(r.x(), Dimension::length), english(r.y(), Dimension::length), english(r.z(), Dimension::length),
              english(u.x(), Dimension::speed), english(u.y(), Dimension::speed), english(u.z(), Dimension::speed));
  std::printf("  thrust %.2f lbf, sensed acceleration %.7f ft/s^2, throttle %.6f\n",
              english(v.thrust, Dimension::weight), english(v.sensed_acceleration, Dimension::acceleration),
              v.throttle);
}

const post::TrajectorySample<>& at_time(const post::SimulationResult<>& result, double time) {
  for (const auto& s : result.samples)
    if (std::abs(s.variables.time - time) < 1e-9) return s;
  throw std::runtime_error("no sample at t = " + std::to_string(time) + " s");
}

void print_json(const post::SimulationResult<>& result) {
  std::cout << "{\"events\": [";
  for (std::size_t i = 0; i < result.events.size(); ++i) {
    const auto& e = result.events[i].after.variables;
    std::cout << (i ? ", " : "") << "{\"time_s\": " << example::shortest(e.time) << ", \"name\": \"phase "
              << result.events[i].name
              << "\", \"weight_lb\": " << example::shortest(english(e.weight, Dimension::weight))
              << ", \"altitude_ft\": " << example::shortest(english(e.altitude, Dimension::length)) << '}';
  }
  const auto& b = result.final.variables;
  std::cout << "],\n \"burnout\": {\"time_s\": " << example::shortest(b.time)
            << ", \"weight_lb\": " << example::shortest(english(b.weight, Dimension::weight))
            << ", \"altitude_ft\": " << example::shortest(english(b.altitude, Dimension::length))
            << ", \"inertial_velocity_fps\": " << example::shortest(english(b.inertial_speed, Dimension::speed))
            << ", \"inertial_flight_path_deg\": " << example::shortest(b.inertial_flight_path_angle * kDegreesPerRadian)
            << ", \"geocentric_latitude_deg\": " << example::shortest(b.geocentric_latitude * kDegreesPerRadian)
            << ", \"longitude_deg\": " << example::shortest(b.longitude * kDegreesPerRadian) << "}}\n";
}

int write_outputs(const post::SimulationResult<>& result, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  example::write_reported(folder / "profile.csv", [&](std::ostream& csv) {
    post::write_profile(csv, result,
                        {.variables = {"time", "altitude", "inertial_speed", "relative_speed", "mach",
                                       "dynamic_pressure", "throttle", "weight", "pitch", "angle_of_attack"}});
  });
  example::write_checked(folder / "sample_ascent.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,1000 font ',11'\nset output 'sample_ascent.png'\n"
              "set datafile separator ','\nset grid\nset key off\nset xlabel 'time, s'\n"
              "set multiplot layout 2,2 title 'POST sample ascent (Example 1 pitch rates)'\n"
              "set ylabel 'altitude, ft'\nplot 'profile.csv' every ::1 using 1:2 with lines lw 2\n"
              "set ylabel 'inertial velocity, ft/s'\nplot 'profile.csv' every ::1 using 1:3 with lines lw 2\n"
              "set ylabel 'dynamic pressure, lb/ft^2'\nplot 'profile.csv' every ::1 using 1:6 with lines lw 2\n"
              "set ylabel 'throttle'\nset yrange [0:1.05]\nplot 'profile.csv' every ::1 using 1:7 with steps lw 2\n"
              "unset multiplot\n";
  });
  return example::draw(folder, "sample_ascent.gp", "sample_ascent.png");
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "sample_ascent_output"};
  const auto stop =
      example::parse(argc, argv, "sample_ascent",
                     "usage: sample_ascent [--output-dir DIR] | --json\n"
                     "Flies POST's sample ascent; writes DIR/profile.csv and DIR/sample_ascent.png\n"
                     "(DIR defaults to sample_ascent_output), or prints the events and burnout as JSON.\n",
                     line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const auto result = sample_ascent::simulator().run(sample_ascent::phases());
    if (line.json) {
      print_json(result);
      return 0;
    }
    print_state("t = 0 s", at_time(result, 0.0));
    print_state("t = 15 s", at_time(result, 15.0));
    std::cout << "\nprint block (every 50 s and at both sides of each event, English units):\n";
    post::write_print_block(
        std::cout, result,
        {.variables = {"TIME", "ALTITO", "VELI", "GAMMAI", "DYNP", "WEIGHT", "throttle"}, .interval = 50.0});
    std::cout << "\nphases:\n";
    post::write_phase_summary(std::cout, result);
    const auto& b = result.final.variables;
    std::printf(
        "\nburnout at t = %.4f s: altitude %.1f ft, inertial velocity %.2f ft/s, flight path %.4f deg, "
        "weight %.1f lb\n",
        b.time, english(b.altitude, Dimension::length), english(b.inertial_speed, Dimension::speed),
        b.inertial_flight_path_angle * kDegreesPerRadian, english(b.weight, Dimension::weight));
    return write_outputs(result, line.folder);
  } catch (const std::exception& error) {
    std::cerr << "sample_ascent: " << error.what() << '\n';
    return 1;
  }
}
