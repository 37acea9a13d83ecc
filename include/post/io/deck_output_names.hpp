#pragma once
/// \file
/// \brief The Hollerith names of a deck that name variables the library does not have.
///
/// Criteria, targets, objectives, feedback variables, print and monitor lists and table
/// arguments name output variables (CRITR = 6HALTITO); controls name inputs (INDVR = 6HDBANK).
/// Such a name is a value, not a variable, so check_deck_names does not judge it; this lists the
/// ones that neither the output dictionary (kFlightVariableInfo, by descriptive or POST name) nor
/// the deck vocabulary has, with the nearest names, so that a user sees before any run which
/// parts of a deck the library cannot fly yet and which names are misspelled.

#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "post/io/deck_vocabulary.hpp"
#include "post/io/namelist.hpp"
#include "post/io/nearest_names.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief A Hollerith name that names no variable of the library: where, in which variable,
/// and the nearest known names ("" if none is near).
struct UnknownDeckName {
  std::string name;
  std::string variable;
  DeckPosition at;
  std::string nearest;
};

namespace detail {

inline bool names_output(std::string_view namelist, std::string_view variable) {
  if (namelist == "TAB") return variable == "TABLE";
  for (const std::string_view name : {"CRITR", "OPTVAR", "DEPVR", "DGF", "PRNT", "MONX", "MONY"})
    if (variable == name) return true;
  return false;
}

/// \brief Whether `name` is an input a control may set: a $GENDAT variable, an element of one
/// written with its index appended (PITPC2 for PITPC(2)), a table multiplier, a TABLk of the
/// $SEARCH tables, or CRITR (the value of an event's criterion).
inline bool is_control_name(std::string_view name) {
  if (name == "CRITR" || find_deck_variable("GENDAT", name) != nullptr) return true;
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1])))
    --digits;
  if (digits < name.size() && digits > 0) {
    const std::string_view base = name.substr(0, digits);
    if (base == "TABL" || find_deck_variable("GENDAT", base) != nullptr) return true;
  }
  return !multiplier_variable(name).name.empty();
}

inline std::vector<std::string> output_names() {
  std::vector<std::string> names;
  for (const auto& info : kFlightVariableInfo<double>) {
    names.emplace_back(info.name);
    if (!info.alias.empty()) names.emplace_back(info.alias);
  }
  return names;
}

}  // namespace detail

/// \brief The Hollerith names of `deck` that name no output variable of the dictionary (in
/// CRITR, OPTVAR, DEPVR, DGF, PRNT, MONX, MONY and a $TAB's arguments) or no input a control can
/// set (INDVR), in deck order.
inline std::vector<UnknownDeckName> unknown_deck_names(const NamelistDeck& deck) {
  static const std::vector<std::string> outputs = detail::output_names();
  std::vector<UnknownDeckName> unknown;
  for (const NamelistGroup& group : deck.groups) {
    for (const NamelistAssignment& assignment : group.assignments) {
      const bool output = detail::names_output(group.name, assignment.name);
      const bool control = group.name == "SEARCH" && assignment.name == "INDVR";
      if (!output && !control) continue;
      // A table's first element is its own name; the tables are checked by check_deck_names.
      const std::size_t first = group.name == "TAB" ? 1 : 0;
      for (std::size_t k = first; k < assignment.values.size(); ++k) {
        const NamelistValue& value = assignment.values[k];
        if (value.kind != NamelistValue::Kind::text) continue;
        const std::string name(value.trimmed_text());
        if (name.empty()) continue;  // a blank name names nothing, as a blank place in a print list
        const bool known = output ? lookup_flight_variable<double>(name) != nullptr : detail::is_control_name(name);
        if (!known) unknown.push_back({name, assignment.name, value.at, output ? did_you_mean(name, outputs) : ""});
      }
    }
  }
  return unknown;
}

}  // namespace post
