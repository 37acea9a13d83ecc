#pragma once
/// \file
/// \brief Everything in post/vehicle: engines, aerodynamics, aeroheating, steering laws, stages,
/// the variable dictionary and the model set.

#include "post/vehicle/acceleration_limit.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/aerodynamic_force.hpp"
#include "post/vehicle/aerodynamic_moments.hpp"
#include "post/vehicle/aeroheating.hpp"
#include "post/vehicle/air_breathing_engine.hpp"
#include "post/vehicle/body_rate_attitude.hpp"
#include "post/vehicle/coefficient_aerodynamics.hpp"
#include "post/vehicle/coefficient_sum.hpp"
#include "post/vehicle/engine.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/heat_rate.hpp"
#include "post/vehicle/impulsive_burn.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"
#include "post/vehicle/mass_properties.hpp"
#include "post/vehicle/model_set.hpp"
#include "post/vehicle/reaction_jet.hpp"
#include "post/vehicle/rocket_engine.hpp"
#include "post/vehicle/stage.hpp"
#include "post/vehicle/steering.hpp"
#include "post/vehicle/throttle_table.hpp"
#include "post/vehicle/thrust_direction.hpp"
#include "post/vehicle/variable_table.hpp"
#include "post/vehicle/velocity_losses.hpp"
