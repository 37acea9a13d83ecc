#pragma once
/// \file
/// \brief POST's extended namelist input: the reader of a deck's cards into namelist groups.
///
/// The syntax is the one the seed describes ("Input Procedures", Figures 5 and 23):
/// - Column 1 is a control column: C or / makes the card a comment; blank, P or L may precede
///   the `$` that opens a namelist (the list option: errors only, every card, every card with its
///   count). The data are in columns 2 and on; a `$` may also stand in column 1.
/// - `$NAME` opens namelist NAME; `$` (or `$END`) closes it.
/// - `NAME = v1, v2, ...,` assigns from the first element, `NAME(k) = ...` from element k; the
///   values run over as many cards as they need, and each assignment ends with a comma.
/// - Values: integers, reals (`1.`, `.5`, `1.E5`, `1.D5`), logicals (`.TRUE.`, `.F.`), octal
///   integers in CDC's notation (`777B`), Hollerith strings `nHxxx` (exactly n characters, blanks
///   included; a card is 80 columns, blank past its end) and `0H*xxx*` (delimited by any
///   character not in the string), `M*v` for M copies of v, and an empty value (`,,`, or `M*`
///   followed by a comma) that leaves its element as it was.
/// - A `/` outside a Hollerith string makes the rest of the card a comment.
/// Names are not case-sensitive and are kept in upper case. Anything else is a DeckError that
/// points at the card and column.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "post/io/deck_text.hpp"

namespace post {

/// \brief One value of a namelist assignment.
struct NamelistValue {
  enum class Kind { empty, number, logical, text };

  Kind kind = Kind::empty;
  double number = 0.0;
  bool integer = false;  ///< written without a decimal point or exponent (or in octal)
  bool logical = false;
  std::string text;  ///< a Hollerith string, every character as written
  DeckPosition at;

  /// \brief The Hollerith string without its trailing blanks (how names are compared).
  std::string_view trimmed_text() const {
    const std::size_t end = text.find_last_not_of(' ');
    return end == std::string::npos ? std::string_view{} : std::string_view(text).substr(0, end + 1);
  }
};

/// \brief `NAME(first_index) = values`: the values go to elements first_index, first_index + 1, ...
struct NamelistAssignment {
  std::string name;  ///< upper case
  int first_index = 1;
  bool subscripted = false;           ///< written with `(k)`
  std::vector<NamelistValue> values;  ///< repeats expanded
  DeckPosition at;
};

/// \brief One namelist, `$NAME ... $`.
struct NamelistGroup {
  std::string name;        ///< upper case, without the `$`
  char list_option = ' ';  ///< column 1 of its opening card: ' ', 'P' or 'L'
  DeckPosition at;         ///< its `$NAME`
  DeckPosition end;        ///< the `$` that closes it
  std::vector<NamelistAssignment> assignments;

  /// \brief The last assignment to `variable` (upper case), or null.
  const NamelistAssignment* find(std::string_view variable) const {
    for (auto it = assignments.rbegin(); it != assignments.rend(); ++it)
      if (it->name == variable) return &*it;
    return nullptr;
  }

  /// \brief The value element `index` (1-based) of `variable` last received here, or null if no
  /// assignment gave it one (an empty value gives none).
  const NamelistValue* element(std::string_view variable, int index) const {
    const NamelistValue* found = nullptr;
    for (const NamelistAssignment& assignment : assignments) {
      if (assignment.name != variable || index < assignment.first_index) continue;
      const auto offset = static_cast<std::size_t>(index - assignment.first_index);
      if (offset < assignment.values.size() && assignment.values[offset].kind != NamelistValue::Kind::empty)
        found = &assignment.values[offset];
    }
    return found;
  }
};

/// \brief A deck as read: its cards (for messages) and its namelists in order.
struct NamelistDeck {
  DeckText text;
  std::vector<NamelistGroup> groups;
};

namespace detail {

/// \brief The most elements one `M*v` may fill, and all the values of a deck together: bounds far
/// above what decks hold (Figure 32's has about 2 000 values) that keep a mistyped repeat count
/// from asking for gigabytes.
inline constexpr int kMaxRepeat = 100000;
inline constexpr std::size_t kMaxDeckValues = 1000000;

/// \brief A token of the namelist syntax.
struct NamelistToken {
  enum class Kind { open, close, name, left, right, equals, comma, repeat, value, end };
  Kind kind = Kind::end;
  std::string name;  ///< a name, or the namelist's for `open`
  int count = 0;     ///< a repeat count
  char list_option = ' ';
  NamelistValue value;
  DeckPosition at;
};

/// \brief Splits a deck's cards into tokens, dropping comment cards and trailing comments.
class NamelistScanner {
 public:
  explicit NamelistScanner(const DeckText& text) : text_(text) {}

  std::vector<NamelistToken> tokens() {
    std::vector<NamelistToken> out;
    for (int line = 1; line <= text_.card_count(); ++line)
      scan_card(line, out);
    NamelistToken end;
    end.kind = NamelistToken::Kind::end;
    end.at = {text_.card_count() + 1, 1};
    out.push_back(std::move(end));
    return out;
  }

 private:
  static bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_name_char(char c) { return is_letter(c) || is_digit(c) || c == '_'; }
  static bool is_blank(char c) { return c == ' ' || c == '\t'; }
  static bool ends_value(char c) { return is_blank(c) || c == ',' || c == '$' || c == '/' || c == ')'; }

  [[noreturn]] void fail(int line, std::size_t index, std::string problem, std::string fix) const {
    text_.fail({line, static_cast<int>(index) + 1}, std::move(problem), std::move(fix));
  }

  static std::string shown(char c) {
    if (std::isprint(static_cast<unsigned char>(c))) return std::string("'") + c + "'";
    return "the byte " + std::to_string(static_cast<unsigned char>(c));
  }

  void scan_card(int line, std::vector<NamelistToken>& out) {
    const std::string_view card = text_.card(line);
    if (card.empty()) return;
    const char control = card[0];
    std::size_t i = 1;
    char list_option = ' ';
    switch (control) {
      case 'C':
      case 'c':
      case '/':
        return;
      case 'P':
      case 'p':
      case 'L':
      case 'l':
        if (card.size() < 2 || card[1] != '$')
          fail(line, 0, "column 1 holds the list option " + shown(control) + " but column 2 does not open a namelist",
               "a list option (P or L) stands right before the '$' of $NAME; start data cards in column 2");
        list_option = static_cast<char>(std::toupper(static_cast<unsigned char>(control)));
        break;
      case '$':
        i = 0;
        break;
      case ' ':
      case '\t':
        break;
      default:
        fail(line, 0, "column 1 is the control column, and " + shown(control) + " is not a control character there",
             "start the card's data in column 2; column 1 takes C or / for a comment card, or blank, P or L "
             "before a namelist's '$'");
    }
    while (i < card.size()) {
      const char c = card[i];
      if (is_blank(c)) {
        ++i;
      } else if (c == '/') {
        return;
      } else {
        i = scan_token(line, card, i, list_option, out);
        list_option = ' ';
      }
    }
  }

  std::size_t scan_token(int line, std::string_view card, std::size_t i, char list_option,
                         std::vector<NamelistToken>& out) {
    NamelistToken token;
    token.at = {line, static_cast<int>(i) + 1};
    const char c = card[i];
    const auto simple = [&](NamelistToken::Kind kind) {
      token.kind = kind;
      out.push_back(std::move(token));
      return i + 1;
    };
    switch (c) {
      case '(':
        return simple(NamelistToken::Kind::left);
      case ')':
        return simple(NamelistToken::Kind::right);
      case '=':
        return simple(NamelistToken::Kind::equals);
      case ',':
        return simple(NamelistToken::Kind::comma);
      case '$':
        return scan_dollar(line, card, i, list_option, token, out);
      default:
        break;
    }
    if (is_letter(c)) {
      std::size_t end = i;
      while (end < card.size() && is_name_char(card[end]))
        ++end;
      token.kind = NamelistToken::Kind::name;
      token.name = upper(card.substr(i, end - i));
      out.push_back(std::move(token));
      return end;
    }
    if (is_digit(c) || c == '.' || c == '+' || c == '-') return scan_value(line, card, i, token, out);
    if (c == '*')
      fail(line, i, "a '*' without a repeat count before it",
           "write a repeat as M*value with the count M right before the '*', e.g. 3*1.0");
    fail(line, i, "unexpected " + shown(c),
         "names, numbers, Hollerith strings (nH...), '(', ')', '=', ',' and '$' "
         "make up a namelist; a '/' starts a comment");
  }

  std::size_t scan_dollar(int line, std::string_view card, std::size_t i, char list_option, NamelistToken& token,
                          std::vector<NamelistToken>& out) {
    std::size_t end = i + 1;
    while (end < card.size() && is_name_char(card[end]))
      ++end;
    const std::string name = upper(card.substr(i + 1, end - i - 1));
    if (name.empty() || name == "END") {
      token.kind = NamelistToken::Kind::close;
    } else {
      if (!is_letter(card[i + 1]))
        fail(line, i + 1, "a namelist name starts with a letter", "open a namelist with $NAME, e.g. $GENDAT");
      token.kind = NamelistToken::Kind::open;
      token.name = name;
      token.list_option = list_option;
    }
    out.push_back(std::move(token));
    return end;
  }

  std::size_t scan_value(int line, std::string_view card, std::size_t i, NamelistToken& token,
                         std::vector<NamelistToken>& out) {
    std::size_t end = i;
    while (end < card.size() && is_digit(card[end]))
      ++end;
    const std::string_view digits = card.substr(i, end - i);
    if (!digits.empty() && end < card.size()) {
      const char next = static_cast<char>(std::toupper(static_cast<unsigned char>(card[end])));
      if (next == 'H') return scan_hollerith(line, card, i, end, token, out);
      if (next == '*') {
        token.kind = NamelistToken::Kind::repeat;
        token.count = count_of(line, i, digits, "repeat count");
        if (token.count < 1 || token.count > kMaxRepeat)
          fail(line, i, "a repeat count of " + std::string(digits) + " is outside 1.." + std::to_string(kMaxRepeat),
               "repeat a value M*v with 1 <= M <= " + std::to_string(kMaxRepeat));
        out.push_back(std::move(token));
        return end + 1;
      }
      if (next == 'B' && (end + 1 == card.size() || ends_value(card[end + 1])))
        return scan_octal(line, card, i, end, token, out);
    }
    if (card[i] == '.' && i + 1 < card.size() && is_letter(card[i + 1])) return scan_logical(line, card, i, token, out);
    return scan_number(line, card, i, token, out);
  }

  std::size_t scan_hollerith(int line, std::string_view card, std::size_t i, std::size_t h, NamelistToken& token,
                             std::vector<NamelistToken>& out) {
    const int length = count_of(line, i, card.substr(i, h - i), "Hollerith length");
    std::size_t begin = h + 1, end = 0;
    if (length == 0) {
      if (begin >= card.size())
        fail(line, h, "0H must be followed by a delimiter, the string and the delimiter again",
             "write a delimited Hollerith string as 0H*TEXT*, with any character not in TEXT for *");
      const char delimiter = card[begin];
      const std::size_t close = card.find(delimiter, begin + 1);
      if (close == std::string_view::npos)
        fail(line, begin, "the Hollerith string opened by " + shown(delimiter) + " is not closed on this card",
             "end the string with the same delimiter " + shown(delimiter) + " on the same card");
      token.value.text = std::string(card.substr(begin + 1, close - begin - 1));
      end = close + 1;
    } else {
      constexpr std::size_t kCardColumns = 80;
      const std::size_t available = std::max(card.size(), kCardColumns) - std::min(begin, kCardColumns);
      if (static_cast<std::size_t>(length) > available)
        fail(line, i, std::to_string(length) + "H asks for more characters than are left on the card",
             "a Hollerith string ends on its card; count the characters after H again, blanks included");
      std::string text(card.substr(std::min(begin, card.size()), static_cast<std::size_t>(length)));
      text.resize(static_cast<std::size_t>(length), ' ');
      token.value.text = std::move(text);
      end = begin + static_cast<std::size_t>(length);
    }
    token.kind = NamelistToken::Kind::value;
    token.value.kind = NamelistValue::Kind::text;
    token.value.at = token.at;
    out.push_back(std::move(token));
    return end;
  }

  std::size_t scan_octal(int line, std::string_view card, std::size_t i, std::size_t b, NamelistToken& token,
                         std::vector<NamelistToken>& out) {
    std::uint64_t value = 0;
    for (std::size_t k = i; k < b; ++k) {
      if (card[k] > '7')
        fail(line, k,
             "the octal integer " + std::string(card.substr(i, b - i + 1)) + " has the digit " + shown(card[k]),
             "octal digits are 0-7");
      if (value > (std::uint64_t{1} << 50))
        fail(line, i, "the octal integer is too large", "octal values go up to 2^53");
      value = value * 8 + static_cast<std::uint64_t>(card[k] - '0');
    }
    make_number(token, static_cast<double>(value), true);
    out.push_back(std::move(token));
    return b + 1;
  }

  std::size_t scan_logical(int line, std::string_view card, std::size_t i, NamelistToken& token,
                           std::vector<NamelistToken>& out) {
    std::size_t end = i + 1;
    while (end < card.size() && is_letter(card[end]))
      ++end;
    const std::string word = upper(card.substr(i + 1, end - i - 1));
    if (end >= card.size() || card[end] != '.' || !(word == "TRUE" || word == "T" || word == "FALSE" || word == "F"))
      fail(line, i, "a '.' followed by a letter starts a logical, and this is not one",
           "write a logical as .TRUE., .FALSE., .T. or .F.");
    token.kind = NamelistToken::Kind::value;
    token.value.kind = NamelistValue::Kind::logical;
    token.value.logical = word[0] == 'T';
    token.value.at = token.at;
    out.push_back(std::move(token));
    return end + 1;
  }

  std::size_t scan_number(int line, std::string_view card, std::size_t i, NamelistToken& token,
                          std::vector<NamelistToken>& out) {
    std::string number;
    std::size_t k = i;
    bool integer = true, mantissa_digits = false;
    if (card[k] == '+' || card[k] == '-') number += card[k++];
    while (k < card.size() && is_digit(card[k]))
      number += card[k++], mantissa_digits = true;
    if (k < card.size() && card[k] == '.') {
      integer = false;
      number += card[k++];
      while (k < card.size() && is_digit(card[k]))
        number += card[k++], mantissa_digits = true;
    }
    if (!mantissa_digits)
      fail(line, i, "a number needs at least one digit", "write numbers as 12, 1.5, .5, 1.E5 or -2.5D-3");
    if (k < card.size() && (std::toupper(static_cast<unsigned char>(card[k])) == 'E' ||
                            std::toupper(static_cast<unsigned char>(card[k])) == 'D')) {
      integer = false;
      number += 'e';
      ++k;
      if (k < card.size() && (card[k] == '+' || card[k] == '-')) number += card[k++];
      const std::size_t exponent = k;
      while (k < card.size() && is_digit(card[k]))
        number += card[k++];
      if (k == exponent) fail(line, k, "the exponent of this number has no digits", "write an exponent as E5 or E-5");
    }
    if (k < card.size() && !ends_value(card[k]))
      fail(line, k, shown(card[k]) + " right after the number " + std::string(card.substr(i, k - i)),
           "end each value with a comma; a decimal point appears once in a number");
    double value = 0.0;
    const char* first = number.data() + (number[0] == '+' ? 1 : 0);
    const auto parsed = std::from_chars(first, number.data() + number.size(), value);
    if (parsed.ec == std::errc::result_out_of_range || !std::isfinite(value))
      fail(line, i, "the number " + std::string(card.substr(i, k - i)) + " is outside the range of a double",
           "write a number between about 1e-308 and 1e308 in magnitude");
    make_number(token, value, integer);
    out.push_back(std::move(token));
    return k;
  }

  static void make_number(NamelistToken& token, double value, bool integer) {
    token.kind = NamelistToken::Kind::value;
    token.value.kind = NamelistValue::Kind::number;
    token.value.number = value;
    token.value.integer = integer;
    token.value.at = token.at;
  }

  int count_of(int line, std::size_t i, std::string_view digits, const char* what) const {
    int value = 0;
    const auto parsed = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (parsed.ec != std::errc{})
      fail(line, i, std::string("the ") + what + ' ' + std::string(digits) + " is too large",
           std::string("a ") + what + " is a small integer");
    return value;
  }

  static std::string upper(std::string_view text) {
    std::string out(text);
    for (char& c : out)
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
  }

  const DeckText& text_;
};

/// \brief Builds the namelists from the tokens.
class NamelistParser {
  using Kind = NamelistToken::Kind;

 public:
  NamelistParser(const DeckText& text, std::vector<NamelistToken> tokens) : text_(text), tokens_(std::move(tokens)) {}

  std::vector<NamelistGroup> groups() {
    std::vector<NamelistGroup> out;
    while (peek().kind != Kind::end) {
      const NamelistToken& open = next();
      if (open.kind != Kind::open)
        text_.fail(open.at, describe(open) + " outside a namelist",
                   "data go inside a namelist: $SEARCH, $GENDAT, $TBLMLT or $TAB, closed by '$'");
      out.push_back(group(open));
    }
    return out;
  }

 private:
  const NamelistToken& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(position_ + ahead, tokens_.size() - 1)];
  }
  const NamelistToken& next() { return tokens_[std::min(position_++, tokens_.size() - 1)]; }

  static std::string describe(const NamelistToken& token) {
    switch (token.kind) {
      case Kind::open:
        return "$" + token.name;
      case Kind::close:
        return "the '$' that closes a namelist";
      case Kind::name:
        return "the name " + token.name;
      case Kind::left:
        return "'('";
      case Kind::right:
        return "')'";
      case Kind::equals:
        return "'='";
      case Kind::comma:
        return "','";
      case Kind::repeat:
        return "the repeat " + std::to_string(token.count) + "*";
      case Kind::value:
        return "a value";
      case Kind::end:
        return "the end of the deck";
    }
    return "a token";
  }

  NamelistGroup group(const NamelistToken& open) {
    NamelistGroup group;
    group.name = open.name;
    group.list_option = open.list_option;
    group.at = open.at;
    while (true) {
      const NamelistToken& token = next();
      switch (token.kind) {
        case Kind::close:
          group.end = token.at;
          return group;
        case Kind::name:
          group.assignments.push_back(assignment(token));
          break;
        case Kind::end:
          text_.fail(open.at, "$" + open.name + " is not closed before the end of the deck",
                     "close the namelist with '$' after its last value");
        case Kind::open:
          text_.fail(token.at,
                     "$" + token.name + " opens before $" + open.name + " (line " + std::to_string(open.at.line) +
                         ") is closed",
                     "close $" + open.name + " with '$' first");
        default:
          text_.fail(token.at,
                     "expected a variable name or the '$' that closes $" + open.name + ", found " + describe(token),
                     "assign as NAME = value, each assignment ended by a comma");
      }
    }
  }

  NamelistAssignment assignment(const NamelistToken& name) {
    NamelistAssignment out;
    out.name = name.name;
    out.at = name.at;
    if (peek().kind == Kind::left) {
      next();
      const NamelistToken& index = next();
      if (index.kind != Kind::value || index.value.kind != NamelistValue::Kind::number || !index.value.integer ||
          index.value.number < 1 || index.value.number > std::numeric_limits<int>::max())
        text_.fail(index.at, "the subscript of " + out.name + " must be a positive integer",
                   "write one element as " + out.name + "(3) = value; subscripts start at 1");
      out.first_index = static_cast<int>(index.value.number);
      out.subscripted = true;
      const NamelistToken& right = next();
      if (right.kind != Kind::right)
        text_.fail(right.at, "expected ')' after the subscript of " + out.name + ", found " + describe(right),
                   "subscripts are one integer: " + out.name + "(3)");
    }
    const NamelistToken& equals = next();
    if (equals.kind != Kind::equals)
      text_.fail(equals.at, "expected '=' after " + out.name + ", found " + describe(equals),
                 "assign as " + out.name + " = value,");
    values(out);
    return out;
  }

  void values(NamelistAssignment& out) {
    bool after_separator = true, any = false;
    while (true) {
      const NamelistToken& token = peek();
      if (token.kind == Kind::value || token.kind == Kind::repeat) {
        if (!after_separator)
          text_.fail(token.at, "expected ',' between two values of " + out.name, "separate the values by commas");
        element(out);
        after_separator = false;
        any = true;
      } else if (token.kind == Kind::comma) {
        if (after_separator) add(out, 1, empty_at(token.at));
        next();
        after_separator = true;
        any = true;
      } else if (token.kind == Kind::name) {
        // A name followed by a value is taken for an assignment that lacks its '='.
        const Kind after = peek(1).kind;
        if (after != Kind::equals && after != Kind::left && after != Kind::value && after != Kind::repeat)
          text_.fail(
              token.at, token.name + " stands where a value of " + out.name + " belongs",
              "a name given as a value is a Hollerith string: " + std::to_string(token.name.size()) + "H" + token.name);
        if (!after_separator)
          text_.fail(token.at, "expected ',' after the value of " + out.name + " before " + token.name,
                     "end each assignment with a comma");
        break;
      } else if (token.kind == Kind::close || token.kind == Kind::end) {
        break;
      } else {
        text_.fail(token.at, "expected a value of " + out.name + ", found " + describe(token),
                   "values are numbers, logicals, Hollerith strings (nH...) or M*value repeats");
      }
    }
    if (out.values.empty() && !any)
      text_.fail(out.at, out.name + " has no value", "give it one: " + out.name + " = value,");
  }

  void element(NamelistAssignment& out) {
    const NamelistToken& token = next();
    if (token.kind == Kind::value) {
      add(out, 1, token.value);
      return;
    }
    const NamelistToken& repeated = peek();
    if (repeated.kind == Kind::value) {
      next();
      add(out, static_cast<std::size_t>(token.count), repeated.value);
    } else if (repeated.kind == Kind::comma || repeated.kind == Kind::close || repeated.kind == Kind::name) {
      add(out, static_cast<std::size_t>(token.count), empty_at(token.at));
    } else {
      text_.fail(repeated.at,
                 "expected the value to repeat after " + std::to_string(token.count) + "*, found " + describe(repeated),
                 "write a repeat as M*value, e.g. 3*1.0");
    }
  }

  void add(NamelistAssignment& out, std::size_t copies, const NamelistValue& value) {
    values_ += copies;
    if (values_ > kMaxDeckValues)
      text_.fail(value.at, "the deck's values come to more than " + std::to_string(kMaxDeckValues),
                 "check the repeat counts M*v; a deck holds far fewer values");
    out.values.insert(out.values.end(), copies, value);
  }

  static NamelistValue empty_at(DeckPosition at) {
    NamelistValue value;
    value.at = at;
    return value;
  }

  const DeckText& text_;
  std::vector<NamelistToken> tokens_;
  std::size_t position_ = 0;
  std::size_t values_ = 0;
};

}  // namespace detail

/// \brief Reads a deck's namelists; `source` names it in messages (a file name).
/// \throws DeckError at the first card in error, with the card, a caret and the fix.
inline NamelistDeck read_namelist_deck(std::string_view text, std::string source) {
  NamelistDeck deck{DeckText(text, std::move(source)), {}};
  detail::NamelistParser parser(deck.text, detail::NamelistScanner(deck.text).tokens());
  deck.groups = parser.groups();
  return deck;
}

}  // namespace post
