#pragma once
/// \file
/// \brief The trajectory of a deck's problem as the library's input: the planet, atmosphere and
/// gravity of its first event, the start, and one `PhaseInput` per event before the final one.
///
/// Event k starts the phase named by its number and the next event's CRITR and VALUE end it
/// (seed, "Events and phases"). What an event's $GENDAT, $TBLMLT and $TAB give changes the
/// phase; everything else carries over, as in POST. The options read are those whose meaning the
/// seed gives (Tables 11 and 12, the decks' comments); any other value of a flag is refused with
/// the flag named, never replaced by a default. docs/decks.md lists what is read.

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "post/core/units.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/io/deck_reading.hpp"
#include "post/io/deck_table.hpp"
#include "post/io/print_block.hpp"
#include "post/planet/geopotential.hpp"
#include "post/planet/planet.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"
#include "post/vehicle/rocket_engine.hpp"
#include "post/vehicle/steering.hpp"

namespace post {

/// \brief The atmosphere a deck selects by NPC(5).
enum class DeckAtmosphere {
  post_standard_1962,  ///< NPC(5) = 2, POST's 1962 standard (Figure 36: "2 = 1962 STANDARD")
};

/// \brief The gravity a deck selects by NPC(16).
enum class DeckGravity {
  zonal,       ///< NPC(16) = 0 (stored): the planet's J2, J3, J4
  point_mass,  ///< NPC(16) = 1 (Figure 38: "SELECTS SPHERICAL EARTH")
};

/// \brief A problem's trajectory, in SI.
struct DeckTrajectory {
  std::string title;
  Planet<double> planet;
  DeckAtmosphere atmosphere = DeckAtmosphere::post_standard_1962;
  DeckGravity gravity = DeckGravity::zonal;
  LaunchSite<double> site;
  std::vector<PhaseInput<double>> phases;
  SimulationOptions options;
  PrintBlock print;  ///< PRNT at PINC (English)
};

/// \brief The first-event inputs that set the start, as the search's controls may name them.
inline constexpr std::array<std::string_view, 10> kDeckStartNames{"ALTITO", "GCLAT",  "LONG", "AZL",    "VELR",
                                                                  "GAMMAR", "AZVELR", "VELI", "GAMMAI", "AZVELI"};

/// \brief The field of the start that first-event input `name` sets, if it is one: the position,
/// the launch azimuth, and the velocity of the kind NPC(3) selects (`inertial`: VELI, GAMMAI,
/// AZVELI; else VELR, GAMMAR, AZVELR).
inline std::optional<double LaunchSite<>::*> deck_start_field(std::string_view name, bool inertial) {
  if (name == "ALTITO") return &LaunchSite<>::altitude;
  if (name == "GCLAT") return &LaunchSite<>::geocentric_latitude;
  if (name == "LONG") return &LaunchSite<>::longitude;
  if (name == "AZL") return &LaunchSite<>::azimuth;
  if (name == (inertial ? "VELI" : "VELR")) return &LaunchSite<>::relative_speed;
  if (name == (inertial ? "GAMMAI" : "GAMMAR")) return &LaunchSite<>::relative_flight_path_angle;
  if (name == (inertial ? "AZVELI" : "AZVELR")) return &LaunchSite<>::relative_heading;
  return std::nullopt;
}

namespace detail {

/// \brief Reads the events of one problem into a `DeckTrajectory`.
class DeckTrajectoryReader {
 public:
  explicit DeckTrajectoryReader(const DeckReading& deck) : deck_(deck) {}

  DeckTrajectory read() const {
    if (deck_.event_count() < 2)
      deck_.fail(deck_.search().at, "the problem flies fewer than two events",
                 "give the first event's $GENDAT and a final one with ENDPRB = 1");
    DeckTrajectory trajectory;
    if (const NamelistValue* title = deck_.given(0, "TITLE")) trajectory.title = trimmed(title->text);
    trajectory.planet = planet();
    trajectory.atmosphere = atmosphere();
    trajectory.gravity = deck_.flag(0, "NPC", 16, 0) == 1 ? DeckGravity::point_mass : DeckGravity::zonal;
    refuse_flag_other_than(0, 16, {0, 1}, "0 (the planet's J2-J4) or 1 (a spherical planet)");
    trajectory.site = site();
    trajectory.options = options();
    trajectory.print = print_block();
    for (std::size_t e = 0; e + 1 < deck_.event_count(); ++e)
      trajectory.phases.push_back(phase(e));
    return trajectory;
  }

 private:
  static std::string trimmed(const std::string& text) {
    const std::size_t begin = text.find_first_not_of(' '), end = text.find_last_not_of(' ');
    return begin == std::string::npos ? std::string{} : text.substr(begin, end - begin + 1);
  }

  /// Refuses a value of flag NPC(k) in effect at `e` that is not among `read`.
  void refuse_flag_other_than(std::size_t e, int k, std::initializer_list<int> read, const std::string& meaning) const {
    const NamelistValue* value = deck_.in_effect(e, "NPC", k);
    if (value == nullptr) return;
    const int flag = deck_.whole(*value, DeckReading::indexed("NPC", k));
    for (const int r : read)
      if (flag == r) return;
    deck_.fail(value->at,
               "NPC(" + std::to_string(k) + ") = " + std::to_string(flag) + " is not an option post run flies",
               "give " + meaning + "; docs/decks.md lists the options read");
  }

  /// Refuses `name` given at an event after the first: the run reads it once.
  void first_event_only(std::string_view name, int index = 1) const {
    for (std::size_t e = 1; e < deck_.event_count(); ++e)
      if (const NamelistValue* value = deck_.given(e, name, index))
        deck_.fail(value->at, DeckReading::indexed(name, index) + " changes at event " + deck_.event_name(e),
                   "give it in the first event only: post run reads it there");
  }

  Planet<double> planet() const {
    for (const char* name : {"RE", "RP", "MU", "OMEGA", "J2", "J3", "J4"})
      first_event_only(name);
    const std::string why = "the seed does not print POST's stored planet";
    Planet<double> planet;
    planet.name = "the deck's planet";
    planet.equatorial_radius = deck_.required_si(0, "RE", why);
    planet.polar_radius = deck_.required_si(0, "RP", why);
    planet.gravitational_parameter = deck_.required_si(0, "MU", why);
    planet.rotation_rate = deck_.required_si(0, "OMEGA", why);
    planet.j2 = deck_.si(0, "J2").value_or(0.0);
    planet.j3 = deck_.si(0, "J3").value_or(0.0);
    planet.j4 = deck_.si(0, "J4").value_or(0.0);
    try {
      planet.validate();
    } catch (const InputError& error) {
      deck_.fail(deck_.general(0).at, error.problem(), error.fix());
    }
    return planet;
  }

  DeckAtmosphere atmosphere() const {
    for (int k : {5, 16})
      first_event_only("NPC", k);
    refuse_flag_other_than(0, 5, {2}, "2 (the 1962 standard)");
    return DeckAtmosphere::post_standard_1962;
  }

  /// The start: NPC(3) = 4 Earth-relative (VELR, GAMMAR, AZVELR) or 2 inertial (VELI, GAMMAI,
  /// AZVELI) speed, flight-path angle and azimuth; NPC(4) = 2 spherical position (ALTITO,
  /// GCLAT, LONG); TIME; AZL, the azimuth of the launch frame of inertial Euler steering.
  LaunchSite<double> site() const {
    for (const char* name :
         {"VELR", "GAMMAR", "AZVELR", "VELI", "GAMMAI", "AZVELI", "ALTITO", "GCLAT", "GDLAT", "LONG", "TIME", "AZL"})
      first_event_only(name);
    for (int k : {3, 4})
      first_event_only("NPC", k);
    refuse_flag_other_than(0, 3, {2, 4},
                           "2 (inertial VELI, GAMMAI, AZVELI) or 4 (Earth-relative VELR, GAMMAR, AZVELR)");
    refuse_flag_other_than(0, 4, {2}, "2 (ALTITO, GCLAT, LONG)");
    if (const NamelistValue* geodetic = deck_.given(0, "GDLAT"))
      deck_.fail(geodetic->at, "GDLAT (geodetic latitude) is not read by post run yet",
                 "give the geocentric latitude GCLAT");
    const bool inertial = deck_.flag(0, "NPC", 3, 4) == 2;
    const std::string why = "the start's position";
    LaunchSite<double> site;
    site.geocentric_latitude = deck_.required_si(0, "GCLAT", why);
    site.longitude = deck_.required_si(0, "LONG", why);
    site.altitude = deck_.si(0, "ALTITO").value_or(0.0);
    site.velocity = inertial ? StartVelocity::inertial : StartVelocity::planet_relative;
    site.relative_speed = deck_.si(0, inertial ? "VELI" : "VELR").value_or(0.0);
    site.relative_flight_path_angle = deck_.si(0, inertial ? "GAMMAI" : "GAMMAR").value_or(0.0);
    site.relative_heading = deck_.si(0, inertial ? "AZVELI" : "AZVELR").value_or(0.0);
    site.azimuth = deck_.si(0, "AZL").value_or(0.0);
    site.time = deck_.si(0, "TIME").value_or(0.0);
    return site;
  }

  SimulationOptions options() const {
    for (const char* name : {"MAXTIM", "ALTMIN", "ALTMAX"})
      first_event_only(name);
    SimulationOptions options;
    options.max_time = deck_.si(0, "MAXTIM").value_or(options.max_time);
    options.min_altitude = deck_.si(0, "ALTMIN").value_or(options.min_altitude);
    options.max_altitude = deck_.si(0, "ALTMAX").value_or(options.max_altitude);
    try {
      options.validate();
    } catch (const InputError& error) {
      deck_.fail(deck_.general(0).at, error.problem(), error.fix());
    }
    return options;
  }

  PrintBlock print_block() const {
    first_event_only("PINC");
    PrintBlock block;
    block.interval = deck_.si(0, "PINC").value_or(0.0);
    const NamelistAssignment* list = deck_.general(0).find("PRNT");
    for (std::size_t e = 1; e < deck_.event_count() && list == nullptr; ++e)
      if ((list = deck_.general(e).find("PRNT")))
        deck_.fail(list->at, "PRNT is first given at event " + deck_.event_name(e),
                   "give the print list in the first event: post run prints one list for the whole run");
    if (list == nullptr) return block;
    for (const NamelistValue& value : list->values) {
      if (value.kind != NamelistValue::Kind::text) continue;
      const std::string name(value.trimmed_text());
      if (lookup_flight_variable<double>(name) == nullptr)
        deck_.fail(value.at, "PRNT names " + name + ", which the library's dictionary does not have",
                   "see `post variables` for the names a print list may give");
      block.variables.push_back(name);
    }
    return block;
  }

  /// The criterion that starts event `e` (its CRITR and VALUE, VALUE in CRITR's unit).
  EndCriterion<double> criterion(std::size_t e) const {
    const NamelistValue* name = deck_.given(e, "CRITR");
    const NamelistValue* value = deck_.given(e, "VALUE");
    if (name == nullptr || value == nullptr)
      deck_.fail(deck_.general(e).at, "event " + deck_.event_name(e) + " has no " + (name ? "VALUE" : "CRITR"),
                 "give the event's criterion: CRITR = 4HTIME, VALUE = 15.0,");
    const std::string variable(name->trimmed_text());
    const FlightVariableInfo<double>* info = lookup_flight_variable<double>(variable);
    if (info == nullptr)
      deck_.fail(name->at, "CRITR names " + variable + ", which the library's dictionary does not have",
                 "see `post variables` for the names a criterion may give");
    return {std::string(info->name), to_si(deck_.number(*value), info->dimension, UnitSystem::english)};
  }

  PhaseInput<double> phase(std::size_t e) const {
    PhaseInput<double> input;
    input.name = deck_.event_name(e);
    input.end = criterion(e + 1);
    vehicle(e, input);
    steering(e, input);
    if (deck_.given(e, "DT")) input.step = deck_.si(e, "DT");
    refuse_flag_other_than(e, 2, {1}, "1 (fourth-order Runge-Kutta)");
    if (e == 0 || deck_.given(e, "NPC", 7) || deck_.given(e, "ASMAX")) {
      refuse_flag_other_than(e, 7, {0, 1}, "0 (no limit) or 1 (throttling to ASMAX)");
      if (deck_.flag(e, "NPC", 7, 0) == 0) {
        input.max_acceleration = -1.0;
      } else {
        const double limit = deck_.required_si(e, "ASMAX", "NPC(7) = 1 limits the acceleration to it");
        if (!(limit > 0.0 && std::isfinite(limit)))  // the library reads <= 0 as no limit: not silently here
          deck_.fail(deck_.in_effect(e, "ASMAX")->at, "ASMAX is " + DeckReading::number_name(limit) + " g",
                     "give a positive limit in g with NPC(7) = 1, or NPC(7) = 0 for none");
        input.max_acceleration = limit * kStandardGravity;
      }
    }
    return input;
  }

  /// Whether event `e` gives table `name` in its own $TAB.
  bool gives_table(std::size_t e, std::string_view name) const {
    for (const std::size_t group : deck_.event(e).tables) {
      const NamelistValue* first = deck_.history().deck().groups[group].element("TABLE", 1);
      if (first != nullptr && first->trimmed_text() == name) return true;
    }
    return false;
  }

  /// The table `name` in effect at `e`, read, or none.
  std::optional<DeckTableInput> table(std::size_t e, std::string_view name) const {
    const NamelistGroup* group = deck_.history().table(deck_.problem(), e, name);
    if (group == nullptr) return std::nullopt;
    return read_deck_table(*group, deck_.text());
  }

  /// A table multiplier in effect at `e` (1 if none).
  double multiplier(std::size_t e, std::string_view name) const {
    const NamelistValue* value = deck_.history().multiplier(deck_.problem(), e, name);
    return value == nullptr ? 1.0 : deck_.number(*value);
  }

  /// The stage, engines and jettison event `e` gives. A new stage (WGTSG or WPROPI, SREF, the
  /// aerodynamic tables given at `e`) is built from everything in effect there: with WGTSG it
  /// replaces the vehicle (structure WGTSG - WPROPI); without, the vehicle keeps its mass and
  /// loads WPROPI (POST's staging by jettison, WJETT dropped first).
  void vehicle(std::size_t e, PhaseInput<double>& input) const {
    const bool new_stage = e == 0 || deck_.given(e, "WGTSG") || deck_.given(e, "WPROPI") || deck_.given(e, "SREF") ||
                           gives_table(e, "CDT") || gives_table(e, "CLT");
    const bool new_engines = deck_.given(e, "NPC", 9) || deck_.given(e, "NENG") || gives_table(e, "TVC1T") ||
                             gives_table(e, "WD1T") || gives_table(e, "AE1T");
    if (const NamelistValue* jettison = deck_.given(e, "WJETT")) input.jettison_mass = mass(deck_.number(*jettison));
    if (!new_stage) {
      if (new_engines) input.engines = engines(e);
      return;
    }
    const auto weight = [&](std::string_view name, const char* why) {
      if (const NamelistValue* value = deck_.given(e, name)) return mass(deck_.number(*value));
      deck_.fail(deck_.general(e).at,
                 "event " + deck_.event_name(e) + " has no " + std::string(name) + " (" + why + ")",
                 "give " + std::string(name) + " in this event's $GENDAT");
    };
    Stage<double> stage;
    stage.propellant_mass = weight("WPROPI", "a new stage's propellant: the event changes the vehicle");
    if (e == 0 || deck_.given(e, "WGTSG")) {
      stage.structure_mass = weight("WGTSG", "the vehicle's gross weight") - stage.propellant_mass;
      input.staging = Staging::replace;
    } else {
      input.staging = Staging::keep_mass;
    }
    stage.engines = engines(e);
    stage.aerodynamics = aerodynamics(e);
    input.stage = std::move(stage);
  }

  /// A weight in lb as the mass it is, kg.
  static double mass(double pounds) { return pounds * UnitConstants{}.kilograms_per_pound_mass; }

  /// NPC(9) = 0: no engines; 1 (Figure 34: "ROCKET THRUST"): NENG rocket engines of constant
  /// vacuum thrust TVC1T, weight flow WD1T and exit area AE1T (Figure 38's constant tables).
  std::vector<AllModels::engine<double>> engines(std::size_t e) const {
    refuse_flag_other_than(e, 9, {0, 1}, "0 (no propulsion) or 1 (rocket engines)");
    if (deck_.flag(e, "NPC", 9, 0) == 0) {
      // Engines given at an event that flies without propulsion are an input error, not dropped.
      for (const char* table : {"TVC1T", "WD1T", "AE1T"})
        if (gives_table(e, table) || deck_.given(e, "NENG"))
          deck_.fail(deck_.general(e).at,
                     "event " + deck_.event_name(e) + " gives an engine while NPC(9) is 0 (no propulsion)",
                     "give NPC(9) = 1 for rocket thrust, or leave the engine's NENG and tables out");
      return {};
    }
    const NamelistValue* count = deck_.in_effect(e, "NENG");
    if (count == nullptr || deck_.whole(*count, "NENG") != 1)
      deck_.fail(count ? count->at : deck_.general(e).at, "post run reads one rocket engine (NENG = 1) so far",
                 "give NENG = 1 with TVC1T, WD1T and AE1T");
    const auto constant = [&](std::string_view name, const char* holds) {
      const std::optional<DeckTableInput> input = table(e, name);
      if (!input)
        deck_.fail(deck_.general(e).at, "NPC(9) = 1 needs the table " + std::string(name) + " (" + holds + ")",
                   "give it in a $TAB of this event or an earlier one: TABLE = 6H" + std::string(name) + ", 0, value,");
      if (!input->arguments.empty())
        deck_.fail(input->at, "post run reads " + std::string(name) + " as a constant so far",
                   "give it as a constant table: TABLE = 6H" + std::string(name) + ", 0, value,");
      return input->constant * multiplier(e, std::string(name.substr(0, name.size() - 1)) + 'M');
    };
    const double thrust = to_si(constant("TVC1T", "the vacuum thrust, lb"), Dimension::weight, UnitSystem::english);
    const double flow = constant("WD1T", "the weight flow rate, lb/s");
    const double area = to_si(constant("AE1T", "the nozzle exit area, ft^2"), Dimension::area, UnitSystem::english);
    if (!(flow > 0.0))
      deck_.fail(table(e, "WD1T")->at, "the weight flow rate WD1T is not positive",
                 "give the engine's weight flow in lb/s, e.g. 12464.7");
    RocketEngine<double> engine;
    engine.vacuum_thrust = thrust;
    engine.vacuum_specific_impulse = thrust / to_si(flow, Dimension::weight, UnitSystem::english);  // T / w-dot, s
    engine.exit_area = area;
    return {engine};
  }

  /// C_D and C_L tables of MACH (first argument) and ALPHA (second, deg) with SREF, times their
  /// multipliers CDM and CLM; none without the tables. NPC(8) keeps its stored value 1.
  std::optional<AllModels::aerodynamics<double>> aerodynamics(std::size_t e) const {
    refuse_flag_other_than(e, 8, {1}, "1 (its stored value), with the tables CDT and CLT");
    std::optional<DeckTableInput> drag = table(e, "CDT"), lift = table(e, "CLT");
    if (!drag && !lift) return std::nullopt;
    if (!drag || !lift)
      deck_.fail((drag ? drag : lift)->at, "post run reads CDT and CLT together",
                 std::string("give the table ") + (drag ? "CLT" : "CDT") + " too");
    for (const DeckTableInput* input : {&*drag, &*lift})
      if (input->arguments != std::vector<std::string>{"MACH", "ALPHA"})
        deck_.fail(input->at, "post run reads " + input->name + " as a table of MACH and ALPHA so far",
                   "give TABLE = 6H" + input->name + ", 2, 4HMACH, 5HALPHA, points per row, rows, options, rows");
    const double reference_area = deck_.required_si(e, "SREF", "the aerodynamic reference area");
    const std::array<double, 2> scale{1.0, kRadiansPerDegree<double>};  // (Mach, alpha in deg)
    Table<2> drag_table = deck_table<2>(*drag, deck_.text(), scale, 1.0);
    Table<2> lift_table = deck_table<2>(*lift, deck_.text(), scale, 1.0);
    try {
      LiftDragAerodynamics<double> aerodynamics(reference_area, std::move(drag_table), std::move(lift_table));
      aerodynamics.set_drag_multiplier(multiplier(e, "CDM"));
      aerodynamics.set_lift_multiplier(multiplier(e, "CLM"));
      return aerodynamics;
    } catch (const InputError& error) {
      deck_.fail(deck_.in_effect(e, "SREF")->at, "SREF: " + error.problem(), error.fix());
    }
  }

  /// IGUID(1) = 1 inertial or 2 relative Euler angles (IGUID(13) = 3: yaw from the inertial
  /// velocity's azimuth, Figure 34), IGUID(4) = 1 polynomials (Figures 34 and 38): a channel
  /// whose coefficients event `e` gives is `c1 + c2 t + c3 t^2 + c4 t^3` (deg, t the time since
  /// the event) with the constant c1 given there or, if not, the angle carried on.
  void steering(std::size_t e, PhaseInput<double>& input) const {
    bool changed = false;
    for (int k = 1; k <= 15; ++k)
      changed = changed || deck_.given(e, "IGUID", k) != nullptr;
    if (changed || e == 0) {
      const int type = deck_.flag(e, "IGUID", 1, 0), form = deck_.flag(e, "IGUID", 4, 0);
      const int yaw_reference = deck_.flag(e, "IGUID", 13, 1);
      for (int k = 2; k <= 15; ++k) {
        if (k == 4 || k == 13) continue;
        const int stored = k == 5 ? 1 : k == 12 ? 2 : 0;
        if (const NamelistValue* value = deck_.in_effect(e, "IGUID", k);
            value && deck_.whole(*value, "IGUID") != stored)
          deck_.fail(value->at, "IGUID(" + std::to_string(k) + ") is not read by post run yet",
                     "leave IGUID(" + std::to_string(k) + ") at its stored value " + std::to_string(stored));
      }
      const NamelistValue* at = deck_.in_effect(e, "IGUID", 1);
      if ((type != 1 && type != 2) || form != 1)
        deck_.fail(at ? at->at : deck_.general(e).at,
                   "IGUID(1) = " + std::to_string(type) + ", IGUID(4) = " + std::to_string(form) +
                       " is not a steering post run flies yet",
                   "give IGUID(1) = 1 (inertial) or 2 (relative Euler angles) with IGUID(4) = 1 (polynomials)");
      if (yaw_reference != 1 && !(type == 2 && yaw_reference == 3))
        deck_.fail(
            deck_.in_effect(e, "IGUID", 13)->at,
            "IGUID(13) = " + std::to_string(yaw_reference) + " is not read with IGUID(1) = " + std::to_string(type),
            "give IGUID(13) = 1, or 3 with relative Euler angles");
      input.attitude = type == 1            ? AttitudeAngles::inertial_euler
                       : yaw_reference == 3 ? AttitudeAngles::relative_euler_velocity_yaw
                                            : AttitudeAngles::relative_euler;
    }
    const double degree = kRadiansPerDegree<double>;
    const auto channel = [&](std::string_view name) -> std::optional<AllModels::steering_law<double>> {
      bool given = false;
      for (int k = 1; k <= 4; ++k)
        given = given || deck_.given(e, name, k) != nullptr;
      if (!given) return std::nullopt;
      SteeringPolynomial<double> law;
      if (const NamelistValue* constant = deck_.given(e, name, 1)) law.c0 = deck_.number(*constant) * degree;
      for (int k = 2; k <= 4; ++k)
        if (const NamelistValue* value = deck_.in_effect(e, name, k))
          law.coefficients[static_cast<std::size_t>(k - 2)] = deck_.number(*value) * degree;
      return law;
    };
    input.pitch = channel("PITPC");
    input.yaw = channel("YAWPC");
    input.roll = channel("ROLPC");
  }

  const DeckReading& deck_;
};

}  // namespace detail

/// \brief The trajectory problem `deck` flies.
/// \throws DeckError at the first input the run cannot take, naming it and what to give instead
inline DeckTrajectory deck_trajectory(const DeckReading& deck) {
  return detail::DeckTrajectoryReader(deck).read();
}

}  // namespace post
