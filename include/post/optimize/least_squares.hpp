#pragma once
/// \file
/// \brief The least-squares kernels of the searches, by complete orthogonal decomposition: the
/// minimum-norm solution of a rank-deficient or underdetermined system, and the projection onto
/// the null space of constraint gradients with the multipliers of a gradient. They depend on no
/// model, and they are the searches' heaviest code to compile, so a program may compile them once:
/// `extern template` declarations where they are used and one explicit instantiation
/// (docs/architecture.md, "Compiling the heavy parts once").

#include <Eigen/Dense>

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

/// \brief The projection onto the null space of the rows of `a` and the least-squares multipliers
/// of a gradient on them.
template <Scalar T = double>
struct NullSpaceProjection {
  DynamicMatrix<T> projection;   ///< `I - a^+ a`
  DynamicVector<T> multipliers;  ///< the minimum-norm least-squares solution of `a^T lambda = g`
};

/// \brief The projection `I - a^+ a` onto the null space of the rows of `a` (the active
/// constraints' gradients) and the multipliers `lambda` of `a^T lambda = g` (seed, "Projected
/// gradient": the gradient's part that moves along the constraints, and their Lagrange
/// multipliers), both by complete orthogonal decomposition at Eigen's default rank threshold.
template <Scalar T = double>
NullSpaceProjection<T> null_space_projection(const DynamicMatrix<T>& a, const DynamicVector<T>& g);

template <Scalar T>
DynamicVector<T> minimum_norm_solution(const DynamicMatrix<T>& a, const DynamicVector<T>& b, const T& threshold) {
  Eigen::CompleteOrthogonalDecomposition<DynamicMatrix<T>> decomposition(a);
  decomposition.setThreshold(threshold);
  return decomposition.solve(b);
}

template <Scalar T>
NullSpaceProjection<T> null_space_projection(const DynamicMatrix<T>& a, const DynamicVector<T>& g) {
  const auto decomposition = a.transpose().completeOrthogonalDecomposition();
  NullSpaceProjection<T> result;
  result.multipliers = decomposition.solve(g);
  result.projection =
      DynamicMatrix<T>::Identity(a.cols(), a.cols()) - a.completeOrthogonalDecomposition().pseudoInverse() * a;
  return result;
}

}  // namespace post
