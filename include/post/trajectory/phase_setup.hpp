#pragma once
/// \file
/// \brief Applying a phase's input at its event to the data in force (POST's carry-over rule:
/// only what is given changes): the vehicle, jettison and propellant accounting (seed eqs. 5-10),
/// the options, the time references and the steering channels. Pure functions of the input and
/// the data; the variables they need at the event are passed in.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/one_of.hpp"
#include "post/core/scalar.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/phase_validation.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/rocket_engine.hpp"

namespace post {

/// The shortest fixed integration step a phase may give, s.
inline constexpr double kShortestStep = 1e-6;

/// \brief What the phase engine keeps in force besides the dynamics' data: the integrator and the
/// fixed step.
template <Scalar T, class Models>
struct LegSettings {
  typename Models::integrator integrator{};
  T step = T(1);  ///< s
};

namespace detail {

/// Validates the stage's engines and sums the rockets' thrust terms.
template <Scalar T, class Models>
void set_engines(PhaseData<T, Models>& active) {
  using std::abs;
  const auto& engines = active.stage.engines;
  if (engines.size() > 15) {
    throw InputError("the stage has " + std::to_string(engines.size()) + " engines",
                     "give at most 15 engines per phase, as POST allows");
  }
  active.rocket_vacuum_thrust = active.rocket_exit_area = Vector3<Body, T>();
  active.rocket_vacuum_moment = active.rocket_exit_area_moment = Vector3<Body, T>();
  active.rocket_thrust_sum = active.rocket_exit_area_sum = active.rocket_mass_flow = T(0);
  active.air_breathing_count = active.tabulated_rocket_count = 0;
  if constexpr (Models::has_engines) {
    for (std::size_t e = 0; e < engines.size(); ++e) {
      visit_model(
          [&](const auto& engine) {
            const Vector3<Body, T> u = engine.validate().direction();
            active.thrust_direction[e] = u;
            active.gimbal_point[e] = engine.gimbal_point;
            if constexpr (std::same_as<std::decay_t<decltype(engine)>, RocketEngine<T>>) {
              active.rocket_exit_area += u * engine.exit_area;
              active.rocket_exit_area_moment += cross(engine.gimbal_point, u) * engine.exit_area;
              active.rocket_exit_area_sum += engine.exit_area;
              if (engine.tabulated()) {
                const auto argument = [](const std::optional<PerformanceTable<T>>& table, const char* use) {
                  return table ? steering_argument<T>(table->variable, use) : nullptr;
                };
                active.tabulated_rockets[active.tabulated_rocket_count++] = {
                    e, argument(engine.vacuum_thrust_table, "a rocket's thrust table in"),
                    argument(engine.specific_impulse_table, "a rocket's specific impulse table in")};
              } else {
                active.rocket_vacuum_thrust += u * engine.vacuum_thrust;
                active.rocket_vacuum_moment += cross(engine.gimbal_point, u) * engine.vacuum_thrust;
                active.rocket_thrust_sum += abs(engine.vacuum_thrust);
                active.rocket_mass_flow += engine.mass_flow(T(1));
              }
            } else {
              active.air_breathing[active.air_breathing_count++] = e;
            }
          },
          engines[e]);
    }
  }
}

/// Whether the engines in force burn: some thrust or flow at full throttle.
template <Scalar T, class Models>
bool burns(const PhaseData<T, Models>& active) {
  return active.rocket_mass_flow > T(0) || active.air_breathing_count > 0 || active.tabulated_rocket_count > 0;
}

/// Cuts the engines in force: the stage's propellant is gone, so they give no thrust and no
/// flow until an event gives propellant again.
template <Scalar T, class Models>
void cut_engines(PhaseData<T, Models>& active) {
  active.rocket_vacuum_thrust = active.rocket_exit_area = Vector3<Body, T>();
  active.rocket_vacuum_moment = active.rocket_exit_area_moment = Vector3<Body, T>();
  active.rocket_thrust_sum = active.rocket_exit_area_sum = active.rocket_mass_flow = T(0);
  active.air_breathing_count = active.tabulated_rocket_count = 0;
}

/// The counted engines' share of the flow; constant between events when it is 1 or all are rockets
/// of constant thrust and Isp.
template <Scalar T, class Models>
T counted_fraction(const PhaseData<T, Models>& active) {
  if (!active.propellant_engines) return T(1);
  const auto& engines = active.stage.engines;
  std::vector<bool> counted(engines.size(), false);
  for (const std::size_t e : *active.propellant_engines) {
    if (e >= engines.size()) {
      throw InputError("the propellant accounting counts engine " + std::to_string(e) + " of a stage with " +
                           std::to_string(engines.size()) + " engines",
                       "give engine indices from 0 for the stage in force");
    }
    counted[e] = true;
  }
  T total{}, share{};
  bool all = true;
  for (std::size_t e = 0; e < engines.size(); ++e) {
    all = all && counted[e];
    const auto* rocket = model_if<RocketEngine<T>>(engines[e]);
    if (rocket && !rocket->tabulated()) {
      total += rocket->mass_flow(T(1));
      if (counted[e]) share += rocket->mass_flow(T(1));
    } else if (!std::all_of(counted.begin(), counted.end(), [](bool c) { return c; })) {
      throw InputError(
          "the propellant accounting counts only some engines of a stage with air-breathing engines "
          "or tabulated rockets, whose share of the flow changes",
          "count all engines, or only rocket engines in a stage of constant-performance rockets");
    }
  }
  if (all || total == T(0)) return T(1);
  return share / total;
}

/// The stage, engines, heating, jettisons, impulsive burn and propellant accounting of `input`
/// (seed eqs. 5-10 and Table 9), with `consumed` the propellant consumed before the event (kg).
template <Scalar T, class Models, class State>
void apply_vehicle(const PhaseInput<T, Models>& input, PhaseData<T, Models>& active, State& x, bool first,
                   const T& consumed) {
  using std::isfinite;
  if (input.stage && !(input.stage->structure_mass >= T(0) && input.stage->propellant_mass >= T(0) &&
                       isfinite(input.stage->structure_mass) && isfinite(input.stage->propellant_mass))) {
    throw InputError("the stage's structure and propellant masses are not both finite and non-negative",
                     "give masses in kg >= 0");
  }
  const bool keeps_mass = input.stage && input.staging == Staging::keep_mass;
  if (keeps_mass && first) {
    throw InputError("the first phase's stage keeps the mass, but there is none yet", "stage by replacing");
  }
  if (input.stage) {
    active.stage = *input.stage;
    if (keeps_mass) {
      active.stage.structure_mass = x.mass;  // the propellant is taken from it below
    } else {
      active.stage.structure_mass += active.payload_mass;  // the payload rides on
      x.mass = active.stage.structure_mass + active.stage.propellant_mass;
    }
  }
  if (input.payload_mass) {
    if (!(*input.payload_mass >= T(0) && isfinite(*input.payload_mass))) {
      std::ostringstream problem;
      problem << "the payload mass of " << *input.payload_mass << " kg is negative or not finite";
      throw InputError(problem.str(), "give the payload in kg >= 0 (0 deploys it)");
    }
    const T change = *input.payload_mass - active.payload_mass;
    active.payload_mass = *input.payload_mass;
    active.stage.structure_mass += change;
    x.mass += change;
  }
  if (input.engines) active.stage.engines = *input.engines;
  if (input.heating) {
    active.heating = input.heating->validate();
    active.heats = active.heating.heats();
  }
  const auto* coefficients =
      active.stage.aerodynamics ? model_if<CoefficientAerodynamics<T>>(*active.stage.aerodynamics) : nullptr;
  const auto& moments = active.stage.moments;
  const auto reads_wind_angles = [&](const auto& model) {
    return model.uses(&FlightVariables<T>::sideslip_angle) || model.uses(&FlightVariables<T>::bank_angle);
  };
  active.aerodynamics_need_wind_angles =
      (coefficients && (coefficients->axes() == CoefficientAxes::wind || reads_wind_angles(*coefficients))) ||
      (moments && reads_wind_angles(*moments));
  if (input.jettison_mass && input.jettison_mass_fraction) {
    throw InputError("the phase gives both a jettison mass and a jettison mass-fraction table", "give one of them");
  }
  std::optional<T> dropped = input.jettison_mass;
  if (input.jettison_mass_fraction) {
    const T initial = active.stage.propellant_mass;
    const T lambda = (*input.jettison_mass_fraction)(initial);
    if (!(T(0) < lambda && lambda <= T(1))) {
      std::ostringstream problem;
      problem << "the stage mass fraction " << lambda << " at the stage's initial propellant " << initial
              << " kg is not in (0, 1]";
      throw InputError(problem.str(), "give mass fractions propellant / (propellant + structure) in (0, 1]");
    }
    dropped = initial * (T(1) / lambda - T(1));  // seed eq. 10
  }
  if (dropped) {
    if (!(T(0) <= *dropped && *dropped < active.stage.structure_mass)) {
      std::ostringstream problem;
      problem << "the jettison mass " << *dropped << " kg is not between 0 and the structure's "
              << active.stage.structure_mass << " kg";
      throw InputError(problem.str(), "jettison part of the structure, or give a new stage");
    }
    active.stage.structure_mass -= *dropped;
    x.mass -= *dropped;
  }
  if (keeps_mass) {
    if (!(active.stage.propellant_mass < active.stage.structure_mass)) {
      std::ostringstream problem;
      problem << "the stage's propellant of " << active.stage.propellant_mass
              << " kg is not less than the vehicle's mass of " << active.stage.structure_mass
              << " kg after the jettison";
      throw InputError(problem.str(), "load less propellant, or jettison less");
    }
    active.stage.structure_mass -= active.stage.propellant_mass;
  }
  if (!(T(0) < active.stage.structure_mass)) {
    std::ostringstream problem;
    problem << "the stage's structure mass is " << active.stage.structure_mass
            << " kg: the vehicle would have no mass when its propellant is gone";
    throw InputError(problem.str(), "give the stage a structure mass > 0 kg (the mass without propellant)");
  }
  if (input.propellant_jettison) {
    const T dumped = *input.propellant_jettison, remaining = x.mass - active.stage.structure_mass;
    if (!(T(0) <= dumped && dumped <= remaining)) {
      std::ostringstream problem;
      problem << "the propellant jettison of " << dumped << " kg is not between 0 and the " << remaining
              << " kg of propellant the stage has";
      throw InputError(problem.str(), "jettison at most the propellant that remains");
    }
    x.mass -= dumped;
  }
  T burned{};
  if (input.impulse) {
    const ImpulseRecord<T> impulse = apply_impulse(*input.impulse, x, T(x.mass - active.stage.structure_mass));
    active.impulsive_delta_v += impulse.delta_v;
    burned = impulse.propellant;
  }
  set_engines(active);
  if (!(x.mass > active.stage.structure_mass)) cut_engines(active);
  if (input.propellant_engines) active.propellant_engines = *input.propellant_engines;
  active.consumed_at_event = input.propellant_consumed ? *input.propellant_consumed : consumed + burned;
  if (!isfinite(active.consumed_at_event))
    throw InputError("the initial propellant consumed is not finite", "give it in kg");
  active.mass_at_event = x.mass;
  active.consumed_fraction = counted_fraction(active);
}

}  // namespace detail

/// \brief What the models in force read of the dictionary before the attitude: the steering
/// channels' arguments and feedback variables, the coefficient terms, the aeroheating tables and
/// the steering equations; all of it for user guidance (`guided`).
template <Scalar T, class Models>
DictionaryReads dictionary_reads(const PhaseData<T, Models>& active, bool guided) {
  if (guided) return {true, true, true, true, true, false, true, true};
  DictionaryReads reads;
  if (active.throttle) add_read(reads, active.throttle->argument);
  for (std::size_t i = 0; i < active.tabulated_rocket_count; ++i) {
    for (const auto field : {active.tabulated_rockets[i].thrust_argument, active.tabulated_rockets[i].impulse_argument})
      if (field) add_read(reads, field);
  }
  for (const auto& channel : active.channel) {
    add_read(reads, channel.argument);
    for (const auto field : channel.feedback)
      if (field) add_read(reads, field);
  }
  const auto* coefficients =
      active.stage.aerodynamics ? model_if<CoefficientAerodynamics<T>>(*active.stage.aerodynamics) : nullptr;
  for (const FlightVariableInfo<T>& info : kFlightVariableInfo<T>) {
    if ((coefficients && coefficients->uses(info.field)) ||
        (active.stage.moments && active.stage.moments->uses(info.field)) || active.heating.uses(info.field))
      add_read(reads, info.field);
  }
  if (active.acceleration_steering) {
    for (std::size_t i = 0; i < active.acceleration_steering->equations.size(); ++i)
      add_read(reads, active.steering_equation_fields[i]);
  }
  return reads;
}

/// \brief Applies an event's `input` (a phase's, or an interrupt's changes) at time `t` (s) to
/// the data in force `active` and `leg` and to the state `x` (its mass), with `end` the criterion
/// of the phase's end and `consumed` the propellant consumed before the event (kg). The first
/// phase's state must already be the initial state with its stage's mass. The steering channels
/// are resolved afterwards, by `resolve_steering`, once the variables after these changes are
/// known. `steers_attitude` and `has_guidance` say what the dynamics can do.
template <Scalar T, class Models, class State>
void apply_phase_input(const PhaseInput<T, Models>& input, const EndCriterion<T>& end, PhaseData<T, Models>& active,
                       LegSettings<T, Models>& leg, const T& t, State& x, bool first, const T& consumed,
                       bool steers_attitude, bool has_guidance) {
  using std::isfinite;
  if (first && !input.stage) {
    throw InputError("the first phase gives no stage", "give the first phase a Stage (masses, engines)");
  }
  if (!isfinite(end.value)) {
    throw InputError("the end value of " + end.variable + " is not finite", "give a finite end value");
  }
  active.computes_load_rate = active.computes_load_rate || is_load_rate<T>(end.variable);
  detail::apply_vehicle(input, active, x, first, consumed);
  if (input.step) {
    // A step too short to fly any phase (a million steps a second) is a typing error, not a choice.
    if (!(T(kShortestStep) <= *input.step && isfinite(*input.step))) {
      std::ostringstream problem;
      problem << "the integration step of " << *input.step << " s is not a finite step of at least " << kShortestStep
              << " s";
      throw InputError(problem.str(), "give a step in s, for RK4 typically 0.1 to 10 s");
    }
    leg.step = *input.step;
  }
  if (input.max_acceleration) {
    if (std::isnan(to_double(*input.max_acceleration))) {
      throw InputError("the acceleration limit is NaN", "give a limit in m/s^2, or 0 for none");
    }
    active.max_acceleration = *input.max_acceleration;
  }
  if (input.density_multiplier) {
    if (!(*input.density_multiplier > T(0) && isfinite(*input.density_multiplier))) {
      std::ostringstream problem;
      problem << "the density multiplier " << *input.density_multiplier << " is not a positive finite factor";
      throw InputError(problem.str(), "give the factor on the atmosphere's density, 1 for the model as it is");
    }
    active.density_multiplier = *input.density_multiplier;
  }
  if (input.wind_multiplier) {
    if (!isfinite(*input.wind_multiplier)) {
      throw InputError("the wind multiplier is not finite",
                       "give the factor on the wind's velocity, 1 for the model as it is, 0 for calm");
    }
    active.wind_multiplier = *input.wind_multiplier;
  }
  if (input.throttle) {
    if (!input.throttle->table) {
      active.throttle.reset();
    } else {
      for (const T& value : input.throttle->table->values()) {
        if (!(T(0) <= value && value <= T(1))) {
          std::ostringstream problem;
          problem << "the throttle table has the value " << value << ", outside [0, 1]";
          throw InputError(problem.str(), "give throttle values from 0 (off) to 1 (full thrust)");
        }
      }
      active.throttle = ThrottleInForce<T>{*input.throttle->table,
                                           steering_argument<T>(input.throttle->variable, "a throttle table in")};
    }
  }
  if (active.throttle && active.max_acceleration > T(0)) {
    throw InputError("the phase's throttle comes from both a throttle table and the acceleration limit",
                     "give one of them: set max_acceleration to 0, or the throttle to ThrottleTable{} (none)");
  }
  require_steering_supported(input, steers_attitude, has_guidance);
  if (input.attitude) active.attitude = *input.attitude;
  if (input.acceleration_steering) {
    if (input.acceleration_steering->unknowns.empty() && input.acceleration_steering->equations.empty()) {
      active.acceleration_steering.reset();
    } else {
      active.acceleration_steering = input.acceleration_steering->validate();
      for (std::size_t i = 0; i < active.acceleration_steering->equations.size(); ++i) {
        active.steering_equation_fields[i] =
            find_flight_variable<T>(active.acceleration_steering->equations[i].variable).field;
      }
    }
  }
  if (input.guidance) active.guidance_mode = *input.guidance;
  if (active.guidance_mode != 0 && active.acceleration_steering) {
    throw InputError("both the user guidance and generalized acceleration steering would steer the phase",
                     "turn one of them off (guidance = 0, or an empty AccelerationSteering)");
  }
  if (input.constraint) active.constraint = *input.constraint;
  if (input.integrator) {
    visit_model(
        [](const auto& integrator) {
          if constexpr (requires { integrator.control; }) integrator.control.validate();
        },
        *input.integrator);
    leg.integrator = *input.integrator;
  }
  active.event_time = t;
  for (std::size_t i = 0; i < 3; ++i) {
    if (const auto& change = input.time_references[i]) {
      const T value = change->value.value_or(active.time_reference(i, t));
      const T rate = change->rate.value_or(active.time_reference_rate[i]);
      if (!(isfinite(value) && isfinite(rate))) {
        throw InputError("time reference " + std::to_string(i + 1) + " is given a value or rate that is not finite",
                         "give finite values in s and rates in s/s");
      }
      active.time_reference_base[i] = value;
      active.time_reference_rate[i] = rate;
      active.time_reference_since[i] = t;
    }
  }
}

/// \brief Resolves the three steering channels at the event: a given law replaces the channel's,
/// and every law carries on from the angles `carried` (roll, yaw, pitch) at the event. `start`
/// holds the variables before the attitude just after the event (`Dynamics::variables_before_attitude`).
template <Scalar T, class Models>
void resolve_steering(const PhaseInput<T, Models>& input, const EndCriterion<T>& end, PhaseData<T, Models>& active,
                      const FlightVariables<T>& start, const std::array<T, 3>& carried) {
  using Law = typename PhaseInput<T, Models>::Law;
  const std::optional<Law>* given[3] = {&input.roll, &input.yaw, &input.pitch};
  active.feedback_after_attitude = false;
  active.reorientation_end = T(std::numeric_limits<double>::quiet_NaN());
  for (int c = 0; c < 3; ++c) {
    auto& channel = active.channel[c];
    if (*given[c]) visit_model([&](const auto& law) { channel.law = law; }, **given[c]);
    channel.start_angle = carried[c];
    channel.zero = false;
    if (const auto* p = model_if<SteeringPolynomial<T>>(channel.law)) {
      p->validate();
      channel.argument = steering_argument<T>(p->variable, "steering by");
      // c0 given, or chosen so that the angle is continuous across the event.
      channel.start_angle = *given[c] && p->c0 ? *p->c0 : carried[c] - p->angle(T(0), start.*channel.argument);
      channel.zero = channel.start_angle == T(0) && p->coefficients == std::array<T, 3>{};
    } else if (const auto* table = model_if<SteeringTable<T>>(channel.law)) {
      channel.argument = steering_argument<T>(table->variable, "steering by");
    } else if (const auto* f = model_if<SteeringFeedback<T>>(channel.law)) {
      f->validate();
      channel.feedback = {steering_argument<T>(f->nominal_variable, "a nominal steering profile in"),
                          find_flight_variable<T>(f->variable).field,
                          steering_argument<T>(f->desired_variable, "a desired feedback profile in"),
                          f->rate_variable.empty() ? nullptr : find_flight_variable<T>(f->rate_variable).field};
      for (const std::size_t k : {1, 3}) {
        if (channel.feedback[k] && !find_flight_variable<T>(k == 1 ? f->variable : f->rate_variable).before_attitude) {
          active.feedback_after_attitude = true;
        }
      }
      for (const auto field : channel.feedback)
        active.computes_load_rate = active.computes_load_rate || field == &FlightVariables<T>::sensed_acceleration_rate;
      channel.argument = channel.feedback[0];
    } else if (const auto* to_event = model_if<SteeringToEvent<T>>(channel.law)) {
      to_event->validate();
      channel.argument = steering_argument<T>(end.variable, "a piecewise-linear steering law ending on");
      channel.start_argument = start.*channel.argument;
      if (end.value == channel.start_argument) {
        std::ostringstream problem;
        problem << "a piecewise-linear steering law ends where it starts (" << end.variable << " = " << end.value
                << " at the phase's start)";
        throw InputError(problem.str(), "give the phase an end event that lies ahead");
      }
      channel.slope = (to_event->target - channel.start_angle) / (end.value - channel.start_argument);
    } else if (const auto* turn = model_if<SteeringAtRate<T>>(channel.law)) {
      using std::abs;
      turn->validate();
      channel.argument = &FlightVariables<T>::time_since_event;
      channel.start_argument = start.time_since_event;
      channel.slope = turn->target < channel.start_angle ? -turn->rate : turn->rate;
      const T arrival = channel.start_argument + abs(turn->target - channel.start_angle) / turn->rate;
      if (!(arrival <= active.reorientation_end)) active.reorientation_end = arrival;
    }
  }
}

}  // namespace post
