#pragma once
/// \file
/// \brief The reverse of `deck_run`: a trajectory and search of the library written as POST's
/// namelists, for the inputs `deck_run` reads (docs/decks.md, "Running a deck"). A C++ case can
/// then be handed to POST's users as a deck, and a deck's run compared after a round trip.
///
/// Phase k (0-based) of the trajectory is started by event k + 1; the final event, N + 1 for N
/// phases, is the last phase's end. Values are written in the deck's English units with the
/// digits that read back to the same double. An input the deck cannot express (a thrust table, a
/// steering table, an interrupt, ...) is an `InputError` that names it, never left out.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/one_of.hpp"
#include "post/core/units.hpp"
#include "post/io/deck_trajectory.hpp"
#include "post/io/deck_vocabulary.hpp"
#include "post/io/namelist.hpp"
#include "post/io/namelist_writer.hpp"
#include "post/optimize/search.hpp"
#include "post/optimize/trajectory_problem.hpp"
#include "post/planet/geopotential.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

namespace detail {

/// \brief Builds the namelists of a trajectory and a search.
class DeckWriter {
 public:
  DeckWriter(const DeckTrajectory& trajectory, const SearchFormulation& formulation, const SearchOptions& options)
      : trajectory_(trajectory), formulation_(formulation), options_(options) {}

  std::vector<NamelistGroup> write() {
    const std::vector<PhaseInput<double>>& phases = trajectory_.phases;
    if (phases.empty()) refuse("the trajectory has no phases", "give at least one phase");
    search();
    for (std::size_t k = 0; k < phases.size(); ++k)
      event(k);
    NamelistGroup& last = open("GENDAT");
    number(last, "EVENT", event_number(phases.size()));
    criterion(last, phases.back().end);
    number(last, "ENDPHS", 1, true);
    number(last, "ENDPRB", 1, true);
    return std::move(groups_);
  }

 private:
  static constexpr double kPound = UnitConstants{}.kilograms_per_pound_mass;  ///< kg per lb

  [[noreturn]] static void refuse(const std::string& problem, const std::string& fix) {
    throw InputError(problem + ", which a deck cannot express yet", fix);
  }

  NamelistGroup& open(const char* name) {
    NamelistGroup group;
    group.name = name;
    group.list_option = 'P';
    groups_.push_back(std::move(group));
    return groups_.back();
  }

  static NamelistValue value_of(double x, bool integer = false) {
    NamelistValue value;
    value.kind = NamelistValue::Kind::number;
    value.number = x;
    value.integer = integer;
    return value;
  }
  static NamelistValue name_of(std::string_view text) {
    NamelistValue value;
    value.kind = NamelistValue::Kind::text;
    value.text = std::string(text);
    return value;
  }
  static void assign(NamelistGroup& group, std::string name, std::vector<NamelistValue> values, int index = 1) {
    NamelistAssignment assignment;
    assignment.name = std::move(name);
    assignment.first_index = index;
    assignment.subscripted = index != 1;
    assignment.values = std::move(values);
    group.assignments.push_back(std::move(assignment));
  }
  static void number(NamelistGroup& group, std::string name, double x, bool integer = false, int index = 1) {
    assign(group, std::move(name), {value_of(x, integer)}, index);
  }
  static void english(NamelistGroup& group, std::string name, double si, Dimension dimension) {
    number(group, std::move(name), from_si(si, dimension, UnitSystem::english));
  }

  static std::string event_number(std::size_t k) { return std::to_string(k + 1); }
  static void number(NamelistGroup& group, std::string name, const std::string& event) {
    number(group, std::move(name), std::stod(event));
  }

  /// The POST name of dictionary variable `variable`.
  static std::string_view post_name(const std::string& variable) {
    const FlightVariableInfo<double>& info = find_flight_variable<double>(variable);
    if (info.alias.empty())
      refuse("the variable " + std::string(info.name) + " has no POST name",
             "use a variable with a POST name (`post variables` lists them)");
    return info.alias;
  }

  /// The index of the phase named `name`.
  std::size_t phase_index(const std::string& name) const {
    for (std::size_t k = 0; k < trajectory_.phases.size(); ++k)
      if (trajectory_.phases[k].name == name) return k;
    refuse("a search input names the phase '" + name + "' that the trajectory does not have", "name a phase");
  }

  /// The number of the event at whose plus side `at` is read.
  std::string event_at(const EventPoint& at) const {
    if (!at.event.empty())
      refuse("a search input is read at the interrupt '" + at.event + "'", "read it at a phase's start or the end");
    return at.phase.empty() ? event_number(trajectory_.phases.size()) : event_number(phase_index(at.phase));
  }

  void criterion(NamelistGroup& group, const EndCriterion<double>& end) const {
    const FlightVariableInfo<double>& info = find_flight_variable<double>(end.variable);
    assign(group, "CRITR", {name_of(post_name(end.variable))});
    english(group, "VALUE", end.value, info.dimension);
  }

  void search() {
    NamelistGroup& group = open("SEARCH");
    if (formulation_.controls.empty()) {
      number(group, "SRCHM", 0, true);
      return;
    }
    const SearchOptions defaults;
    if (options_.p2_tolerance != defaults.p2_tolerance || options_.max_step != defaults.max_step ||
        options_.first_optimization_step != defaults.first_optimization_step)
      refuse("the search's P2 tolerance, longest step or first optimization step is not the library's default",
             "keep SearchOptions' p2_tolerance, max_step and first_optimization_step at their defaults");
    number(group, "SRCHM", 4, true);
    number(group, "MAXITR", static_cast<double>(options_.max_iterations), true);
    number(group, "UTOL", options_.control_tolerance);
    if (const auto& objective = formulation_.objective) {
      const FlightVariableInfo<double>& info = find_flight_variable<double>(objective->variable);
      const double unit = to_si(1.0, info.dimension, UnitSystem::english);
      number(group, "OPT", objective->sense == Objective::Sense::maximize ? 1 : -1, true);
      assign(group, "OPTVAR", {name_of(post_name(objective->variable))});
      number(group, "OPTPH", event_at(objective->at));
      if (objective->weight != 1.0) number(group, "WOPT", objective->weight * unit);
      number(group, "OPTTOL", options_.cost_tolerance / (unit * objective->weight));
    }
    std::vector<NamelistValue> names, events, initial, perturbations, weights;
    for (const Control& control : formulation_.controls) {
      const auto [name, event, deck_unit] = control_input(control);
      const double factor = control.unit / deck_unit;  // 1 when the control is in the deck's unit
      names.push_back(name_of(name));
      events.push_back(value_of(std::stod(event)));
      initial.push_back(value_of(control.initial * factor));
      perturbations.push_back(value_of(control.perturbation * factor));
      if (control.scale) weights.push_back(value_of(1.0 / (*control.scale * factor)));
    }
    if (!weights.empty() && weights.size() != names.size())
      refuse("some controls have a scale and others not", "give every control a scale, or none");
    number(group, "NINDV", static_cast<double>(names.size()), true);
    assign(group, "INDVR", std::move(names));
    assign(group, "INDPH", std::move(events));
    assign(group, "U", std::move(initial));
    assign(group, "PERT", std::move(perturbations));
    if (!weights.empty()) {
      number(group, "MODEW", 0, true);
      assign(group, "WU", std::move(weights));
    }
    if (formulation_.targets.empty()) return;
    std::vector<NamelistValue> variables, at, desired, tolerances, relations;
    for (const Target& target : formulation_.targets) {
      if (target.over) refuse("the path constraint on " + target.variable, "constrain the variable at an event");
      const FlightVariableInfo<double>& info = find_flight_variable<double>(target.variable);
      variables.push_back(name_of(post_name(target.variable)));
      at.push_back(value_of(std::stod(event_at(target.at))));
      desired.push_back(value_of(from_si(target.value, info.dimension, UnitSystem::english)));
      tolerances.push_back(value_of(from_si(target.tolerance, info.dimension, UnitSystem::english) -
                                    from_si(0.0, info.dimension, UnitSystem::english)));
      relations.push_back(value_of(target.relation == Relation::equal     ? 0
                                   : target.relation == Relation::at_most ? 1
                                                                          : -1,
                                   true));
    }
    number(group, "NDEPV", static_cast<double>(variables.size()), true);
    assign(group, "DEPVR", std::move(variables));
    assign(group, "DEPPH", std::move(at));
    assign(group, "DEPVAL", std::move(desired));
    assign(group, "DEPTL", std::move(tolerances));
    assign(group, "IDEPVR", std::move(relations));
  }

  struct ControlInput {
    std::string name;   ///< INDVR
    std::string event;  ///< INDPH
    double unit = 1.0;  ///< the SI value of one deck unit of it
  };

  ControlInput control_input(const Control& control) const {
    if (const auto* coefficient = std::get_if<control::SteeringCoefficient>(&control.handle)) {
      if (coefficient->power > 3) refuse("the control " + control.name + " (a power above 3)", "use PITPC1-4");
      const char* channel = coefficient->channel == SteeringChannel::pitch ? "PITPC"
                            : coefficient->channel == SteeringChannel::yaw ? "YAWPC"
                                                                           : "ROLPC";
      return {channel + std::to_string(coefficient->power + 1), event_number(phase_index(coefficient->phase)),
              kRadiansPerDegree<double>};
    }
    if (std::holds_alternative<control::LaunchMass>(control.handle)) return {"WGTSG", "1", kPound};
    if (const auto* start = std::get_if<control::Start>(&control.handle)) {
      const bool inertial = trajectory_.site.velocity == StartVelocity::inertial;
      for (const std::string_view name : kDeckStartNames)
        if (deck_start_field(name, inertial) == start->field)
          return {std::string(name), "1",
                  to_si(1.0, find_deck_variable("GENDAT", name)->dimension, UnitSystem::english)};
      refuse("the control " + control.name + " (a start value other than position, azimuth and velocity)",
             "control the altitude, latitude, longitude, launch azimuth or the start's velocity");
    }
    if (const auto* jettison = std::get_if<control::JettisonMass>(&control.handle))
      return {"WJETT", event_number(phase_index(jettison->phase)), kPound};
    if (const auto* end = std::get_if<control::EndValue>(&control.handle)) {
      const std::size_t k = phase_index(end->phase);
      const FlightVariableInfo<double>& info = find_flight_variable<double>(trajectory_.phases[k].end.variable);
      return {"CRITR", event_number(k + 1), to_si(1.0, info.dimension, UnitSystem::english)};
    }
    refuse("the control " + control.name + "'s handle",
           "use a steering coefficient, the launch mass, a start value, a jettison or an end value");
  }

  void first_event(NamelistGroup& group) const {
    const DeckTrajectory& t = trajectory_;
    if (!t.title.empty()) assign(group, "TITLE", {name_of(t.title)});
    number(group, "FESN", event_number(t.phases.size()));
    const SimulationOptions defaults;
    english(group, "MAXTIM", t.options.max_time, Dimension::time);
    if (t.options.min_altitude != defaults.min_altitude)
      english(group, "ALTMIN", t.options.min_altitude, Dimension::length);
    if (t.options.max_altitude != defaults.max_altitude)
      english(group, "ALTMAX", t.options.max_altitude, Dimension::length);
    english(group, "RE", t.planet.equatorial_radius, Dimension::length);
    english(group, "RP", t.planet.polar_radius, Dimension::length);
    english(group, "MU", t.planet.gravitational_parameter, Dimension::gravitational_parameter);
    number(group, "OMEGA", t.planet.rotation_rate);
    const double zonal[] = {t.planet.j2, t.planet.j3, t.planet.j4};
    for (int k = 0; k < 3; ++k)
      if (zonal[k] != 0.0) number(group, "J" + std::to_string(k + 2), zonal[k]);
    number(group, "NPC", t.gravity == DeckGravity::point_mass ? 1 : 0, true, 16);
    number(group, "NPC", 2, true, 5);
    const LaunchSite<double>& site = t.site;
    if (site.julian_date || site.inertial_state || site.elements || site.tracking_station ||
        site.greenwich_hour_angle != 0.0 || site.velocity == StartVelocity::atmosphere_relative)
      refuse("the start's date, state, elements, station, hour angle or air-relative speed",
             "start from latitude, longitude, altitude and a planet-relative or inertial velocity");
    const bool inertial = site.velocity == StartVelocity::inertial;
    number(group, "NPC", inertial ? 2 : 4, true, 3);
    english(group, inertial ? "VELI" : "VELR", site.relative_speed, Dimension::speed);
    english(group, inertial ? "GAMMAI" : "GAMMAR", site.relative_flight_path_angle, Dimension::angle);
    english(group, inertial ? "AZVELI" : "AZVELR", site.relative_heading, Dimension::angle);
    number(group, "NPC", 2, true, 4);
    english(group, "ALTITO", site.altitude, Dimension::length);
    english(group, "GCLAT", site.geocentric_latitude, Dimension::angle);
    english(group, "LONG", site.longitude, Dimension::angle);
    english(group, "AZL", site.azimuth, Dimension::angle);
    if (site.time != 0.0) english(group, "TIME", site.time, Dimension::time);
    if (t.print.interval > 0.0) english(group, "PINC", t.print.interval, Dimension::time);
    if (!t.print.variables.empty()) {
      std::vector<NamelistValue> names;
      for (const std::string& variable : t.print.variables)
        names.push_back(name_of(post_name(variable)));
      assign(group, "PRNT", std::move(names));
    }
  }

  /// Event k + 1: what phase k gives.
  void event(std::size_t k) {
    const PhaseInput<double>& phase = trajectory_.phases[k];
    refuse_unwritable(phase);
    NamelistGroup general = NamelistGroup{};
    general.name = "GENDAT";
    general.list_option = 'P';
    number(general, "EVENT", event_number(k));
    if (k == 0)
      first_event(general);
    else
      criterion(general, trajectory_.phases[k - 1].end);
    std::vector<NamelistGroup> tables;
    NamelistGroup multipliers;
    multipliers.name = "TBLMLT";
    multipliers.list_option = 'P';
    if (phase.stage) {
      if (k == 0 && phase.staging != Staging::replace)
        refuse("the first phase's staging by jettison", "give the first stage with Staging::replace");
      number(general, "WPROPI", phase.stage->propellant_mass / kPound);
      if (phase.staging == Staging::replace)
        number(general, "WGTSG", (phase.stage->structure_mass + phase.stage->propellant_mass) / kPound);
      if (k > 0 && !phase.stage->aerodynamics && aerodynamics_given_)
        refuse("phase " + phase.name + "'s stage without aerodynamics after one with them",
               "give every stage after the first with aerodynamics the tables too");
      aerodynamics_given_ = aerodynamics_given_ || phase.stage->aerodynamics.has_value();
      if (phase.stage->mass_properties || phase.stage->moments)
        refuse("phase " + phase.name + "'s mass properties or moment coefficients", "fly the 3DOF case");
      engines(general, tables, multipliers, phase.stage->engines);
      aerodynamics(general, tables, multipliers, phase.stage->aerodynamics, phase.name);
    } else if (phase.engines) {
      engines(general, tables, multipliers, *phase.engines);
    }
    if (phase.jettison_mass) number(general, "WJETT", *phase.jettison_mass / kPound);
    steering(general, phase, k);
    if (phase.step) number(general, "DT", *phase.step);
    if (phase.integrator && !model_if<FixedStepRk4>(*phase.integrator))
      refuse("phase " + phase.name + "'s integrator (other than RK4)", "fly the phase with RK4");
    if (phase.max_acceleration) {
      number(general, "NPC", *phase.max_acceleration > 0.0 ? 1 : 0, true, 7);
      if (*phase.max_acceleration > 0.0) number(general, "ASMAX", *phase.max_acceleration / kStandardGravity);
    }
    NamelistGroup& last = tables.empty() ? general : tables.back();
    number(last, "ENDPHS", 1, true);
    groups_.push_back(std::move(general));
    if (tables.empty()) return;
    groups_.push_back(std::move(multipliers));
    for (NamelistGroup& table : tables)
      groups_.push_back(std::move(table));
  }

  static void refuse_unwritable(const PhaseInput<double>& phase) {
    const auto check = [&](bool given, const char* field) {
      if (given) refuse("phase " + phase.name + "'s " + field, "leave it out of a phase that is written as a deck");
    };
    check(phase.acceleration_steering.has_value(), "acceleration steering");
    check(phase.guidance.has_value(), "guidance");
    check(phase.payload_mass.has_value(), "payload");
    check(phase.jettison_mass_fraction.has_value(), "jettison mass fraction");
    check(phase.propellant_jettison.has_value(), "propellant jettison");
    check(phase.propellant_engines.has_value(), "propellant engines");
    check(phase.propellant_consumed.has_value(), "propellant consumed");
    check(phase.impulse.has_value(), "impulsive burn");
    check(phase.constraint.has_value(), "ground constraint");
    check(phase.throttle.has_value(), "throttle table");
    check(phase.heating.has_value(), "aeroheating");
    check(phase.density_multiplier.has_value(), "density multiplier");
    check(phase.wind_multiplier.has_value(), "wind multiplier");
    check(phase.body_attitude.has_value(), "body attitude");
    check(!phase.interrupts.empty(), "interrupting events");
    for (const auto& reference : phase.time_references)
      check(reference.has_value(), "time reference change");
  }

  static NamelistGroup table_group(const std::string& name, std::vector<NamelistValue> values) {
    NamelistGroup group;
    group.name = "TAB";
    group.list_option = 'P';
    values.insert(values.begin(), name_of(name));
    assign(group, "TABLE", std::move(values));
    return group;
  }

  static void engines(NamelistGroup& general, std::vector<NamelistGroup>& tables, NamelistGroup& multipliers,
                      const std::vector<AllModels::engine<double>>& engines) {
    number(general, "NPC", engines.empty() ? 0 : 1, true, 9);
    if (engines.empty()) return;
    if (engines.size() > 1) refuse("more than one engine", "give one engine");
    const RocketEngine<double>* rocket = model_if<RocketEngine<double>>(engines.front());
    if (rocket == nullptr || rocket->vacuum_thrust_table || rocket->specific_impulse_table ||
        rocket->pitch_incidence != 0.0 || rocket->yaw_incidence != 0.0)
      refuse("an engine other than a rocket of constant thrust and impulse without incidence",
             "give one RocketEngine of constant vacuum thrust, impulse and exit area");
    number(general, "NENG", 1, true);
    const double thrust = from_si(rocket->vacuum_thrust, Dimension::weight, UnitSystem::english);
    tables.push_back(table_group("TVC1T", {value_of(0, true), value_of(thrust)}));
    tables.push_back(table_group("WD1T", {value_of(0, true), value_of(thrust / rocket->vacuum_specific_impulse)}));
    tables.push_back(table_group(
        "AE1T", {value_of(0, true), value_of(from_si(rocket->exit_area, Dimension::area, UnitSystem::english))}));
    for (const char* multiplier : {"TVC1M", "WD1M", "AE1M"})
      number(multipliers, multiplier, 1.0);
  }

  static void aerodynamics(NamelistGroup& general, std::vector<NamelistGroup>& tables, NamelistGroup& multipliers,
                           const std::optional<AllModels::aerodynamics<double>>& aerodynamics,
                           const std::string& phase) {
    if (!aerodynamics) return;
    const LiftDragAerodynamics<double>* model = model_if<LiftDragAerodynamics<double>>(*aerodynamics);
    if (model == nullptr)
      refuse("phase " + phase + "'s aerodynamics (other than lift and drag tables)", "give LiftDragAerodynamics");
    english(general, "SREF", model->reference_area(), Dimension::area);
    const auto table = [&](const char* name, const char* multiplier, const Table<2>& t) {
      const TableOptions<double>& options = t.options();
      if (options.interpolation != Interpolation::linear || options.out_of_range != OutOfRange::clamp)
        refuse(std::string("the ") + name + " table's interpolation or extrapolation", "use linear, ends held");
      const std::vector<double>& alpha = t.breakpoints(0);
      const std::vector<double>& mach = t.breakpoints(1);
      std::vector<NamelistValue> values{value_of(2, true), name_of("MACH"), name_of("ALPHA"),
                                        value_of(static_cast<double>(mach.size()), true),
                                        value_of(static_cast<double>(alpha.size()), true)};
      for (int k = 0; k < 8; ++k)
        values.push_back(value_of(1, true));
      for (std::size_t i = 0; i < alpha.size(); ++i) {
        values.push_back(value_of(alpha[i] / kRadiansPerDegree<double>));
        for (std::size_t j = 0; j < mach.size(); ++j) {
          values.push_back(value_of(mach[j]));
          values.push_back(value_of(t.values()[i * mach.size() + j]));
        }
      }
      tables.push_back(table_group(name, std::move(values)));
      number(multipliers, multiplier, t.multiplier());
    };
    table("CDT", "CDM", model->drag());
    table("CLT", "CLM", model->lift());
  }

  /// The attitude angles and the channels' polynomials of phase k: the elements that differ from
  /// the ones in effect (PITPC(2) always, so that the channel is given).
  void steering(NamelistGroup& general, const PhaseInput<double>& phase, std::size_t k) {
    if (k == 0 || phase.attitude) {
      const AttitudeAngles angles = phase.attitude.value_or(AttitudeAngles::inertial_euler);
      if (angles != AttitudeAngles::inertial_euler && angles != AttitudeAngles::relative_euler &&
          angles != AttitudeAngles::relative_euler_velocity_yaw)
        refuse("phase " + phase.name + "'s attitude angles (other than Euler angles)", "steer by Euler angles");
      number(general, "IGUID", angles == AttitudeAngles::inertial_euler ? 1 : 2, true, 1);
      number(general, "IGUID", 1, true, 4);
      number(general, "IGUID", angles == AttitudeAngles::relative_euler_velocity_yaw ? 3 : 1, true, 13);
    }
    const auto channel = [&](const char* name, const std::optional<AllModels::steering_law<double>>& law,
                             std::array<double, 3>& in_effect) {
      if (!law) return;
      const SteeringPolynomial<double>* polynomial = model_if<SteeringPolynomial<double>>(*law);
      if (polynomial == nullptr || polynomial->variable != "time_since_event")
        refuse("phase " + phase.name + "'s " + name + " law (other than a polynomial in the time since the event)",
               "steer by polynomials in the time since the event");
      const double degree = kRadiansPerDegree<double>;
      if (polynomial->c0) number(general, name, *polynomial->c0 / degree, false, 1);
      for (std::size_t i = 0; i < 3; ++i)
        if (i == 0 || polynomial->coefficients[i] != in_effect[i])
          number(general, name, polynomial->coefficients[i] / degree, false, static_cast<int>(i) + 2);
      in_effect = polynomial->coefficients;
    };
    channel("PITPC", phase.pitch, pitch_);
    channel("YAWPC", phase.yaw, yaw_);
    channel("ROLPC", phase.roll, roll_);
  }

  const DeckTrajectory& trajectory_;
  const SearchFormulation& formulation_;
  const SearchOptions& options_;
  std::vector<NamelistGroup> groups_;
  std::array<double, 3> pitch_{}, yaw_{}, roll_{};  ///< the polynomial coefficients in effect
  bool aerodynamics_given_ = false;                 ///< whether a stage so far had aerodynamics
};

}  // namespace detail

/// \brief The namelists of `trajectory` flown with `formulation` and `options` ($SEARCH first,
/// then each event's $GENDAT, $TBLMLT and $TAB).
/// \throws InputError naming the first input a deck cannot express
inline std::vector<NamelistGroup> deck_namelists(const DeckTrajectory& trajectory,
                                                 const SearchFormulation& formulation = {},
                                                 const SearchOptions& options = {}) {
  return detail::DeckWriter(trajectory, formulation, options).write();
}

/// \brief The deck of `trajectory` flown with `formulation` and `options`, as cards.
inline std::string write_deck(const DeckTrajectory& trajectory, const SearchFormulation& formulation = {},
                              const SearchOptions& options = {}) {
  return write_namelist_deck(deck_namelists(trajectory, formulation, options));
}

}  // namespace post
