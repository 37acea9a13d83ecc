#pragma once
/// \file
/// \brief The whole of post.

#include "post/core.hpp"
#include "post/orbit.hpp"
#include "post/planet.hpp"
#include "post/vehicle.hpp"
#include "post/dynamics.hpp"
#include "post/trajectory.hpp"
#include "post/io.hpp"
#include "post/optimize.hpp"
#include "post/study.hpp"
