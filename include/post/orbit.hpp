#pragma once
/// \file
/// \brief Orbital mechanics: conic states, the anomalies and Kepler's equation, the classical
/// elements.

#include "post/orbit/anomalies.hpp"
#include "post/orbit/conic_elements.hpp"
#include "post/orbit/conic_state.hpp"
#include "post/orbit/impact.hpp"
