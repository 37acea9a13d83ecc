#pragma once
/// \file
/// \brief How a phase is integrated: the choices a phase names (RK4 with its step, an adaptive
/// pair, Adams, Encke or Laplace), each with its settings. The legs of trajectory/ fly them.

#include "post/integrate/step_control.hpp"

namespace post {

/// \brief RK4 with the phase's `step` (POST's default).
struct FixedStepRk4 {};

/// \brief An adaptive pair (`DormandPrince54`, `Dop853`) with its step control: its steps land on
/// criteria in time, end where the model changes piece (`Dynamics::piece`) and at events.
template <class Method>
struct AdaptiveIntegration {
  StepControl control;
};

/// \brief The variable-order Adams method with its step control; it restarts at events and where
/// the model changes piece.
struct AdamsIntegration {
  StepControl control;
};

/// \brief Encke's method for a coast (no mass flow): the conic rectified every step, the
/// deviation by `Method` (RK4 by default), with steps of `step` seconds or, when
/// `true_anomaly_step` is positive, of that increment of true anomaly (rad; seed Table 9).
template <class Method>
struct EnckeIntegration {
  double step = 60.0;
  double true_anomaly_step = 0.0;
};

/// \brief Laplace's method for an unperturbed coast (seed eq. 31): each step is the exact
/// two-body motion, of `step` seconds or, when `true_anomaly_step` is positive, of that increment
/// of true anomaly (rad). A phase whose acceleration departs from the two-body one (harmonics,
/// drag, thrust) is refused.
struct LaplaceIntegration {
  double step = 600.0;
  double true_anomaly_step = 0.0;
};

}  // namespace post
