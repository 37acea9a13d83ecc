#pragma once
/// \file
/// \brief A reaction-control jet: a small rocket at a point of the vehicle, firing along a fixed
/// direction, on/off or in proportion to its command.

#include <cmath>
#include <sstream>
#include <string>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/planet/geopotential.hpp"

namespace post {

/// \brief How a jet's thrust follows its firing level `f` (its actuator's position, in [0, 1]).
enum class JetFiring {
  proportional,  ///< thrust `f F` (a throttled or pulse-width-modulated jet, averaged)
  on_off,        ///< full thrust `F` once `f` reaches the threshold, none below it
};

/// \brief The force, the moment about the centre of mass and the propellant flow of a set of jets.
template <Scalar T>
struct JetEffect {
  Vector3<Body, T> force;   ///< N, body axes
  Vector3<Body, T> moment;  ///< N m about the centre of mass, body axes
  T mass_flow{};            ///< kg/s
  T thrust{};               ///< N, the sum of the jets' thrust magnitudes
};

/// \brief A reaction-control jet: thrust `F` (N) along `direction` (body axes, the force on the
/// vehicle, opposite the exhaust; any non-zero vector, used as its unit vector) acting at
/// `position` (m, vehicle reference frame), with specific impulse `Isp` (s): mass flow
/// `F_fired / (g0 Isp)`, moment `(r_jet - r_cg) x F_fired` about the centre of mass.
template <Scalar T>
struct ReactionJet {
  Vector3<Body, T> position;
  Vector3<Body, T> direction;
  T thrust{};
  T specific_impulse{};
  JetFiring firing = JetFiring::proportional;
  T threshold = T(0.5);  ///< the firing level at which an on/off jet fires

  /// \brief Throws `InputError` (naming the jet as `which`) unless the thrust and specific
  /// impulse are positive, the direction non-zero, the position finite and an on/off jet's
  /// threshold in (0, 1].
  const ReactionJet& validate(const std::string& which) const {
    using std::isfinite;
    const T length = direction.norm();
    const bool threshold_ok = firing == JetFiring::proportional || (threshold > T(0) && threshold <= T(1));
    if (!(isfinite(thrust) && thrust > T(0) && isfinite(specific_impulse) && specific_impulse > T(0) &&
          isfinite(length) && length > T(0) && position.components().allFinite() && threshold_ok)) {
      std::ostringstream problem;
      problem << which << " has thrust " << thrust << " N, specific impulse " << specific_impulse
              << " s, direction of length " << length << ", position (" << position.x() << ", " << position.y() << ", "
              << position.z() << ") m and firing threshold " << threshold;
      throw InputError(problem.str(),
                       "give a positive thrust and specific impulse, a non-zero direction, a finite position and, "
                       "for an on/off jet, a threshold in (0, 1]");
    }
    return *this;
  }

  /// \brief Adds to `effect` this jet fired at level `level` (in [0, 1]) with the centre of mass
  /// at `center_of_mass`.
  void add_to(JetEffect<T>& effect, const T& level, const Vector3<Body, T>& center_of_mass) const {
    const T fired = firing == JetFiring::proportional ? level * thrust : level >= threshold ? thrust : T(0);
    const Vector3<Body, T> force = direction * (fired / direction.norm());
    effect.force += force;
    effect.moment += cross(Vector3<Body, T>(position - center_of_mass), force);
    effect.mass_flow += fired / (specific_impulse * T(kStandardGravity));
    effect.thrust += fired;
  }
};

}  // namespace post
