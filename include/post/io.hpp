#pragma once
/// \file
/// \brief Everything in post/io: print blocks, profiles and summaries of runs.

#include "post/io/json.hpp"
#include "post/io/print_block.hpp"
