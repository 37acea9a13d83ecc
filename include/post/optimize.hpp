#pragma once
/// \file
/// \brief Everything in post/optimize: the nonlinear program, sensitivities, the search
/// algorithms, trajectories as problems and their decomposition.

#include "post/optimize/davidon.hpp"
#include "post/optimize/decomposition.hpp"
#include "post/optimize/differentiated_problem.hpp"
#include "post/optimize/function_model.hpp"
#include "post/optimize/least_squares.hpp"
#include "post/optimize/multiple_runs.hpp"
#include "post/optimize/newton_raphson.hpp"
#include "post/optimize/nonlinear_program.hpp"
#include "post/optimize/penalty_method.hpp"
#include "post/optimize/projected_gradient.hpp"
#include "post/optimize/search.hpp"
#include "post/optimize/search_json.hpp"
#include "post/optimize/sensitivities.hpp"
#include "post/optimize/thread_pool.hpp"
#include "post/optimize/trajectory_problem.hpp"
