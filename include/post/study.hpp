#pragma once
/// \file
/// \brief Everything in post/study: dispersion studies, their Monte Carlo runs and statistics.

#include "post/study/dispersion_study.hpp"
#include "post/study/distribution.hpp"
#include "post/study/monte_carlo.hpp"
#include "post/study/statistics.hpp"
