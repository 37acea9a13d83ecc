// A simulator the tests share, compiled once (simulators.hpp).
#include "../simulators.hpp"

template class post::PhaseEngine<post::test::ExponentialSimulator::dynamics_type>;
