#pragma once
/// \file
/// \brief A $TAB's TABLE array read into its name, arguments and values, and made a post::Table.
///
/// The layout is the one the seed's decks show (Figures 32, 34 and 36): TABLE = name, the number
/// of arguments k, then
/// - k = 0: the constant value;
/// - k = 1: the argument's Hollerith name, the number of points n, three options, then the n
///   (argument, value) pairs;
/// - k = 2: both arguments' names, the points per row n and the number of rows m, eight options,
///   then m rows, each the second argument's value and n (first argument, value) pairs.
/// The seed does not say what the options mean. Every table of Figure 32 gives 1 for all of them;
/// Figure 36 gives 3 for the first option of two monovariant tables, which may select the cubic
/// interpolation the seed mentions. The library reads 1 (as linear interpolation, the ends held)
/// and refuses any other value, naming the option, rather than guess. Trivariant tables, which no
/// deck of the seed shows, are refused likewise.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/row_wise_table.hpp"
#include "post/core/table.hpp"
#include "post/io/namelist.hpp"

namespace post {

/// \brief A $TAB's table as the deck gives it, in the deck's units.
struct DeckTableInput {
  std::string name;                    ///< e.g. "CDT"
  std::vector<std::string> arguments;  ///< the arguments' names, first argument first
  double constant = 0.0;               ///< the value of a constant table
  std::vector<TableRow<>> rows;        ///< one row for a monovariant table (its `second` unused)
  DeckPosition at;                     ///< the TABLE assignment
};

namespace detail {

/// \brief Reads the TABLE array of `group` element by element, failing at the element in error.
class DeckTableReader {
 public:
  DeckTableReader(const NamelistGroup& group, const DeckText& text) : text_(text) {
    const NamelistAssignment* table = group.find("TABLE");
    if (table == nullptr) text.fail(group.at, "this $TAB has no TABLE", "give the table: TABLE = 6HCDT   ,1,...");
    if (table->first_index != 1)
      text.fail(table->at, "TABLE is given from element " + std::to_string(table->first_index),
                "give the whole table from its first element: TABLE = name, arguments, ...");
    values_ = &table->values;
    at_ = table->at;
  }

  DeckTableInput read() {
    DeckTableInput input;
    input.at = at_;
    input.name = name("the table's name");
    const int arguments = count("the number of arguments", 0, 3);
    if (arguments == 3)
      fail(position_ - 1, "trivariant tables are not read yet (no deck of the seed shows their layout)",
           "give the table as bivariant tables in the third argument's values");
    for (int k = 0; k < arguments; ++k)
      input.arguments.push_back(name("an argument's name"));
    if (arguments == 0) {
      input.constant = number("the constant value");
    } else if (arguments == 1) {
      const int points = count("the number of points", 1, kMaxPoints);
      options(3);
      input.rows.push_back(row(0.0, points));
    } else {
      const int points = count("the number of points per row", 1, kMaxPoints);
      const int rows = count("the number of rows", 1, kMaxPoints);
      options(8);
      for (int r = 0; r < rows; ++r) {
        const double second = number("the row's second argument");
        input.rows.push_back(row(second, points));
      }
    }
    if (position_ != values_->size())
      fail(position_, "TABLE has " + std::to_string(values_->size() - position_) + " values past the table's end",
           "check the numbers of points and rows against the values given");
    return input;
  }

 private:
  static constexpr int kMaxPoints = 10000;

  [[noreturn]] void fail(std::size_t index, std::string problem, std::string fix) const {
    const DeckPosition at = index < values_->size() ? (*values_)[index].at : at_;
    text_.fail(at, "TABLE element " + std::to_string(index + 1) + ": " + problem, std::move(fix));
  }

  const NamelistValue& next(const char* what) {
    if (position_ >= values_->size())
      fail(position_, std::string("the table ends before ") + what,
           "check the numbers of points and rows against the values given");
    return (*values_)[position_++];
  }

  std::string name(const char* what) {
    const NamelistValue& value = next(what);
    if (value.kind != NamelistValue::Kind::text)
      fail(position_ - 1, std::string(what) + " is a Hollerith name", "write it as nHNAME, e.g. 4HMACH");
    return std::string(value.trimmed_text());
  }

  double number(const char* what) {
    const NamelistValue& value = next(what);
    if (value.kind != NamelistValue::Kind::number)
      fail(position_ - 1, std::string(what) + " is a number", "give a number here");
    return value.number;
  }

  int count(const char* what, int least, int most) {
    const double value = number(what);
    if (value != std::floor(value) || value < least || value > most)
      fail(position_ - 1,
           std::string(what) + " is an integer from " + std::to_string(least) + " to " + std::to_string(most),
           "check the table's header: name, arguments, counts, options");
    return static_cast<int>(value);
  }

  void options(int count) {
    for (int k = 1; k <= count; ++k) {
      const double option = number("the table's options");
      if (option != 1.0)
        fail(position_ - 1,
             "option " + std::to_string(k) + " is " + std::to_string(option) +
                 "; the seed does not say what values other than 1 mean",
             "give 1 (linear interpolation, the ends held), the only option value the library reads");
    }
  }

  TableRow<> row(double second, int points) {
    TableRow<> row{second, {}, {}};
    for (int k = 0; k < points; ++k) {
      row.first.push_back(number("a breakpoint"));
      row.values.push_back(number("a value"));
    }
    return row;
  }

  const DeckText& text_;
  const std::vector<NamelistValue>* values_ = nullptr;
  DeckPosition at_;
  std::size_t position_ = 0;
};

}  // namespace detail

/// \brief The table of the $TAB `group`.
/// \throws DeckError at the element that does not fit the layout.
inline DeckTableInput read_deck_table(const NamelistGroup& group, const DeckText& text) {
  return detail::DeckTableReader(group, text).read();
}

/// \brief `input` as a post::Table of its `N` arguments: each argument scaled by its
/// `argument_scale` and each value by `value_scale` (deck units to SI); a bivariant table's axes
/// are {second argument, first argument} (post::row_wise_table).
/// \throws DeckError at the TABLE if the table has another number of arguments, or if its
/// breakpoints do not increase (with the table's own message)
template <std::size_t N>
requires(N <= 2) Table<N> deck_table(const DeckTableInput& input, const DeckText& text,
                                     const std::array<double, N>& argument_scale, double value_scale) {
  if (input.arguments.size() != N)
    text.fail(input.at,
              "table " + input.name + " has " + std::to_string(input.arguments.size()) + " arguments where " +
                  std::to_string(N) + " are expected",
              "give " + input.name + " as a table of " + std::to_string(N) + (N == 1 ? " argument" : " arguments"));
  TableOptions<double> options;
  options.name = "table " + input.name;
  try {
    if constexpr (N == 0) {
      return Table<0>(input.constant * value_scale, options);
    } else {
      std::vector<TableRow<>> rows = input.rows;
      for (TableRow<>& row : rows) {
        if constexpr (N == 2) row.second *= argument_scale[1];
        for (double& x : row.first)
          x *= argument_scale[0];
        for (double& y : row.values)
          y *= value_scale;
      }
      if constexpr (N == 1) {
        return Table<1>(std::move(rows.front().first), std::move(rows.front().values), options);
      } else {
        return row_wise_table(rows, options);
      }
    }
  } catch (const InputError& error) {
    text.fail(input.at, "table " + input.name + ": " + error.problem(), error.fix());
  }
}

/// \brief Reads every $TAB of `deck` and makes it a post::Table in the deck's units, so that a
/// layout that does not add up, an option the library does not read or breakpoints that do not
/// increase are found before any run.
/// \throws DeckError at the first table in error
inline void check_deck_tables(const NamelistDeck& deck) {
  for (const NamelistGroup& group : deck.groups) {
    if (group.name != "TAB") continue;
    const DeckTableInput table = read_deck_table(group, deck.text);
    if (table.arguments.empty()) (void)deck_table<0>(table, deck.text, {}, 1.0);
    if (table.arguments.size() == 1) (void)deck_table<1>(table, deck.text, {1.0}, 1.0);
    if (table.arguments.size() == 2) (void)deck_table<2>(table, deck.text, {1.0, 1.0}, 1.0);
  }
}

}  // namespace post
