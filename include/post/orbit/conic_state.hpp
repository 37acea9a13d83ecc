#pragma once
/// \file
/// \brief A position and velocity on a conic: what the two-body propagators and the orbital
/// elements read and return.

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"

namespace post {

/// \brief A position (m) and velocity (m/s) on a conic, in frame `F`.
template <Frame F, Scalar T = double>
struct ConicState {
  Vector3<F, T> position;
  Vector3<F, T> velocity;
};

}  // namespace post
