// Newton-Raphson over the entry simulator, compiled once (compiled_once.hpp).
#include <post/optimize/newton_raphson.hpp>

#include "../compiled_once.hpp"

post::SearchResult example::target(const EntryProblem& problem, const post::SearchOptions& settings,
                                   Progress progress) {
  return post::newton_raphson(problem, settings, reporting_to(progress));
}
