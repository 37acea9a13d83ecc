#pragma once
/// \file
/// \brief Namelists written back as cards that read_namelist_deck reads to the same values.
///
/// Each namelist opens on its own card (`P$GENDAT`, with its list option), each assignment starts
/// a card indented four columns, values follow separated by commas and continue on further cards
/// past column 72, and ` $` closes the namelist. Numbers are written with the fewest digits that
/// read back to the same double (integers without a decimal point), texts as nH strings with
/// every character (an empty one as 0H**), empty values as nothing between two commas.

#include <charconv>
#include <cstddef>
#include <string>
#include <vector>

#include "post/io/namelist.hpp"

namespace post {

namespace detail {

inline std::string namelist_value_text(const NamelistValue& value) {
  switch (value.kind) {
    case NamelistValue::Kind::empty:
      return {};
    case NamelistValue::Kind::logical:
      return value.logical ? ".TRUE." : ".FALSE.";
    case NamelistValue::Kind::text:  // 0H would open a delimited string: an empty one is 0H**
      return value.text.empty() ? std::string("0H**") : std::to_string(value.text.size()) + 'H' + value.text;
    case NamelistValue::Kind::number:
      break;
  }
  char buffer[400];
  if (value.integer) {
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, value.number, std::chars_format::fixed, 0);
    return std::string(buffer, written.ptr);
  }
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value.number);
  std::string text(buffer, written.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += '.';
  return text;
}

}  // namespace detail

/// \brief The cards of `group`, each ending in a newline.
inline std::string write_namelist_group(const NamelistGroup& group) {
  constexpr std::size_t kLastColumn = 72;
  std::string out =
      (group.list_option == ' ' ? std::string(" ") : std::string(1, group.list_option)) + '$' + group.name + '\n';
  for (const NamelistAssignment& assignment : group.assignments) {
    std::string card = "    " + assignment.name;
    if (assignment.subscripted) card += '(' + std::to_string(assignment.first_index) + ')';
    card += " =";
    for (const NamelistValue& value : assignment.values) {
      const std::string text = detail::namelist_value_text(value);
      if (card.size() + text.size() + 2 > kLastColumn && card.size() > 8) {
        out += card + '\n';
        card = "       ";
      }
      card += ' ' + text + ',';
    }
    out += card + '\n';
  }
  return out + " $\n";
}

/// \brief The cards of `groups` in order: a deck that reads back to the same namelists.
inline std::string write_namelist_deck(const std::vector<NamelistGroup>& groups) {
  std::string out;
  for (const NamelistGroup& group : groups)
    out += write_namelist_group(group);
  return out;
}

}  // namespace post
