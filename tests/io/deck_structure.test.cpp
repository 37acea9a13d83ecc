#include "post/io/deck_structure.hpp"

#include <doctest/doctest.h>

#include <string>
#include <string_view>
#include <vector>

#include "../../examples/ssto_entry_case.hpp"
#include "post/io/namelist_json.hpp"
#include "support/example_decks.hpp"

namespace {

using post::DeckError;
using post::NamelistValue;

std::vector<post::DeckProblemInput> problems_of(std::string_view text) {
  return post::deck_problems(post::read_namelist_deck(text, "deck.inp"));
}

// The error the deck's structure raises: its line and message.
std::pair<int, std::string> error_of(std::string_view text) {
  try {
    (void)problems_of(text);
  } catch (const DeckError& error) {
    return {error.where().line, error.what()};
  }
  FAIL("the deck's structure was accepted: " << text);
  return {};
}

constexpr std::string_view kTwoEvents =
    " $SEARCH $\n"
    " $GENDAT EVENT = 1., ENDPHS = 1, $\n"
    " $GENDAT EVENT = 2., CRITR = 4HTIME, VALUE = 10., ENDPHS = 1, ENDPRB = 1, ENDJOB = 1, $\n";

}  // namespace

TEST_CASE("the seed's input rules: $SEARCH, then a $GENDAT per event, tables after $TBLMLT") {
  const auto problems = problems_of(kTwoEvents);
  REQUIRE(problems.size() == 1);
  REQUIRE(problems[0].events.size() == 2);
  CHECK(problems[0].events[1].event == 2.0);

  CHECK(error_of(" $GENDAT EVENT = 1., ENDPHS = 1, $").second.find("opens with $SEARCH") != std::string::npos);
  CHECK(error_of(" $SEARCH $\n $GENDAT EVENT = 1., ENDPHS = 1, ENDPRB = 1, $").second.find("fewer than two events") !=
        std::string::npos);
  CHECK(error_of(" $SEARCH $\n $GENDAT EVENT = 1., $\n $TAB TABLE = 4HCDT ,0,1., ENDPHS = 1, $").first == 3);
  CHECK(error_of(" $SEARCH $\n $GENDAT EVENT = 1., $\n $GENDAT EVENT = 2., ENDPHS = 1, $").second.find("ENDPHS") !=
        std::string::npos);
  CHECK(error_of(" $SEARCH $\n $GENDAT DT = 1., ENDPHS = 1, $").second.find("does not name its event") !=
        std::string::npos);
  CHECK(error_of(" $SEARCH $\n $GENDAT EVENT = 1., ENDPHS = 1, $\n $GENDAT EVENT = 1., ENDPHS = 1, ENDPRB = 1, $")
            .second.find("defined twice") != std::string::npos);
  CHECK(error_of(std::string(kTwoEvents) + " $GENDAT EVENT = 3., ENDPHS = 1, $").second.find("follows ENDJOB") !=
        std::string::npos);
  CHECK(error_of(" $SEARCH $\n $GENDAT EVENT = 1., ENDPHS = 1, $\n $GENDAT EVENT = 2., ENDPHS = 1, $")
            .second.find("ends inside a problem") != std::string::npos);
  CHECK(error_of(" $SEARCH $\n $GENDAT EVENT = 1., ENDPHS = 2, $").second.find("takes one value, 1") !=
        std::string::npos);
  // A misspelled namelist gets the nearest names.
  CHECK(error_of(" $SEARCH $\n $GENDT EVENT = 1., $").second.find("did you mean GENDAT?") != std::string::npos);
}

TEST_CASE("the seed's Example 2 deck (Figure 32) reads into its two problems and 16 events") {
  const post::NamelistDeck deck =
      post::read_namelist_deck(test_support::example_deck("ssto_entry.inp"), "ssto_entry.inp");
  const auto problems = post::deck_problems(deck);
  REQUIRE(problems.size() == 2);
  // The events of the seed's Figure 31 and its deck, in order; problem 2 is its $SEARCH alone.
  std::vector<double> events;
  for (const auto& event : problems[0].events)
    events.push_back(event.event);
  CHECK(events == std::vector<double>{1, 10, 20, 30, 35, 40, 50, 60, 65, 70, 75, 76, 80, 95, 98, 100});
  CHECK(problems[1].events.empty());
  const post::NamelistGroup& search = deck.groups[problems[1].search];
  CHECK(search.find("INDVR")->values[3].trimmed_text() == "CRITR");
  CHECK(search.element("DEPVAL", 1)->number == -1200.0);

  // Every table's TABLE array holds as many numbers as its header announces: a constant, or
  // n points of a monovariant table, or n2 rows of (argument, n1 points) of a bivariant one.
  int tables = 0;
  for (const auto& event : problems[0].events) {
    for (const std::size_t index : event.tables) {
      const auto& table = deck.groups[index].find("TABLE")->values;
      const int dimensions = static_cast<int>(table.at(1).number);
      std::size_t expected = 0;
      if (dimensions == 0) expected = 3;
      if (dimensions == 1) expected = 4 + 3 + 2 * static_cast<std::size_t>(table.at(3).number);
      if (dimensions == 2) {
        const auto n1 = static_cast<std::size_t>(table.at(4).number), n2 = static_cast<std::size_t>(table.at(5).number);
        expected = 6 + 8 + n2 * (1 + 2 * n1);
      }
      CHECK_MESSAGE(table.size() == expected, "table " << table[0].text << " at line " << table[0].at.line);
      ++tables;
    }
  }
  CHECK(tables == 14);
}

TEST_CASE("Example 2's deck and the C++ case hold the same subsonic drag table") {
  // Two typings of the seed's CDT (Figure 32): the deck's and ssto_entry_case.hpp's. Each deck row
  // is an angle of attack and 15 (Mach, C_D) pairs; the case's table is on the union of the rows'
  // Mach breakpoints, so each pair must read back from it at the row's angle of attack.
  const post::NamelistDeck deck =
      post::read_namelist_deck(test_support::example_deck("ssto_entry.inp"), "ssto_entry.inp");
  const auto problems = post::deck_problems(deck);
  const auto& event80 = problems[0].events[12];
  REQUIRE(event80.event == 80.0);
  const auto& table = deck.groups[event80.tables[0]].find("TABLE")->values;
  REQUIRE(table[0].trimmed_text() == "CDT");
  const post::Stage<> stage = ssto_entry::supersonic_stage();
  REQUIRE(stage.aerodynamics);
  const auto* aerodynamics = post::model_if<post::LiftDragAerodynamics<>>(*stage.aerodynamics);
  REQUIRE(aerodynamics != nullptr);
  const auto& drag = aerodynamics->drag();
  for (std::size_t row = 0; row < 14; ++row) {
    const std::size_t begin = 14 + row * 31;
    const double alpha = table[begin].number * ssto_entry::kDegree;
    for (std::size_t k = 0; k < 15; ++k) {
      const double mach = table[begin + 1 + 2 * k].number, cd = table[begin + 2 + 2 * k].number;
      CHECK_MESSAGE(drag(alpha, mach) == doctest::Approx(cd).epsilon(1e-12), "alpha row " << row << ", Mach " << mach);
    }
  }
}

TEST_CASE("a read deck as JSON keeps every value and its card") {
  const post::NamelistDeck deck = post::read_namelist_deck(kTwoEvents, "deck.inp");
  const std::string json = post::namelist_deck_json(deck, post::deck_problems(deck));
  CHECK(json.find("{\"name\": \"CRITR\", \"first_index\": 1, \"line\": 3, \"column\": 22, \"values\": [\"TIME\"]}") !=
        std::string::npos);
  CHECK(json.find("\"event\": 2, \"general\": {\"namelist\": \"GENDAT\", \"line\": 3") != std::string::npos);
}
