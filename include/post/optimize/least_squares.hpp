#pragma once
/// \file
/// \brief The least-squares kernels of the searches, by complete orthogonal decomposition: the
/// minimum-norm solution of a rank-deficient or underdetermined system, and the projection onto
/// the null space of constraint gradients. They depend on no
/// model, and they are the searches' heaviest code to compile, so a program may compile them once:
/// `extern template` declarations where they are used and one explicit instantiation
/// (docs/architecture.md, "Compiling the heavy parts once").

#include <Eigen/Dense>

#include <algorithm>
#include <limits>

#include "post/core/scalar.hpp"

namespace post {

template <Scalar T = double>
using DynamicMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <Scalar T = double>
using DynamicVector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// \brief The minimum-norm least-squares solution of `a x = b`, with the rank decided at the
/// relative pivot `threshold` (Eigen's `setThreshold`).
template <Scalar T = double>
DynamicVector<T> minimum_norm_solution(const DynamicMatrix<T>& a, const DynamicVector<T>& b, const T& threshold);

/// \brief The minimum-norm least-squares solution of `a x = b` at Eigen's default rank threshold,
/// `min(rows, cols)` machine epsilons.
template <Scalar T = double>
DynamicVector<T> minimum_norm_solution(const DynamicMatrix<T>& a, const DynamicVector<T>& b) {
  return minimum_norm_solution(a, b, std::numeric_limits<T>::epsilon() * T(std::min(a.rows(), a.cols())));
}

/// \brief The projection `I - a^+ a` onto the null space of the rows of `a` (the active
/// constraints' gradients: the gradient's part that moves along the constraints, seed "Projected
/// gradient"), by complete orthogonal decomposition at Eigen's default rank threshold.
template <Scalar T = double>
DynamicMatrix<T> null_space_projector(const DynamicMatrix<T>& a);

template <Scalar T>
DynamicVector<T> minimum_norm_solution(const DynamicMatrix<T>& a, const DynamicVector<T>& b, const T& threshold) {
  // The threshold must be set before the decomposition: its orthogonal factor Z is built for the
  // rank found then, and a solve at another rank reads reflectors that were never computed.
  Eigen::CompleteOrthogonalDecomposition<DynamicMatrix<T>> decomposition(a.rows(), a.cols());
  decomposition.setThreshold(threshold);
  decomposition.compute(a);
  return decomposition.solve(b);
}

template <Scalar T>
DynamicMatrix<T> null_space_projector(const DynamicMatrix<T>& a) {
  return DynamicMatrix<T>::Identity(a.cols(), a.cols()) - a.completeOrthogonalDecomposition().pseudoInverse() * a;
}

}  // namespace post
