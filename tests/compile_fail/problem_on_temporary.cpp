// A trajectory problem refers to its simulator: one built on a temporary would dangle, so it does
// not compile.
// expect: use of deleted function|call to deleted constructor

#include <post/optimize/trajectory_problem.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/presets.hpp>
#include <post/trajectory/simulation.hpp>

using Simulator = post::Simulator<post::NoAtmosphere<>>;

Simulator simulator() {
  return {post::planets::wgs84(), post::NoAtmosphere<>(), post::LaunchSite<>{}};
}

int main() {
  const post::SearchFormulation formulation{
      {{.name = "pitch", .handle = post::control::SteeringCoefficient{"burn", post::SteeringChannel::pitch, 1}}}};
#ifdef POST_SHOULD_COMPILE
  const Simulator flight = simulator();
  const post::TrajectoryProblem<Simulator> problem(flight, {}, formulation);
#else
  const post::TrajectoryProblem<Simulator> problem(simulator(), {}, formulation);
#endif
  return static_cast<int>(problem.control_count());
}
