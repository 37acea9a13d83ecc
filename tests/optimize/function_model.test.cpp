// A function model checks its shapes where they enter: controls, perturbations and scales, and
// the dependent values the function returns, which once crashed in Eigen or overran the heap.

#include <post/optimize/function_model.hpp>
#include <post/optimize/newton_raphson.hpp>

#include <cmath>

#include <doctest/doctest.h>

namespace {

using Vector = Eigen::VectorXd;

/// y = u_1 + u_2, for one constraint, or `extra` more values than that.
auto sum(Eigen::Index extra) {
  return [extra](const Vector& u) { return post::Evaluation{0.0, Vector::Constant(1 + extra, u.sum())}; };
}

const std::vector<post::ConstraintSpec> kOneConstraint{{"sum", post::Relation::equal, 1.0, 1e-9}};

}  // namespace

TEST_CASE("a function model without controls, or with misshapen perturbations or scales, is refused") {
  CHECK_THROWS_WITH_AS(post::FunctionModel(sum(0), Vector(0), kOneConstraint), doctest::Contains("has 0 controls"),
                       post::InputError);
  CHECK_THROWS_AS(post::FunctionModel(sum(0), Vector::Constant(2, NAN), kOneConstraint), post::InputError);
  post::FunctionModel model(sum(0), Vector::Zero(2), kOneConstraint);
  CHECK_THROWS_WITH_AS(model.with_perturbations(Vector::Constant(3, 1e-6)),
                       doctest::Contains("perturbations are 3 values"), post::InputError);
  CHECK_THROWS_WITH_AS(model.with_scales(Vector::Constant(2, -1.0)),
                       doctest::Contains("one positive scale per control"), post::InputError);
  CHECK_THROWS_AS(post::FunctionModel(sum(0), Vector::Zero(2), {{"sum", post::Relation::equal, 1.0, 0.0}}),
                  post::InputError);
}

TEST_CASE("a function returning the wrong number of dependent values is an error, not a crash") {
  for (const Eigen::Index extra : {Eigen::Index(-1), Eigen::Index(2)}) {
    const post::FunctionModel model(sum(extra), Vector::Zero(2), kOneConstraint);
    // The search reports the initial guess's failure with the function's message.
    CHECK_THROWS_WITH_AS(post::newton_raphson(model), doctest::Contains("dependent values for 1 constraints"),
                         post::Error);
  }
  // The right shape solves: u_1 + u_2 = 1 from (0, 0).
  const auto solved = post::newton_raphson(post::FunctionModel(sum(0), Vector::Zero(2), kOneConstraint));
  CHECK(solved.controls.sum() == doctest::Approx(1.0).epsilon(1e-9));
}

TEST_CASE("search options or an objective weight that would call any point converged are refused, by field") {
  const post::FunctionModel model(sum(0), Vector::Zero(2), kOneConstraint);
  post::SearchOptions loose;
  loose.p2_tolerance = INFINITY;
  CHECK_THROWS_WITH_AS(post::newton_raphson(model, loose), doctest::Contains("SearchOptions::p2_tolerance is inf"),
                       post::InputError);
  const post::FunctionModel weighted(sum(0), Vector::Zero(2), kOneConstraint, NAN);
  CHECK_THROWS_WITH_AS(post::newton_raphson(weighted), doctest::Contains("the objective's weight is nan"),
                       post::InputError);
}
