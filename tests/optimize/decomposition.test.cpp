// The decomposition (seed, "Targeting and Optimization"; Example 5) on a problem whose optimum is
// known in closed form, against the same problem solved whole by the projected gradient method.
#include <doctest/doctest.h>

#include <post/optimize/decomposition.hpp>
#include <post/optimize/function_model.hpp>
#include <post/optimize/projected_gradient.hpp>

#include <cmath>

namespace {

using post::ConstraintSpec;
using post::Relation;

// Two "segments" sharing a budget. Controls u = (x1, x2, x3, p); the first segment's targets
// y1 = x1 + x2 (its value free: a master control) and y2 = x1 - x2 = 0, the second's
// y3 = x3 + x1 + x2 = 3 (it depends on what the first did), and the budget left
// y4 = 10 - (x1^2 + x2^2 + x3^2 + p) >= 0 couples them. Maximize p. With the segments met,
// x1 = x2 = v / 2 and x3 = 3 - v, so the budget is 10 - v^2 / 2 - (3 - v)^2 - p, largest at
// v = 2: p* = 7 at x = (1, 1, 1).
post::Evaluation segments(const Eigen::VectorXd& u) {
  Eigen::VectorXd y(4);
  y << u[0] + u[1], u[0] - u[1], u[2] + u[0] + u[1], 10.0 - u.head<3>().squaredNorm() - u[3];
  return {u[3], y};
}

std::vector<ConstraintSpec> targets(bool first_value_free) {
  std::vector<ConstraintSpec> specs{{"y1", Relation::equal, 2.5, 1e-6},
                                    {"y2", Relation::equal, 0.0, 1e-6},
                                    {"y3", Relation::equal, 3.0, 1e-6},
                                    {"budget", Relation::at_least, 0.0, 1e-6}};
  if (first_value_free) specs.erase(specs.begin());
  return specs;
}

auto full_model() {
  Eigen::VectorXd start(4);
  start << 0.5, 0.5, 0.5, 4.0;
  return post::FunctionModel(segments, start, targets(false), -1.0);
}

post::DecompositionFormulation formulation() {
  return {.subproblems = {{"first", {0, 1}, {0, 1}}, {"second", {2}, {2}}},
          .master = {{.kind = post::MasterControl::Kind::target_value, .index = 0, .perturbation = 1e-6},
                     {.kind = post::MasterControl::Kind::control, .index = 3, .perturbation = 1e-6}}};
}

}  // namespace

TEST_CASE("the decomposed problem reaches the whole problem's optimum, known in closed form") {
  const auto full = full_model();
  const post::Decomposition master(full, formulation());
  CHECK(master.control_count() == 2);
  CHECK(master.control_name(0) == "the value of y1");
  REQUIRE(master.constraints().size() == 1);
  CHECK(master.constraints()[0].name == "budget");

  post::SearchOptions options;
  options.p2_tolerance = 1e-4;
  options.cost_tolerance = 1e-9;
  options.control_tolerance = 1e-8;
  const post::SearchResult result = post::projected_gradient(master, options);
  CHECK(result.status == post::SearchStatus::converged);
  // The objective is flat at the optimum (p* - p = 3/2 (v - 2)^2), so the cost tolerance places v
  // only to about its square root.
  CHECK(result.controls[0] == doctest::Approx(2.0).epsilon(1e-4));
  CHECK(result.controls[1] == doctest::Approx(7.0).epsilon(1e-6));
  const auto solved = master.solve(result.controls, full.initial());
  CHECK(solved.controls.head<3>().isApprox(Eigen::Vector3d::Ones(), 1e-4));
  REQUIRE(solved.subproblems.size() == 2);
  for (const post::SearchResult& s : solved.subproblems)
    CHECK(s.status == post::SearchStatus::converged);
  CHECK(master.trajectory_runs() > result.trajectory_runs);

  // The same problem whole: the first segment's value is free, the four controls one level.
  Eigen::VectorXd start(4);
  start << 0.5, 0.5, 0.5, 4.0;
  const auto without_first = [](const Eigen::VectorXd& u) {
    post::Evaluation e = segments(u);
    e.dependent = Eigen::VectorXd(e.dependent.tail<3>());
    return e;
  };
  const post::FunctionModel whole(without_first, start, targets(true), -1.0);
  const post::SearchResult direct = post::projected_gradient(whole, options);
  CHECK(direct.status == post::SearchStatus::converged);
  CHECK(direct.controls[3] == doctest::Approx(result.controls[1]).epsilon(1e-6));
}

TEST_CASE("a perturbed target value re-solves only the subproblems from its own on") {
  const auto full = full_model();
  auto f = formulation();
  f.master.push_back({.kind = post::MasterControl::Kind::target_value, .index = 2, .perturbation = 1e-6});
  const post::Decomposition master(full, f);
  const auto nominal = master.evaluate(master.initial());
  CHECK(nominal.solution.head<3>().isApprox(Eigen::Vector3d(1.25, 1.25, 0.5), 1e-6));
  const std::size_t before = master.trajectory_runs();
  Eigen::VectorXd moved = master.initial();
  moved[2] += 1e-3;
  const post::Evaluation perturbed = master.evaluate_perturbed(nominal, moved, 2);
  // The second segment alone re-solves (x3 = 3.001 - 2.5): its start, one perturbed run, the
  // Newton step's trial and the joined run; the first keeps the nominal's x1 = x2 = 1.25 unflown.
  CHECK(perturbed.dependent[0] == doctest::Approx(10.0 - 2.0 * 1.25 * 1.25 - std::pow(0.501, 2) - 4.0).epsilon(1e-9));
  CHECK(master.trajectory_runs() - before == 4);
}

TEST_CASE("a subproblem that cannot meet its targets is a DomainError naming it") {
  // y2 = x1 - x2 and y1 = x1 + x2 with x2 fixed by the master: no x1 meets both.
  const auto full = full_model();
  post::DecompositionFormulation f{
      .subproblems = {{"first", {0}, {0, 1}}, {"second", {2}, {2}}},
      .master = {{.kind = post::MasterControl::Kind::control, .index = 3, .perturbation = 1e-6}}};
  const post::Decomposition master(full, f);
  CHECK_THROWS_WITH_AS(master.evaluate(master.initial()), doctest::Contains("the subproblem first did not converge"),
                       post::DomainError);
}

TEST_CASE("a formulation that is not a decomposition of the full problem is refused, saying why") {
  const auto full = full_model();
  const auto refused = [&](post::DecompositionFormulation f, const char* what) {
    CHECK_THROWS_WITH_AS(post::Decomposition(full, std::move(f)), doctest::Contains(what), post::InputError);
  };
  auto f = formulation();
  f.subproblems[1].controls = {1};
  refused(f, "the control 1 is in second and in first");
  f = formulation();
  f.subproblems[1].targets = {7};
  refused(f, "second names target 7, but the full problem has 4");
  f = formulation();
  f.master[1].index = 2;
  refused(f, "the control 2 is in the master and in second");
  f = formulation();
  f.master[0].index = 3;
  refused(f, "moves the value of a target no subproblem meets");
  f = formulation();
  f.master[1].perturbation = 0.0;
  refused(f, "needs a non-zero finite perturbation");
  f = formulation();
  f.subproblems[0].targets.clear();
  refused(f, "the subproblem first has 2 controls and 0 targets");
  f = formulation();
  f.subproblems[1].targets = {3};
  refused(f, "the subproblem second has the inequality budget");
  f = formulation();
  f.master.clear();
  refused(f, "the master problem has no controls");
  f = formulation();
  f.subproblems.clear();
  refused(f, "the decomposition has no subproblems");
}
