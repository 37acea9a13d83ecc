#pragma once
/// \file
/// \brief A read deck as JSON: its problems, events and every assignment with its card position,
/// for tools that want the deck without parsing POST's syntax.

#include <cstddef>
#include <string>
#include <vector>

#include "post/io/deck_structure.hpp"
#include "post/io/json.hpp"
#include "post/io/namelist.hpp"

namespace post {

namespace detail {

inline std::string namelist_value_json(const NamelistValue& value) {
  switch (value.kind) {
    case NamelistValue::Kind::empty:
      return "null";
    case NamelistValue::Kind::number:
      return json_number(value.number);
    case NamelistValue::Kind::logical:
      return value.logical ? "true" : "false";
    case NamelistValue::Kind::text:
      return json_string(value.text);
  }
  return "null";
}

inline std::string namelist_group_json(const NamelistGroup& group) {
  std::string out = "{\"namelist\": " + json_string(group.name) + ", \"line\": " + std::to_string(group.at.line) +
                    ", \"assignments\": [";
  for (std::size_t k = 0; k < group.assignments.size(); ++k) {
    const NamelistAssignment& assignment = group.assignments[k];
    out += k == 0 ? "" : ", ";
    out += "{\"name\": " + json_string(assignment.name) +
           ", \"first_index\": " + std::to_string(assignment.first_index) +
           ", \"line\": " + std::to_string(assignment.at.line) +
           ", \"column\": " + std::to_string(assignment.at.column) + ", \"values\": [";
    for (std::size_t v = 0; v < assignment.values.size(); ++v)
      out += (v == 0 ? "" : ", ") + namelist_value_json(assignment.values[v]);
    out += "]}";
  }
  return out + "]}";
}

}  // namespace detail

/// \brief `deck` as one JSON object: `source` and `problems`, each with its `search` namelist
/// and `events` (`event`, `general`, `multipliers` or null, `tables`). A value is a number, a
/// string (a Hollerith string as written), true/false, or null for an empty value.
inline std::string namelist_deck_json(const NamelistDeck& deck, const std::vector<DeckProblemInput>& problems) {
  const auto group = [&](std::size_t index) { return detail::namelist_group_json(deck.groups[index]); };
  std::string out = "{\"source\": " + json_string(deck.text.source()) + ", \"problems\": [";
  for (std::size_t p = 0; p < problems.size(); ++p) {
    out += (p == 0 ? "{\"search\": " : ", {\"search\": ") + group(problems[p].search) + ", \"events\": [";
    for (std::size_t e = 0; e < problems[p].events.size(); ++e) {
      const DeckEventInput& event = problems[p].events[e];
      out += (e == 0 ? "{\"event\": " : ", {\"event\": ") + json_number(event.event) +
             ", \"general\": " + group(event.general) +
             ", \"multipliers\": " + (event.multipliers ? group(*event.multipliers) : std::string("null")) +
             ", \"tables\": [";
      for (std::size_t t = 0; t < event.tables.size(); ++t)
        out += (t == 0 ? "" : ", ") + group(event.tables[t]);
      out += "]}";
    }
    out += "]}";
  }
  return out + "]}";
}

}  // namespace post
