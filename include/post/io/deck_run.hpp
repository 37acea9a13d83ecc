#pragma once
/// \file
/// \brief A deck's problem as a run of the library: its trajectory (`DeckTrajectory`) and its
/// search (`DeckSearch`). Every input the problem gives is either read or refused: an input the
/// run does not read yet is an error that names it, never left out silently.

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "post/io/deck_reading.hpp"
#include "post/io/deck_search.hpp"
#include "post/io/deck_trajectory.hpp"

namespace post {

/// \brief One problem of a deck, ready to fly.
struct DeckRun {
  DeckTrajectory trajectory;
  DeckSearch search;
};

namespace detail {

/// The inputs a run reads, by namelist (the values each takes are checked where it is read).
inline constexpr std::array<std::string_view, 41> kRunGeneralNames{
    "EVENT",  "CRITR", "VALUE",  "ENDPHS", "ENDPRB", "ENDJOB", "TITLE", "FESN",   "MAXTIM", "ALTMIN", "ALTMAX",
    "NPC",    "MDL",   "PINC",   "PRNT",   "DT",     "TIME",   "RE",    "RP",     "MU",     "OMEGA",  "J2",
    "J3",     "J4",    "ALTITO", "GCLAT",  "GDLAT",  "LONG",   "VELI",  "GAMMAI", "AZVELI", "VELR",   "GAMMAR",
    "AZVELR", "WGTSG", "WPROPI", "WJETT",  "NENG",   "SREF",   "IGUID", "AZL"};
inline constexpr std::array<std::string_view, 4> kRunSteeringNames{"PITPC", "YAWPC", "ROLPC", "ASMAX"};
inline constexpr std::array<std::string_view, 26> kRunSearchNames{
    "SRCHM",  "MAXITR", "OPT",  "OPTVAR", "OPTPH",  "WOPT",  "MODEW",  "NINDV",  "INDVR",
    "INDPH",  "U",      "PERT", "WU",     "NDEPV",  "DEPVR", "DEPPH",  "DEPVAL", "DEPTL",
    "IDEPVR", "LISTIN", "IDEB", "ENDJOB", "OPTTOL", "UTOL",  "CONEPS", "PCTCC"};
inline constexpr std::array<std::string_view, 6> kRunMultiplierNames{"ENDPHS", "CDM", "CLM", "TVC1M", "WD1M", "AE1M"};
inline constexpr std::array<std::string_view, 5> kRunTables{"CDT", "CLT", "TVC1T", "WD1T", "AE1T"};
/// The NPC flags read (Table 11): 2 integration, 3 and 4 initialization, 5 atmosphere, 7
/// acceleration limit, 8 aerodynamic coefficients, 9 propulsion, 16 gravity; 19 (the input
/// print) is the listing's.
inline constexpr std::array<int, 9> kRunFlags{2, 3, 4, 5, 7, 8, 9, 16, 19};

template <std::size_t N>
bool among(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// Refuses every input of `group` that a run does not read.
inline void refuse_unread(const DeckReading& deck, const NamelistGroup& group) {
  for (const NamelistAssignment& assignment : group.assignments) {
    const std::string_view name = assignment.name;
    bool read = false;
    if (group.name == "GENDAT") read = among(kRunGeneralNames, name) || among(kRunSteeringNames, name);
    if (group.name == "SEARCH") read = among(kRunSearchNames, name);
    if (group.name == "TBLMLT") read = among(kRunMultiplierNames, name);
    if (group.name == "TAB") read = name == "TABLE" || name == "ENDPHS";
    if (!read) {
      const DeckVariable* known = find_deck_variable(group.name, name);
      deck.fail(assignment.at,
                assignment.name + " (" + (known ? std::string(known->description) : std::string("a table multiplier")) +
                    ") is not read by post run yet",
                "remove it to fly the deck without it (post check reads every input); docs/decks.md lists what "
                "post run reads");
    }
    if (name != "NPC") continue;
    for (std::size_t k = 0; k < assignment.values.size(); ++k) {
      const int flag = assignment.first_index + static_cast<int>(k);
      const NamelistValue& value = assignment.values[k];
      if (value.kind == NamelistValue::Kind::empty ||
          std::find(kRunFlags.begin(), kRunFlags.end(), flag) != kRunFlags.end())
        continue;
      if (deck.whole(value, "NPC(" + std::to_string(flag) + ")") != 0)
        deck.fail(value.at, "NPC(" + std::to_string(flag) + ") is not read by post run yet",
                  "leave NPC(" + std::to_string(flag) + ") at its stored value 0");
    }
  }
  if (group.name != "TAB") return;
  const NamelistValue* table = group.element("TABLE", 1);
  if (table != nullptr && !among(kRunTables, table->trimmed_text()))
    deck.fail(table->at, "the table " + std::string(table->trimmed_text()) + " is not read by post run yet",
              "post run reads CDT and CLT (of MACH and ALPHA) and the constant TVC1T, WD1T and AE1T");
}

}  // namespace detail

/// \brief Problem `problem` (0-based) of `history` as a run.
/// \throws DeckError at the first input the run does not read or cannot take
inline DeckRun deck_run(const DeckHistory& history, std::size_t problem) {
  const DeckReading deck(history, problem);
  detail::refuse_unread(deck, deck.search());
  for (std::size_t e = 0; e < deck.event_count(); ++e) {
    const DeckEventInput& event = deck.event(e);
    if (const NamelistValue* roving = deck.given(e, "EVENT", 2))
      deck.fail(roving->at, "roving events (EVENT(2)) are not flown by post run yet",
                "give the event as a primary one, EVENT = its number alone");
    detail::refuse_unread(deck, deck.general(e));
    if (event.multipliers) detail::refuse_unread(deck, history.deck().groups[*event.multipliers]);
    for (const std::size_t table : event.tables)
      detail::refuse_unread(deck, history.deck().groups[table]);
  }
  return {deck_trajectory(deck), deck_search(deck)};
}

}  // namespace post
