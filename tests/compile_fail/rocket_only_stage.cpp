// A model set is a type: a stage of a rockets-only set cannot hold a turbojet.
// expect: no matching function|cannot convert|could not convert

#include <post/vehicle/air_breathing_engine.hpp>
#include <post/vehicle/rocket_engine.hpp>
#include <post/vehicle/stage.hpp>

using Rockets = post::ModelSet<post::Engines<post::RocketEngine>>;

int main() {
  post::Stage<double, Rockets> stage;
#ifdef POST_SHOULD_COMPILE
  stage.engines.push_back(post::RocketEngine<>{1.0e6, 300.0, 0.0});
#else
  stage.engines.push_back(post::Turbojet<>{});
#endif
  return static_cast<int>(stage.engines.size());
}
