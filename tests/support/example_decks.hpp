#pragma once
// The text of a deck in examples/decks.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace test_support {

inline std::string example_deck(const std::string& name) {
  std::ifstream in(std::string(POST_TEST_DATA_DIR) + "/../../examples/decks/" + name);
  REQUIRE_MESSAGE(in, "cannot open examples/decks/" << name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace test_support
