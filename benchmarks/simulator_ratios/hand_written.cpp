// The hand-written side of simulator_ratios: the cases' physics over plain double arrays, with
// the classical RK4 step, as one would write them without the library's composition.

#include <cmath>
#include <cstddef>

#include "cases.hpp"

namespace sim_bench {
namespace {

/// One RK4 step over plain arrays of `N` doubles, for a `rhs(t, x, dx)`.
template <std::size_t N, class Rhs>
void rk4_step(const Rhs& rhs, double t, double* x, double h) {
  double k1[N], k2[N], k3[N], k4[N], y[N];
  rhs(t, x, k1);
  for (std::size_t i = 0; i < N; ++i)
    y[i] = x[i] + 0.5 * h * k1[i];
  rhs(t + 0.5 * h, y, k2);
  for (std::size_t i = 0; i < N; ++i)
    y[i] = x[i] + 0.5 * h * k2[i];
  rhs(t + 0.5 * h, y, k3);
  for (std::size_t i = 0; i < N; ++i)
    y[i] = x[i] + h * k3[i];
  rhs(t + h, y, k4);
  for (std::size_t i = 0; i < N; ++i)
    x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

/// The sample ascent's first stage: x = (r, v, m), ECI, SI.
struct AscentRhs {
  const AscentData& d;

  void operator()(double t, const double* x, double* dx) const {
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double r = std::sqrt(r2);
    const double altitude = r - d.a * d.b / std::sqrt(d.b * d.b + (d.a * d.a - d.b * d.b) * (x[2] * x[2] / r2));
    const auto air = (*d.atmosphere)(altitude);
    const double vr[3] = {x[3] + d.omega * x[1], x[4] - d.omega * x[0], x[5]};
    // C_body_launch = R2(theta) with roll = yaw = 0.
    const double theta = d.pitch_rate * t, c = std::cos(theta), s = std::sin(theta);
    double body[3][3];
    for (int j = 0; j < 3; ++j) {
      body[0][j] = c * d.launch[0][j] - s * d.launch[2][j];
      body[1][j] = d.launch[1][j];
      body[2][j] = s * d.launch[0][j] + c * d.launch[2][j];
    }
    double vb[3];
    for (int i = 0; i < 3; ++i)
      vb[i] = body[i][0] * vr[0] + body[i][1] * vr[1] + body[i][2] * vr[2];
    const double speed = std::sqrt(vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]);
    const double alpha = speed > 0.0 ? std::atan2(vb[2], vb[0]) : 0.0;
    const double mach = air.speed_of_sound > 0.0 ? speed / air.speed_of_sound : 0.0;
    const auto aero = d.aerodynamics->force(0.5 * air.density * speed * speed, alpha, mach);
    const double f[3] = {d.vacuum_thrust - air.pressure * d.exit_area + aero.x(), aero.y(), aero.z()};
    const double g = -d.mu / (r2 * r);
    for (int i = 0; i < 3; ++i) {
      dx[i] = x[3 + i];
      dx[3 + i] = (body[0][i] * f[0] + body[1][i] * f[1] + body[2][i] * f[2]) / x[6] + g * x[i];
    }
    dx[6] = -d.mass_flow;
  }
};

/// A torque-free rigid body: x = (r, v, m, q, omega), q = q_body_eci scalar first, omega the body
/// rates; `dq/dt = 1/2 q ⊗ (0, omega)` with q normalized, `I domega/dt = -omega x I omega`.
struct RigidRhs {
  const RigidData& d;

  void operator()(double, const double* x, double* dx) const {
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double g = -d.mu / (r2 * std::sqrt(r2));
    const double length = std::sqrt(x[7] * x[7] + x[8] * x[8] + x[9] * x[9] + x[10] * x[10]);
    const double q0 = x[7] / length, q1 = x[8] / length, q2 = x[9] / length, q3 = x[10] / length;
    const double p = x[11], q = x[12], r = x[13];
    for (int i = 0; i < 3; ++i) {
      dx[i] = x[3 + i];
      dx[3 + i] = g * x[i];
    }
    dx[6] = 0.0;
    dx[7] = (-q1 * p - q2 * q - q3 * r) / 2.0;
    dx[8] = (q0 * p + q2 * r - q3 * q) / 2.0;
    dx[9] = (q0 * q + q3 * p - q1 * r) / 2.0;
    dx[10] = (q0 * r + q1 * q - q2 * p) / 2.0;
    double h[3];
    for (int i = 0; i < 3; ++i)
      h[i] = d.inertia[i][0] * p + d.inertia[i][1] * q + d.inertia[i][2] * r;
    const double torque[3] = {-(q * h[2] - r * h[1]), -(r * h[0] - p * h[2]), -(p * h[1] - q * h[0])};
    for (int i = 0; i < 3; ++i)
      dx[11 + i] = d.inverse[i][0] * torque[0] + d.inverse[i][1] * torque[1] + d.inverse[i][2] * torque[2];
  }
};

}  // namespace

Ascent hand_ascent(const AscentData& data, const Ascent& start) {
  Ascent x = start;
  const AscentRhs rhs{data};
  for (int k = 0; k < kSteps; ++k)
    rk4_step<7>(rhs, k * kStep3, x.data(), kStep3);
  return x;
}

Rigid hand_rigid(const RigidData& data, const Rigid& start) {
  Rigid x = start;
  const RigidRhs rhs{data};
  for (int k = 0; k < kSteps; ++k)
    rk4_step<14>(rhs, k * kStep6, x.data(), kStep6);
  return x;
}

}  // namespace sim_bench
