// ascent_sweep: a trade study of POST's sample ascent at its optimum pitch program
// (examples/sample_ascent_case.hpp): every combination of five launch azimuths (60 to 120 deg)
// and five payloads (0 to 20 t carried from lift-off), through the same machinery as the
// dispersion study (a ParameterSweep's runs on the thread pool, inputs written through handles).
//
// It prints the burnout altitude, speed, flight-path angle and orbit inclination of each point,
// writes DIR/sweep.csv and DIR/sweep.png (burnout altitude and speed against payload, a curve per
// azimuth). --json prints the points as one JSON array.

#include <post/core/units.hpp>
#include <post/study.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "ascent_dispersions_case.hpp"
#include "example_output.hpp"

namespace {

const double kDegree = post::kRadiansPerDegree<double>;

/// A point's burnout: altitude, inertial speed, flight-path angle and inclination.
struct Point {
  double altitude_m, inertial_speed_m_s, flight_path_angle_deg, inclination_deg;
};

post::ParameterSweep sweep() {
  return post::ParameterSweep({
      {"launch_azimuth_deg",
       {60.0, 75.0, 90.0, 105.0, 120.0},
       post::control::Start{&post::LaunchSite<>::azimuth},
       kDegree},
      {"payload_kg", {0.0, 5000.0, 10000.0, 15000.0, 20000.0}, post::control::Payload{"1"}},
  });
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line{.folder = "ascent_sweep_output"};
  const auto stop = example::parse(
      argc, argv, "ascent_sweep",
      "usage: ascent_sweep [--output-dir DIR] | --json\n"
      "Flies POST's sample ascent over launch azimuths 60-120 deg and payloads 0-20 t; prints each point's\n"
      "burnout and writes DIR/sweep.csv and DIR/sweep.png (DIR defaults to ascent_sweep_output), or prints\n"
      "the points as JSON.\n",
      line, [](const std::string&, const auto&) { return false; });
  if (stop) return *stop;
  try {
    const post::ParameterSweep grid = sweep();
    const auto simulator = sample_ascent::simulator();
    post::SimulationOptions options = ascent_dispersions::options();
    options.orbit_variables = true;
    const ascent_dispersions::Trajectory trajectory(simulator, sample_ascent::phases(), grid, options);
    post::ThreadPool pool(2);
    const auto points = post::run_study(grid, 0, grid.runs(), pool, [&](std::uint64_t, const std::vector<double>& v) {
      const auto& b = trajectory.fly(v).final.variables;
      return Point{b.altitude, b.inertial_speed, b.inertial_flight_path_angle / kDegree, b.inclination / kDegree};
    });
    std::vector<post::StudyColumn> columns{
        {"altitude_m", {}}, {"inertial_speed_m_s", {}}, {"flight_path_angle_deg", {}}, {"inclination_deg", {}}};
    for (const Point& p : points) {
      columns[0].values.push_back(p.altitude_m);
      columns[1].values.push_back(p.inertial_speed_m_s);
      columns[2].values.push_back(p.flight_path_angle_deg);
      columns[3].values.push_back(p.inclination_deg);
    }
    if (line.json) {
      std::cout << '[';
      for (std::size_t k = 0; k < points.size(); ++k) {
        const auto v = grid.draw(k);
        const Point& p = points[k];
        std::cout << (k ? ", " : "") << "{\"launch_azimuth_deg\": " << example::shortest(v[0])
                  << ", \"payload_kg\": " << example::shortest(v[1])
                  << ", \"altitude_m\": " << example::shortest(p.altitude_m)
                  << ", \"inertial_speed_m_s\": " << example::shortest(p.inertial_speed_m_s)
                  << ", \"flight_path_angle_deg\": " << example::shortest(p.flight_path_angle_deg)
                  << ", \"inclination_deg\": " << example::shortest(p.inclination_deg) << '}';
      }
      std::cout << "]\n";
      return 0;
    }
    std::printf("%12s %12s %14s %16s %18s %16s\n", "azimuth, deg", "payload, kg", "altitude, m", "speed, m/s",
                "flight path, deg", "inclination, deg");
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto v = grid.draw(k);
      const Point& p = points[k];
      std::printf("%12.1f %12.0f %14.1f %16.3f %18.4f %16.4f\n", v[0], v[1], p.altitude_m, p.inertial_speed_m_s,
                  p.flight_path_angle_deg, p.inclination_deg);
    }
    std::filesystem::create_directories(line.folder);
    example::write_reported(line.folder / "sweep.csv",
                            [&](std::ostream& out) { post::write_study_csv(out, grid, 0, columns); });
    // sweep.csv: run, azimuth (2), payload (3), altitude (4), speed (5), flight path (6), inclination (7).
    example::write_checked(line.folder / "sweep.gp", [](std::ostream& s) {
      s << "set terminal pngcairo size 1400,600 font ',11'\nset output 'sweep.png'\n"
           "set datafile separator ','\nset grid\nset key outside right title 'azimuth, deg'\n"
           "set multiplot layout 1,2 title 'sample ascent: burnout against payload and launch azimuth'\n"
           "set xlabel 'payload, t'\nset ylabel 'burnout altitude, km'\n"
           "plot for [a in '60 75 90 105 120'] 'sweep.csv' every ::1 using ($2 == a ? $3 / 1000 : NaN):($4 / 1000) "
           "with linespoints lw 2 title a\n"
           "set ylabel 'burnout inertial speed, m/s'\n"
           "plot for [a in '60 75 90 105 120'] 'sweep.csv' every ::1 using ($2 == a ? $3 / 1000 : NaN):5 "
           "with linespoints lw 2 title a\n"
           "unset multiplot\n";
    });
    return example::draw(line.folder, "sweep.gp", "sweep.png");
  } catch (const std::exception& error) {
    std::cerr << "ascent_sweep: " << error.what() << '\n';
    return 1;
  }
}
