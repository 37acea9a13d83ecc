#pragma once
/// \file
/// \brief A deck's problems and events: POST's sequence of namelists, checked.
///
/// The seed's input rules (Figures 22 and 23): every problem opens with $SEARCH; then one
/// $GENDAT per event, each naming its event (EVENT = 10.); a phase that needs tables follows its
/// $GENDAT with one $TBLMLT and one $TAB per table; the last namelist of each event's input holds
/// ENDPHS = 1; the final event's holds ENDPRB = 1 and, in the last problem, ENDJOB = 1 ends the
/// deck. The first problem has at least two events (a beginning and an end). A later problem may
/// consist of its $SEARCH alone: it flies the events carried over from the problem before.

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "post/io/json.hpp"
#include "post/io/namelist.hpp"
#include "post/io/nearest_names.hpp"

namespace post {

/// \brief One event's input: its $GENDAT and, if the phase has tables, its $TBLMLT and $TABs.
/// Indices are into NamelistDeck::groups.
struct DeckEventInput {
  double event = 0.0;  ///< EVENT(1), the event number
  std::size_t general = 0;
  std::optional<std::size_t> multipliers;
  std::vector<std::size_t> tables;
};

/// \brief One problem: its $SEARCH and its events in deck order.
struct DeckProblemInput {
  std::size_t search = 0;
  std::vector<DeckEventInput> events;
};

/// \brief The namelists POST reads.
inline constexpr std::array<std::string_view, 4> kNamelistNames{"SEARCH", "GENDAT", "TBLMLT", "TAB"};

namespace detail {

/// \brief Whether `group` sets `flag` to 1 (ENDPHS, ENDPRB, ENDJOB), the deck's terminators.
inline bool sets_flag(const NamelistGroup& group, std::string_view flag, const DeckText& text) {
  const NamelistAssignment* assignment = group.find(flag);
  if (assignment == nullptr) return false;
  const NamelistValue& value = assignment->values.front();
  if (assignment->values.size() != 1 || value.kind != NamelistValue::Kind::number ||
      (value.number != 0.0 && value.number != 1.0))
    text.fail(assignment->at, std::string(flag) + " takes one value, 1 (or 0 to leave it unset)",
              "write " + std::string(flag) + " = 1,");
  return value.number == 1.0;
}

}  // namespace detail

/// \brief The problems of `deck`, with the sequence rules checked.
/// \throws DeckError naming the namelist out of place and what the rules expect there.
inline std::vector<DeckProblemInput> deck_problems(const NamelistDeck& deck) {
  const DeckText& text = deck.text;
  std::vector<DeckProblemInput> problems;
  bool phase_open = false, problem_open = false, job_ended = false;
  const NamelistGroup* last = nullptr;
  for (std::size_t k = 0; k < deck.groups.size(); ++k) {
    const NamelistGroup& group = deck.groups[k];
    const std::string& name = group.name;
    if (job_ended)
      text.fail(group.at, "$" + name + " follows ENDJOB = 1, which ended the deck",
                "remove the cards after the namelist with ENDJOB = 1, or move ENDJOB to the end");
    if (name != "SEARCH" && name != "GENDAT" && name != "TBLMLT" && name != "TAB") {
      const std::string near = did_you_mean(name, kNamelistNames);
      text.fail(group.at, "$" + name + " is not a POST namelist" + (near.empty() ? "" : "; " + near),
                "POST reads $SEARCH, $GENDAT, $TBLMLT and $TAB");
    }
    if (problems.empty() && name != "SEARCH")
      text.fail(group.at, "a deck opens with $SEARCH, not $" + name,
                "start the deck with $SEARCH (empty, $SEARCH $, if nothing is targeted or optimized)");
    if (name == "SEARCH") {
      if (problem_open)
        text.fail(group.at, "$SEARCH opens a new problem before the previous one ended",
                  "end the previous problem with ENDPRB = 1 in its last event's namelists");
      // A problem is open from its first event to ENDPRB; its $SEARCH alone leaves it closed.
      problems.push_back({k, {}});
    } else if (name == "GENDAT") {
      if (phase_open)
        text.fail(group.at, "$GENDAT starts a new event before the last one's input ended",
                  "end each event's input with ENDPHS = 1 in its last namelist");
      const NamelistValue* event = group.element("EVENT", 1);
      if (event == nullptr)
        text.fail(group.at, "this $GENDAT does not name its event", "give its event number: EVENT = 10.,");
      const NamelistValue& number = *event;
      if (number.kind != NamelistValue::Kind::number || !(number.number > 0.0))
        text.fail(number.at, "an event number is a positive number", "write EVENT = 10.,");
      for (const DeckEventInput& earlier : problems.back().events)
        if (earlier.event == number.number)
          text.fail(number.at, "event " + json_number(number.number) + " is defined twice in this problem",
                    "give each event its own number; to change an event's data later, use the next problem");
      problems.back().events.push_back({number.number, k, std::nullopt, {}});
      phase_open = true;
      problem_open = true;
    } else if (name == "TBLMLT") {
      if (!phase_open || last == nullptr || last->name != "GENDAT")
        text.fail(group.at, "$TBLMLT belongs right after an event's $GENDAT",
                  "put $TBLMLT after the $GENDAT of the phase whose tables it multiplies, before its $TABs");
      problems.back().events.back().multipliers = k;
    } else {
      if (!phase_open || last == nullptr || (last->name != "TBLMLT" && last->name != "TAB"))
        text.fail(group.at, "$TAB follows the phase's $TBLMLT or another $TAB",
                  "put $TBLMLT (empty if no multiplier changes: $TBLMLT $) before the phase's first $TAB");
      problems.back().events.back().tables.push_back(k);
    }
    if (detail::sets_flag(group, "ENDPHS", text)) {
      if (name == "SEARCH") text.fail(group.at, "ENDPHS = 1 in $SEARCH", "ENDPHS ends an event's input: move it");
      phase_open = false;
    }
    if (detail::sets_flag(group, "ENDPRB", text)) {
      if (phase_open)
        text.fail(group.at, "ENDPRB = 1 ends the problem while this event's input is still open",
                  "give the namelist with ENDPRB = 1 also ENDPHS = 1");
      problem_open = false;
    }
    job_ended = detail::sets_flag(group, "ENDJOB", text);
    last = &group;
  }
  if (problems.empty()) text.fail({1, 1}, "the deck has no namelists", "a deck is $SEARCH, then a $GENDAT per event");
  if (phase_open || problem_open) {
    const NamelistGroup& group = deck.groups.back();
    text.fail(group.at, phase_open ? "the deck ends inside an event's input" : "the deck ends inside a problem",
              "end the last event with ENDPHS = 1 and ENDPRB = 1 (and ENDJOB = 1 to end the job)");
  }
  if (problems.front().events.size() < 2)
    text.fail(deck.groups[problems.front().search].at, "the first problem has fewer than two events",
              "a trajectory needs a beginning event and an end event, each a $GENDAT with EVENT =");
  return problems;
}

}  // namespace post
