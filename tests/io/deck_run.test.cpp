// A deck as a run (io/deck_run.hpp): the reconstructed Figure 29 deck of the seed's Example 1
// flies the same case as the C++ example and its search reaches the same optimum; inputs a run
// does not read are refused with the card and the input named.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "../../examples/ascent_optimization_case.hpp"
#include "post/io/deck_run.hpp"
#include "support/example_decks.hpp"

namespace {

post::DeckRun run_of(const std::string& text, const std::string& source = "sample_ascent.inp") {
  const post::NamelistDeck deck = post::read_namelist_deck(text, source);
  const post::DeckHistory history(deck, post::deck_problems(deck));
  post::check_deck_names(deck);
  return post::deck_run(history, 0);
}

const std::string& sample_ascent_deck() {
  static const std::string text = test_support::example_deck("sample_ascent.inp");
  return text;
}

/// The sample deck with `from` replaced by `to` (which must be there).
std::string changed(const std::string& from, const std::string& to) {
  std::string text = sample_ascent_deck();
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

/// The deck's message for an input it refuses: the error's what() names the card and the fix.
std::string refusal(const std::string& text) {
  try {
    (void)run_of(text);
  } catch (const post::DeckError& error) {
    return error.what();
  }
  return "(accepted)";
}

example::AscentSimulator simulator_of(const post::DeckTrajectory& trajectory) {
  return {trajectory.planet, post::PostStandard1962<>(), trajectory.site,
          post::PointMassGravity<>(trajectory.planet.gravitational_parameter)};
}

}  // namespace

TEST_CASE("Figure 29's deck maps onto the sample ascent's planet, start and eleven phases") {
  const post::DeckRun run = run_of(sample_ascent_deck());
  const post::DeckTrajectory& t = run.trajectory;
  CHECK(t.title == "SPACE SHUTTLE ASCENT SAMPLE (EXAMPLE 1)");
  CHECK(t.gravity == post::DeckGravity::point_mass);
  CHECK(t.atmosphere == post::DeckAtmosphere::post_standard_1962);
  const post::Planet<double> earth = post::planets::spherical_earth();
  CHECK(relative(t.planet.equatorial_radius, earth.equatorial_radius) < 1e-15);
  CHECK(relative(t.planet.gravitational_parameter, earth.gravitational_parameter) < 1e-15);
  CHECK(t.planet.rotation_rate == earth.rotation_rate);
  const post::LaunchSite<double> site = sample_ascent::launch_site();
  CHECK(relative(t.site.geocentric_latitude, site.geocentric_latitude) < 1e-15);
  CHECK(relative(t.site.longitude, site.longitude) < 1e-15);
  CHECK(relative(t.site.azimuth, site.azimuth) < 1e-15);
  REQUIRE(t.phases.size() == 11);
  const auto expected = ascent_optimization::phases();
  for (std::size_t k = 0; k < expected.size(); ++k) {
    CAPTURE(k);
    CHECK(t.phases[k].name == expected[k].name);
    CHECK(t.phases[k].end.variable == expected[k].end.variable);
    CHECK(t.phases[k].end.value == doctest::Approx(expected[k].end.value).epsilon(1e-15));
    CHECK(t.phases[k].stage.has_value() == expected[k].stage.has_value());
    CHECK(t.phases[k].step == expected[k].step);
  }
  CHECK(t.phases[4].max_acceleration == doctest::Approx(29.41995).epsilon(1e-15));
  CHECK(t.phases[8].staging == post::Staging::keep_mass);
  CHECK(t.phases[7].engines->empty());
  CHECK(t.print.variables.size() == 8);
  CHECK(t.print.interval == 50.0);
}

TEST_CASE("the deck's nominal trajectory is the C++ case's to 1e-10 at burnout") {
  const post::DeckRun run = run_of(sample_ascent_deck());
  const example::AscentSimulator from_deck = simulator_of(run.trajectory);
  const auto deck_flight = from_deck.run(run.trajectory.phases, run.trajectory.options);
  const auto cpp_flight = sample_ascent::simulator().run(ascent_optimization::phases());
  const auto& a = deck_flight.samples.back().variables;
  const auto& b = cpp_flight.samples.back().variables;
  // The deck gives the JSON's SI values in English units to 17 digits, but its tables' angles in
  // whole degrees, where the C++ case has them in radians to 9 digits (-0.34906585 for -20 deg, 1e-9
  // apart): the burnout altitude moves by 3.6e-11 of itself.
  CHECK(relative(a.time, b.time) < 1e-10);
  CHECK(relative(a.altitude, b.altitude) < 1e-10);
  CHECK(relative(a.inertial_speed, b.inertial_speed) < 1e-10);
  CHECK(relative(a.weight, b.weight) < 1e-10);
}

TEST_CASE("the deck's $SEARCH is Example 1's formulation, and its optimum is the C++ example's to 1e-9") {
  const post::DeckRun run = run_of(sample_ascent_deck());
  const post::DeckSearch& search = run.search;
  REQUIRE(search.mode == post::DeckSearchMode::projected_gradient);
  const post::SearchFormulation expected = ascent_optimization::formulation();
  REQUIRE(search.formulation.controls.size() == expected.controls.size());
  for (std::size_t j = 0; j < expected.controls.size(); ++j) {
    const post::Control &c = search.formulation.controls[j], &e = expected.controls[j];
    CAPTURE(j);
    CHECK(c.initial == e.initial);
    CHECK(c.perturbation == e.perturbation);
    CHECK(c.unit == doctest::Approx(e.unit).epsilon(1e-15));
    CHECK(*c.scale == doctest::Approx(*e.scale).epsilon(1e-15));
    CHECK(c.handle.index() == e.handle.index());
  }
  REQUIRE(search.formulation.targets.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(search.formulation.targets[i].variable == expected.targets[i].variable);
    CHECK(search.formulation.targets[i].value == doctest::Approx(expected.targets[i].value).epsilon(1e-15));
    CHECK(search.formulation.targets[i].tolerance == doctest::Approx(expected.targets[i].tolerance).epsilon(1e-15));
    CHECK(search.targets[i].event == "12");
  }
  REQUIRE(search.formulation.objective);
  CHECK(search.formulation.objective->variable == "weight");
  CHECK(search.formulation.objective->sense == post::Objective::Sense::maximize);
  const post::SearchOptions settings = ascent_optimization::options();
  CHECK(search.options.max_iterations == settings.max_iterations);
  CHECK(search.options.cost_tolerance == doctest::Approx(settings.cost_tolerance).epsilon(1e-15));
  CHECK(search.options.control_tolerance == settings.control_tolerance);

  const example::AscentSimulator from_deck = simulator_of(run.trajectory);
  const ascent_optimization::Problem deck_problem(from_deck, run.trajectory.phases, search.formulation,
                                                  run.trajectory.options);
  const post::SearchResult deck_result = ascent_optimization::solve(deck_problem, search.options);
  const auto simulator = sample_ascent::simulator();
  const ascent_optimization::Problem cpp_problem(simulator, ascent_optimization::phases(), expected);
  const post::SearchResult cpp_result = ascent_optimization::solve(cpp_problem, settings);
  REQUIRE(deck_result.status == post::SearchStatus::converged);
  CHECK(deck_result.iterations.size() == cpp_result.iterations.size());
  CHECK(deck_result.trajectory_runs == cpp_result.trajectory_runs);
  CHECK(relative(deck_result.evaluation.objective, cpp_result.evaluation.objective) < 1e-9);
  CHECK(deck_result.p2 <= 1.0);
}

TEST_CASE("a second problem given as its $SEARCH alone flies the first problem's events") {
  // Figure 32's form: after ENDPRB, a $SEARCH that targets the burnout speed by the launch weight.
  const std::string text = changed("    ENDJOB = 1,\n", "") +
                           "P$SEARCH\n    SRCHM = 4, NINDV = 1, INDVR = 5HWGTSG, INDPH = 1., U = 4.0E6, PERT = 2.,\n"
                           "    NDEPV = 1, DEPVR = 4HVELI, DEPVAL = 25000., DEPTL = .1,\n    ENDJOB = 1,\n $\n";
  const post::NamelistDeck deck = post::read_namelist_deck(text, "two_problems.inp");
  const post::DeckHistory history(deck, post::deck_problems(deck));
  REQUIRE(history.problems().size() == 2);
  const post::DeckRun first = post::deck_run(history, 0), second = post::deck_run(history, 1);
  REQUIRE(second.trajectory.phases.size() == first.trajectory.phases.size());
  REQUIRE(second.search.formulation.controls.size() == 1);
  CHECK(!second.search.formulation.objective);
  const example::AscentSimulator simulator = simulator_of(second.trajectory);
  const ascent_optimization::Problem problem(simulator, second.trajectory.phases, second.search.formulation,
                                             second.trajectory.options);
  const post::SearchResult result = ascent_optimization::solve(problem, second.search.options);
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.evaluation.dependent[0] / ascent_optimization::kFoot - 25000.0) <= 0.1);
  // The deck's launch weight, 4 033 281 lb, burns out at about 25 853 ft/s: a slower burnout
  // needs a heavier vehicle.
  CHECK(result.controls[0] > 4.04e6);
}

TEST_CASE("a run refuses what it does not read, at the card, naming the input") {
  SUBCASE("an atmosphere option it does not fly") {
    const std::string message = refusal(changed("NPC(5) = 2,", "NPC(5) = 3,"));
    CHECK(message.find("NPC(5) = 3 is not an option post run flies") != std::string::npos);
    CHECK(message.find("sample_ascent.inp:") == 0);
  }
  SUBCASE("a search mode it does not make") {
    CHECK(refusal(changed("SRCHM = 4,", "SRCHM = 5,")).find("SRCHM = 5 is not a search post run makes") !=
          std::string::npos);
  }
  SUBCASE("an input it does not read yet") {
    const std::string message = refusal(changed("    PINC = 50.,", "    PINC = 50., ALTMAX = 1.E6, SPECI = 1.,"));
    CHECK(message.find("SPECI (special-variable inputs) is not read by post run yet") != std::string::npos);
  }
  SUBCASE("a flag it does not read, set away from its stored value") {
    CHECK(refusal(changed("NPC(2) = 1,", "NPC(2) = 1, NPC(14) = 1,")).find("NPC(14) is not read by post run yet") !=
          std::string::npos);
  }
  SUBCASE("a control it cannot set") {
    CHECK(refusal(changed("5HWGTSG,", "5HWPROP,")).find("INDVR(9) = WPROP at event 1 is not a control") !=
          std::string::npos);
  }
  SUBCASE("the seed's undefined convergence constants") {
    CHECK(refusal(changed("UTOL = .01,", "UTOL = .01, CONEPS(1) = 89.,")).find("CONEPS is not read by post run") !=
          std::string::npos);
  }
  SUBCASE("a steering it does not fly") {
    CHECK(refusal(changed("IGUID(1) = 1, IGUID(4) = 1,", "IGUID(1) = 0, IGUID(4) = 1,"))
              .find("IGUID(1) = 0, IGUID(4) = 1 is not a steering post run flies yet") != std::string::npos);
  }
  SUBCASE("a criterion the dictionary does not have") {
    CHECK(refusal(changed("CRITR = 4HTIME, VALUE = 15.,", "CRITR = 4HTIMX, VALUE = 15.,"))
              .find("CRITR names TIMX, which the library's dictionary does not have") != std::string::npos);
  }
  SUBCASE("an acceleration limit that is no limit") {
    CHECK(refusal(changed("ASMAX = 3.,", "ASMAX = 0.,")).find("ASMAX is 0 g") != std::string::npos);
  }
  SUBCASE("an engine given where NPC(9) flies without propulsion") {
    CHECK(refusal(changed("    NPC(9) = 1, NENG = 1,", "    NENG = 1,"))
              .find("event 1 gives an engine while NPC(9) is 0 (no propulsion)") != std::string::npos);
  }
  SUBCASE("a new stage without its propellant") {
    CHECK(refusal(changed("    WPROPI = 809000.05438804,\n", ""))
              .find("event 9 has no WPROPI (a new stage's propellant: the event changes the vehicle)") !=
          std::string::npos);
  }
}
