// The entries' and the cruise's simulator, compiled once (compiled_once.hpp).
#include "../compiled_once.hpp"

template class post::PhaseEngine<example::EntrySimulator::dynamics_type>;
