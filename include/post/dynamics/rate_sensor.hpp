#pragma once
/// \file
/// \brief The sensors of a flight control system's rate feedback: perfect, or a rate gyro with
/// bias, scale factor and sampled noise from a counter-based generator.

#include <cmath>
#include <cstdint>
#include <sstream>

#include "post/core/counter_random.hpp"
#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief A sensor the flight control system reads the body rates through: `s(t, omega)` gives
/// the measured rates (rad/s, body axes) at time `t` (s) for the true inertial rates `omega`; a
/// pure function of both, so that every evaluation of a step and every restart sees the same
/// measurement. `s.validate()` throws `InputError` for unusable parameters.
template <class S, class T>
concept RateSensor = requires(const S& s, const T& t, const Vector3<Body, T>& omega) {
  { s(t, omega) } -> std::convertible_to<Vector3<Body, T>>;
  s.validate();
};

/// \brief The perfect sensor: it measures the true rates.
struct PerfectRateSensor {
  template <Scalar T>
  Vector3<Body, T> operator()(const T&, const Vector3<Body, T>& omega) const {
    return omega;
  }
  void validate() const {}
};

/// \brief A strapdown rate gyro per body axis: `omega_m = (1 + k) omega + b + sigma n_j`, with
/// scale-factor error `k`, bias `b` (rad/s) and white noise of deviation `sigma` (rad/s) held
/// over each sample period `dt_s` (s): `n_j` is the standard normal draw of sample
/// `j = floor(t / dt_s)` from the counter-based generator keyed by `seed`, so the noise is a
/// function of time (a run and its restarts see the same samples; choose the integration step
/// to divide `dt_s` so that no step straddles a sample's edge).
template <Scalar T>
struct RateGyro {
  Vector3<Body, T> bias;
  Vector3<Body, T> scale_factor;
  Vector3<Body, T> noise;
  T sample_period = T(0.01);
  std::uint64_t seed = 1;

  const RateGyro& validate() const {
    using std::isfinite;
    const bool ok = bias.components().allFinite() && scale_factor.components().allFinite() &&
                    noise.components().allFinite() && noise.x() >= T(0) && noise.y() >= T(0) && noise.z() >= T(0) &&
                    isfinite(sample_period) && sample_period > T(0);
    if (!ok) {
      std::ostringstream problem;
      problem << "the rate gyro has bias (" << bias.x() << ", " << bias.y() << ", " << bias.z()
              << ") rad/s, scale factor (" << scale_factor.x() << ", " << scale_factor.y() << ", " << scale_factor.z()
              << "), noise deviation (" << noise.x() << ", " << noise.y() << ", " << noise.z()
              << ") rad/s and sample period " << sample_period << " s";
      throw InputError(problem.str(),
                       "give a finite bias and scale factor, noise deviations >= 0 and a positive sample period");
    }
    return *this;
  }

  /// \brief The measured rates at time `t` (s) for the true rates `omega`; throws `DomainError`
  /// where the sample's index `t / dt_s` passes 2^62 (a sample period too short for the time).
  Vector3<Body, T> operator()(const T& t, const Vector3<Body, T>& omega) const {
    using std::abs;
    using std::floor;
    const double index = floor(to_double(t) / to_double(sample_period));
    if (!(abs(index) < 0x1.0p62)) {
      std::ostringstream problem;
      problem << "the rate gyro's sample index at t = " << t << " s with a sample period of " << sample_period
              << " s is " << index << ", past 2^62";
      throw DomainError(problem.str(), "give the gyro a sample period of at least t / 2^62");
    }
    const auto counter = static_cast<std::uint64_t>(static_cast<std::int64_t>(index)) * 3;
    const Vector3<Body, T> drawn(T(counter_normal(seed, counter)), T(counter_normal(seed, counter + 1)),
                                 T(counter_normal(seed, counter + 2)));
    return Vector3<Body, T>(omega.components() + scale_factor.components().cwiseProduct(omega.components()) +
                            bias.components() + noise.components().cwiseProduct(drawn.components()));
  }
};

}  // namespace post
