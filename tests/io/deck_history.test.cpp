#include "post/io/deck_history.hpp"

#include <doctest/doctest.h>

#include <cstddef>
#include <string_view>

#include "../../examples/sixdof_entry_case.hpp"
#include "post/io/deck_vocabulary.hpp"
#include "post/io/namelist_writer.hpp"
#include "support/example_decks.hpp"
#include "support/namelists.hpp"

namespace {

// The index of event `number` among the problem's events.
std::size_t event_index(const post::DeckHistory& history, double number) {
  const auto& events = history.problems().front().events;
  for (std::size_t e = 0; e < events.size(); ++e)
    if (events[e].event == number) return e;
  FAIL("no event " << number);
  return 0;
}

}  // namespace

TEST_CASE("Example 2's inputs carry over from event to event as the deck's cards say") {
  const post::NamelistDeck deck = post::read_namelist_deck(test_support::example_deck("ssto_entry.inp"), "ssto.inp");
  const post::DeckHistory history(deck, post::deck_problems(deck));
  const auto general = [&](double event, std::string_view name, int index = 1) {
    const post::NamelistValue* value = history.general(0, event_index(history, event), name, index);
    REQUIRE_MESSAGE(value != nullptr, name << '(' << index << ") at event " << event);
    return value->number;
  };
  // DT: 20 s at event 1, 10 at 10, 2 at 20 and on to 40 (which gives 2.0 again), 10 at 60, 5 at 80.
  CHECK(general(1, "DT") == 20.0);
  CHECK(general(10, "DT") == 10.0);
  CHECK(general(35, "DT") == 2.0);
  CHECK(general(50, "DT") == 2.0);
  CHECK(general(65, "DT") == 10.0);
  CHECK(general(100, "DT") == 5.0);
  // IGUID = 0, 0, 3 at event 1; IGUID = 0, 0, 0 at event 30; event 40 sets elements 1, 2, 6-8 only.
  CHECK(general(20, "IGUID", 3) == 3.0);
  CHECK(general(40, "IGUID", 3) == 0.0);
  CHECK(general(40, "IGUID", 8) == 4.0);
  CHECK(general(60, "IGUID", 3) == 3.0);
  CHECK(general(65, "IGUID", 8) == 1.0);
  // An element no event gave has no value; an empty value (HRAT's last, ",,") gives none either.
  CHECK(history.general(0, event_index(history, 100), "IGUID", 9) == nullptr);
  CHECK(history.general(0, event_index(history, 100), "HRAT", 11) == nullptr);

  // Tables: the hypersonic CDT of event 1 until event 80 gives its Mach x alpha one.
  const auto dimensions = [&](double event, std::string_view name) {
    const post::NamelistGroup* table = history.table(0, event_index(history, event), name);
    REQUIRE(table != nullptr);
    return table->element("TABLE", 2)->number;
  };
  CHECK(dimensions(10, "CDT") == 1.0);
  CHECK(dimensions(76, "CDT") == 1.0);
  CHECK(dimensions(80, "CDT") == 2.0);
  CHECK(dimensions(100, "CLT") == 2.0);
  // GDF3T: a constant 100 from event 40, the monovariant table in TIMRF1 from event 50.
  CHECK(dimensions(40, "GDF3T") == 0.0);
  CHECK(dimensions(60, "GDF3T") == 1.0);
  CHECK(history.table(0, event_index(history, 30), "GDF3T") == nullptr);
  // The TPS unit-weight multiplier, from event 95.
  CHECK(history.multiplier(0, event_index(history, 80), "WUA1M") == nullptr);
  CHECK(history.multiplier(0, event_index(history, 98), "WUA1M")->number == 1.25);

  // The second problem, its $SEARCH alone, flies the first problem's events.
  CHECK(&history.flown(1) == &history.problems().front());
  CHECK(history.general(1, event_index(history, 100), "VALUE")->number == 50000.0);
}

TEST_CASE("Example 2's deck written back reads to the same namelists") {
  const post::NamelistDeck deck = post::read_namelist_deck(test_support::example_deck("ssto_entry.inp"), "ssto.inp");
  const post::NamelistDeck again = post::read_namelist_deck(post::write_namelist_deck(deck.groups), "written.inp");
  CHECK(test_support::same_namelists(deck.groups, again.groups));
  CHECK(post::deck_problems(again).size() == 2);
}

TEST_CASE("Example 6's deck (Figure 39) reads, checks, and starts where the C++ case starts") {
  const post::NamelistDeck deck =
      post::read_namelist_deck(test_support::example_deck("sixdof_entry.inp"), "sixdof_entry.inp");
  const post::DeckHistory history(deck, post::deck_problems(deck));
  post::check_deck_names(deck);
  REQUIRE(history.problems().front().events.size() == 2);
  const auto first = [&](std::string_view name, int index = 1) {
    const post::NamelistValue* value = history.general(0, 0, name, index);
    REQUIRE_MESSAGE(value != nullptr, name);
    return value->number;
  };
  CHECK(first("TIME") == example::sixdof_entry::kStartTime);
  CHECK(first("ALTITO") == 152488.89);
  CHECK(first("GCLAT") == 39.500882);
  CHECK(first("VELR") == 8734.5313);
  CHECK(first("WGTSG") == 182986.0);
  // IGUID(12) is given twice; the last assignment counts.
  CHECK(first("IGUID", 12) == 3.0);
  CHECK(history.general(0, 1, "VALUE")->number == example::sixdof_entry::kTerminalSpeedFps);
}
