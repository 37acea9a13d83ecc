// atmosphere_profile: the atmosphere models of post, side by side.
//
// With no arguments it tabulates every model from the ground to its top, writes one CSV per
// model and a four-panel PNG (gnuplot) into the output folder, and prints where they are.
// With --model NAME --json ALT... it prints one JSON array for the given geometric altitudes.
// Run with --help for the model names.

#include <post/planet.hpp>

#include "example_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace {

using Model = std::variant<post::UsStandard1962<>, post::PostStandard1962<>, post::TableAtmosphere<>,
                           post::ExponentialAtmosphere<>>;

struct NamedModel {
  std::string_view name;
  std::string_view description;
  double plot_top_m;  ///< the profile's top (the exponential model has none)
  Model (*make)();
};

const std::vector<NamedModel>& models() {
  static const std::vector<NamedModel> kModels{
      {"us1962", "U.S. Standard Atmosphere 1962 as defined, -5 to 700 km", 700e3,
       [] { return Model(post::UsStandard1962<>()); }},
      {"post1962", "POST's Table IV-1 form of the 1962 standard, -5 to 700 km", 700e3,
       [] { return Model(post::PostStandard1962<>()); }},
      {"patrick1963", "1963 Patrick AFB reference atmosphere (public table), 0 to 66 km", 66e3,
       [] { return Model(post::patrick_afb_1963()); }},
      {"exponential", "isothermal exponential, rho0 = 1.225 kg/m^3, H = 7.2 km, T = 250 K", 200e3,
       [] { return Model(post::ExponentialAtmosphere<>(1.225, 7200.0, 250.0)); }},
  };
  return kModels;
}

const NamedModel* find_model(std::string_view name) {
  for (const auto& m : models())
    if (m.name == name) return &m;
  return nullptr;
}

post::AtmosphereState<> evaluate(const Model& model, double altitude) {
  return std::visit([&](const auto& m) { return m(altitude); }, model);
}

void print_help() {
  std::cout << "usage: atmosphere_profile [--output-dir DIR]\n"
               "       atmosphere_profile --model NAME --json ALTITUDE_M [ALTITUDE_M ...]\n\n"
               "Without --json: writes DIR/<model>.csv for every model and DIR/atmospheres.png\n"
               "(DIR defaults to atmosphere_profile_output). With --json: prints a JSON array with\n"
               "one object per geometric altitude (m): altitude_m, temperature_K, pressure_Pa,\n"
               "density_kg_m3, speed_of_sound_m_s.\n\nmodels:\n";
  for (const auto& m : models())
    std::cout << "  " << m.name << std::string(m.name.size() < 14 ? 14 - m.name.size() : 1, ' ') << m.description
              << '\n';
}

int print_json(const NamedModel& named, const std::vector<double>& altitudes) {
  const Model model = named.make();
  std::vector<post::AtmosphereState<>> states;
  states.reserve(altitudes.size());
  for (const double h : altitudes)
    states.push_back(evaluate(model, h));
  std::cout << '[';
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    std::cout << (i == 0 ? "" : ",") << "\n  {\"altitude_m\": " << example::shortest(altitudes[i])
              << ", \"temperature_K\": " << example::shortest(s.temperature)
              << ", \"pressure_Pa\": " << example::shortest(s.pressure)
              << ", \"density_kg_m3\": " << example::shortest(s.density)
              << ", \"speed_of_sound_m_s\": " << example::shortest(s.speed_of_sound) << '}';
  }
  std::cout << "\n]\n";
  return 0;
}

int write_profiles(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  for (const auto& named : models()) {
    const Model model = named.make();
    example::write_reported(folder / (std::string(named.name) + ".csv"), [&](std::ostream& csv) {
      csv << "altitude_m,temperature_K,pressure_Pa,density_kg_m3,speed_of_sound_m_s\n";
      const double step = named.plot_top_m > 100e3 ? 1000.0 : 250.0;
      for (double h = 0.0; h <= named.plot_top_m + 1e-6; h += step) {
        const auto s = evaluate(model, h);
        csv << h << ',' << s.temperature << ',' << s.pressure << ',' << s.density << ',' << s.speed_of_sound << '\n';
      }
    });
  }
  example::write_checked(folder / "atmospheres.gp", [&](std::ostream& script) {
    script << "set terminal pngcairo size 1400,1000 font ',11'\n"
              "set output 'atmospheres.png'\n"
              "set datafile separator ','\n"
              "set key bottom right\nset grid\nset ylabel 'geometric altitude, km'\n"
              "set multiplot layout 2,2 title 'post atmosphere models'\n";
    // Temperature and speed of sound up to 150 km, where the models differ; p and rho to the top.
    const char* panels[4][3] = {{"2", "temperature, K", "set yrange [0:150]\nset xrange [150:1000]\n"},
                                {"3", "pressure, Pa", "set logscale x\nset format x '10^{%L}'\n"},
                                {"4", "density, kg/m^3", "set logscale x\nset format x '10^{%L}'\n"},
                                {"5", "speed of sound, m/s", "set yrange [0:150]\nset xrange [250:650]\n"}};
    for (const auto& panel : panels) {
      script << "unset logscale\nset format x '%g'\nset xrange [*:*]\nset yrange [*:*]\n"
             << panel[2] << "set xlabel '" << panel[1] << "'\nplot ";
      for (std::size_t i = 0; i < models().size(); ++i) {
        const auto name = std::string(models()[i].name);
        script << (i ? ", " : "") << "'" << name << ".csv' every ::1 using " << panel[0]
               << ":($1/1000) with lines lw 2 title '" << name << "'";
      }
      script << '\n';
    }
    script << "unset multiplot\n";
  });
  return example::draw(folder, "atmospheres.gp", "atmospheres.png");
}

std::optional<double> parse_number(const std::string& text) {
  std::size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

int usage_error(const std::string& message) {
  std::cerr << "atmosphere_profile: " << message << "\nRun atmosphere_profile --help for usage.\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::filesystem::path folder = "atmosphere_profile_output";
  const NamedModel* model = nullptr;
  bool json = false;
  std::vector<double> altitudes;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      print_help();
      return 0;
    } else if (a == "--model" || a == "--output-dir") {
      if (i + 1 == args.size()) return usage_error(a + " needs a value");
      const std::string& value = args[++i];
      if (a == "--output-dir") {
        folder = value;
      } else if (!(model = find_model(value))) {
        return usage_error("unknown model '" + value + "'; the models are us1962, post1962, patrick1963, exponential");
      }
    } else if (a == "--json") {
      json = true;
    } else if (json) {
      const auto value = parse_number(a);
      if (!value) return usage_error("argument " + std::to_string(i + 1) + " ('" + a + "') is not an altitude in m");
      altitudes.push_back(*value);
    } else {
      return usage_error("unexpected argument '" + a + "'");
    }
  }
  try {
    if (json) {
      if (!model) return usage_error("--json needs --model NAME");
      if (altitudes.empty()) return usage_error("--json needs at least one altitude in m");
      return print_json(*model, altitudes);
    }
    if (model) return usage_error("--model goes with --json");
    return write_profiles(folder);
  } catch (const std::exception& error) {
    std::cerr << "atmosphere_profile: " << error.what() << '\n';
    return 1;
  }
}
