#pragma once
/// \file
/// \brief The domain check the gravity models share: a field is defined outside a radius (the
/// centre for a point mass, deep inside the planet for a zonal series).

#include <cmath>
#include <sstream>
#include <string_view>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"

namespace post::detail {

template <Scalar T>
[[noreturn, gnu::cold, gnu::noinline]] void reject_gravity_position(const T& r2, const T& r2_min,
                                                                    std::string_view model) {
  using std::sqrt;
  std::ostringstream problem;
  problem << "gravity evaluated at |r| = " << sqrt(r2) << " m, where the model is not defined (|r| must be finite and ";
  if (r2_min > T(0)) {
    problem << "above " << sqrt(r2_min) << " m)";
  } else {
    problem << "away from the centre)";
  }
  throw DomainError(problem.str(),
                    "check the state: a trajectory below the surface has impacted (SimulationOptions::min_altitude "
                    "stops it there by default)",
                    ErrorLocation::in_model(std::string(model)));
}

/// \brief Throws `DomainError` unless `|r|^2` is finite and above `r2_min` (m^2).
template <Scalar T>
void require_outside(const T& r2, const T& r2_min, std::string_view model) {
  using std::isfinite;
  if (!(r2_min < r2 && isfinite(r2))) reject_gravity_position(r2, r2_min, model);
}

}  // namespace post::detail
