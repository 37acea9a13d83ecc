#pragma once
/// \file
/// \brief Everything in post/trajectory (and the vehicle models, dynamics and integrators it uses):
/// phases, events, legs, the phase engine and the simulators.

#include "post/dynamics.hpp"
#include "post/integrate/rk4.hpp"
#include "post/trajectory/find_event.hpp"
#include "post/trajectory/leg.hpp"
#include "post/trajectory/leg_integrators.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/phase_engine.hpp"
#include "post/trajectory/phase_setup.hpp"
#include "post/trajectory/phase_validation.hpp"
#include "post/trajectory/simulation.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle.hpp"
