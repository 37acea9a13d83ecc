// The search of examples/cruise_point_performance.cpp, in a file of its own to keep each file's
// compile time short.

#include "cruise_point_performance_case.hpp"

namespace cruise_point_performance {

post::SearchResult solve(const Problem& problem, const post::SearchOptions& settings,
                         void (*progress)(const post::IterationRecord&)) {
  return post::projected_gradient(problem, settings, [&](const post::IterationRecord& r) {
    if (progress) progress(r);
  });
}

}  // namespace cruise_point_performance
