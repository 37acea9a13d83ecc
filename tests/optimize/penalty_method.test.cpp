// The single-penalty-function methods: steepest descent, conjugate gradients and Davidon's
// method on Rosenbrock's function and a quadratic, and the penalty formulation of Hock and
// Schittkowski's problem 6 approaching its constrained optimum (1, 1) as the weight grows.

#include <post/optimize/function_model.hpp>
#include <post/optimize/penalty_method.hpp>

#include <cmath>

#include <doctest/doctest.h>

namespace {

using Vector = Eigen::VectorXd;

post::SearchOptions tight() {
  post::SearchOptions options;
  options.max_iterations = 500;
  options.cost_tolerance = 1e-12;
  options.control_tolerance = 1e-9;
  return options;
}

Vector point(double x, double y) {
  Vector v(2);
  v << x, y;
  return v;
}

}  // namespace

TEST_CASE("Davidon's method minimizes Rosenbrock's function from (-1.2, 1)") {
  const auto rosenbrock = [](const Vector& x) {
    return post::Evaluation{100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2), Vector(0)};
  };
  const post::FunctionModel model(rosenbrock, point(-1.2, 1.0), {});
  const auto davidon = post::penalty_method<post::DavidonMethod, post::SymmetricDifference>(model, 1.0, tight());
  CHECK(davidon.status == post::SearchStatus::converged);
  CHECK((davidon.controls - point(1.0, 1.0)).norm() < 1e-4);
}

TEST_CASE("steepest descent and conjugate gradients minimize a quadratic") {
  const auto quadratic = [](const Vector& x) {
    return post::Evaluation{std::pow(x[0] - 3.0, 2) + 10.0 * std::pow(x[1] + 1.0, 2), Vector(0)};
  };
  const post::FunctionModel model(quadratic, point(0.0, 0.0), {});
  const auto steepest = post::penalty_method<post::SteepestDescent, post::SymmetricDifference>(model, 1.0, tight());
  const auto conjugate = post::penalty_method<post::ConjugateGradients, post::SymmetricDifference>(model, 1.0, tight());
  CHECK(steepest.status == post::SearchStatus::converged);
  CHECK(conjugate.status == post::SearchStatus::converged);
  CHECK((steepest.controls - point(3.0, -1.0)).norm() < 1e-4);
  CHECK((conjugate.controls - point(3.0, -1.0)).norm() < 1e-4);
}

TEST_CASE("a penalized equality constraint is met as 1 / weight: min x1 + x2 subject to x1^2 + x2^2 = 2") {
  // Phi = x1 + x2 + K (x1^2 + x2^2 - 2)^2 is least at x1 = x2 = a with 2 + 8 K a (2 a^2 - 2) = 0:
  // a = -1 - 1 / (16 K) to first order, off the constrained optimum (-1, -1) by 1 / (16 K).
  const auto problem = [](const Vector& x) {
    Vector y(1);
    y << x.squaredNorm();
    return post::Evaluation{x[0] + x[1], y};
  };
  const post::FunctionModel model(problem, point(0.5, -0.3), {{"circle", post::Relation::equal, 2.0, 1.0}});
  for (const double weight : {1e2, 1e4}) {
    const auto r = post::penalty_method<post::DavidonMethod, post::SymmetricDifference>(model, weight, tight());
    CHECK(r.status == post::SearchStatus::converged);
    CHECK(r.controls[0] == doctest::Approx(-1.0 - 1.0 / (16.0 * weight)).epsilon(1e-6));
    CHECK(r.controls[1] == doctest::Approx(-1.0 - 1.0 / (16.0 * weight)).epsilon(1e-6));
  }
  CHECK_THROWS_AS(post::penalty_method<post::DavidonMethod>(model, 0.0), post::InputError);
}
