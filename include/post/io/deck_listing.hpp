#pragma once
/// \file
/// \brief The input listing POST prints: the cards of each namelist as its list option asks.
///
/// Seed Figure 5, "special namelist list options": column 1 of a namelist's opening card blank
/// lists only the cards containing errors (a read deck has none: the reader stops at the first
/// and prints it), P lists every card of the namelist, L every card with its card count.

#include <cstddef>
#include <string>

#include "post/io/namelist.hpp"

namespace post {

/// \brief The listing of `deck`: for each namelist opened with P or L, its cards from `$NAME` to
/// its closing `$`, the comment cards among them included; with L each card is preceded by its
/// number.
inline std::string deck_listing(const NamelistDeck& deck) {
  std::string out;
  for (const NamelistGroup& group : deck.groups) {
    if (group.list_option == ' ') continue;
    for (int line = group.at.line; line <= group.end.line; ++line) {
      if (group.list_option == 'L') {
        std::string number = std::to_string(line);
        out += std::string(number.size() < 6 ? 6 - number.size() : 0, ' ') + number + "  ";
      }
      out += std::string(deck.text.card(line)) + '\n';
    }
  }
  return out;
}

}  // namespace post
