// The accelerated projected gradient method and Newton-Raphson on published test problems:
// Rosenbrock's function and problems of W. Hock and K. Schittkowski, Test Examples for Nonlinear
// Programming Codes (Lecture Notes in Economics and Mathematical Systems 187, Springer, 1981),
// whose optima are quoted there.

#include <post/optimize/function_model.hpp>
#include <post/optimize/newton_raphson.hpp>
#include <post/optimize/projected_gradient.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <doctest/doctest.h>

namespace {

using Vector = Eigen::VectorXd;

Vector vector(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values)
    v[i++] = x;
  return v;
}

post::ConstraintSpec at_least(std::string name, double value, double tolerance = 1e-6) {
  return {std::move(name), post::Relation::at_least, value, tolerance};
}
post::ConstraintSpec at_most(std::string name, double value, double tolerance = 1e-6) {
  return {std::move(name), post::Relation::at_most, value, tolerance};
}
post::ConstraintSpec equal(std::string name, double value, double tolerance = 1e-6) {
  return {std::move(name), post::Relation::equal, value, tolerance};
}

post::SearchOptions tight(std::size_t iterations = 200) {
  post::SearchOptions options;
  options.max_iterations = iterations;
  options.cost_tolerance = 1e-10;
  options.control_tolerance = 1e-8;
  return options;
}

}  // namespace

TEST_CASE("unconstrained, the method is Davidon's: Rosenbrock's function from (-1.2, 1) to (1, 1)") {
  const auto rosenbrock = [](const Vector& x) {
    return post::Evaluation{100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2), Vector(0)};
  };
  const post::FunctionModel model(rosenbrock, vector({-1.2, 1.0}), {});
  const auto result = post::projected_gradient<post::SymmetricDifference>(model, tight());
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.controls[0] - 1.0) < 1e-4);
  CHECK(std::abs(result.controls[1] - 1.0) < 1e-4);
  CHECK(result.evaluation.objective < 1e-8);
}

TEST_CASE("HS6: an equality constraint, optimum (1, 1)") {
  // min (1 - x1)^2 s.t. 10 (x2 - x1^2) = 0, from (-1.2, 1).
  const auto hs6 = [](const Vector& x) {
    return post::Evaluation{std::pow(1.0 - x[0], 2), vector({10.0 * (x[1] - x[0] * x[0])})};
  };
  const post::FunctionModel model(hs6, vector({-1.2, 1.0}), {equal("c", 0.0)});
  const auto result = post::projected_gradient<post::SymmetricDifference>(model, tight());
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.controls[0] - 1.0) < 1e-4);
  CHECK(std::abs(result.controls[1] - 1.0) < 2e-4);
  CHECK(result.p2 <= 1.0);
}

TEST_CASE("HS71: an equality, an inequality and bounds, optimum f = 17.0140173") {
  // min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 >= 25, sum x_i^2 = 40, 1 <= x_i <= 5.
  const auto hs71 = [](const Vector& x) {
    Vector y(10);
    y << x[0] * x[1] * x[2] * x[3], x.squaredNorm(), x[0], x[1], x[2], x[3], x[0], x[1], x[2], x[3];
    return post::Evaluation{x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2], y};
  };
  std::vector<post::ConstraintSpec> constraints{at_least("product", 25.0), equal("sum of squares", 40.0)};
  for (const char* name : {"x1 >= 1", "x2 >= 1", "x3 >= 1", "x4 >= 1"})
    constraints.push_back(at_least(name, 1.0));
  for (const char* name : {"x1 <= 5", "x2 <= 5", "x3 <= 5", "x4 <= 5"})
    constraints.push_back(at_most(name, 5.0));
  const post::FunctionModel model(hs71, vector({1.0, 5.0, 5.0, 1.0}), constraints);
  const auto result = post::projected_gradient<post::SymmetricDifference>(model, tight());
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.evaluation.objective - 17.0140173) < 1e-5);
  const Vector expected = vector({1.0, 4.7429994, 3.8211503, 1.3794082});
  CHECK((result.controls - expected).lpNorm<Eigen::Infinity>() < 1e-3);
  CHECK(result.p2 <= 1.0);
  // The cost gradient is not zero there, and CTHA (seed eq. 39) has reached 90 deg.
  REQUIRE(result.ctha_deg);
  CHECK(std::abs(*result.ctha_deg - 90.0) < 1e-3);
}

TEST_CASE("HS71 with the bounds as control bounds: the same optimum, no run outside them, the bound shown") {
  std::size_t outside = 0;
  const auto hs71 = [&outside](const Vector& x) {
    if ((x.array() < 1.0).any() || (x.array() > 5.0).any()) ++outside;
    return post::Evaluation{x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2], vector({x.prod(), x.squaredNorm()})};
  };
  for (const bool symmetric : {true, false}) {
    CAPTURE(symmetric);
    outside = 0;
    auto model = post::FunctionModel(hs71, vector({1.0, 5.0, 5.0, 1.0}),
                                     {at_least("product", 25.0), equal("sum of squares", 40.0)})
                     .with_bounds(Vector::Constant(4, 1.0), Vector::Constant(4, 5.0))
                     .with_perturbations(Vector::Constant(4, 1e-6));
    const auto result = symmetric ? post::projected_gradient<post::SymmetricDifference>(model, tight())
                                  : post::projected_gradient(model, tight());
    CHECK(result.status == post::SearchStatus::converged);
    CHECK(std::abs(result.evaluation.objective - 17.0140173) < 1e-5);
    CHECK((result.controls - vector({1.0, 4.7429994, 3.8211503, 1.3794082})).lpNorm<Eigen::Infinity>() < 1e-3);
    CHECK(result.iterations.back().at_bound == std::vector<std::size_t>{0});
    CHECK(outside == 0);
  }
}

TEST_CASE("at a bound the differences step inside: backward first-order, one-sided second-order symmetric") {
  // f = exp(u), y = sin(u) at the upper bound u = 1: every run at u - h or u - 2h.
  const auto f = [](const Vector& x) {
    CHECK(x[0] <= 1.0);
    return post::Evaluation{std::exp(x[0]), vector({std::sin(x[0])})};
  };
  auto model = post::FunctionModel(f, vector({1.0}), {equal("y", 0.0)}).with_bounds(vector({0.0}), vector({1.0}));
  const auto nominal = model.evaluate(model.initial());
  const auto error = [&]<class Policy>(Policy, double h) {
    const auto s = post::sensitivities<Policy>(model, nominal, model.initial(), vector({h}), 1);
    return std::max(std::abs(s.gradient[0] - std::exp(1.0)), std::abs(s.jacobian(0, 0) - std::cos(1.0)));
  };
  const double h = 1e-3;
  const double forward = error(post::ForwardDifference{}, h), symmetric = error(post::SymmetricDifference{}, h);
  CHECK(forward < std::exp(1.0) * h);
  CHECK(forward > 0.25 * std::exp(1.0) * h);  // first order: about e h / 2
  CHECK(symmetric < std::exp(1.0) * h * h);
  CHECK(symmetric / error(post::SymmetricDifference{}, 0.5 * h) == doctest::Approx(4.0).epsilon(0.05));
}

TEST_CASE("a start outside a control's bounds, or crossed bounds, are refused naming the control") {
  const auto f = [](const Vector& x) { return post::Evaluation{x.squaredNorm(), Vector(0)}; };
  auto model = post::FunctionModel(f, vector({0.0, 3.0}), {}).with_bounds(vector({-1.0, -1.0}), vector({1.0, 1.0}));
  CHECK_THROWS_WITH_AS(post::projected_gradient(model), doctest::Contains("control 2 starts at 3"), post::InputError);
  model.with_bounds(vector({-1.0, 1.0}), vector({1.0, -1.0}));
  CHECK_THROWS_WITH_AS(post::newton_raphson(model), doctest::Contains("bounds [1, -1]"), post::InputError);
}

TEST_CASE("HS35: inequalities only, from an interior start, optimum (4/3, 7/9, 4/9)") {
  const auto hs35 = [](const Vector& x) {
    const double f = 9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2] + 2.0 * x[0] * x[0] + 2.0 * x[1] * x[1] + x[2] * x[2] +
                     2.0 * x[0] * x[1] + 2.0 * x[0] * x[2];
    return post::Evaluation{f, vector({x[0] + x[1] + 2.0 * x[2], x[0], x[1], x[2]})};
  };
  const post::FunctionModel model(hs35, vector({0.5, 0.5, 0.5}),
                                  {at_most("sum", 3.0), at_least("x1", 0.0), at_least("x2", 0.0), at_least("x3", 0.0)});
  const auto result = post::projected_gradient<post::SymmetricDifference>(model, tight());
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.evaluation.objective - 1.0 / 9.0) < 1e-6);
  CHECK((result.controls - vector({4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0})).lpNorm<Eigen::Infinity>() < 1e-3);
}

TEST_CASE("HS21: an infeasible start is corrected, then an inequality stays active, optimum -99.96") {
  // min 0.01 x1^2 + x2^2 - 100 s.t. 10 x1 - x2 >= 10, 2 <= x1 <= 50, -50 <= x2 <= 50, from (-1, -1).
  const auto hs21 = [](const Vector& x) {
    return post::Evaluation{0.01 * x[0] * x[0] + x[1] * x[1] - 100.0,
                            vector({10.0 * x[0] - x[1], x[0], x[0], x[1], x[1]})};
  };
  const post::FunctionModel model(hs21, vector({-1.0, -1.0}),
                                  {at_least("c", 10.0), at_least("x1 >= 2", 2.0), at_most("x1 <= 50", 50.0),
                                   at_least("x2 >= -50", -50.0), at_most("x2 <= 50", 50.0)});
  const auto result = post::projected_gradient<post::SymmetricDifference>(model, tight());
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.evaluation.objective + 99.96) < 1e-6);
  CHECK((result.controls - vector({2.0, 0.0})).lpNorm<Eigen::Infinity>() < 1e-4);
}

TEST_CASE("Newton-Raphson converges quadratically on a smooth square system") {
  // x^2 + y^2 = 4, x y = 1: the root near (1.93, 0.52).
  const auto system = [](const Vector& x) {
    return post::Evaluation{0.0, vector({x[0] * x[0] + x[1] * x[1], x[0] * x[1]})};
  };
  const post::FunctionModel model(system, vector({2.0, 0.3}),
                                  {equal("radius", 4.0, 1e-13), equal("product", 1.0, 1e-13)});
  std::vector<double> errors;
  const auto result = post::newton_raphson<post::SymmetricDifference>(
      model, tight(20), [&](const post::IterationRecord& r) { errors.push_back(std::sqrt(r.p2) * 1e-13); });
  CHECK(result.status == post::SearchStatus::converged);
  const double x = std::sqrt(2.0 + std::sqrt(3.0)), y = 1.0 / x;
  CHECK(std::abs(result.controls[0] - x) < 1e-12);
  CHECK(std::abs(result.controls[1] - y) < 1e-12);
  // Each error about the square of the one before, once close (until rounding).
  bool quadratic = false;
  for (std::size_t i = 1; i < errors.size(); ++i) {
    if (errors[i - 1] < 1e-2 && errors[i - 1] > 1e-7) {
      CHECK(errors[i] < 10.0 * errors[i - 1] * errors[i - 1]);
      quadratic = true;
    }
  }
  CHECK(quadratic);
}

TEST_CASE("a control that moves nothing is frozen with a warning naming it; with none that moves, no_effect") {
  const auto f = [](const Vector& x) { return post::Evaluation{std::pow(x[0] - 2.0, 2), Vector(0)}; };
  const post::FunctionModel model(f, vector({0.0, 1.0}), {});
  const auto result = post::projected_gradient(model, tight());
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.controls[0] - 2.0) < 1e-4);
  CHECK(result.controls[1] == 1.0);
  REQUIRE(result.warnings.size() == 1);
  CHECK(result.warnings[0].find("control 2") != std::string::npos);
  CHECK(result.warnings[0].find("iteration 1") != std::string::npos);
  CHECK(result.iterations.back().frozen == std::vector<std::size_t>{1});

  const auto flat = [](const Vector&) { return post::Evaluation{1.0, Vector(0)}; };
  const post::FunctionModel nothing(flat, vector({0.0, 1.0}), {});
  const auto stopped = post::projected_gradient(nothing, tight());
  CHECK(stopped.status == post::SearchStatus::no_effect);
  CHECK(stopped.controls == vector({0.0, 1.0}));
}

TEST_CASE("constraint steps that each remove less than 1 % of P2 end the search with no_progress") {
  // y = 1 + 1e-6 atan(u) cannot reach 0: every Newton step is cut to the step limit and lowers P2
  // by a few parts in a million.
  const auto f = [](const Vector& x) { return post::Evaluation{0.0, vector({1.0 + 1e-6 * std::atan(x[0])})}; };
  const post::FunctionModel model(f, vector({0.0}), {equal("y", 0.0, 1e-3)});
  for (const auto& result : {post::newton_raphson(model, tight()), post::projected_gradient(model, tight())}) {
    CHECK(result.status == post::SearchStatus::no_progress);
    CHECK(result.message.find("less than 1 % of P2") != std::string::npos);
    CHECK(result.iterations.size() == 4);  // the start and three stalled steps
  }
}

TEST_CASE("a trial that gives NaN is stepped around; a NaN start is refused with a clear error") {
  // The objective is NaN for x < 0.5; the minimum of (x - 1)^2 lies beyond.
  const auto f = [](const Vector& x) {
    return post::Evaluation{x[0] < 0.5 ? std::nan("") : std::pow(x[0] - 1.0, 2), Vector(0)};
  };
  const post::FunctionModel model(f, vector({3.0}), {});
  auto options = tight();
  options.max_step = 10.0;
  const auto result = post::projected_gradient<post::SymmetricDifference>(model, options);
  CHECK(result.status == post::SearchStatus::converged);
  CHECK(std::abs(result.controls[0] - 1.0) < 1e-4);
  const post::FunctionModel bad(f, vector({0.0}), {});
  CHECK_THROWS_WITH_AS(post::projected_gradient(bad), doctest::Contains("not finite"), post::DomainError);
}
