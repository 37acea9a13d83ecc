#pragma once
/// \file
/// \brief The value an input has at each event of a deck: data carried over from event to event.
///
/// POST reads each event's namelists into the program's memory, so an input keeps the value it
/// was last given until a later event gives another (seed: a value "will be carried over from one
/// phase to the next until overriden by user input"); a table given in a later phase replaces the
/// earlier one of the same name. Within a problem that is all. A problem given as its $SEARCH
/// alone flies the events of the problem before it, with their data (Figure 32's second problem).

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

#include "post/io/deck_structure.hpp"
#include "post/io/namelist.hpp"

namespace post {

/// \brief A read deck with its problems, answering what each input is at each event.
class DeckHistory {
 public:
  /// \param deck a read deck; it must outlive the history
  DeckHistory(const NamelistDeck& deck, std::vector<DeckProblemInput> problems)
      : deck_(deck), problems_(std::move(problems)) {}
  DeckHistory(NamelistDeck&&, std::vector<DeckProblemInput>) = delete;  // it would dangle

  const NamelistDeck& deck() const { return deck_; }
  const std::vector<DeckProblemInput>& problems() const { return problems_; }

  /// \brief The problem whose events problem `problem` flies: itself, or for a $SEARCH-only
  /// problem the nearest earlier one with events.
  const DeckProblemInput& flown(std::size_t problem) const {
    std::size_t p = problem;
    while (p > 0 && problems_[p].events.empty())
      --p;
    return problems_[p];
  }

  /// \brief Element `index` (1-based) of the $GENDAT variable `name` in effect during event
  /// `event` (an index into the flown problem's events), or null if no event up to it gave one.
  const NamelistValue* general(std::size_t problem, std::size_t event, std::string_view name, int index = 1) const {
    const DeckProblemInput& events = flown(problem);
    for (std::size_t e = event + 1; e-- > 0;)
      if (const NamelistValue* value = deck_.groups[events.events[e].general].element(name, index)) return value;
    return nullptr;
  }

  /// \brief The $TAB of table `name` (e.g. "CDT") in effect during event `event`, or null.
  const NamelistGroup* table(std::size_t problem, std::size_t event, std::string_view name) const {
    const DeckProblemInput& events = flown(problem);
    for (std::size_t e = event + 1; e-- > 0;) {
      const std::vector<std::size_t>& tables = events.events[e].tables;
      for (auto it = tables.rbegin(); it != tables.rend(); ++it) {
        const NamelistGroup& group = deck_.groups[*it];
        const NamelistValue* first = group.element("TABLE", 1);
        if (first != nullptr && first->kind == NamelistValue::Kind::text && first->trimmed_text() == name)
          return &group;
      }
    }
    return nullptr;
  }

  /// \brief The $TBLMLT multiplier `name` (e.g. "CDM") in effect during event `event`, or null.
  const NamelistValue* multiplier(std::size_t problem, std::size_t event, std::string_view name) const {
    const DeckProblemInput& events = flown(problem);
    for (std::size_t e = event + 1; e-- > 0;)
      if (events.events[e].multipliers)
        if (const NamelistValue* value = deck_.groups[*events.events[e].multipliers].element(name, 1)) return value;
    return nullptr;
  }

 private:
  const NamelistDeck& deck_;
  std::vector<DeckProblemInput> problems_;
};

}  // namespace post
