#pragma once
/// \file
/// \brief Input handles (seed, "Targeting and Optimization Input (SEARCH)"): named places in the
/// phase data and the start that a value is written to, shared by the optimizer's controls and a
/// study's dispersed or swept inputs. `InputHandles` finds the phase each handle first acts in
/// and writes values through them.

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/one_of.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/trajectory/phase.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/rocket_engine.hpp"

namespace post {

/// \brief A steering channel.
enum class SteeringChannel { roll, yaw, pitch };

/// \brief Handles: what a control or a study's input sets. Phases are named; the input first
/// acts in that phase.
namespace control {

/// The coefficient of `power` (0: the constant term, 1: the rate, ...) of a phase's steering
/// polynomial on `channel` (rad per unit of its variable to the power).
struct SteeringCoefficient {
  std::string phase;
  SteeringChannel channel = SteeringChannel::pitch;
  std::size_t power = 1;
};

/// The target angle (rad) of a phase's piecewise-linear steering on `channel` (`SteeringToEvent`,
/// POST's DBANK, DALPHA, ...) or of its reorientation at a rate (`SteeringAtRate`).
struct SteeringTarget {
  std::string phase;
  SteeringChannel channel = SteeringChannel::roll;
};

/// The value of the criterion that ends a phase (POST lets an event's time or latitude vary).
struct EndValue {
  std::string phase;
};

/// The launch mass (kg): the first stage's structure is set so that structure plus propellant
/// (plus the first phase's payload) is the value.
struct LaunchMass {};

/// A stage's structure or propellant mass (kg), in the phase that gives the stage.
struct StageStructure {
  std::string phase;
};
struct StagePropellant {
  std::string phase;
};

/// The mass jettisoned at a phase's start event (kg).
struct JettisonMass {
  std::string phase;
};

/// The payload given at a phase's start event (kg; POST's WPLD as an independent variable).
struct Payload {
  std::string phase;
};

/// A value of the start (`LaunchSite`: latitude, longitude, altitude, relative speed,
/// flight-path angle or heading), which acts from the first phase.
struct Start {
  double LaunchSite<>::*field;
};

/// The y-value at `index` of a phase's steering table on `channel` (rad).
struct SteeringTableValue {
  std::string phase;
  SteeringChannel channel = SteeringChannel::pitch;
  std::size_t index = 0;
};

/// The table multiplier of an aerodynamic coefficient of the stage a phase gives: coefficient 0
/// (C_D or C_A), 1 (C_L or C_N) or 2 (C_Y), and for coefficient sums the term (seed eq. 16's
/// multipliers).
struct AerodynamicMultiplier {
  std::string phase;
  std::size_t coefficient = 0;
  std::size_t term = 0;
};

/// The multiplier of the atmosphere's density or of the wind's velocity from a phase's start on
/// (`PhaseInput::density_multiplier`, `wind_multiplier`): a dispersed or swept atmosphere.
struct Air {
  enum class Value { density, wind };
  std::string phase;
  Value value = Value::density;
};

/// A value of the impulsive burn at a phase's start (`ImpulsiveBurn`): its speed change (m/s),
/// propellant (kg) or target speed (m/s), whichever form the burn has, or its pitch or yaw (rad).
struct Impulse {
  enum class Value { amount, pitch, yaw };
  std::string phase;
  Value value = Value::amount;
};

/// A constant of rocket engine `engine` among the engines a phase gives (its `engines`, or
/// else its stage's): the vacuum thrust (N) or the vacuum specific impulse (s). An engine whose
/// thrust or impulse is a table is refused.
struct Engine {
  enum class Value { vacuum_thrust, specific_impulse };
  std::string phase;
  std::size_t engine = 0;
  Value value = Value::vacuum_thrust;
};

}  // namespace control

using ControlHandle = std::variant<control::SteeringCoefficient, control::SteeringTarget, control::EndValue,
                                   control::LaunchMass, control::StageStructure, control::StagePropellant,
                                   control::JettisonMass, control::Payload, control::Start, control::SteeringTableValue,
                                   control::AerodynamicMultiplier, control::Impulse, control::Engine, control::Air>;

/// \brief A handle with the words its messages name it by ("the control CTHA").
struct NamedHandle {
  std::string who;
  ControlHandle handle;
};

/// \brief The field of `LaunchSite<S>` that `field` is of `LaunchSite<double>` (a
/// `control::Start` handle written into a start of another scalar).
template <Scalar S>
S LaunchSite<S>::*start_field(double LaunchSite<>::*field) {
  using Site = LaunchSite<S>;
  const std::pair<double LaunchSite<>::*, S Site::*> fields[] = {
      {&LaunchSite<>::geocentric_latitude, &Site::geocentric_latitude},
      {&LaunchSite<>::longitude, &Site::longitude},
      {&LaunchSite<>::altitude, &Site::altitude},
      {&LaunchSite<>::azimuth, &Site::azimuth},
      {&LaunchSite<>::relative_speed, &Site::relative_speed},
      {&LaunchSite<>::relative_flight_path_angle, &Site::relative_flight_path_angle},
      {&LaunchSite<>::relative_heading, &Site::relative_heading},
      {&LaunchSite<>::time, &Site::time},
      {&LaunchSite<>::greenwich_hour_angle, &Site::greenwich_hour_angle}};
  for (const auto& [of_double, of_s] : fields)
    if (of_double == field) return of_s;
  throw InputError("a start handle points at a field the launch site does not have as a number",
                   "point control::Start at a latitude, longitude, altitude, azimuth, speed, angle or time");
}

/// \brief Handles onto the phases `Phase` (a `PhaseInput` of any scalar): each one's entry
/// phase, found once, and the phases or start with values written through them.
template <class Phase>
class InputHandles {
 public:
  using S = typename Phase::scalar;

  /// Throws `InputError` for a handle that names a phase not in `phases` (a handle that the
  /// phase cannot take is refused when a value is written through it).
  InputHandles(const std::vector<Phase>& phases, std::vector<NamedHandle> handles) : handles_(std::move(handles)) {
    for (const NamedHandle& h : handles_) {
      entry_phase_.push_back(std::visit([&](const auto& handle) { return phase_of(handle, phases, h.who); }, h.handle));
      moves_start_ = moves_start_ || std::holds_alternative<control::Start>(h.handle);
    }
  }

  std::size_t size() const { return handles_.size(); }
  /// The phase (index) where handle `j` first acts: a run that changes it only restarts there.
  std::size_t entry_phase(std::size_t j) const { return entry_phase_[j]; }
  /// Whether some handle sets a value of the start (`control::Start`).
  bool moves_start() const { return moves_start_; }

  /// The trajectory time (s) before which handle `j` changes nothing, where the phases tell it
  /// before any run: a value of a steering table in `time` acts only where its interpolation
  /// reads it (step: from its own breakpoint, linear: the one before, cubic: two before; the
  /// values near the table's start, which also shape what lies before it, from the start). None
  /// for every other handle.
  std::optional<double> acts_from(std::size_t j, const std::vector<Phase>& phases) const {
    const auto* node = std::get_if<control::SteeringTableValue>(&handles_[j].handle);
    if (!node) return std::nullopt;
    const auto& steering = channel(phases[entry_phase_[j]], node->channel);
    const auto* table = steering ? model_if<SteeringTable<S>>(*steering) : nullptr;
    if (!table || find_flight_variable<S>(table->variable).field != &FlightVariables<S>::time) return std::nullopt;
    const std::size_t width = [&]() -> std::size_t {
      switch (table->table.options().interpolation) {
        case Interpolation::step:
          return 0;
        case Interpolation::linear:
          return 1;
        case Interpolation::cubic:
          break;
      }
      return 2;
    }();
    if (node->index < std::max<std::size_t>(1, 2 * width)) return std::nullopt;
    return to_double(table->table.breakpoints(0)[node->index - width]);
  }

  /// `phases` with `value(j)` (SI) written through each handle j, to the phase it enters.
  template <class Value>
  std::vector<Phase> apply(std::vector<Phase> phases, const Value& value) const {
    for (std::size_t j = 0; j < handles_.size(); ++j) {
      const NamedHandle& h = handles_[j];
      std::visit([&](const auto& handle) { set(handle, h.who, value(j), phases[entry_phase_[j]]); }, h.handle);
    }
    return phases;
  }

  /// `site` with the `control::Start` handles' values `value(j)` (SI) written.
  template <class Value>
  LaunchSite<S> site(LaunchSite<S> site, const Value& value) const {
    for (std::size_t j = 0; j < handles_.size(); ++j) {
      if (const auto* start = std::get_if<control::Start>(&handles_[j].handle)) {
        if constexpr (std::same_as<S, double>) {
          site.*(start->field) = value(j);
        } else {
          site.*(start_field<S>(start->field)) = value(j);
        }
      }
    }
    return site;
  }

 private:
  static std::size_t phase_of(const control::LaunchMass&, const std::vector<Phase>&, const std::string&) { return 0; }
  static std::size_t phase_of(const control::Start&, const std::vector<Phase>&, const std::string&) { return 0; }
  template <class Handle>
  static std::size_t phase_of(const Handle& handle, const std::vector<Phase>& phases, const std::string& who) {
    for (std::size_t k = 0; k < phases.size(); ++k)
      if (phases[k].name == handle.phase) return k;
    throw InputError("there is no phase named '" + handle.phase + "' (used by " + who + ")", "name one of the phases");
  }

  template <class AnyPhase>
  static auto& channel(AnyPhase& phase, SteeringChannel which) {
    switch (which) {
      case SteeringChannel::roll:
        return phase.roll;
      case SteeringChannel::yaw:
        return phase.yaw;
      case SteeringChannel::pitch:
        break;
    }
    return phase.pitch;
  }

  template <class Law>
  static Law& law(Phase& phase, SteeringChannel which, const std::string& who, const char* kind) {
    auto& steering = channel(phase, which);
    Law* found = steering ? model_if<Law>(*steering) : nullptr;
    if (!found) {
      throw InputError(who + " sets a value of a " + kind + ", but phase '" + phase.name +
                           "' gives no such steering on that channel",
                       std::string("give the phase a ") + kind + " on the channel");
    }
    return *found;
  }

  static void set(const control::SteeringCoefficient& h, const std::string& who, const S& value, Phase& phase) {
    auto& polynomial = law<SteeringPolynomial<S>>(phase, h.channel, who, "steering polynomial");
    if (h.power == 0) {
      polynomial.c0 = value;
    } else if (h.power <= polynomial.coefficients.size()) {
      polynomial.coefficients[h.power - 1] = value;
    } else {
      throw InputError(who + " sets power " + std::to_string(h.power) + " of a cubic steering polynomial",
                       "give a power from 0 to 3");
    }
  }
  static void set(const control::SteeringTarget& h, const std::string& who, const S& value, Phase& phase) {
    auto& steering = channel(phase, h.channel);
    if (auto* turn = steering ? model_if<SteeringAtRate<S>>(*steering) : nullptr) {
      turn->target = value;
    } else {
      law<SteeringToEvent<S>>(phase, h.channel, who, "piecewise-linear steering or reorientation at a rate").target =
          value;
    }
  }
  static void set(const control::SteeringTableValue& h, const std::string& who, const S& value, Phase& phase) {
    auto& table = law<SteeringTable<S>>(phase, h.channel, who, "steering table");
    if (h.index >= table.table.values().size()) {
      throw InputError(who + " sets value " + std::to_string(h.index) + " of a table of " +
                           std::to_string(table.table.values().size()),
                       "give an index into the table");
    }
    table.table.set_value(h.index, value);
  }
  static void set(const control::EndValue&, const std::string&, const S& value, Phase& phase) {
    phase.end.value = value;
  }
  static void set(const control::LaunchMass&, const std::string& who, const S& value, Phase& phase) {
    auto& stage = require_stage(phase, who);
    stage.structure_mass = value - stage.propellant_mass - phase.payload_mass.value_or(S(0));
  }
  static void set(const control::StageStructure&, const std::string& who, const S& value, Phase& phase) {
    require_stage(phase, who).structure_mass = value;
  }
  static void set(const control::StagePropellant&, const std::string& who, const S& value, Phase& phase) {
    require_stage(phase, who).propellant_mass = value;
  }
  static void set(const control::Start&, const std::string&, const S&, Phase&) {}
  static void set(const control::JettisonMass&, const std::string&, const S& value, Phase& phase) {
    phase.jettison_mass = value;
  }
  static void set(const control::Payload&, const std::string&, const S& value, Phase& phase) {
    phase.payload_mass = value;
  }

  static void set(const control::Impulse& h, const std::string& who, const S& value, Phase& phase) {
    if (!phase.impulse) {
      throw InputError(who + " sets an impulsive burn, but phase '" + phase.name + "' gives none",
                       "give the phase an ImpulsiveBurn (PhaseInput::impulse)");
    }
    ImpulsiveBurn<S>& burn = *phase.impulse;
    switch (h.value) {
      case control::Impulse::Value::pitch:
        burn.pitch = value;
        return;
      case control::Impulse::Value::yaw:
        burn.yaw = value;
        return;
      case control::Impulse::Value::amount:
        break;
    }
    for (std::optional<S>* form : {&burn.delta_v, &burn.propellant, &burn.target_speed}) {
      if (*form) {
        *form = value;
        return;
      }
    }
    throw InputError(who + " sets the amount of the impulsive burn at phase '" + phase.name +
                         "', which gives no delta_v, propellant or target_speed",
                     "give the burn one of the three");
  }
  static void set(const control::AerodynamicMultiplier& h, const std::string& who, const S& value, Phase& phase) {
    auto& stage = require_stage(phase, who);
    if (!stage.aerodynamics) {
      throw InputError(
          who + " sets an aerodynamic multiplier, but the stage phase '" + phase.name + "' gives has no aerodynamics",
          "point it at a phase whose stage has aerodynamic tables");
    }
    if (auto* tables = model_if<LiftDragAerodynamics<S>>(*stage.aerodynamics)) {
      if (h.coefficient > 1 || h.term != 0) {
        throw InputError(who + " sets coefficient " + std::to_string(h.coefficient) + ", term " +
                             std::to_string(h.term) + " of lift/drag tables",
                         "give coefficient 0 (drag) or 1 (lift), term 0");
      }
      h.coefficient == 0 ? tables->set_drag_multiplier(value) : tables->set_lift_multiplier(value);
    } else if (auto* sums = model_if<CoefficientAerodynamics<S>>(*stage.aerodynamics)) {
      sums->set_multiplier(h.coefficient, h.term, value);
    }
  }

  static void set(const control::Air& h, const std::string&, const S& value, Phase& phase) {
    (h.value == control::Air::Value::density ? phase.density_multiplier : phase.wind_multiplier) = value;
  }

  static void set(const control::Engine& h, const std::string& who, const S& value, Phase& phase) {
    auto& engines = phase.engines ? *phase.engines : require_stage(phase, who).engines;
    if (h.engine >= engines.size()) {
      throw InputError(who + " sets engine " + std::to_string(h.engine) + " of the " + std::to_string(engines.size()) +
                           " engines phase '" + phase.name + "' gives",
                       "give an index into the phase's engines (its own, or else its stage's)");
    }
    auto* rocket = model_if<RocketEngine<S>>(engines[h.engine]);
    if (!rocket || rocket->tabulated()) {
      throw InputError(who + " sets a constant of engine " + std::to_string(h.engine) + " of phase '" + phase.name +
                           "', which is not a rocket engine of constant thrust and impulse",
                       "disperse a tabulated engine through its table, or point the handle at a constant rocket");
    }
    (h.value == control::Engine::Value::vacuum_thrust ? rocket->vacuum_thrust : rocket->vacuum_specific_impulse) =
        value;
  }

  static auto& require_stage(Phase& phase, const std::string& who) {
    if (!phase.stage) {
      throw InputError(who + " acts on a stage, but phase '" + phase.name + "' gives no stage",
                       "point it at a phase that gives a stage");
    }
    return *phase.stage;
  }

  std::vector<NamedHandle> handles_;
  std::vector<std::size_t> entry_phase_;
  bool moves_start_ = false;
};

}  // namespace post
