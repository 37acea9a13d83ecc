#pragma once
/// \file
/// \brief Everything in post/trajectory (and the vehicle models and integrator it uses).

#include "post/integrate/rk4.hpp"
#include "post/trajectory/attitude_frames.hpp"
#include "post/trajectory/coefficient_aerodynamics.hpp"
#include "post/trajectory/find_event.hpp"
#include "post/trajectory/flight_variables.hpp"
#include "post/trajectory/guidance.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/range_reference.hpp"
#include "post/trajectory/simulation.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/trajectory/state3.hpp"
#include "post/vehicle/steering.hpp"
#include "post/vehicle/acceleration_limit.hpp"
#include "post/vehicle/aerodynamic_force.hpp"
#include "post/vehicle/air_breathing_engine.hpp"
#include "post/vehicle/engine.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"
#include "post/vehicle/rocket_engine.hpp"
#include "post/vehicle/thrust_direction.hpp"
