#pragma once
/// \file
/// \brief The simulators: the phase engine composed with the 3DOF or the 6DOF equations of
/// motion.

#include "post/dynamics/guidance.hpp"
#include "post/dynamics/rigid_body6.hpp"
#include "post/dynamics/translational3.hpp"
#include "post/planet/gravity.hpp"
#include "post/planet/wind.hpp"
#include "post/trajectory/phase_engine.hpp"
#include "post/vehicle/model_set.hpp"

namespace post {

/// \brief A 3DOF simulator (`Translational3`) over an atmosphere `A` (its scalar type is the
/// simulator's), a gravity model `G` (the planet's zonal field by default, `PointMassGravity` for
/// a spherical planet), a wind model `W` (none by default), user guidance `Guide` (none by
/// default; `with_guidance` composes one) and a model set `Models` (all models by default),
/// composed at compile time. Constructed as `Translational3` is: from a planet, the atmosphere
/// and the launch site, and optionally the gravity, wind and guidance.
template <Atmosphere A, class G = ZonalGravity<typename A::scalar>, WindModel W = NoWind<typename A::scalar>,
          class Guide = NoGuidance, class Models = AllModels>
using Simulator = PhaseEngine<Translational3<A, G, W, Guide, Models>>;

/// \brief A 6DOF simulator (`RigidBody6`): the same phases, events and integrators with the
/// attitude integrated, and an autopilot `Pilot` (none by default, `AttitudeAutopilot`) that
/// tracks the phases' steering. Constructed from a planet, the atmosphere, the launch site, the
/// gravity, the wind, the rigid body's `RigidBodyStart` and optionally the autopilot.
template <Atmosphere A, class G = ZonalGravity<typename A::scalar>, WindModel W = NoWind<typename A::scalar>,
          class Models = AllModels, class Pilot = NoAutopilot>
using RigidBodySimulator = PhaseEngine<RigidBody6<A, G, W, Models, Pilot>>;

}  // namespace post
