#pragma once
/// \file
/// \brief Everything in post/study but MPI (`post/study/mpi_study.hpp`, for programs built with
/// MPI): dispersion studies and sweeps, their runs, statistics and output.

#include "post/study/dispersion_study.hpp"
#include "post/study/distribution.hpp"
#include "post/study/fingerprint.hpp"
#include "post/study/monte_carlo.hpp"
#include "post/study/parameter_sweep.hpp"
#include "post/study/progress_line.hpp"
#include "post/study/statistics.hpp"
#include "post/study/study_output.hpp"
#include "post/study/study_trajectory.hpp"
