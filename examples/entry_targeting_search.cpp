// The targeting of examples/entry_targeting.cpp, in a file of its own to keep each file's
// compile time short.

#include "entry_targeting_case.hpp"

namespace entry_targeting {

post::SearchResult solve(const Problem& problem, const post::SearchOptions& settings,
                         void (*progress)(const post::IterationRecord&)) {
  return post::newton_raphson(problem, settings, [&](const post::IterationRecord& r) {
    if (progress) progress(r);
  });
}

}  // namespace entry_targeting
