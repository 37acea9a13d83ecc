// The projected gradient over the orbital transfers' simulator, compiled once (compiled_once.hpp).
#include <post/optimize/projected_gradient.hpp>

#include "../compiled_once.hpp"

post::SearchResult example::optimize(const OrbitProblem& problem, const post::SearchOptions& settings,
                                     Progress progress) {
  return post::projected_gradient(problem, settings, reporting_to(progress));
}
