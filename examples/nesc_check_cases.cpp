// nesc_check_cases: the NESC 6-DOF verification check-cases 1-10 (NASA/TM-2015-218675) flown by
// the rigid-body simulator: the state at 30 s of each case printed beside the seven tools'
// agreement where ../shared/reference/nesc-6dof-check-cases.md gives it, the time histories
// written as CSV and plotted. --json prints a list of objects, one per case, at t = 30 s.
//   nesc_check_cases [--json] [--output-dir DIR]

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "example_output.hpp"
#include "nesc_check_cases_case.hpp"

namespace {

const char* kUsage =
    "usage: nesc_check_cases [--json] [--output-dir DIR]\n"
    "  The NESC 6-DOF check-cases 1-10 (sphere and brick over the WGS-84 and round Earths), 30 s each.\n"
    "  --json        print a list of JSON objects, one per case, at t = 30 s\n"
    "  --output-dir  where cases.csv, final.json and the plots go (default nesc_check_cases_output)\n";

using example::nesc::Point;

struct Field {
  const char* key;
  double Point::*value;
};

constexpr Field kFields[] = {{"time_s", &Point::time_s},
                             {"altitude_ft", &Point::altitude_ft},
                             {"latitude_deg", &Point::latitude_deg},
                             {"longitude_deg", &Point::longitude_deg},
                             {"v_north_fps", &Point::v_north_fps},
                             {"v_east_fps", &Point::v_east_fps},
                             {"v_down_fps", &Point::v_down_fps},
                             {"p_deg_s", &Point::p_deg_s},
                             {"q_deg_s", &Point::q_deg_s},
                             {"r_deg_s", &Point::r_deg_s},
                             {"yaw_deg", &Point::yaw_deg},
                             {"pitch_deg", &Point::pitch_deg},
                             {"roll_deg", &Point::roll_deg},
                             {"mach", &Point::mach}};

void write_final(std::ostream& out, const std::vector<example::nesc::Case>& cases) {
  out << '[';
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Point& end = cases[i].points.back();
    out << (i ? ",\n " : "") << "{\"case\": " << cases[i].number;
    for (const Field& f : kFields)
      out << ", \"" << f.key << "\": " << example::shortest(end.*f.value);
    out << '}';
  }
  out << "]\n";
}

void write_histories(std::ostream& out, const std::vector<example::nesc::Case>& cases) {
  out << "case";
  for (const Field& f : kFields)
    out << ',' << f.key;
  out << '\n';
  for (const auto& c : cases) {
    for (const Point& p : c.points) {
      out << c.number;
      for (const Field& f : kFields)
        out << ',' << example::shortest(p.*f.value);
      out << '\n';
    }
  }
}

/// The tools' agreement at 30 s (the reference file), for the cases it gives.
void print_reference(int number) {
  switch (number) {
    case 1:
      std::printf(
          "    tools: altitude 15598.9 ft, v_down 960.293 ft/s, v_east 2.101 ft/s, roll -0.1254 deg, "
          "Mach 0.9103\n");
      break;
    case 2:
      std::printf(
          "    tools: p q r 12.618 -17.397 31.120 deg/s, yaw pitch roll -4.289 -3.820 -56.151 deg; "
          "|H| 4.35901e-3 slug ft^2/s, energy 1.39348e-3 ft lbf\n");
      break;
    case 6:
      std::printf(
          "    tools: altitude 16283.8-16284.7 ft, v_down 863.97-864.11 ft/s, v_east 1.843 ft/s, "
          "Mach 0.8212, roll -0.1254 deg\n");
      break;
    default:
      break;
  }
}

void print(const example::nesc::Case& c) {
  const Point& e = c.points.back();
  std::printf("case %2d  %s\n", c.number, c.title.c_str());
  std::printf("    t %.1f s  altitude %.3f ft  latitude %.6g deg  longitude %.6g deg  Mach %.5f\n", e.time_s,
              e.altitude_ft, e.latitude_deg, e.longitude_deg, e.mach);
  std::printf("    v north east down %.4f %.4f %.4f ft/s  p q r %.4f %.4f %.4f deg/s\n", e.v_north_fps, e.v_east_fps,
              e.v_down_fps, e.p_deg_s, e.q_deg_s, e.r_deg_s);
  std::printf("    yaw pitch roll %.4f %.4f %.4f deg  |H| %.6e -> %.6e slug ft^2/s  energy %.6e -> %.6e ft lbf\n",
              e.yaw_deg, e.pitch_deg, e.roll_deg, c.angular_momentum_start, c.angular_momentum_end,
              c.rotational_energy_start, c.rotational_energy_end);
  print_reference(c.number);
}

const char* kPlot =
    "set terminal pngcairo size 1500,1000 font ',10'\nset output 'cases.png'\nset datafile separator ','\n"
    "set multiplot layout 2,3 title 'NESC 6-DOF check-cases 1-10 (post rigid body)'\nset xlabel 'time, s'\n"
    "set ylabel 'altitude, ft'\n"
    "plot for [k=1:10] 'cases.csv' using 2:($1==k ? $3 : 1/0) with lines title sprintf('case %d', k)\n"
    "set ylabel 'body rates, deg/s'\nset title 'case 2: tumbling brick'\n"
    "plot for [c=9:11] 'cases.csv' using 2:($1==2 ? column(c) : 1/0) with lines title word('p q r', c-8)\n"
    "set title 'case 3: tumbling brick, damped'\n"
    "plot for [c=9:11] 'cases.csv' using 2:($1==3 ? column(c) : 1/0) with lines title word('p q r', c-8)\n"
    "unset title\nset ylabel 'down speed, ft/s'\n"
    "plot for [k=1:10] 'cases.csv' using 2:($1==k ? $8 : 1/0) with lines title sprintf('case %d', k)\n"
    "set ylabel 'Euler angles from north-east-down, deg'\nset title 'case 2'\n"
    "plot for [c=12:14] 'cases.csv' using 2:($1==2 ? column(c) : 1/0) with lines title word('yaw pitch roll', c-11)\n"
    "set title 'case 3'\n"
    "plot for [c=12:14] 'cases.csv' using 2:($1==3 ? column(c) : 1/0) with lines title word('yaw pitch roll', c-11)\n"
    "unset multiplot\n";

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line;
  line.folder = "nesc_check_cases_output";
  const auto none = [](const std::string&, const auto&) { return false; };
  if (const auto status = example::parse(argc, argv, "nesc_check_cases", kUsage, line, none)) return *status;
  try {
    std::vector<example::nesc::Case> cases;
    for (int k = example::nesc::kFirstCase; k <= example::nesc::kLastCase; ++k)
      cases.push_back(example::nesc::fly(k));
    if (line.json) {
      write_final(std::cout, cases);
      return 0;
    }
    for (const auto& c : cases)
      print(c);
    std::filesystem::create_directories(line.folder);
    example::write_reported(line.folder / "final.json", [&](std::ostream& out) { write_final(out, cases); });
    example::write_reported(
        line.folder / "cases.csv", [&](std::ostream& out) { write_histories(out, cases); }, " (every 0.1 s)");
    example::write_checked(line.folder / "cases.gp", [](std::ostream& script) { script << kPlot; });
    return example::draw(line.folder, "cases.gp", "cases.png");
  } catch (const std::exception& error) {
    std::cerr << "nesc_check_cases: " << error.what() << '\n';
    return 1;
  }
}
