#pragma once
/// \file
/// \brief One problem of a deck as a run reads it: each input given at an event or in effect
/// there (carried over), in SI, with errors that point at the card.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "post/core/units.hpp"
#include "post/io/deck_history.hpp"
#include "post/io/deck_vocabulary.hpp"

namespace post {

/// \brief Reads problem `problem` of a deck's history: the values of its $SEARCH and of the
/// $GENDAT, $TBLMLT and $TAB of the events it flies. The deck's units are English (seed, the
/// decks of Figures 29-39).
class DeckReading {
 public:
  /// \param history a deck's history; it must outlive the reading
  DeckReading(const DeckHistory& history, std::size_t problem) : history_(history), problem_(problem) {}
  DeckReading(DeckHistory&&, std::size_t) = delete;  // it would dangle

  const DeckText& text() const { return history_.deck().text; }
  const DeckHistory& history() const { return history_; }
  std::size_t problem() const { return problem_; }
  std::size_t event_count() const { return flown().events.size(); }
  const DeckEventInput& event(std::size_t e) const { return flown().events[e]; }
  const NamelistGroup& general(std::size_t e) const { return history_.deck().groups[event(e).general]; }
  const NamelistGroup& search() const { return history_.deck().groups[history_.problems()[problem_].search]; }

  /// \brief The number of event `e` as phases are named: "10" for EVENT = 10.0, "2.5" for 2.5.
  std::string event_name(std::size_t e) const { return number_name(event(e).event); }

  /// \brief Element `index` of $GENDAT variable `name` given at event `e` itself, or null.
  const NamelistValue* given(std::size_t e, std::string_view name, int index = 1) const {
    return general(e).element(name, index);
  }
  /// \brief Element `index` of $GENDAT variable `name` in effect at event `e`, or null.
  const NamelistValue* in_effect(std::size_t e, std::string_view name, int index = 1) const {
    return history_.general(problem_, e, name, index);
  }
  /// \brief Element `index` of $SEARCH variable `name`, or null.
  const NamelistValue* searched(std::string_view name, int index = 1) const { return search().element(name, index); }

  /// \brief A $GENDAT value in effect at `e` in SI (by the unit its vocabulary entry gives), or
  /// none if no event up to `e` gave it.
  std::optional<double> si(std::size_t e, std::string_view name, int index = 1) const {
    const NamelistValue* value = in_effect(e, name, index);
    if (value == nullptr) return std::nullopt;
    const DeckVariable* variable = find_deck_variable("GENDAT", name);
    return to_si(number(*value), variable != nullptr ? variable->dimension : Dimension::dimensionless,
                 UnitSystem::english);
  }

  /// \brief A $GENDAT value in effect at `e` in SI that the run needs.
  /// \throws DeckError at event `e`'s $GENDAT if no event up to it gave one
  double required_si(std::size_t e, std::string_view name, const std::string& why, int index = 1) const {
    const std::optional<double> value = si(e, name, index);
    if (!value)
      fail(general(e).at, "event " + event_name(e) + " has no " + indexed(name, index) + " (" + why + ")",
           "give " + indexed(name, index) + " in this event's $GENDAT or an earlier one");
    return *value;
  }

  /// \brief A program flag (NPC, IGUID) in effect at `e`, or its stored value.
  int flag(std::size_t e, std::string_view name, int index, int stored) const {
    const NamelistValue* value = in_effect(e, name, index);
    return value == nullptr ? stored : whole(*value, indexed(name, index));
  }

  /// \brief A value's number (the vocabulary check has refused other kinds of value for numbers).
  double number(const NamelistValue& value) const {
    if (value.kind != NamelistValue::Kind::number)
      fail(value.at, "a number is expected here", "give a number, e.g. 1.0 or 1E3");
    return value.number;
  }

  /// \brief A value that must be a whole number.
  int whole(const NamelistValue& value, const std::string& what) const {
    const double x = number(value);
    if (x != std::floor(x) || std::abs(x) > 1e9)
      fail(value.at, what + " is a whole number, not " + number_name(x), "give a whole number, e.g. 1");
    return static_cast<int>(x);
  }

  [[noreturn]] void fail(DeckPosition at, std::string problem, std::string fix) const {
    text().fail(at, std::move(problem), std::move(fix));
  }

  /// \brief `NAME(k)`, or `NAME` for its first element.
  static std::string indexed(std::string_view name, int index) {
    return std::string(name) + (index == 1 ? "" : "(" + std::to_string(index) + ")");
  }

  /// \brief A number in the fewest digits that read back as it ("10", "2.5", "0.001").
  static std::string number_name(double x) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, result.ptr);
  }

 private:
  const DeckProblemInput& flown() const { return history_.flown(problem_); }

  const DeckHistory& history_;
  std::size_t problem_;
};

}  // namespace post
