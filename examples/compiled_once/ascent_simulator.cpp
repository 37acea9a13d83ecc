// The sample ascent's simulator, compiled once (compiled_once.hpp).
#include "../compiled_once.hpp"

template class post::PhaseEngine<example::AscentSimulator::dynamics_type>;
