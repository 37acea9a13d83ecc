#pragma once
/// \file
/// \brief The input of one trajectory phase and of the events that interrupt it. Only what an
/// event gives changes there; everything else carries over from before (POST's rule).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/fwd.hpp"
#include "post/integrate/dop853.hpp"
#include "post/integrate/dormand_prince54.hpp"
#include "post/integrate/rk4.hpp"
#include "post/integrate/step_control.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/aeroheating.hpp"
#include "post/vehicle/coefficient_aerodynamics.hpp"
#include "post/vehicle/stage.hpp"
#include "post/vehicle/steering.hpp"

namespace post {

/// \brief How a phase's new `stage` sets the vehicle's mass.
enum class Staging {
  /// The old stage is dropped whole: the mass becomes the new stage's structure plus propellant.
  replace,
  /// POST's staging by jettison: the vehicle keeps its mass, less the phase's jettison; the new
  /// stage's `propellant_mass` is loaded from it and the rest is its structure (the stage's
  /// `structure_mass` is not used). A change of the launch mass then carries through to burnout.
  keep_mass,
};

/// \brief The event that ends a phase: dictionary variable `variable` (a name or POST short
/// name of flight_variables.hpp) reaches `value` (SI).
template <Scalar T>
struct EndCriterion {
  std::string variable;
  T value{};
};

/// \brief What the three steering channels (roll, yaw, pitch) set.
enum class AttitudeAngles {
  inertial_euler,  ///< from the inertial launch frame: C_body_launch = R2(pitch) R3(yaw) R1(roll)
  relative_euler,  ///< from the geographic (north-east-down) frame: C_body_G = R1(roll) R2(pitch) R3(yaw)
  /// Bank, sideslip and angle of attack from the velocity relative to the air:
  /// C_body_wind = R2(alpha) R3(-beta) R1(bank), the wind axes with x along the velocity and
  /// z_wind in the vertical plane through it (pointing down) at zero bank.
  aerodynamic,
  inertial_aerodynamic,  ///< the same angles from the inertial velocity
};

/// \brief A change of one of POST's time references (TIMRF1-3): `value(t) = v_e + rate (t - t_e)`
/// from the event at t_e where it was last changed. A reference not changed at an event runs on.
/// Each starts at 0 with rate 1.
template <Scalar T>
struct TimeReference {
  std::optional<T> value;  ///< the value at this event, s; none: the value it has run to
  std::optional<T> rate;   ///< s/s; none: the rate in force
};

/// \brief A constraint that holds the vehicle on the ground (seed Table 9).
enum class GroundConstraint {
  none,
  /// Position and velocity relative to the planet stay constant (`A_I = omega x V_I`): the
  /// vehicle sits on its turning pad, engines running, until a later event releases it.
  vertical_holddown,
  /// The vehicle accelerates only in the local horizontal plane: the vertical acceleration is
  /// replaced by the centripetal `(v_xG^2 + v_yG^2) / r` that keeps the radius constant.
  horizontal_takeoff,
};

/// \brief How an interrupting event is monitored (seed, "Events and phases").
enum class EventKind {
  /// Monitored only until the phase's end (its primary event). When one occurs it cancels the
  /// phase's secondary events listed before it.
  secondary,
  /// Monitored from the start of the phase that lists it until it occurs, across later phases. An
  /// event with several values is a repeating event: it occurs at each value, in the order given.
  roving,
};

/// \brief RK4 with the phase's `step` (POST's default).
struct FixedStepRk4 {};

/// \brief An adaptive pair (`DormandPrince54`, `Dop853`) with its step control: its steps land on
/// criteria in time, end where the model changes piece (`Simulator::piece`) and at events.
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

/// \brief How a phase is integrated: a closed set, dispatched once per leg between events, so
/// each integration loop is statically typed.
using PhaseIntegrator = std::variant<FixedStepRk4, AdaptiveIntegration<DormandPrince54>, AdaptiveIntegration<Dop853>,
                                     AdamsIntegration, EnckeIntegration<ClassicalRungeKutta4>, LaplaceIntegration>;

/// \brief What changes at the start of a phase, the event that ends it, and the events that
/// may interrupt it.
template <Scalar T>
struct PhaseInput {
  std::string name;
  std::optional<Stage<T>> stage;                  ///< a new stage (jettisons the old one)
  Staging staging = Staging::replace;             ///< how the new stage sets the mass
  std::optional<std::vector<Engine<T>>> engines;  ///< new engines for the current stage
  std::optional<AttitudeAngles> attitude;         ///< which angles the channels set
  std::optional<SteeringLaw<T>> pitch;            ///< pitch angle, or angle of attack, rad
  std::optional<SteeringLaw<T>> yaw;              ///< yaw angle, or sideslip, rad
  std::optional<SteeringLaw<T>> roll;             ///< roll angle, or bank, rad
  /// Generalized acceleration steering: the channels' laws give Newton's starting guess; an
  /// empty system returns to the laws.
  std::optional<AccelerationSteering> acceleration_steering;
  /// User guidance (`Simulator::with_guidance`): a nonzero mode turns it on and is passed to it
  /// (POST's guidance option number); 0 turns it off. Its commands replace the channels' laws.
  std::optional<int> guidance;
  std::optional<T> jettison_mass;  ///< structure dropped at the start event, kg
  /// Or the jettison of seed eq. 10, `W_jett = W_p^1 (1/lambda - 1)`, with the stage mass
  /// fraction lambda from this table of the stage's initial propellant mass W_p^1 (kg).
  std::optional<Table<1, T>> jettison_mass_fraction;
  /// The engines (indices into the stage's) whose flow `propellant_consumed` integrates (seed
  /// eq. 9); all by default.
  std::optional<std::vector<std::size_t>> propellant_engines;
  std::optional<T> propellant_consumed;        ///< W_PC^i at the start event, kg; else carried
  std::optional<GroundConstraint> constraint;  ///< holddown or horizontal takeoff
  std::optional<PhaseIntegrator> integrator;   ///< RK4 (default), adaptive, Adams, Encke, Laplace
  std::optional<T> step;                       ///< integration step, s
  std::optional<T> max_acceleration;           ///< sensed-acceleration limit, m/s^2; <= 0: none
  std::optional<Aeroheating> heating;          ///< the heat rate model and TPS panels
  /// Changes of the time references `time_reference_1` to `_3` (TIMRF1-3) at the start event.
  std::array<std::optional<TimeReference<T>>, 3> time_references{};
  EndCriterion<T> end;
  std::vector<InterruptEvent<T>> interrupts;  ///< secondary and roving events armed here
};

/// \brief An event that interrupts the phases without ending the sequence of primary events:
/// when `variable` reaches its next value, `changes` apply (as a phase's input does, except that
/// its name, end and interrupts are not used and must be empty) and the trajectory goes on to
/// the current phase's end event.
template <Scalar T>
struct InterruptEvent {
  std::string name;
  EventKind kind = EventKind::roving;
  std::string variable;
  std::vector<T> values;  ///< one value, or (roving) the values of a repeating event in order
  PhaseInput<T> changes;
};

/// \brief The values `first, first + increment, ...` (`count` of them) of a repeating event
/// (POST's option 1).
template <Scalar T>
std::vector<T> repeating_values(const T& first, const T& increment, std::size_t count) {
  std::vector<T> values;
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    values.push_back(first + T(static_cast<double>(i)) * increment);
  return values;
}

}  // namespace post
