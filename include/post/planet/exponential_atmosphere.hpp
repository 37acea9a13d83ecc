#pragma once
/// \file
/// \brief An isothermal exponential atmosphere, for tests and quick studies.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"
#include "post/planet/atmosphere_state.hpp"

namespace post {

/// \brief `rho = rho_0 exp(-h / H_s)` at constant temperature, `p = rho T / K2` and
/// `C_s = sqrt(K1 T)` (seed eq. 2). Defined at every altitude above the depth where the
/// pressure would overflow a double (about 700 scale heights below the base); deeper is a
/// `DomainError`, as for any model outside its range.
template <Scalar T>
class ExponentialAtmosphere {
 public:
  using scalar = T;

  /// \param surface_density rho_0, kg/m^3
  /// \param scale_height H_s, m
  /// \param temperature K
  ExponentialAtmosphere(const T& surface_density, const T& scale_height, const T& temperature, GasConstants<T> gas = {})
      : rho0_(surface_density), scale_height_(scale_height), temperature_(temperature), gas_(gas) {
    gas_.validate("exponential");
    using std::isfinite;
    if (!(isfinite(rho0_) && T(0) < rho0_ && isfinite(scale_height_) && T(0) < scale_height_ &&
          isfinite(temperature_) && T(0) < temperature_)) {
      std::ostringstream problem;
      problem << "surface density " << rho0_ << " kg/m^3, scale height " << scale_height_ << " m and temperature "
              << temperature_ << " K are not all positive and finite";
      throw InputError(problem.str(), "give positive finite values", ErrorLocation::in_model("exponential atmosphere"));
    }
    using std::log;
    using std::max;
    range_.bottom =
        -scale_height_ * log(T(std::numeric_limits<double>::max()) / (rho0_ * max(T(1), temperature_ / gas_.k2())));
  }

  const AltitudeRange<T>& altitude_range() const { return range_; }

  AtmosphereState<T> operator()(const T& altitude) const {
    using std::exp;
    range_.check(altitude, "exponential");
    const T density = rho0_ * exp(-altitude / scale_height_);
    return {temperature_, density * temperature_ / gas_.k2(), density, gas_.speed_of_sound(temperature_)};
  }

 private:
  T rho0_;
  T scale_height_;
  T temperature_;
  GasConstants<T> gas_;
  AltitudeRange<T> range_{};
};

}  // namespace post
