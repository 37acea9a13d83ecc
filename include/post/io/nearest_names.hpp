#pragma once
/// \file
/// \brief The known names nearest a misspelled one, for "did you mean" in error messages.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace post {

/// \brief The optimal-string-alignment distance between `a` and `b` ignoring case: insertions,
/// deletions, substitutions and transpositions of neighbours each cost one.
inline std::size_t spelling_distance(std::string_view a, std::string_view b) {
  const auto same = [](char x, char y) {
    return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
  };
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = same(a[i - 1], b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    before.swap(previous);
    previous.swap(current);
  }
  return previous[b.size()];
}

/// \brief Up to `count` names of `known` within a third of `name`'s length (at least one edit)
/// of it, nearest first.
template <class Names>
std::vector<std::string> nearest_names(std::string_view name, const Names& known, std::size_t count = 3) {
  const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> near;
  for (const auto& candidate : known) {
    const std::string_view text(candidate);
    if (const std::size_t distance = spelling_distance(name, text); distance <= limit)
      near.emplace_back(distance, std::string(text));
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> names;
  for (std::size_t k = 0; k < near.size() && k < count; ++k)
    names.push_back(std::move(near[k].second));
  return names;
}

/// \brief "did you mean A, B or C?" for the names nearest `name`, or "" if none is near.
template <class Names>
std::string did_you_mean(std::string_view name, const Names& known) {
  const std::vector<std::string> names = nearest_names(name, known);
  if (names.empty()) return {};
  std::string text = "did you mean ";
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += k + 1 == names.size() ? " or " : ", ";
    text += names[k];
  }
  return text + '?';
}

}  // namespace post
