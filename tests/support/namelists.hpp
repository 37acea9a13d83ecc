#pragma once
// Whether two read decks hold the same namelists: names, list options, assignments and every value
// bit for bit (positions aside). Shared by the writer's round-trip tests and the fuzz target.
#include <bit>
#include <cstdint>
#include <vector>

#include "post/io/namelist.hpp"

namespace test_support {

inline bool same_value(const post::NamelistValue& a, const post::NamelistValue& b) {
  return a.kind == b.kind && std::bit_cast<std::uint64_t>(a.number) == std::bit_cast<std::uint64_t>(b.number) &&
         a.integer == b.integer && a.logical == b.logical && a.text == b.text;
}

inline bool same_namelists(const std::vector<post::NamelistGroup>& a, const std::vector<post::NamelistGroup>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t g = 0; g < a.size(); ++g) {
    if (a[g].name != b[g].name || a[g].list_option != b[g].list_option ||
        a[g].assignments.size() != b[g].assignments.size())
      return false;
    for (std::size_t k = 0; k < a[g].assignments.size(); ++k) {
      const post::NamelistAssignment &x = a[g].assignments[k], &y = b[g].assignments[k];
      if (x.name != y.name || x.first_index != y.first_index || x.subscripted != y.subscripted ||
          x.values.size() != y.values.size())
        return false;
      for (std::size_t v = 0; v < x.values.size(); ++v)
        if (!same_value(x.values[v], y.values[v])) return false;
    }
  }
  return true;
}

}  // namespace test_support
