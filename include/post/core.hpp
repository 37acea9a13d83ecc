#pragma once
/// \file
/// \brief Everything in post/core: scalars, frames, vectors, rotations, units, tables, errors.

#include "post/core/body_reference.hpp"
#include "post/core/counter_random.hpp"
#include "post/core/dual.hpp"
#include "post/core/error.hpp"
#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/rotation.hpp"
#include "post/core/row_wise_table.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/core/units.hpp"
#include "post/core/vector.hpp"
