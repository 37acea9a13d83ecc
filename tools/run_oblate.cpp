// post run over POST's 1962 atmosphere and the planet's zonal gravity (NPC(5) = 2, NPC(16) = 0).
#include "deck_runner.hpp"
#include "post/planet/post_standard_1962.hpp"
#include "post/trajectory/simulation.hpp"
#include "run_settings.hpp"

post_program::RunOutcome post_program::run_oblate(const post::DeckRun& run, std::size_t problem,
                                                  const RunSettings& settings) {
  using Simulator = post::Simulator<post::PostStandard1962<>>;
  const post::DeckTrajectory& trajectory = run.trajectory;
  const Simulator simulator(trajectory.planet, post::PostStandard1962<>(), trajectory.site,
                            trajectory.planet.gravity());
  return run_problem(run, problem, simulator, settings);
}
