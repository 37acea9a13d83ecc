#include "post/io/deck_vocabulary.hpp"

#include <doctest/doctest.h>

#include <string>
#include <string_view>
#include <vector>

#include "post/io/deck_output_names.hpp"

namespace {

// The column and problem the vocabulary check raises on a namelist holding `body`.
std::pair<int, std::string> error_of(std::string_view namelist, std::string_view body) {
  const std::string text = " $" + std::string(namelist) + ' ' + std::string(body) + " $";
  const post::NamelistDeck deck = post::read_namelist_deck(text, "deck.inp");
  try {
    post::check_deck_names(deck);
  } catch (const post::DeckError& error) {
    return {error.where().column, error.problem()};
  }
  FAIL("the names were accepted: " << text);
  return {};
}

bool accepted(std::string_view namelist, std::string_view body) {
  const std::string text = " $" + std::string(namelist) + ' ' + std::string(body) + " $";
  post::check_deck_names(post::read_namelist_deck(text, "deck.inp"));
  return true;
}

}  // namespace

TEST_CASE("deck names are checked against the vocabulary, with the nearest names for a misspelled one") {
  CHECK(accepted("GENDAT", "EVENT = 1., ALTITO = 0., NPC(32) = 1, IGUID = 0, 0, 3., CRITR = 6HALTITO,"));
  CHECK(accepted("SEARCH", "NINDV = 2, INDVR = 6HDBANK ,5HCRITR, U = -26.7, 100., OPT = 1,"));
  CHECK(accepted("TBLMLT", "CDM = 1.1, CLM = .9, CNANM = 5HALPHA,"));
  CHECK(accepted("TAB", "TABLE = 6HCDT   ,1,6HMACH  ,2,1,1,1, 0.,.3, 5.,.2, ENDPHS = 1,"));

  const auto misspelled = error_of("GENDAT", "ALTITU = 0.,");
  CHECK(misspelled.first == 10);
  CHECK(misspelled.second == "ALTITU is not a $GENDAT variable; did you mean ALTITO?");
  CHECK(error_of("SEARCH", "OPTVR = 6HWEIGHT,").second.find("did you mean OPTVAR?") != std::string::npos);
  // A variable of another namelist is not taken: OPTVAR belongs to $SEARCH.
  CHECK(error_of("GENDAT", "OPTVAR = 6HWEIGHT,").second.find("not a $GENDAT variable") != std::string::npos);
  CHECK(error_of("TBLMLT", "CDX = 1.,").second.find("not a $TBLMLT variable") != std::string::npos);
}

TEST_CASE("subscripts stay within a variable's elements and values have its type") {
  CHECK(error_of("GENDAT", "NPC(33) = 1,").second == "NPC has 32 elements, and this assignment reaches element 33");
  CHECK(error_of("GENDAT", "IGUID(14) = 1, 2, 3,").second.find("reaches element 16") != std::string::npos);
  CHECK(error_of("GENDAT", "DT = 1., 2.,").second.find("has 1 element") != std::string::npos);
  // An integer flag takes 3 or 3. but not 3.5; a criterion is a Hollerith name, not a number.
  CHECK(accepted("GENDAT", "NPC(9) = 1.,"));
  const auto fraction = error_of("GENDAT", "NPC(9) = 1.5,");
  CHECK(fraction.first == 19);
  CHECK(fraction.second == "NPC takes an integer");
  CHECK(error_of("GENDAT", "CRITR = 10.,").second == "CRITR takes a Hollerith name (nHNAME)");
  CHECK(error_of("GENDAT", "DT = 4HFAST,").second == "DT takes a number");
  CHECK(error_of("GENDAT", "DT = .TRUE.,").second == "DT takes a number");
}

TEST_CASE("a $TAB names a known table") {
  const auto unknown = error_of("TAB", "TABLE = 6HCDX   ,0,1.,");
  CHECK(unknown.first == 15);
  CHECK(unknown.second.find("did you mean CDT?") != std::string::npos);
  CHECK(error_of("TAB", "TABLE = 1., 2.,").second.find("TABLE starts with the name of a known table") == 0);
}

TEST_CASE("Hollerith names of variables the library does not have are listed, with the nearest ones") {
  const post::NamelistDeck deck = post::read_namelist_deck(
      " $SEARCH OPTVAR = 6HWEIGHT, DEPVR = 6HALTITO, 4HVELI, 6HGAMMAI,\n"
      "    INDVR = 6HPITPC2, 5HTVC1M, 5HTABL1, 5HCRITR, 5HWGTSG, 6HPITCP2, $\n"
      " $GENDAT EVENT = 1., CRITR = 6HALTITU, DGF(3) = 6HHEATRT, PRNT = 4HTIME, 5HXMAX1, $\n"
      " $TAB TABLE = 6HCDT   ,2,6HMACH  ,5HTHTPL, $\n",
      "deck.inp");
  const std::vector<post::UnknownDeckName> unknown = post::unknown_deck_names(deck);
  REQUIRE(unknown.size() == 4);
  CHECK(unknown[0].name == "PITCP2");
  CHECK(unknown[0].variable == "INDVR");
  CHECK(unknown[1].name == "ALTITU");
  CHECK(unknown[1].nearest == "did you mean ALTITO or altitude?");
  CHECK(unknown[1].at.line == 3);
  CHECK(unknown[1].at.column == 30);
  CHECK(unknown[2].name == "XMAX1");
  CHECK(unknown[3].name == "THTPL");
  CHECK(unknown[3].variable == "TABLE");
}
