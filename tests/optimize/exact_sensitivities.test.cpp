// Exact sensitivities (ExactDifference): the seed's Example 1 flown in dual numbers, one
// direction per control, gives the gradient of the burnout weight and the Jacobian of the
// burnout altitude, speed and flight-path angle that symmetric differences approach; the
// projected gradient method converges on them to the optimum it reaches by differences.

#include <post/optimize/differentiated_problem.hpp>
#include <post/optimize/projected_gradient.hpp>

#include <cmath>

#include <doctest/doctest.h>

#include "../examples/ascent_optimization_case.hpp"

namespace {

using D = post::Dual<9>;
using DualSimulator = sample_ascent::SimulatorOf<D, sample_ascent::Models>;
using Problem = post::DifferentiatedProblem<sample_ascent::Simulator, DualSimulator>;

struct Example1 {
  sample_ascent::Simulator simulator = sample_ascent::simulator();
  DualSimulator dual_simulator = sample_ascent::simulator<D, sample_ascent::Models>();
  Problem problem;
  explicit Example1(const std::vector<double>& guess)
      : problem(simulator, ascent_optimization::phases(), dual_simulator,
                ascent_optimization::phases<D, sample_ascent::Models>(), ascent_optimization::formulation(guess)) {}
};

}  // namespace

TEST_CASE("Example 1's exact sensitivities are what symmetric differences approach") {
  const Example1 example(ascent_optimization::near_post_guess());
  const auto& problem = example.problem;
  const Eigen::VectorXd u = problem.initial();
  const auto nominal = problem.evaluate(u);
  const post::Sensitivities exact =
      post::sensitivities<post::ExactDifference>(problem, nominal, u, problem.perturbations(), 1);
  CHECK(exact.runs == 1);
  // Symmetric differences at h and 2h, Richardson-extrapolated (error O(h^4)).
  const Eigen::VectorXd h = problem.perturbations();
  const auto s1 = post::sensitivities<post::SymmetricDifference>(problem, nominal, u, h, 2);
  const auto s2 = post::sensitivities<post::SymmetricDifference>(problem, nominal, u, Eigen::VectorXd(2.0 * h), 2);
  const Eigen::VectorXd gradient = (4.0 * s1.gradient - s2.gradient) / 3.0;
  const Eigen::MatrixXd jacobian = (4.0 * s1.jacobian - s2.jacobian) / 3.0;
  // To 1e-6, or where a derivative is 0 (the burnout weight's in a pitch rate) to 1e-10 of the
  // value over the control's scale: the differences' rounding.
  const Eigen::VectorXd scales = problem.scales();
  const auto agree = [&](double d, double reference, double value, Eigen::Index j) {
    return std::abs(d - reference) <= 1e-6 * std::abs(reference) + 1e-10 * std::abs(value) / scales[j];
  };
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    INFO("control ", problem.control_name(static_cast<std::size_t>(j)), ": exact ", exact.gradient[j], ", differences ",
         gradient[j]);
    CHECK(agree(exact.gradient[j], gradient[j], nominal.evaluation.objective, j));
    for (Eigen::Index i = 0; i < jacobian.rows(); ++i) {
      INFO("dependent ", i, ": exact ", exact.jacobian(i, j), ", differences ", jacobian(i, j));
      CHECK(agree(exact.jacobian(i, j), jacobian(i, j), nominal.evaluation.dependent[i], j));
    }
  }
}

TEST_CASE("the projected gradient method converges on exact sensitivities to the optimum of differences") {
  const Example1 example(ascent_optimization::near_post_guess());
  const auto options = ascent_optimization::options();
  const auto by_differences = post::projected_gradient(example.problem, options);
  const auto exact = post::projected_gradient<post::ExactDifference>(example.problem, options);
  REQUIRE(exact.status == post::SearchStatus::converged);
  MESSAGE("exact: ", exact.iterations.size() - 1, " iterations, ", exact.trajectory_runs,
          " trajectories; differences: ", by_differences.iterations.size() - 1, " iterations, ",
          by_differences.trajectory_runs, " trajectories");
  CHECK(std::abs(exact.evaluation.objective - by_differences.evaluation.objective) <=
        1.0 * example::english::kPoundForce);
}

TEST_CASE("a formulation the dual run cannot differentiate is refused") {
  const auto simulator = sample_ascent::simulator();
  const auto dual_simulator = sample_ascent::simulator<D, sample_ascent::Models>();
  auto formulation = ascent_optimization::formulation();
  auto fewer = ascent_optimization::phases<D, sample_ascent::Models>();
  fewer.pop_back();
  CHECK_THROWS_WITH_AS(Problem(simulator, ascent_optimization::phases(), dual_simulator, fewer, formulation),
                       doctest::Contains("the dual phases are 10 where the phases are 11"), post::InputError);
  formulation.targets.push_back(
      {.variable = "dynamic_pressure", .over = post::PathSpan{}, .relation = post::Relation::at_most, .value = 4.0e4});
  CHECK_THROWS_WITH_AS(Problem(simulator, ascent_optimization::phases(), dual_simulator,
                               ascent_optimization::phases<D, sample_ascent::Models>(), formulation),
                       doctest::Contains("the path constraint on dynamic_pressure has no exact sensitivity"),
                       post::InputError);
  formulation.targets.pop_back();
  formulation.controls.pop_back();
  CHECK_THROWS_WITH_AS(Problem(simulator, ascent_optimization::phases(), dual_simulator,
                               ascent_optimization::phases<D, sample_ascent::Models>(), formulation),
                       doctest::Contains("the dual numbers carry 9 derivatives for 8 controls"), post::InputError);
}
