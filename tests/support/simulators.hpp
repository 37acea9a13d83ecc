#pragma once
// The simulators the tests share, compiled once in support/compiled_once/ (linked into every test
// through post_doctest_main) instead of in each test file that flies them; the examples' two
// (examples/compiled_once.hpp) as well.

#include <post/planet/exponential_atmosphere.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/trajectory/simulation.hpp>

#include "../../examples/compiled_once.hpp"

namespace post::test {

/// Vacuum over the planet's zonal field.
using VacuumSimulator = Simulator<NoAtmosphere<>>;
/// Vacuum over a point mass.
using PointMassVacuumSimulator = Simulator<NoAtmosphere<>, PointMassGravity<>>;
/// An exponential atmosphere over the zonal field.
using ExponentialSimulator = Simulator<ExponentialAtmosphere<>>;

}  // namespace post::test

extern template class post::PhaseEngine<post::test::VacuumSimulator::dynamics_type>;
extern template class post::PhaseEngine<post::test::PointMassVacuumSimulator::dynamics_type>;
extern template class post::PhaseEngine<post::test::ExponentialSimulator::dynamics_type>;
