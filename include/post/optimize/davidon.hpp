#pragma once
/// \file
/// \brief Davidon's variable-metric update (the Davidon-Fletcher-Powell formula).

#include <Eigen/Dense>

namespace post {

/// \brief Updates the inverse-Hessian estimate `h` from a step `dz` and the change `dg` of the
/// gradient over it: `H + dz dz' / (dz' dg) - H dg dg' H / (dg' H dg)`. A pair without positive
/// curvature (`dz' dg <= 0`) leaves H as it is; returns whether it was updated.
inline bool davidon_update(Eigen::MatrixXd& h, const Eigen::VectorXd& dz, const Eigen::VectorXd& dg) {
  const double dz_dg = dz.dot(dg);
  const Eigen::VectorXd h_dg = h * dg;
  const double dg_h_dg = dg.dot(h_dg);
  if (!(dz_dg > 0.0 && dg_h_dg > 0.0)) return false;
  h += dz * dz.transpose() / dz_dg - h_dg * h_dg.transpose() / dg_h_dg;
  return true;
}

/// \brief The Broyden-Fletcher-Goldfarb-Shanno form of the inverse update,
/// `(I - rho dz dg') H (I - rho dg dz') + rho dz dz'` with rho = 1 / (dz' dg): the variable
/// metric that stays well scaled under inexact one-dimensional searches. Same conditions.
inline bool bfgs_update(Eigen::MatrixXd& h, const Eigen::VectorXd& dz, const Eigen::VectorXd& dg) {
  const double dz_dg = dz.dot(dg);
  if (!(dz_dg > 0.0)) return false;
  const Eigen::VectorXd h_dg = h * dg;
  const double rho = 1.0 / dz_dg;
  h += rho * ((1.0 + rho * dg.dot(h_dg)) * dz * dz.transpose() - h_dg * dz.transpose() - dz * h_dg.transpose());
  return true;
}

}  // namespace post
