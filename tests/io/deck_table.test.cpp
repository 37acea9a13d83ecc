#include "post/io/deck_table.hpp"

#include <doctest/doctest.h>

#include <array>
#include <string>
#include <string_view>

#include "../../examples/ssto_entry_case.hpp"
#include "post/io/deck_history.hpp"
#include "support/example_decks.hpp"

namespace {

// A $TAB holding `body` as its TABLE, read, with its deck (for the deck's messages).
struct ReadTable {
  post::NamelistDeck deck;
  post::DeckTableInput input;
};

ReadTable table_of(std::string_view body) {
  ReadTable read{post::read_namelist_deck(" $TAB TABLE = " + std::string(body) + " $", "deck.inp"), {}};
  read.input = post::read_deck_table(read.deck.groups.front(), read.deck.text);
  return read;
}

std::string error_of(std::string_view body) {
  try {
    (void)table_of(body);
  } catch (const post::DeckError& error) {
    return error.problem();
  }
  FAIL("the table was read: " << body);
  return {};
}

}  // namespace

TEST_CASE("a $TAB's constant, monovariant and bivariant tables read as the seed's decks lay them out") {
  const auto [constant_deck, constant] = table_of("6HGNMN3T,0,-180.,");
  CHECK(constant.name == "GNMN3T");
  CHECK(constant.arguments.empty());
  CHECK(post::deck_table<0>(constant, constant_deck.text, {}, 0.5)() == -90.0);

  const auto [mono_deck, mono] = table_of("6HGDF3T ,1,6HTIMRF1,3,1,1,1, 0., 1.4, 30., 1.4, 10.E10, 1.4,");
  REQUIRE(mono.arguments == std::vector<std::string>{"TIMRF1"});
  REQUIRE(mono.rows.size() == 1);
  CHECK(mono.rows[0].first == std::vector<double>{0.0, 30.0, 1e11});
  const auto table = post::deck_table<1>(mono, mono_deck.text, {2.0}, 10.0);
  CHECK(table(60.0) == doctest::Approx(14.0));

  // Two rows with their own breakpoints: linear within each row, then between the rows.
  const auto [bi_deck, bi] =
      table_of("6HCDT   ,2,6HMACH  ,5HALPHA,2,2,1,1,1,1,1,1,1,1, 0., 0.,1., 2.,3., 10., 1.,2., 3.,4.,");
  CHECK(bi.arguments == std::vector<std::string>{"MACH", "ALPHA"});
  const auto cd = post::deck_table<2>(bi, bi_deck.text, {1.0, 1.0}, 1.0);
  CHECK(cd(0.0, 0.0) == 1.0);                    // axes {ALPHA, MACH}: row 0 at Mach 0
  CHECK(cd(0.0, 1.0) == doctest::Approx(2.0));   // row 0 between its Mach 0 and 2
  CHECK(cd(10.0, 2.0) == doctest::Approx(3.0));  // row 1 between its Mach 1 and 3
  CHECK(cd(10.0, 0.0) == 2.0);                   // row 1 held below its first Mach, 1
  CHECK(cd(5.0, 0.0) == doctest::Approx(1.5));   // halfway between the rows
}

TEST_CASE("Example 2's subsonic CDT read from the deck is the C++ case's table") {
  const post::NamelistDeck deck = post::read_namelist_deck(test_support::example_deck("ssto_entry.inp"), "ssto.inp");
  const post::DeckHistory history(deck, post::deck_problems(deck));
  const auto& events = history.problems().front().events;
  const post::NamelistGroup* group = history.table(0, events.size() - 1, "CDT");
  REQUIRE(group != nullptr);
  const post::DeckTableInput input = post::read_deck_table(*group, deck.text);
  CHECK(input.rows.size() == 14);
  const post::Table<2> from_deck = post::deck_table<2>(input, deck.text, {1.0, ssto_entry::kDegree}, 1.0);
  const post::Stage<> stage = ssto_entry::supersonic_stage();
  const auto& from_case = post::model_if<post::LiftDragAerodynamics<>>(*stage.aerodynamics)->drag();
  for (double alpha = -90.0; alpha <= 90.0; alpha += 7.3)
    for (double mach = 0.0; mach <= 31.0; mach += 0.37)
      CHECK(from_deck(alpha * ssto_entry::kDegree, mach) == from_case(alpha * ssto_entry::kDegree, mach));
}

TEST_CASE("a table that does not fit the layout is refused at the element in error") {
  CHECK(error_of("6HCDT   ,1,6HMACH  ,3,1,1,1, 0.,1., 1.,2.,") ==
        "TABLE element 12: the table ends before a breakpoint");
  CHECK(error_of("6HCDT   ,0,1.,2.,") == "TABLE element 4: TABLE has 1 values past the table's end");
  CHECK(error_of("1.,0,1.,") == "TABLE element 1: the table's name is a Hollerith name");
  CHECK(error_of("6HCDT   ,4,1.,").find("TABLE element 2: the number of arguments is an integer from 0 to 3") == 0);
  CHECK(error_of("6HCDT   ,3,").find("trivariant") != std::string::npos);
  // Figure 36's option 3: its meaning is not in the seed, so it is refused, not guessed.
  CHECK(error_of("6HWD1T  ,1,6HMACH  ,2,3,1,1, 2.5,1., 3.,2.,").find("option 1 is 3") != std::string::npos);
  CHECK(error_of("6HCDT   ,1,1.,").find("an argument's name is a Hollerith name") != std::string::npos);
  // Breakpoints that do not increase, and a table of the wrong number of arguments.
  const auto [deck, mono] = table_of("6HCDT   ,1,6HMACH  ,2,1,1,1, 1.,1., 1.,2.,");
  CHECK_THROWS_AS(post::deck_table<1>(mono, deck.text, {1.0}, 1.0), post::DeckError);
  CHECK_THROWS_AS(post::deck_table<2>(mono, deck.text, {1.0, 1.0}, 1.0), post::DeckError);
}

TEST_CASE("check_deck_tables passes Example 2's deck and stops at a table in error") {
  post::check_deck_tables(post::read_namelist_deck(test_support::example_deck("ssto_entry.inp"), "ssto.inp"));
  const post::NamelistDeck deck = post::read_namelist_deck(
      " $SEARCH $\n $GENDAT EVENT = 1., $\n $TBLMLT $\n"
      " $TAB TABLE = 6HCDT   ,1,6HMACH  ,2,1,1,1, 2.,1., 1.,2., ENDPHS = 1, $\n",
      "deck.inp");
  try {
    post::check_deck_tables(deck);
    FAIL("breakpoints 2, 1 were accepted");
  } catch (const post::DeckError& error) {
    CHECK(error.where().line == 4);
    CHECK(std::string(error.problem()).find("table CDT") != std::string::npos);
  }
}
