#pragma once
// What the examples, their tests and the benchmarks compile once, in examples/compiled_once/,
// rather than in every file that uses it (docs/architecture.md, "Compiling the heavy parts
// once"): the cases' two simulators and the searches' least-squares kernels. The case headers
// include this file, so that no file which includes them compiles these again.

#include <post/optimize/least_squares.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/post_standard_1962.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/trajectory/simulation.hpp>

namespace example {

/// The sample ascent's simulator: POST's 1962 atmosphere over a spherical Earth.
using AscentSimulator = post::Simulator<post::PostStandard1962<>, post::PointMassGravity<>>;
/// The entries' and the cruise's simulator: the U.S. Standard Atmosphere 1962 over the zonal field.
using EntrySimulator = post::Simulator<post::UsStandard1962<>>;

}  // namespace example

extern template class post::PhaseEngine<example::AscentSimulator::dynamics_type>;
extern template class post::PhaseEngine<example::EntrySimulator::dynamics_type>;
extern template post::DynamicVector<> post::minimum_norm_solution(const post::DynamicMatrix<>&,
                                                                  const post::DynamicVector<>&, const double&);
extern template post::NullSpaceProjection<> post::null_space_projection(const post::DynamicMatrix<>&,
                                                                        const post::DynamicVector<>&);
