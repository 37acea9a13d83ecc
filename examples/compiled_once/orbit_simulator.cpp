// The orbital transfers' simulator, compiled once (compiled_once.hpp).
#include "../compiled_once.hpp"

template class post::PhaseEngine<example::OrbitSimulator::dynamics_type>;
