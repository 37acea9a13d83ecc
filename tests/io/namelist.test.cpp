#include "post/io/namelist.hpp"
#include "post/io/deck_listing.hpp"
#include "post/io/namelist_writer.hpp"

#include <doctest/doctest.h>

#include <string>
#include <string_view>

#include "support/namelists.hpp"

namespace {

using post::DeckError;
using post::NamelistValue;
using post::read_namelist_deck;

// The error a deck raises, with its position; fails the test if none is raised.
struct Raised {
  int line = 0, column = 0;
  std::string message;
};

Raised error_of(std::string_view deck) {
  try {
    (void)read_namelist_deck(deck, "deck.inp");
  } catch (const DeckError& error) {
    return {error.where().line, error.where().column, error.what()};
  }
  FAIL("the deck was read without an error: " << deck);
  return {};
}

}  // namespace

TEST_CASE("the seed's equivalent ways of giving an array read the same") {
  // Seed, "Input Procedures": EVENT = 1.0, 1.0, or EVENT(1) = 1.0, EVENT(2) = 1.0, or
  // EVENT = 1.0, EVENT(2) = 1.0.
  for (const std::string_view text : {" $GENDAT EVENT = 1.0, 1.0, $", " $GENDAT EVENT(1) = 1.0, EVENT(2) = 1.0, $",
                                      " $GENDAT EVENT = 1.0, EVENT(2) = 1.0 $"}) {
    const auto deck = read_namelist_deck(text, "deck.inp");
    REQUIRE(deck.groups.size() == 1);
    const auto& group = deck.groups[0];
    CHECK(group.name == "GENDAT");
    REQUIRE(group.element("EVENT", 1) != nullptr);
    REQUIRE(group.element("EVENT", 2) != nullptr);
    CHECK(group.element("EVENT", 1)->number == 1.0);
    CHECK(group.element("EVENT", 2)->number == 1.0);
    CHECK(group.element("EVENT", 3) == nullptr);
  }
}

TEST_CASE("values: numbers, logicals, octal, Hollerith strings, repeats and empty values") {
  const auto deck = read_namelist_deck(
      "P$SEARCH\n"
      "  A = 12, -1.5, .5, 1.E5, 2.5D-3, +7.,\n"
      "  B = .TRUE., .F., 777B,\n"
      "  C = 6HALTITO, 6HCDT   ,0H*AB/C, D*, 3HX Y,\n"
      "  D = 3*1.0, 2*, 4.,,\n"
      "  e(3) = 2,\n"
      " $\n",
      "deck.inp");
  REQUIRE(deck.groups.size() == 1);
  const auto& group = deck.groups[0];
  CHECK(group.list_option == 'P');
  const auto* a = group.find("A");
  REQUIRE(a != nullptr);
  REQUIRE(a->values.size() == 6);
  CHECK(a->values[0].integer);
  CHECK(a->values[0].number == 12.0);
  CHECK(a->values[1].number == -1.5);
  CHECK_FALSE(a->values[1].integer);
  CHECK(a->values[2].number == 0.5);
  CHECK(a->values[3].number == 1e5);
  CHECK(a->values[4].number == 2.5e-3);
  CHECK(a->values[5].number == 7.0);
  const auto* b = group.find("B");
  REQUIRE(b->values.size() == 3);
  CHECK(b->values[0].kind == NamelistValue::Kind::logical);
  CHECK(b->values[0].logical);
  CHECK_FALSE(b->values[1].logical);
  CHECK(b->values[2].number == 511.0);
  const auto* c = group.find("C");
  REQUIRE(c->values.size() == 4);
  CHECK(c->values[0].text == "ALTITO");
  CHECK(c->values[1].text == "CDT   ");
  CHECK(c->values[1].trimmed_text() == "CDT");
  CHECK(c->values[2].text == "AB/C, D");  // a slash and a comma inside a string are characters
  CHECK(c->values[3].text == "X Y");
  const auto* d = group.find("D");
  REQUIRE(d->values.size() == 7);
  CHECK(d->values[2].number == 1.0);
  CHECK(d->values[3].kind == NamelistValue::Kind::empty);
  CHECK(d->values[4].kind == NamelistValue::Kind::empty);
  CHECK(d->values[5].number == 4.0);
  CHECK(d->values[6].kind == NamelistValue::Kind::empty);
  const auto* e = group.find("E");  // names are not case-sensitive
  REQUIRE(e != nullptr);
  CHECK(e->first_index == 3);
  CHECK(group.element("E", 3)->number == 2.0);
  // An empty value leaves its element as it was: D(4) and D(5) keep nothing from this group.
  CHECK(group.element("D", 4) == nullptr);
}

TEST_CASE("comment cards, trailing comments and values over several cards") {
  const auto deck = read_namelist_deck(
      "C A COMMENT CARD\n"
      "/ ANOTHER\n"
      " $GENDAT TITLE = 0H*A/B*,   / THE SLASH IN THE STRING IS KEPT\n"
      "    TABLE = 6HCDT   ,1,6HMACH  , 3,1,1,1,   / A TRAILING COMMENT\n"
      "       4.0,.430,\n"
      "\n"
      "       4.5,.420, 5.0,.410,\n"
      " $END\n",
      "deck.inp");
  REQUIRE(deck.groups.size() == 1);
  CHECK(deck.groups[0].find("TITLE")->values[0].text == "A/B");
  const auto* table = deck.groups[0].find("TABLE");
  REQUIRE(table->values.size() == 13);
  CHECK(table->values[12].number == 0.410);
  CHECK(table->values[12].at.line == 7);
}

TEST_CASE("a Hollerith string runs to column 80 of its card, blanks included") {
  const auto deck = read_namelist_deck(" $TAB TABLE = 6HCDT\n $", "deck.inp");
  CHECK(deck.groups[0].find("TABLE")->values[0].text == "CDT   ");
}

TEST_CASE("errors point at the card and column, say what was expected and how to fix it") {
  SUBCASE("a missing '='") {
    const Raised raised = error_of(" $GENDAT\n    CRITR  6HALTITO,\n $");
    CHECK(raised.line == 2);
    CHECK(raised.column == 12);
    CHECK(raised.message.find("deck.inp:2:12: expected '=' after CRITR") == 0);
    // The card and a caret under the column.
    CHECK(raised.message.find(" 2 |     CRITR  6HALTITO,\n   |            ^\n") != std::string::npos);
  }
  SUBCASE("a missing '=' after a comma is not taken for a value") {
    const Raised raised = error_of(" $GENDAT EVENT = 2.,\n    CRITR  6HTIME  ,\n $");
    CHECK(raised.line == 2);
    CHECK(raised.message.find("expected '=' after CRITR") != std::string::npos);
  }
  SUBCASE("a name where a value belongs suggests the Hollerith string") {
    const Raised raised = error_of(" $GENDAT CRITR = ALTITO, $");
    CHECK(raised.column == 18);
    CHECK(raised.message.find("6HALTITO") != std::string::npos);
  }
  SUBCASE("a missing comma between assignments") {
    const Raised raised = error_of(" $GENDAT VALUE = 0.0\n    DT = 2., $");
    CHECK(raised.line == 2);
    CHECK(raised.column == 5);
    CHECK(raised.message.find("expected ','") != std::string::npos);
  }
  SUBCASE("two decimal points") {
    const Raised raised = error_of(" $GENDAT DT = 4.0..430, $");
    CHECK(raised.column == 18);
  }
  SUBCASE("a Hollerith count longer than its card") {
    const Raised raised = error_of(" $GENDAT CRITR = 99HALTITO, $");
    CHECK(raised.column == 18);
    CHECK(raised.message.find("99H") != std::string::npos);
  }
  SUBCASE("an unclosed delimited string") {
    CHECK(error_of(" $GENDAT TITLE = 0H*OPEN, $").column == 20);
  }
  SUBCASE("column 1 is the control column") {
    const Raised raised = error_of(" $GENDAT\nDT = 2.,\n $");
    CHECK(raised.line == 2);
    CHECK(raised.column == 1);
    CHECK(raised.message.find("column 2") != std::string::npos);
    CHECK(error_of("X$GENDAT DT = 2., $").column == 1);
    CHECK(error_of("P GENDAT DT = 2., $").column == 1);
  }
  SUBCASE("an unclosed namelist is reported where it opens") {
    const Raised raised = error_of(" $SEARCH $\n $GENDAT\n    DT = 2.,\n");
    CHECK(raised.line == 2);
    CHECK(raised.column == 2);
    CHECK(raised.message.find("not closed") != std::string::npos);
  }
  SUBCASE("a namelist opened inside another") {
    CHECK(error_of(" $GENDAT DT = 2.,\n $TAB $").line == 2);
  }
  SUBCASE("data outside a namelist") {
    CHECK(error_of("  DT = 2.,").column == 3);
  }
  SUBCASE("subscripts, repeats and numbers out of range") {
    CHECK(error_of(" $GENDAT NPC(0) = 1, $").column == 14);
    CHECK(error_of(" $GENDAT NPC(1,2) = 1, $").column == 15);
    CHECK(error_of(" $GENDAT X = 0*1., $").column == 14);
    CHECK(error_of(" $GENDAT X = 200000*1., $").column == 14);
    std::string many = " $GENDAT\n";
    for (int k = 0; k < 11; ++k)
      many += "  X = 100000*1.,\n";
    const Raised too_many = error_of(many + " $");
    CHECK(too_many.line == 12);
    CHECK(too_many.message.find("more than 1000000") != std::string::npos);
    CHECK(error_of(" $GENDAT X = 1.E999, $").column == 14);
    CHECK(error_of(" $GENDAT X = 1.E, $").column == 17);
    CHECK(error_of(" $GENDAT X = 778B, $").column == 16);
    CHECK(error_of(" $GENDAT X = .MAYBE., $").column == 14);
    CHECK(error_of(" $GENDAT X = *1., $").column == 14);
    CHECK(error_of(" $GENDAT X = 3* = 2, $").column == 17);
    CHECK(error_of(" $GENDAT X = , Y $").column == 16);
    CHECK(error_of(" $GENDAT X = $").column == 10);
  }
}

TEST_CASE("written namelists read back to the same values") {
  const auto deck = read_namelist_deck(
      "P$SEARCH\n"
      "  A = 12, -1.5, .5, 1.E5, 2.5D-3, +7., -0., 1.E300, 5.E-324, 123456789012345678901234567890,\n"
      "  B = .TRUE., .F., 777B, , 3*, 2*6HCDT   ,\n"
      "  C(3) = 0H*A/B, C*, 1HX, 0H//,\n"
      " $\n"
      "L$TAB TABLE = 6HCDT   ,1,6HMACH  ,40*.125, $\n",
      "deck.inp");
  const std::string written = post::write_namelist_deck(deck.groups);
  const auto again = read_namelist_deck(written, "written.inp");
  CHECK(test_support::same_namelists(deck.groups, again.groups));
  CHECK(written.find("L$TAB\n") != std::string::npos);
  // An empty Hollerith string is written delimited: 0H alone would open a delimited one.
  CHECK(written.find("    C(3) = 6HA/B, C, 1HX, 0H**,\n") != std::string::npos);
  for (int line = 1; line <= again.text.card_count(); ++line)
    CHECK(again.text.card(line).size() <= 80);
}

TEST_CASE("the input listing follows each namelist's list option (seed Figure 5)") {
  const auto deck = read_namelist_deck(
      " $SEARCH $\n"
      "P$GENDAT EVENT = 1.,\n"
      "C A COMMENT INSIDE\n"
      "    DT = 5., $\n"
      "C A COMMENT BETWEEN\n"
      "L$TAB TABLE = 6HCDT   ,0,.3,\n"
      " $\n",
      "deck.inp");
  CHECK(deck.groups[1].end.line == 4);
  CHECK(post::deck_listing(deck) ==
        "P$GENDAT EVENT = 1.,\n"
        "C A COMMENT INSIDE\n"
        "    DT = 5., $\n"
        "     6  L$TAB TABLE = 6HCDT   ,0,.3,\n"
        "     7   $\n");
}
