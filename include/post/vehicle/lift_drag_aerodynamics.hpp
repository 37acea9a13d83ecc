#pragma once
/// \file
/// \brief Aerodynamic forces from lift and drag coefficient tables in angle of attack and Mach
/// number (seed eqs. 15-17).

#include <cmath>
#include <utility>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/core/vector.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/aerodynamic_force.hpp"

namespace post {

/// \brief `C_D(alpha, M)` and `C_L(alpha, M)` tables with a reference area. The body-axis
/// coefficients are `C_A = C_D cos(alpha) - C_L sin(alpha)`, `C_N = C_D sin(alpha) + C_L cos(alpha)`,
/// and the force is `F_B = q S (-C_A, 0, -C_N)` (seed eqs. 15-17; no side force).
template <Scalar T>
class LiftDragAerodynamics {
 public:
  /// \param reference_area S, m^2
  /// \param drag C_D over (angle of attack, rad) x (Mach number)
  /// \param lift C_L over (angle of attack, rad) x (Mach number)
  LiftDragAerodynamics(const T& reference_area, Table<2, T> drag, Table<2, T> lift)
      : reference_area_(validated_reference_area(reference_area)), drag_(std::move(drag)), lift_(std::move(lift)) {}

  const T& reference_area() const { return reference_area_; }
  const Table<2, T>& drag() const { return drag_; }
  const Table<2, T>& lift() const { return lift_; }
  /// \brief Sets the drag or lift table's multiplier, as POST's input or the optimizer does.
  void set_drag_multiplier(const T& multiplier) { drag_.set_multiplier(multiplier); }
  void set_lift_multiplier(const T& multiplier) { lift_.set_multiplier(multiplier); }

  /// \brief Force (N) in body axes at dynamic pressure `q` (Pa), angle of attack `alpha` (rad)
  /// and Mach number `mach`.
  Vector3<Body, T> force(const T& dynamic_pressure, const T& alpha, const T& mach) const {
    return aerodynamic_force(dynamic_pressure, reference_area_,
                             axial_normal_from_lift_drag(drag_(alpha, mach), lift_(alpha, mach), alpha));
  }

 private:
  T reference_area_;
  Table<2, T> drag_;
  Table<2, T> lift_;
};

}  // namespace post
