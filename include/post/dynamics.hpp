#pragma once
/// \file
/// \brief Everything in post/dynamics: the equations of motion (3DOF and 6DOF), their state, the
/// flight environment, the force assembly and the phase data they read.

#include "post/dynamics/attitude.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/dynamics/body_pointing.hpp"
#include "post/dynamics/concepts.hpp"
#include "post/dynamics/flight_environment.hpp"
#include "post/dynamics/flight_path_rates.hpp"
#include "post/dynamics/force_assembly.hpp"
#include "post/dynamics/ground_constraint.hpp"
#include "post/dynamics/guidance.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/dynamics/model_piece.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/dynamics/range_reference.hpp"
#include "post/dynamics/rate_along.hpp"
#include "post/dynamics/rigid_body6.hpp"
#include "post/dynamics/state3.hpp"
#include "post/dynamics/state6.hpp"
#include "post/dynamics/steering_by_equations.hpp"
#include "post/dynamics/steering_in_force.hpp"
#include "post/dynamics/translational3.hpp"
