// simulator_ratios: the composed simulators' RK4 steps against the same physics written by hand
// over plain double arrays (hand_written.cpp), and against boost::odeint's runge_kutta4 on a
// std::array state with the simulator's right-hand side. Prints RATIO and IRATIO lines (see
// ratio.hpp); --check fails on FAIL.
// - 3DOF: the first stage of POST's sample ascent (1962 atmosphere, lift/drag tables, point-mass
//   gravity, pitch-rate steering), 2000 steps of 0.05 s, by the simulator composed of the case's
//   model set (sim_rk4_vs_hand) and by the general one of every model (sim_rk4_general_vs_hand).
// - 6DOF: a torque-free rigid body off its principal axes in point-mass gravity, 2000 steps of
//   0.01 s, by the rigid-body simulator composed without engines or aerodynamics
//   (sim6_torque_free_vs_hand).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "../ratio.hpp"
#include "cases.hpp"

namespace {

/// The largest difference of `a` and `b` relative to max(1, |b_i|).
template <std::size_t N>
double differs(const std::array<double, N>& a, const std::array<double, N>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < N; ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  return worst;
}

/// The loops integrate the same equations: they must agree before their costs compare.
void same_physics(const post::bench::Report& report, const std::string& name, double difference, double limit) {
  if (report.measuring()) return;
  std::printf("COUNT %s value=%d limit=0 status=%s max_relative_difference=%.1e\n", name.c_str(), difference > limit,
              difference > limit ? "FAIL" : "PASS", difference);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sim_bench;
  post::bench::Report report(argc, argv);

  const AscentData ascent = ascent_data();
  const Ascent ascent0 = ascent_start();
  Ascent composed_end{}, general_end{}, hand_end{}, odeint_end{};
  const auto composed = [&] { post::bench::keep(composed_end = composed_ascent()); };
  const auto general = [&] { post::bench::keep(general_end = composed_general_ascent()); };
  const auto hand = [&] { post::bench::keep(hand_end = hand_ascent(ascent, ascent0)); };
  const auto odeint = [&] { post::bench::keep(odeint_end = odeint_ascent()); };
  composed();
  general();
  hand();
  odeint();
  same_physics(report, "sim_same_physics_hand", differs(composed_end, hand_end), 1e-9);
  same_physics(report, "sim_same_physics_general", differs(composed_end, general_end), 0.0);
  same_physics(report, "sim_same_physics_odeint", differs(composed_end, odeint_end), 1e-10);
  report.ratio("sim_rk4_vs_hand", 1.05, composed, hand);
  report.ratio("sim_rk4_vs_odeint", 1.00, composed, odeint);
  report.iratio("sim_rk4_vs_hand", 1.05, composed, hand);
  report.iratio("sim_rk4_general_vs_hand", 1.20, general, hand);

  const RigidData rigid = rigid_data();
  const Rigid rigid0 = rigid_start();
  Rigid rigid_end{}, rigid_hand_end{};
  const auto rigid_composed = [&] { post::bench::keep(rigid_end = composed_rigid()); };
  const auto rigid_hand = [&] { post::bench::keep(rigid_hand_end = hand_rigid(rigid, rigid0)); };
  rigid_composed();
  rigid_hand();
  same_physics(report, "sim6_same_physics_hand", differs(rigid_end, rigid_hand_end), 1e-12);
  report.ratio("sim6_torque_free_vs_hand", 1.05, rigid_composed, rigid_hand);
  report.iratio("sim6_torque_free_vs_hand", 1.05, rigid_composed, rigid_hand);
  return report.exit_code();
}
