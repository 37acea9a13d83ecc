// The search of examples/ascent_optimization.cpp, in a file of its own to keep each file's
// compile time short.

#include "ascent_optimization_case.hpp"

namespace ascent_optimization {

post::SearchResult solve(const Problem& problem, const post::SearchOptions& settings,
                         void (*progress)(const post::IterationRecord&)) {
  return post::projected_gradient(problem, settings, [&](const post::IterationRecord& r) {
    if (progress) progress(r);
  });
}

}  // namespace ascent_optimization
