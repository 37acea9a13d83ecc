// sixdof_entry: the seed's Example 6, the Space Shuttle entry as a closed-loop 6DOF simulation
// from Figure 39's deck to the terminal area, its guidance flown by an entry autopilot through
// the elevons and the aft yaw jets (sixdof_entry_case.hpp). Prints the start and the end, the
// autopilot's tracking, the 3DOF trajectory of the same guidance, and its speed as a multiple of real time (6D POST ran
// about 3x real time on a CDC 6500); writes the history as CSV, the end as JSON, and plots of the attitude, the rates
// and the commands. --json prints the end state as one JSON object.
//   sixdof_entry [--json] [--output-dir DIR]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "example_output.hpp"
#include "sixdof_entry_case.hpp"

namespace {

const char* kUsage =
    "usage: sixdof_entry [--json] [--output-dir DIR]\n"
    "  The seed's Example 6: 6DOF Space Shuttle entry from Figure 39's deck to 2500 ft/s.\n"
    "  --json        print the end state as one JSON object\n"
    "  --output-dir  where entry.csv, final.json and entry.png go (default sixdof_entry_output)\n";

using example::sixdof_entry::Point;

struct Field {
  const char* key;
  double Point::*value;
};

constexpr Field kFields[] = {{"time_s", &Point::time_s},
                             {"altitude_ft", &Point::altitude_ft},
                             {"relative_speed_fps", &Point::relative_speed_fps},
                             {"mach", &Point::mach},
                             {"dynamic_pressure_psf", &Point::dynamic_pressure_psf},
                             {"latitude_deg", &Point::latitude_deg},
                             {"longitude_deg", &Point::longitude_deg},
                             {"alpha_deg", &Point::alpha_deg},
                             {"alpha_command_deg", &Point::alpha_command_deg},
                             {"sideslip_deg", &Point::sideslip_deg},
                             {"bank_deg", &Point::bank_deg},
                             {"bank_command_deg", &Point::bank_command_deg},
                             {"p_deg_s", &Point::p_deg_s},
                             {"q_deg_s", &Point::q_deg_s},
                             {"r_deg_s", &Point::r_deg_s},
                             {"attitude_error_deg", &Point::attitude_error_deg},
                             {"elevator_deg", &Point::elevator_deg},
                             {"aileron_deg", &Point::aileron_deg},
                             {"yaw_jet_thrust_lbf", &Point::yaw_jet_thrust_lbf},
                             {"weight_lb", &Point::weight_lb}};

void write_point(std::ostream& out, const Point& p, double real_time_factor) {
  out << '{';
  for (const Field& f : kFields)
    out << '"' << f.key << "\": " << example::shortest(p.*f.value) << ", ";
  out << "\"real_time_factor\": " << example::shortest(real_time_factor) << "}\n";
}

void write_history(std::ostream& out, const example::sixdof_entry::Flight& flight) {
  for (std::size_t i = 0; i < std::size(kFields); ++i)
    out << (i ? "," : "") << kFields[i].key;
  out << '\n';
  for (const Point& p : flight.points) {
    for (std::size_t i = 0; i < std::size(kFields); ++i)
      out << (i ? "," : "") << example::shortest(p.*kFields[i].value);
    out << '\n';
  }
}

void print_point(const char* label, const Point& p) {
  std::printf("%-6s t %7.2f s  altitude %9.1f ft  speed %7.1f ft/s  Mach %5.2f  q %6.1f lb/ft^2\n", label, p.time_s,
              p.altitude_ft, p.relative_speed_fps, p.mach, p.dynamic_pressure_psf);
  std::printf(
      "       latitude %.4f  longitude %.4f deg  alpha %.2f (command %.2f)  bank %.2f (command %.2f)  "
      "sideslip %.3f deg\n",
      p.latitude_deg, p.longitude_deg, p.alpha_deg, p.alpha_command_deg, p.bank_deg, p.bank_command_deg,
      p.sideslip_deg);
}

/// The autopilot's tracking after the start's transient (10 s): the largest and the mean
/// attitude error, and the largest angle-of-attack and bank departures from their commands.
void print_tracking(const example::sixdof_entry::Flight& flight) {
  double largest = 0.0, sum = 0.0, alpha = 0.0, bank = 0.0;
  int n = 0;
  for (const Point& p : flight.points) {
    if (p.time_s < example::sixdof_entry::kStartTime + 10.0) continue;
    largest = std::max(largest, p.attitude_error_deg);
    sum += p.attitude_error_deg;
    alpha = std::max(alpha, std::abs(p.alpha_deg - p.alpha_command_deg));
    bank = std::max(bank, std::abs(p.bank_deg - p.bank_command_deg));
    ++n;
  }
  std::printf(
      "tracking after 10 s: attitude error mean %.3f deg, largest %.3f deg; |alpha - command| up to %.3f deg, "
      "|bank - command| up to %.3f deg (largest in the reversals)\n",
      n ? sum / n : 0.0, largest, alpha, bank);
}

const char* kPlot =
    "set terminal pngcairo size 1500,1000 font ',10'\nset output 'entry.png'\nset datafile separator ','\n"
    "set key autotitle columnhead noenhanced\nset multiplot layout 2,3 title 'Space Shuttle entry, 6DOF (seed Example "
    "6)'\n"
    "set xlabel 'time, s'\nset ylabel 'deg'\nset title 'angle of attack and bank'\n"
    "plot 'entry.csv' using 1:8 with lines, '' using 1:9 with lines dt 2, '' using 1:11 with lines, "
    "'' using 1:12 with lines dt 2\n"
    "set title 'body rates'\nset ylabel 'deg/s'\n"
    "plot 'entry.csv' using 1:13 with lines, '' using 1:14 with lines, '' using 1:15 with lines\n"
    "set title 'attitude error and sideslip'\nset ylabel 'deg'\n"
    "plot 'entry.csv' using 1:16 with lines, '' using 1:10 with lines\n"
    "set title 'elevons'\nplot 'entry.csv' using 1:17 with lines, '' using 1:18 with lines\n"
    "set title 'aft yaw jets (+ yaw right)'\nset ylabel 'lbf'\nplot 'entry.csv' using 1:19 with steps\n"
    "set title 'altitude against speed'\nset xlabel 'relative speed, ft/s'\nset ylabel 'altitude, ft'\n"
    "plot 'entry.csv' using 3:2 with lines\n"
    "unset multiplot\n";

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line;
  line.folder = "sixdof_entry_output";
  const auto none = [](const std::string&, const auto&) { return false; };
  if (const auto status = example::parse(argc, argv, "sixdof_entry", kUsage, line, none)) return *status;
  try {
    const auto begin = std::chrono::steady_clock::now();
    const example::sixdof_entry::Flight flight = example::sixdof_entry::fly();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const Point& start = flight.points.front();
    const Point& end = flight.points.back();
    const double real_time_factor = (end.time_s - start.time_s) / wall;
    if (line.json) {
      write_point(std::cout, end, real_time_factor);
      return 0;
    }
    print_point("start", start);
    print_point("end", end);
    print_tracking(flight);
    const Point steered = example::sixdof_entry::fly_steered().points.back();
    std::printf(
        "3DOF, the same guidance flown exactly: end at t %.2f s, %.1f ft, latitude %.4f, longitude %.4f deg; "
        "6DOF - 3DOF: %+.2f s, %+.1f ft, %+.4f deg, %+.4f deg\n",
        steered.time_s, steered.altitude_ft, steered.latitude_deg, steered.longitude_deg, end.time_s - steered.time_s,
        end.altitude_ft - steered.altitude_ft, end.latitude_deg - steered.latitude_deg,
        end.longitude_deg - steered.longitude_deg);
    std::printf("%.1f s of flight in %.3f s: %.0f times real time (%ld evaluations; 6D POST: about 3 times)\n",
                end.time_s - start.time_s, wall, real_time_factor, flight.evaluations);
    std::filesystem::create_directories(line.folder);
    example::write_reported(line.folder / "final.json",
                            [&](std::ostream& out) { write_point(out, end, real_time_factor); });
    example::write_reported(
        line.folder / "entry.csv", [&](std::ostream& out) { write_history(out, flight); }, " (every 0.5 s)");
    example::write_checked(line.folder / "entry.gp", [](std::ostream& script) { script << kPlot; });
    return example::draw(line.folder, "entry.gp", "entry.png");
  } catch (const std::exception& error) {
    std::cerr << "sixdof_entry: " << error.what() << '\n';
    return 1;
  }
}
