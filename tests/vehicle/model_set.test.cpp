// Model sets: the default set keeps POST's run-time choice per phase; a named set makes each
// kind with one model that model itself (no variant, no dispatch), and refuses at run time what
// its types cannot express.

#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory.hpp>

#include <variant>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

using All = post::AllModels;
using Rockets =
    post::ModelSet<post::Engines<post::RocketEngine>, post::Aerodynamics<post::LiftDragAerodynamics>,
                   post::Steering<post::SteeringPolynomial>, post::HeatRates<>, post::Integrators<post::FixedStepRk4>>;

// The default set is every model, as variants.
static_assert(std::same_as<All::engine<double>, post::Engine<double>>);
static_assert(std::same_as<All::steering_law<double>, post::SteeringLaw<double>>);
static_assert(std::same_as<All::integrator, post::PhaseIntegrator>);
static_assert(std::same_as<post::Stage<>, post::Stage<double, All>>);
static_assert(All::has_acceleration_steering<double> && All::has_heating<double>);
// A named set: each single-model kind is the model itself.
static_assert(std::same_as<Rockets::engine<double>, post::RocketEngine<double>>);
static_assert(std::same_as<Rockets::aerodynamics<double>, post::LiftDragAerodynamics<double>>);
static_assert(std::same_as<Rockets::steering_law<long double>, post::SteeringPolynomial<long double>>);
static_assert(std::same_as<Rockets::heat_rate<double>, post::NoHeating<double>>);
static_assert(std::same_as<Rockets::integrator, post::FixedStepRk4>);
static_assert(!Rockets::has_acceleration_steering<double> && !Rockets::has_heating<double>);
// A channel no phase steers holds its angle by the constant polynomial, whatever the set lists.
using Tables = post::ModelSet<post::Steering<post::SteeringTable>>;
static_assert(std::same_as<Tables::steering_law<double>, post::SteeringTable<double>>);
static_assert(std::same_as<Tables::channel_law<double>,
                           std::variant<post::SteeringPolynomial<double>, post::SteeringTable<double>>>);
// An empty kind holds nothing.
static_assert(std::same_as<post::ModelSet<post::Engines<>>::engine<double>, post::NoModel>);
static_assert(!post::ModelSet<post::Engines<>>::has_engines);

post::Planet<double> free_space() {
  return {"free space", 6.4e6, 6.4e6, 1.0, 0, 0, 0, 0};
}

}  // namespace

TEST_CASE("a model set refuses at run time the steering its types leave out") {
  const post::Simulator<post::NoAtmosphere<>, post::ZonalGravity<double>, post::NoWind<>, post::NoGuidance, Rockets>
      simulator(free_space(), post::NoAtmosphere<>(), post::LaunchSite<>{0.3, 1.0, 1.0e6, 0.5});
  const post::Stage<double, Rockets> stage{1.0e4, 4.0e4, {post::RocketEngine<>{1.0e6, 300.0, 0.0}}, std::nullopt};
  post::PhaseInput<double, Rockets> burn{.name = "burn", .stage = stage, .step = 1.0, .end = {"time", 10.0}};
  const auto flown = simulator.run({burn});
  CHECK(flown.final.variables.time == doctest::Approx(10.0));
  burn.acceleration_steering =
      post::AccelerationSteering<>{{post::SteeringUnknown::pitch}, {{"altitude_rate", 0.0, 1e-6}}};
  CHECK_THROWS_WITH_AS(simulator.run({burn}), doctest::Contains("model set leaves out"), post::InputError);
}
