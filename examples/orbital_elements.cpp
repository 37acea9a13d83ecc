// orbital_elements: the classical elements (and the apses, period, energy, anomalies and times
// to the apses) of an inertial position and velocity given in km and km/s, with --json as one
// JSON object; otherwise printed, and written with the conic's path (CSV) and a plot.
//   orbital_elements 6524.834 6862.875 6448.296 4.901327 5.533756 -1.976341 --json

#include <post/orbit.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "example_output.hpp"

namespace {

constexpr double kKm = 1000.0;
constexpr double kDegree = std::numbers::pi / 180.0;

const char* kUsage =
    "usage: orbital_elements X Y Z VX VY VZ [--mu KM3_S2] [--radius KM] [--json] [--output-dir DIR]\n"
    "  The elements of the conic through the inertial position (km) and velocity (km/s).\n"
    "  --mu      the gravitational parameter, km^3/s^2 (default the Earth's, WGS-84: 398600.4418)\n"
    "  --radius  the radius the apsis altitudes are measured from, km (default 6378.137)\n"
    "  --json    print one JSON object instead of the table and the files\n"
    "  --output-dir  where elements.json, orbit.csv and orbit.png go (default orbital_elements_output)\n";

std::optional<double> number(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

struct Field {
  const char* key;
  double value;
};

/// The elements and what they give, in the example's units (km, s, deg); infinite ones are null.
std::vector<Field> fields(const post::ConicElements<double>& el, double mu, double radius) {
  return {{"a_km", el.semi_major_axis() / kKm},
          {"e", el.eccentricity},
          {"i_deg", el.inclination / kDegree},
          {"raan_deg", el.ascending_node / kDegree},
          {"argp_deg", el.argument_of_periapsis / kDegree},
          {"true_anomaly_deg", el.true_anomaly / kDegree},
          {"p_km", el.semi_latus_rectum / kKm},
          {"period_s", el.period(mu)},
          {"periapsis_radius_km", el.periapsis_radius() / kKm},
          {"apoapsis_radius_km", el.apoapsis_radius() / kKm},
          {"periapsis_altitude_km", (el.periapsis_radius() - radius) / kKm},
          {"apoapsis_altitude_km", (el.apoapsis_radius() - radius) / kKm},
          {"energy_km2_s2", el.specific_energy(mu) / (kKm * kKm)},
          {"angular_momentum_km2_s", el.angular_momentum(mu) / (kKm * kKm)},
          {"circular_speed_km_s", el.circular_speed(mu) / kKm},
          // E or H in rad, or D = tan(nu/2) on a parabola; M in rad.
          {"eccentric_anomaly", el.eccentric_anomaly()},
          {"mean_anomaly_rad", el.mean_anomaly()},
          {"time_since_periapsis_s", el.time_since_periapsis(mu)},
          {"time_to_periapsis_s", el.time_to_periapsis(mu)},
          {"time_to_apoapsis_s", el.time_to_apoapsis(mu)}};
}

const char* kind_name(post::ConicKind kind) {
  switch (kind) {
    case post::ConicKind::ellipse:
      return "ellipse";
    case post::ConicKind::parabola:
      return "parabola";
    case post::ConicKind::hyperbola:
      return "hyperbola";
  }
  return "";
}

void write_json(std::ostream& out, const post::ConicElements<double>& el, double mu, double radius) {
  out << "{\"kind\": \"" << kind_name(el.kind()) << '"';
  for (const Field& f : fields(el, mu, radius))
    out << ", \"" << f.key << "\": " << example::shortest(f.value);
  out << "}\n";
}

/// The conic's path: a revolution of an ellipse, an open conic out to ten times p.
void write_path(std::ostream& out, post::ConicElements<double> el, double mu) {
  const double limit = el.kind() == post::ConicKind::ellipse ? std::numbers::pi : std::acos(-0.9 / el.eccentricity);
  out << "true_anomaly_deg,x_km,y_km,z_km\n";
  for (int k = 0; k <= 360; ++k) {
    el.true_anomaly = -limit + 2.0 * limit * k / 360.0;
    const auto s = post::conic_state(el, mu);
    out << el.true_anomaly / kDegree << ',' << s.position.x() / kKm << ',' << s.position.y() / kKm << ','
        << s.position.z() / kKm << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  example::CommandLine line;
  line.folder = "orbital_elements_output";
  std::vector<double> values;
  double mu = 398600.4418, radius = 6378.137;
  std::string bad;
  const auto option = [&](const std::string& a, const auto& next) {
    if (a == "--mu" || a == "--radius") {
      const auto text = next();
      const auto value = text ? number(*text) : std::nullopt;
      if (!value || !(*value > 0.0)) {
        bad = a + " needs a positive number";
        return true;
      }
      (a == "--mu" ? mu : radius) = *value;
      return true;
    }
    const auto value = number(a);
    if (!value) return false;
    values.push_back(*value);
    return true;
  };
  if (const auto status = example::parse(argc, argv, "orbital_elements", kUsage, line, option)) return *status;
  if (!bad.empty() || values.size() != 6) {
    std::cerr << "orbital_elements: "
              << (bad.empty()
                      ? "give the position (km) and velocity (km/s): six numbers, not " + std::to_string(values.size())
                      : bad)
              << "\nRun orbital_elements --help for usage.\n";
    return 2;
  }
  try {
    const post::ConicState<post::Eci> state{post::Vector3<post::Eci>(values[0], values[1], values[2]) * kKm,
                                            post::Vector3<post::Eci>(values[3], values[4], values[5]) * kKm};
    const double mu_si = mu * kKm * kKm * kKm, radius_si = radius * kKm;
    const auto el = post::conic_elements(state, mu_si);
    if (line.json) {
      write_json(std::cout, el, mu_si, radius_si);
      return 0;
    }
    std::printf("%s\n", kind_name(el.kind()));
    for (const Field& f : fields(el, mu_si, radius_si))
      std::printf("  %-24s %.12g\n", f.key, f.value);
    std::filesystem::create_directories(line.folder);
    example::write_reported(line.folder / "elements.json",
                            [&](std::ostream& out) { write_json(out, el, mu_si, radius_si); });
    example::write_reported(line.folder / "orbit.csv", [&](std::ostream& out) { write_path(out, el, mu_si); });
    example::write_checked(line.folder / "orbit.gp", [&](std::ostream& script) {
      script << "set terminal pngcairo size 1000,900 font ',11'\nset output 'orbit.png'\n"
                "set datafile separator ','\nset view equal xyz\nset xlabel 'x, km'\nset ylabel 'y, km'\n"
                "set zlabel 'z, km'\nset ticslevel 0\nset title 'the conic through the state (inertial axes)'\n"
                "set parametric\nset urange [0:2*pi]\nset vrange [-pi/2:pi/2]\nset isosamples 24,12\n"
             << "R = " << radius << '\n'
             << "splot R*cos(u)*cos(v), R*sin(u)*cos(v), R*sin(v) with lines lc rgb '#b0b0b0' title 'planet', "
                "'orbit.csv' every ::1 using 2:3:4 with lines lw 2 title 'conic', '-' using 1:2:3 with points pt 7 "
                "ps 1.5 title 'state'\n"
             << values[0] << ',' << values[1] << ',' << values[2] << "\ne\n";
    });
    return example::draw(line.folder, "orbit.gp", "orbit.png");
  } catch (const std::exception& error) {
    std::cerr << "orbital_elements: " << error.what() << '\n';
    return 1;
  }
}
