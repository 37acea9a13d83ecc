#pragma once
/// \file
/// \brief An input deck's text as numbered cards, and the error that points into it.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "post/core/error.hpp"

namespace post {

/// \brief A place in a deck: 1-based line (card) and column.
struct DeckPosition {
  int line = 0;
  int column = 0;
};

/// \brief An error in a deck, printed as compilers print theirs: `file:line:column: problem`,
/// the card itself, a caret under the column, and the fix (seed, "Input Procedures", item 5:
/// "a diagnostic below any card in error with an arrow pointing to the erroneous column").
class DeckError : public InputError {
 public:
  DeckError(std::string problem, std::string fix, std::string source, DeckPosition at, std::string_view card)
      : InputError(std::move(problem), std::move(fix), located(std::move(source), at)) {
    const int column = at.column;
    const std::string number = std::to_string(at.line);
    listing_ = where().source + ':' + number + ':' + std::to_string(column) + ": " + this->problem() + '\n';
    std::string shown(card);
    for (char& c : shown)
      if (c == '\t') c = ' ';  // one column per character, so the caret stays under it
    listing_ += ' ' + number + " | " + shown + '\n';
    listing_ += std::string(number.size() + 1, ' ') + " | " + std::string(column > 1 ? column - 1 : 0, ' ') + "^\n";
    if (!this->fix().empty()) listing_ += "Fix: " + this->fix();
  }

  const char* what() const noexcept override { return listing_.c_str(); }

 private:
  static ErrorLocation located(std::string source, DeckPosition at) {
    ErrorLocation where;
    where.source = std::move(source);
    where.line = at.line;
    where.column = at.column;
    return where;
  }

  std::string listing_;
};

/// \brief A deck's text split into cards (lines, without their line ends), with its source name.
class DeckText {
 public:
  DeckText(std::string_view text, std::string source) : source_(std::move(source)) {
    std::size_t begin = 0;
    while (begin <= text.size()) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string_view::npos) end = text.size();
      std::string_view card = text.substr(begin, end - begin);
      if (!card.empty() && card.back() == '\r') card.remove_suffix(1);
      if (end == text.size() && card.empty()) break;
      cards_.emplace_back(card);
      begin = end + 1;
    }
  }

  const std::string& source() const { return source_; }
  int card_count() const { return static_cast<int>(cards_.size()); }

  /// \brief Card `line`, 1-based.
  std::string_view card(int line) const { return cards_[static_cast<std::size_t>(line - 1)]; }

  /// \brief Throws a DeckError at `at`, showing its card.
  [[noreturn]] void fail(DeckPosition at, std::string problem, std::string fix) const {
    const std::string_view shown = at.line >= 1 && at.line <= card_count() ? card(at.line) : std::string_view{};
    throw DeckError(std::move(problem), std::move(fix), source_, at, shown);
  }

 private:
  std::string source_;
  std::vector<std::string> cards_;
};

}  // namespace post
