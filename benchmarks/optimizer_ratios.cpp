// optimizer_ratios: the optimizer on the seed's Example 1 (examples/ascent_optimization_case.hpp).
// - RATIO pga_vs_slsqp_trajectories: the trajectories each method takes to a feasible point
//   (P2 <= 1) within 5 lb of the lower of the two best burnout weights found, against NLopt's
//   SLSQP (Debian libnlopt-cxx-dev) on the same trajectory functor, scaled controls and
//   restarted forward-difference gradients; RATIO pga_vs_slsqp_time, the wall time of the two
//   whole runs (ours to its convergence test, SLSQP until it stops improving). SKIP without NLopt.
// - COUNT gradient_restart_evaluations: a forward-difference gradient's right-hand-side
//   evaluations with restarts, against 1 + sum_k (t_f - t_k)/(t_f - t_0) nominal trajectories
//   (in evaluations: the nominal's per-phase counts), and COUNT gradient_full_rerun_evaluations.
// - RATIO gradient_2_threads_vs_1: the wall time of a gradient on 2 threads over 1 (goal 0.6).
// - COUNT example1_far_iterations, example1_far_trajectories, example1_near_post_iterations and
//   example1_near_post_trajectories: the projected gradient on Example 1 from the far guess and
//   from a start near POST's (limits: the counts measured when they were added; the goals of 15
//   and 10 iterations are not met, docs/optimization.md).
// --quick runs fewer rounds; --check makes a FAIL exit non-zero.

#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <post/optimize/differentiated_problem.hpp>

#include "../examples/ascent_optimization_case.hpp"
#include "ratio.hpp"

#if POST_HAVE_NLOPT
#include <nlopt.hpp>
#endif

namespace {

using namespace ascent_optimization;

/// The evaluations a run made in phases `k` on.
std::size_t evaluations_from(const post::SimulationResult<>& r, std::size_t k) {
  return std::accumulate(r.phase_evaluations.begin() + static_cast<std::ptrdiff_t>(k), r.phase_evaluations.end(),
                         std::size_t{0});
}

void restart_counts(post::bench::Report& report, const Problem& problem) {
  const Eigen::VectorXd u = problem.initial();
  const auto nominal = problem.evaluate(u);
  const post::SimulationResult<>& n = nominal.result;
  const double t0 = n.phase_starts.front().variables.time, tf = n.final.variables.time;
  std::size_t measured = evaluations_from(n, 0), full = measured;
  double formula_evaluations = static_cast<double>(measured), formula_time = 1.0;
  for (std::size_t j = 0; j < problem.control_count(); ++j) {
    const std::size_t k = problem.entry_phase(j);
    Eigen::VectorXd shifted = u;
    shifted[static_cast<Eigen::Index>(j)] += problem.perturbations()[static_cast<Eigen::Index>(j)];
    const auto restarted = problem.simulator().rerun_from(n, k, problem.apply(shifted));
    measured += evaluations_from(restarted, k);
    full += evaluations_from(problem.evaluate(shifted).result, 0);
    formula_evaluations += static_cast<double>(evaluations_from(n, k));
    formula_time += (tf - n.phase_starts[k].variables.time) / (tf - t0);
  }
  const double nominal_evaluations = static_cast<double>(evaluations_from(n, 0));
  std::printf(
      "restart formula 1 + sum (t_f - t_k)/(t_f - t_0) = %.3f nominal trajectories in time, %.3f in "
      "evaluations; measured %.3f; full reruns %.3f\n",
      formula_time, formula_evaluations / nominal_evaluations, static_cast<double>(measured) / nominal_evaluations,
      static_cast<double>(full) / nominal_evaluations);
  report.count("gradient_restart_evaluations", static_cast<long>(measured), std::lround(formula_evaluations));
  report.count("gradient_full_rerun_evaluations", static_cast<long>(full),
               std::lround(nominal_evaluations * static_cast<double>(problem.control_count() + 1)));
}

void thread_ratio(post::bench::Report& report, const Problem& problem) {
  const Eigen::VectorXd u = problem.initial();
  const auto nominal = problem.evaluate(u);
  post::ThreadPool one(1), two(2);
  const auto gradient = [&](post::ThreadPool& pool) {
    return [&] {
      for (int i = 0; i < 5; ++i)
        post::bench::keep(post::sensitivities(problem, nominal, u, problem.perturbations(), pool).gradient[0]);
    };
  };
  report.ratio("gradient_2_threads_vs_1", 0.6, gradient(two), gradient(one));
}

#if POST_HAVE_NLOPT
/// SLSQP on the same problem: scaled controls, the objective as the search minimizes it (in
/// units of its initial value), equality constraints in tolerances, gradients by the same
/// restarted forward differences. Returns the runs and the result.
struct SlsqpOutcome {
  std::size_t runs = 0;
  double burnout_lb = 0.0;
  double p2 = 0.0;
  nlopt::result status = nlopt::FAILURE;
  std::vector<std::pair<std::size_t, double>> feasible;  ///< (runs so far, burnout lb) at each feasible point
};

SlsqpOutcome slsqp(const Problem& problem, const post::SearchOptions& options) {
  const Eigen::VectorXd scale = problem.scales();
  const auto m = static_cast<Eigen::Index>(problem.control_count());
  // The objective relative to its initial size (SLSQP's quasi-Newton start assumes unit scale).
  const double unit = std::abs(problem.evaluate(problem.initial()).evaluation.objective);
  SlsqpOutcome out;
  struct Point {
    std::vector<double> x;
    double cost = 0.0;
    Eigen::VectorXd c, gradient;
    Eigen::MatrixXd jacobian;
  } point;
  const auto evaluate_at = [&](const std::vector<double>& x, bool derivatives) {
    if (x == point.x && (!derivatives || point.gradient.size() == m)) return;
    Eigen::VectorXd u(m);
    for (Eigen::Index j = 0; j < m; ++j)
      u[j] = x[static_cast<std::size_t>(j)] * scale[j];
    const auto nominal = problem.evaluate(u);
    ++out.runs;
    point.x = x;
    point.cost = problem.objective_weight() * nominal.evaluation.objective / unit;
    point.c = post::normalized_constraints(problem.constraints(), nominal.evaluation.dependent);
    if (post::weighted_errors(problem.constraints(), point.c).squaredNorm() <= options.p2_tolerance) {
      out.feasible.emplace_back(out.runs, nominal.evaluation.objective / kPoundForce);
    }
    point.gradient.resize(0);
    if (derivatives) {
      const auto s = post::sensitivities(problem, nominal, u, problem.perturbations(), 1);
      out.runs += s.runs;
      point.gradient = problem.objective_weight() * s.gradient.cwiseProduct(scale) / unit;
      point.jacobian = s.jacobian * scale.asDiagonal();
      for (std::size_t i = 0; i < problem.constraints().size(); ++i)
        point.jacobian.row(static_cast<Eigen::Index>(i)) /= problem.constraints()[i].tolerance;
    }
  };
  struct Context {
    decltype(evaluate_at)& evaluate;
    Point& point;
  } context{evaluate_at, point};
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(m));
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& grad, void* data) {
        auto& k = *static_cast<Context*>(data);
        k.evaluate(x, !grad.empty());
        for (std::size_t j = 0; j < grad.size(); ++j)
          grad[j] = k.point.gradient[static_cast<Eigen::Index>(j)];
        return k.point.cost;
      },
      &context);
  opt.add_equality_mconstraint(
      [](unsigned n, double* result, unsigned dimension, const double* x, double* grad, void* data) {
        auto& k = *static_cast<Context*>(data);
        k.evaluate(std::vector<double>(x, x + dimension), grad != nullptr);
        for (unsigned i = 0; i < n; ++i) {
          result[i] = k.point.c[i];
          if (grad) {
            for (unsigned j = 0; j < dimension; ++j)
              grad[i * dimension + j] = k.point.jacobian(i, j);
          }
        }
      },
      &context, std::vector<double>(problem.constraints().size(), 0.5));
  // Tight tolerances: it runs until it stops improving; the comparison is at equal burnout weight.
  opt.set_ftol_abs(1e-3 * options.cost_tolerance / unit);
  opt.set_xtol_abs(1e-6);
  opt.set_maxeval(500);
  std::vector<double> x(static_cast<std::size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j)
    x[static_cast<std::size_t>(j)] = problem.initial()[j] / scale[j];
  double cost = 0.0;
  try {
    out.status = opt.optimize(x, cost);
  } catch (const std::exception&) {
    out.status = nlopt::FAILURE;
  }
  Eigen::VectorXd u(m);
  for (Eigen::Index j = 0; j < m; ++j)
    u[j] = x[static_cast<std::size_t>(j)] * scale[j];
  const auto final = problem.evaluate(u);
  out.burnout_lb = final.evaluation.objective / kPoundForce;
  out.p2 = post::weighted_error_p2(problem.constraints(), final.evaluation.dependent);
  return out;
}
#endif

/// The trajectories a search took to reach a feasible point within `margin_lb` of `best_lb`, or none.
std::optional<std::size_t> runs_to_reach(const std::vector<std::pair<std::size_t, double>>& feasible, double best_lb,
                                         double margin_lb) {
  for (const auto& [runs, burnout_lb] : feasible)
    if (burnout_lb >= best_lb - margin_lb) return runs;
  return std::nullopt;
}

void against_slsqp(post::bench::Report& report, const Problem& problem) {
#if POST_HAVE_NLOPT
  const auto ours = post::projected_gradient(problem, options());
  const SlsqpOutcome theirs = slsqp(problem, options());
  std::vector<std::pair<std::size_t, double>> our_feasible;
  std::size_t runs = 0;
  for (const auto& r : ours.iterations) {
    runs += r.runs;
    if (r.p2 <= options().p2_tolerance) our_feasible.emplace_back(runs, r.objective / kPoundForce);
  }
  // Compared at equal quality: the lower of the two best feasible burnout weights.
  const auto best_of = [](const std::vector<std::pair<std::size_t, double>>& feasible) {
    double best = 0.0;
    for (const auto& point : feasible)
      best = std::max(best, point.second);
    return best;
  };
  const double best_lb = std::min(best_of(our_feasible), best_of(theirs.feasible));
  constexpr double kMarginLb = 5.0;
  const auto ours_to = runs_to_reach(our_feasible, best_lb, kMarginLb);
  const auto theirs_to = runs_to_reach(theirs.feasible, best_lb, kMarginLb);
  std::printf("projected gradient: %s after %zu iterations, %zu trajectories, burnout %.1f lb, P2 %.3g\n",
              post::to_string(ours.status), ours.iterations.size() - 1, ours.trajectory_runs,
              ours.evaluation.objective / kPoundForce, ours.p2);
  std::printf("SLSQP: status %d, %zu trajectories, burnout %.1f lb, P2 %.3g\n", static_cast<int>(theirs.status),
              theirs.runs, theirs.burnout_lb, theirs.p2);
  std::printf("trajectories to a feasible burnout weight within %.0f lb of %.1f lb: ours %s, SLSQP %s\n", kMarginLb,
              best_lb, ours_to ? std::to_string(*ours_to).c_str() : "never",
              theirs_to ? std::to_string(*theirs_to).c_str() : "never");
  if (ours_to && theirs_to) {
    report.reported_ratio("pga_vs_slsqp_trajectories", static_cast<double>(*ours_to) / static_cast<double>(*theirs_to),
                          1.0);
  } else {
    report.skip("pga_vs_slsqp_trajectories", "a method found no feasible point");
  }
  report.ratio(
      "pga_vs_slsqp_time", 1.0, [&] { post::bench::keep(post::projected_gradient(problem, options()).p2); },
      [&] { post::bench::keep(slsqp(problem, options()).p2); });
#else
  (void)problem;
  report.skip("pga_vs_slsqp_trajectories", "NLopt not found (Debian libnlopt-cxx-dev)");
  report.skip("pga_vs_slsqp_time", "NLopt not found (Debian libnlopt-cxx-dev)");
#endif
}

}  // namespace

/// A search's end on one line, and its iterations and trajectories as COUNT lines.
void report_search(post::bench::Report& report, const std::string& name, const post::SearchResult& result,
                   long iterations, long trajectories) {
  std::printf("%s: %s at %.1f lb, P2 %.2g, CTHA %.4f deg\n", name.c_str(), post::to_string(result.status),
              result.evaluation.objective / kPoundForce, result.p2, result.ctha_deg.value_or(0.0));
  report.count(name + "_iterations", static_cast<long>(result.iterations.size() - 1), iterations);
  report.count(name + "_trajectories", static_cast<long>(result.trajectory_runs), trajectories);
}

/// The projected gradient's iterations and trajectories on Example 1 from the far guess and from
/// a start near POST's, each to the example's convergence test. The limits are today's counts,
/// so that a change that costs more fails; issue 19's goals (15 and 10 iterations) are not met.
void convergence_counts(post::bench::Report& report, const sample_ascent::Simulator& simulator) {
  const std::pair<const char*, std::vector<double>> starts[] = {{"far", far_guess()}, {"near_post", near_post_guess()}};
  for (const auto& [name, guess] : starts) {
    const Problem problem(simulator, phases(), formulation(guess));
    const post::SearchResult result = post::projected_gradient(problem, options());
    const bool far = name[0] == 'f';
    report_search(report, std::string("example1_") + name, result, far ? 21 : 19, far ? 263 : 213);
  }
}

/// Exact sensitivities (one run of Example 1 in dual numbers, nine directions) against forward
/// differences (nine perturbed runs restarted from each control's phase): the time of one
/// gradient (issue 15's goal 0.5), and the projected gradient's iterations and runs on them (a
/// dual run counts as one trajectory; the limits are today's counts).
void exact_sensitivities(post::bench::Report& report, const sample_ascent::Simulator& simulator) {
  using D = post::Dual<9>;
  const auto dual_simulator = sample_ascent::simulator<D, sample_ascent::Models>();
  using Exact = post::DifferentiatedProblem<sample_ascent::Simulator, decltype(dual_simulator)>;
  const std::pair<const char*, std::vector<double>> starts[] = {{"far", far_guess()}, {"near_post", near_post_guess()}};
  for (const auto& [name, guess] : starts) {
    const Exact problem(simulator, phases(), dual_simulator, phases<D, sample_ascent::Models>(), formulation(guess));
    const post::SearchResult result = post::projected_gradient<post::ExactDifference>(problem, options());
    const bool far = name[0] == 'f';
    report_search(report, std::string("example1_exact_") + name, result, far ? 21 : 16, far ? 103 : 65);
    if (far) continue;
    const Eigen::VectorXd u = problem.initial();
    const auto nominal = problem.evaluate(u);
    post::ThreadPool one(1);
    report.ratio(
        "exact_gradient_vs_forward_differences", 0.5,
        [&] { post::bench::keep(problem.exact_sensitivities(nominal, u).gradient[0]); },
        [&] { post::bench::keep(post::sensitivities(problem, nominal, u, problem.perturbations(), one).gradient[0]); });
  }
}

int main(int argc, char** argv) {
  post::bench::Report report(argc, argv);
  const auto simulator = sample_ascent::simulator();
  convergence_counts(report, simulator);
  const Problem problem(simulator, phases(), formulation());
  restart_counts(report, problem);
  thread_ratio(report, problem);
  against_slsqp(report, problem);
  exact_sensitivities(report, simulator);
  return report.exit_code();
}
