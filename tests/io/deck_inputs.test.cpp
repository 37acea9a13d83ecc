// Every deck in tests/data/decks (decks in error, and each input the fuzzer found to break the
// reader once) goes through the reader, the writer's round trip and the checks: it reads, or it
// raises a DeckError that points at a card of the deck.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "post/io/deck_structure.hpp"
#include "post/io/deck_table.hpp"
#include "post/io/deck_vocabulary.hpp"
#include "post/io/namelist.hpp"
#include "post/io/namelist_writer.hpp"
#include "support/namelists.hpp"

TEST_CASE("the decks of tests/data/decks read or raise a DeckError that points into them") {
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(POST_TEST_DATA_DIR) + "/decks")) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string name = entry.path().filename().string();
    CAPTURE(name);
    try {
      const post::NamelistDeck deck = post::read_namelist_deck(text.str(), name);
      const post::NamelistDeck again = post::read_namelist_deck(post::write_namelist_deck(deck.groups), name);
      CHECK(test_support::same_namelists(deck.groups, again.groups));
      (void)post::deck_problems(deck);
      post::check_deck_names(deck);
      post::check_deck_tables(deck);
    } catch (const post::DeckError& error) {
      CHECK(error.where().source == name);
      CHECK(error.where().line >= 1);
      CHECK(error.where().column >= 1);
    }
    ++decks;
  }
  CHECK(decks >= 1);
}
