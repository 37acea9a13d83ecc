#pragma once
/// \file
/// \brief A flight control system in 6D POST's modules: a rate sensor, an autopilot law with
/// gains per channel, a mixing of its three channels onto the effectors (control surfaces and
/// reaction-control jets) and an actuator per effector, whose states the rigid body integrates.

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/actuator.hpp"
#include "post/dynamics/flight_control.hpp"
#include "post/dynamics/rate_sensor.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/mass_properties.hpp"
#include "post/vehicle/reaction_jet.hpp"

namespace post {

/// \brief A control surface, by the dictionary variable its deflection sets (rad): the
/// aerodynamic coefficient terms read it as an argument or a multiplier.
enum class ControlSurface { aileron, elevator, rudder, flap };

/// \brief The axis an engine gimbal turns its engine's thrust about.
enum class GimbalAxis {
  pitch,  ///< the deflection adds to the engine's pitch incidence dp (seed eq. 14)
  yaw,    ///< to its yaw incidence dy
};

/// \brief An engine gimbal: the actuator's position (rad) deflects engine `engine` (counted from 0
/// in the stage's list; a rocket of constant thrust) about `axis`, its thrust turning about the
/// engine's gimbal point.
struct EngineGimbal {
  std::size_t engine = 0;
  GimbalAxis axis = GimbalAxis::pitch;
};

/// \brief The dictionary variable of `surface`'s deflection.
template <Scalar T>
constexpr FlightVariable<T> deflection_variable(ControlSurface surface) {
  switch (surface) {
    case ControlSurface::aileron:
      return &FlightVariables<T>::aileron_deflection;
    case ControlSurface::elevator:
      return &FlightVariables<T>::elevator_deflection;
    case ControlSurface::rudder:
      return &FlightVariables<T>::rudder_deflection;
    case ControlSurface::flap:
      break;
  }
  return &FlightVariables<T>::flap_deflection;
}

/// \brief An autopilot law `L` of a `FlightControlSystem`: `l(phi, omega_m)` gives the three
/// channel commands (roll, pitch, yaw; in the units the mixing takes) for the attitude error
/// `phi` (rad, body axes) and the measured body rates `omega_m` (rad/s); `l.validate()` throws
/// `InputError` for unusable gains.
template <class L, class T>
concept AutopilotLaw = requires(const L& l, const Vector3<Body, T>& v) {
  { l(v, v) } -> std::convertible_to<Vector3<Body, T>>;
  l.validate();
};

/// \brief The preloaded autopilot law: attitude and rate feedback per channel,
/// `u = K_phi phi - K_omega omega_m` component by component (6D POST's rate/attitude autopilot;
/// gains in the mixing's units per rad and per rad/s).
template <Scalar T>
struct AttitudeRateLaw {
  Vector3<Body, T> attitude_gain;
  Vector3<Body, T> rate_gain;

  const AttitudeRateLaw& validate() const {
    if (!(attitude_gain.components().allFinite() && rate_gain.components().allFinite())) {
      throw InputError("the autopilot's attitude or rate gains are not finite", "give finite gains per channel");
    }
    return *this;
  }

  Vector3<Body, T> operator()(const Vector3<Body, T>& phi, const Vector3<Body, T>& measured_rates) const {
    return Vector3<Body, T>(attitude_gain.components().cwiseProduct(phi.components()) -
                            rate_gain.components().cwiseProduct(measured_rates.components()));
  }
};

/// \brief An effector: what it drives (a control surface, a reaction-control jet whose firing
/// level is the actuator's position, or an engine gimbal), its actuator, and its trim position
/// `delta_0`.
template <Scalar T>
struct Effector {
  std::variant<ControlSurface, ReactionJet<T>, EngineGimbal> drives;
  Actuator<T> actuator;
  T trim{};
};

/// \brief A flight control system (seed "Guidance and Control": sensor, autopilot, controls,
/// actuators): each evaluation measures the body rates through `Sensor`, turns the guidance's
/// attitude error and the measured rates into three channel commands `u` by the autopilot
/// `Law`, mixes them onto the `N` effectors, `delta_c = delta_0 + M u` (M is N x 3), and drives
/// each effector's actuator toward its command; the actuators' positions and rates are states
/// of the rigid body (`2 N` of them), so a surface deflects, a jet fires and an engine turns
/// where its actuator is, not where it is told to be. Navigation is perfect (the attitude error
/// is the true one). With `CommandRate::fed_forward` the law's rate input is the measured rates
/// less the commanded attitude's (`omega_m - omega_c`), so that a turning command is followed
/// without the rate loop's lag. A `FlightControl`.
template <std::size_t N, Scalar T = double, class Sensor = PerfectRateSensor, class Law = AttitudeRateLaw<T>>
requires RateSensor<Sensor, T> && AutopilotLaw<Law, T>
class FlightControlSystem {
 public:
  static constexpr std::size_t states = 2 * N;
  using Mixing = Eigen::Matrix<T, static_cast<int>(N), 3>;

  /// \param mixing M, N rows (one per effector) by 3 columns (roll, pitch, yaw channels)
  FlightControlSystem(Law law, std::array<Effector<T>, N> effectors,
                      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& mixing, Sensor sensor = {},
                      CommandRate rate = CommandRate::ignored)
      : law_(std::move(law)), sensor_(std::move(sensor)), effectors_(std::move(effectors)), rate_(rate) {
    if (mixing.rows() != static_cast<Eigen::Index>(N) || mixing.cols() != 3) {
      std::ostringstream problem;
      problem << "the mixing matrix is " << mixing.rows() << " x " << mixing.cols() << " for " << N
              << " effectors and 3 channels";
      throw InputError(problem.str(), "give one row per effector and one column per channel (roll, pitch, yaw): " +
                                          std::to_string(N) + " x 3");
    }
    mixing_ = mixing;
    validate();
  }

  const Law& law() const { return law_; }
  const Sensor& sensor() const { return sensor_; }
  const std::array<Effector<T>, N>& effectors() const { return effectors_; }
  const Mixing& mixing() const { return mixing_; }
  CommandRate command_rate() const { return rate_; }

  /// \brief Throws `InputError` naming the effector for an unusable actuator, jet or trim, a
  /// surface or an engine's gimbal axis driven twice, an engine past the 15th, a jet whose stops
  /// leave [0, 1], or a mixing entry that is not finite.
  const FlightControlSystem& validate() const {
    using std::isfinite;
    law_.validate();
    sensor_.validate();
    if (!mixing_.allFinite()) throw InputError("the mixing matrix is not finite", "give finite entries");
    for (std::size_t i = 0; i < N; ++i) {
      const Effector<T>& e = effectors_[i];
      const std::string which = "effector " + std::to_string(i + 1);
      e.actuator.validate(which + "'s actuator");
      if (!(isfinite(e.trim) && e.trim >= e.actuator.minimum && e.trim <= e.actuator.maximum)) {
        std::ostringstream problem;
        problem << which << "'s trim " << e.trim << " is outside its actuator's stops [" << e.actuator.minimum << ", "
                << e.actuator.maximum << "]";
        throw InputError(problem.str(), "give a trim position between the stops");
      }
      if (const auto* jet = std::get_if<ReactionJet<T>>(&e.drives)) {
        jet->validate(which + " (a reaction jet)");
        if (e.actuator.minimum < T(0) || e.actuator.maximum > T(1)) {
          throw InputError(which + " is a reaction jet whose actuator's stops leave [0, 1]",
                           "a jet's firing level is between 0 (off) and 1 (full thrust): give its actuator minimum 0 "
                           "and maximum 1");
        }
      } else if (const auto* gimbal = std::get_if<EngineGimbal>(&e.drives)) {
        if (gimbal->engine >= 15) {
          throw InputError(
              which + " gimbals engine " + std::to_string(gimbal->engine + 1) + ", but a phase has at most 15 engines",
              "count the stage's engines from 0");
        }
        for (std::size_t j = 0; j < i; ++j) {
          const auto* other = std::get_if<EngineGimbal>(&effectors_[j].drives);
          if (other && other->engine == gimbal->engine && other->axis == gimbal->axis) {
            throw InputError(which + " gimbals engine " + std::to_string(gimbal->engine + 1) +
                                 " about the axis that effector " + std::to_string(j + 1) + " does",
                             "give each engine axis one effector (mix several channels onto it through its row of M)");
          }
        }
      } else {
        const ControlSurface surface = std::get<ControlSurface>(e.drives);
        for (std::size_t j = 0; j < i; ++j) {
          const auto* other = std::get_if<ControlSurface>(&effectors_[j].drives);
          if (other && *other == surface) {
            throw InputError(which + " drives the " +
                                 std::string(flight_variable_name(deflection_variable<T>(surface))) +
                                 " that effector " + std::to_string(j + 1) + " drives",
                             "give each surface one effector (mix several channels onto it through its row of M)");
          }
        }
      }
    }
    return *this;
  }

  /// \brief The actuators at their trim positions, at rest.
  std::array<T, states> initial_controls() const {
    std::array<T, states> s{};
    for (std::size_t i = 0; i < N; ++i)
      s[2 * i] = effectors_[i].trim;
    return s;
  }

  /// \brief The surfaces' deflections into `known` and the jets' force, moment and flow, with the
  /// actuators at the positions `s` and the centre of mass of `mass` (the gimbals' part, which
  /// needs the engines' thrust, the rigid body adds from `gimbal`).
  ControlEffect<T> effect(const std::array<T, states>& s, const MassPropertiesAt<T>& mass,
                          FlightVariables<T>& known) const {
    JetEffect<T> jets;
    for (std::size_t i = 0; i < N; ++i) {
      const T& position = s[2 * i];
      if (const auto* jet = std::get_if<ReactionJet<T>>(&effectors_[i].drives)) {
        jet->add_to(jets, position, mass.center_of_mass);
      } else if (!std::holds_alternative<EngineGimbal>(effectors_[i].drives)) {
        known.*deflection_variable<T>(std::get<ControlSurface>(effectors_[i].drives)) = position;
      }
    }
    known.reaction_control_thrust = jets.thrust;
    return {jets.force, jets.moment, jets.mass_flow};
  }

  /// \brief True when an effector gimbals engine `engine`.
  bool gimbals(std::size_t engine) const {
    for (const Effector<T>& e : effectors_) {
      const auto* gimbal = std::get_if<EngineGimbal>(&e.drives);
      if (gimbal && gimbal->engine == engine) return true;
    }
    return false;
  }

  /// \brief Engine `engine`'s gimbal deflections with the actuators at the positions `s`.
  GimbalDeflection<T> gimbal(const std::array<T, states>& s, std::size_t engine) const {
    GimbalDeflection<T> deflection;
    for (std::size_t i = 0; i < N; ++i) {
      const auto* gimbal = std::get_if<EngineGimbal>(&effectors_[i].drives);
      if (gimbal && gimbal->engine == engine)
        (gimbal->axis == GimbalAxis::pitch ? deflection.pitch : deflection.yaw) = s[2 * i];
    }
    return deflection;
  }

  /// \brief The actuators' rates toward the mixed commands for `in` (no moment of its own), the
  /// channel commands recorded into `known` when `full`.
  ControlResponse<T, states> respond(const ControlInputs<T>& in, const std::array<T, states>& s,
                                     FlightVariables<T>& known, bool full) const {
    const Vector3<Body, T> u = law_(in.attitude_error, sensor_(in.time, in.body_rates) - in.command_rate);
    const Eigen::Matrix<T, static_cast<int>(N), 1> command = mixing_ * u.components();
    ControlResponse<T, states> response;
    for (std::size_t i = 0; i < N; ++i) {
      const ActuatorRates<T> rates = effectors_[i].actuator.rates(
          effectors_[i].trim + command[static_cast<Eigen::Index>(i)], s[2 * i], s[2 * i + 1]);
      response.state_rates[2 * i] = rates.position;
      response.state_rates[2 * i + 1] = rates.rate;
    }
    if (full) {
      known.roll_command = u.x();
      known.pitch_command = u.y();
      known.yaw_command = u.z();
    }
    return response;
  }

 private:
  Law law_;
  Sensor sensor_;
  std::array<Effector<T>, N> effectors_;
  CommandRate rate_;
  Mixing mixing_;
};

}  // namespace post
