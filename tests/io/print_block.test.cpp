#include <post/io/print_block.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory/simulation.hpp>

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

post::SimulationResult<> two_burns() {
  const post::Planet<double> planet{"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
  const post::Simulator<post::NoAtmosphere<>> simulator(planet, post::NoAtmosphere<>(),
                                                        post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const post::Stage<> stage{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}};
  return simulator.run({{.name = "first", .stage = stage, .step = 1.0, .end = {"time", 10.0}},
                        {.name = "second", .end = {"time_since_event", 10.0}}});
}

}  // namespace

TEST_CASE("a print block converts to the chosen units and prints both sides of each event") {
  const auto result = two_burns();
  std::ostringstream out;
  post::write_print_block(out, result, {.variables = {"TIME", "ALTITO", "WEIGHT"}, .interval = 5.0});
  const auto text = lines(out.str());
  REQUIRE(text.size() == 2 + 6);  // names, units; t = 0, 5; the event at 10 s, - and +; 15, 20
  CHECK(text[0].find("altitude") != std::string::npos);
  CHECK(text[1].find("ft") != std::string::npos);
  CHECK(text[1].find("lb") != std::string::npos);
  CHECK(text[4].find("ev second -") != std::string::npos);
  CHECK(text[5].find("ev second +") != std::string::npos);
  // The row at t = 5 s: altitude in feet is the SI altitude over 0.3048 m/ft.
  std::istringstream row(text[3]);
  double time = 0, altitude_ft = 0, weight_lb = 0;
  row >> time >> altitude_ft >> weight_lb;
  const auto& at_5 = result.samples[5].variables;
  CHECK(time == 5.0);
  CHECK(altitude_ft == doctest::Approx(at_5.altitude / 0.3048).epsilon(1e-9));
  CHECK(weight_lb == doctest::Approx(at_5.weight / 4.4482216152605).epsilon(1e-9));
}

TEST_CASE("two events at one time both print, and the stream's format is left as it was") {
  const post::Planet<double> planet{"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
  const post::Simulator<post::NoAtmosphere<>> simulator(planet, post::NoAtmosphere<>(),
                                                        post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const post::Stage<> stage{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}};
  const auto result = simulator.run({{.name = "a", .stage = stage, .step = 1.0, .end = {"time", 4.0}},
                                     {.name = "b", .end = {"time_since_event", 0.0}},
                                     {.name = "c", .end = {"time_since_event", 2.0}}});
  std::ostringstream out;
  out << std::setprecision(3);
  post::write_print_block(out, result, {.variables = {"TIME"}, .interval = 1.0});
  const std::string text = out.str();
  CHECK(text.find("ev b -") != std::string::npos);
  CHECK(text.find("ev c +") != std::string::npos);
  CHECK(text.find("end") != std::string::npos);
  CHECK(out.precision() == 3);
}

TEST_CASE("profiles and summaries") {
  const auto result = two_burns();
  std::ostringstream csv;
  post::write_profile(csv, result, {.variables = {"time", "VELI"}, .units = post::UnitSystem::metric});
  const auto rows = lines(csv.str());
  CHECK(rows.front() == "time [s],inertial_speed [m/s]");
  CHECK(rows.size() == result.samples.size() + 1);
  std::ostringstream summary;
  post::write_phase_summary(summary, result);
  const auto phases = lines(summary.str());
  REQUIRE(phases.size() == 3);
  CHECK(phases[1].find("first") != std::string::npos);
  CHECK(phases[2].find("second") != std::string::npos);
  CHECK_THROWS_WITH_AS(post::write_profile(csv, result, {.variables = {"ALTITUD"}}),
                       doctest::Contains("unknown variable"), post::InputError);
  CHECK_THROWS_AS(post::write_print_block(csv, result, {.variables = {}}), post::InputError);
  CHECK_THROWS_AS(post::write_print_block(csv, result, {.variables = {"TIME"}, .interval = -1.0}), post::InputError);
}
