#pragma once
/// \file
/// \brief A problem's $SEARCH as the library's search: controls (INDVR, INDPH, U, PERT, WU),
/// dependent variables (DEPVR, DEPPH, DEPVAL, DEPTL, IDEPVR), the objective (OPTVAR, OPTPH, OPT,
/// WOPT) and the options (SRCHM, MAXITR), all in the deck's units (seed, "Targeting and
/// Optimization Input (SEARCH)").

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "post/core/units.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/io/deck_reading.hpp"
#include "post/io/deck_trajectory.hpp"
#include "post/optimize/search.hpp"
#include "post/optimize/trajectory_problem.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief What a $SEARCH asks for (SRCHM).
enum class DeckSearchMode {
  nominal,             ///< SRCHM = 0, or no controls: the nominal trajectory only
  projected_gradient,  ///< SRCHM = 4, the accelerated projected gradient (Figure 34)
};

/// \brief A dependent variable or the objective as the deck names it, for output in its units.
struct DeckQuantity {
  std::string name;       ///< its Hollerith name (ALTITO)
  std::string event;      ///< the number of the event at whose plus side it is read
  Dimension dimension{};  ///< the deck's unit is this dimension's English one
};

/// \brief A problem's search.
struct DeckSearch {
  DeckSearchMode mode = DeckSearchMode::nominal;
  SearchFormulation formulation;
  SearchOptions options;
  std::vector<DeckQuantity> targets;  ///< as the formulation's targets, in order
  std::optional<DeckQuantity> objective;
};

namespace detail {

/// \brief Reads a problem's $SEARCH against the phases of its trajectory.
class DeckSearchReader {
 public:
  explicit DeckSearchReader(const DeckReading& deck) : deck_(deck) {}

  DeckSearch read() const {
    DeckSearch search;
    const int mode = count("SRCHM", 0, -1000, 1000);
    if (mode != 0 && mode != 4)
      deck_.fail(deck_.searched("SRCHM")->at, "SRCHM = " + std::to_string(mode) + " is not a search post run makes",
                 "give SRCHM = 4 (the accelerated projected gradient) or 0 (the nominal trajectory only)");
    const int controls = count("NINDV", 0, 0, 25);
    if (mode == 0 || controls == 0) return search;
    search.mode = DeckSearchMode::projected_gradient;
    if (const NamelistValue* modew = deck_.searched("MODEW"); modew && deck_.whole(*modew, "MODEW") != 0)
      deck_.fail(modew->at, "MODEW = " + std::to_string(deck_.whole(*modew, "MODEW")) + " is not read by post run",
                 "give MODEW = 0 with the weights WU, or leave both out for the library's scaling");
    for (int k = 1; k <= controls; ++k)
      search.formulation.controls.push_back(control(k));
    const int dependents = count("NDEPV", 0, 0, 25);
    for (int k = 1; k <= dependents; ++k) {
      auto [target, quantity] = dependent(k);
      search.formulation.targets.push_back(std::move(target));
      search.targets.push_back(std::move(quantity));
    }
    if (const int sense = count("OPT", 0, -1, 1); sense != 0) {
      const NamelistValue* name = deck_.searched("OPTVAR");
      if (name == nullptr)
        deck_.fail(deck_.search().at, "OPT = " + std::to_string(sense) + " without OPTVAR",
                   "name the optimization variable: OPTVAR = 6HWEIGHT,");
      const FlightVariableInfo<double>& info = output(*name, "OPTVAR");
      const double unit = to_si(1.0, info.dimension, UnitSystem::english);
      const std::size_t at = event_of(deck_.searched("OPTPH"));
      Objective objective{.variable = std::string(info.name),
                          .at = event_point(at),
                          .sense = sense > 0 ? Objective::Sense::maximize : Objective::Sense::minimize};
      if (const NamelistValue* weight = deck_.searched("WOPT")) objective.weight = positive(*weight, "WOPT") / unit;
      if (const NamelistValue* tolerance = deck_.searched("OPTTOL"))
        search.options.cost_tolerance = positive(*tolerance, "OPTTOL") * unit * objective.weight;
      search.objective = DeckQuantity{std::string(name->trimmed_text()), deck_.event_name(at), info.dimension};
      search.formulation.objective = std::move(objective);
    }
    search.options.max_iterations = static_cast<std::size_t>(count("MAXITR", 50, 1, 100000));
    search.options.control_tolerance = optional_positive("UTOL", search.options.control_tolerance);
    if (const NamelistAssignment* given = deck_.search().find("CONEPS"))
      deck_.fail(given->at, "CONEPS is not read by post run (the seed does not define its elements)",
                 "leave it out and give this library's OPTTOL and UTOL for the convergence tolerances");
    if (const NamelistAssignment* given = deck_.search().find("PCTCC"))
      deck_.fail(given->at,
                 "PCTCC (the fractional change of the controls in the first trial step) is not read by post run yet",
                 "leave it out: the library sizes its first step in the weighted controls");
    if (const NamelistValue* debug = deck_.searched("IDEB"); debug && deck_.whole(*debug, "IDEB") != 0)
      deck_.fail(debug->at, "IDEB (the trial-step summary) is not printed by post run yet",
                 "leave IDEB out; post run prints the summary of every iteration");
    return search;
  }

 private:
  /// A whole-number $SEARCH input from `least` to `most`, or `stored`.
  int count(std::string_view name, int stored, int least, int most) const {
    const NamelistValue* value = deck_.searched(name);
    if (value == nullptr) return stored;
    const int n = deck_.whole(*value, std::string(name));
    if (n < least || n > most)
      deck_.fail(value->at,
                 std::string(name) + " = " + std::to_string(n) + " is outside " + std::to_string(least) + " to " +
                     std::to_string(most),
                 "give " + std::string(name) + " from " + std::to_string(least) + " to " + std::to_string(most));
    return n;
  }

  double positive(const NamelistValue& value, const std::string& what) const {
    const double x = deck_.number(value);
    if (!(x > 0.0 && std::isfinite(x)))
      deck_.fail(value.at, what + " is " + DeckReading::number_name(x) + ", not a positive number",
                 "give a positive number");
    return x;
  }

  double optional_positive(std::string_view name, double otherwise) const {
    const NamelistValue* value = deck_.searched(name);
    return value == nullptr ? otherwise : positive(*value, std::string(name));
  }

  /// The element `k` of $SEARCH array `name`, which the search needs.
  const NamelistValue& element(std::string_view name, int k, const char* what) const {
    const NamelistValue* value = deck_.searched(name, k);
    if (value == nullptr)
      deck_.fail(deck_.search().at, "the $SEARCH has no " + DeckReading::indexed(name, k) + " (" + what + ")",
                 "give " + std::string(name) + " for each of the " +
                     (name.starts_with("DEP") || name == "IDEPVR" ? "NDEPV" : "NINDV") + " variables");
    return *value;
  }

  const FlightVariableInfo<double>& output(const NamelistValue& name, const std::string& what) const {
    if (name.kind != NamelistValue::Kind::text)
      deck_.fail(name.at, what + " is a Hollerith name", "write it as nHNAME, e.g. 6HALTITO");
    const FlightVariableInfo<double>* info = lookup_flight_variable<double>(name.trimmed_text());
    if (info == nullptr)
      deck_.fail(name.at,
                 what + " names " + std::string(name.trimmed_text()) + ", which the library's dictionary does not have",
                 "see `post variables` for the names the search may read");
    return *info;
  }

  /// The index of the event numbered `number`.
  std::optional<std::size_t> event_index(double number) const {
    for (std::size_t e = 0; e < deck_.event_count(); ++e)
      if (deck_.event(e).event == number) return e;
    return std::nullopt;
  }

  /// The event `phase` names (DEPPH, OPTPH): the final one if it is past it or not given (seed:
  /// "If DEPPH(I) is greater than FESN or not input, the last phase is assumed").
  std::size_t event_of(const NamelistValue* phase) const {
    const std::size_t final = deck_.event_count() - 1;
    if (phase == nullptr || deck_.number(*phase) > deck_.event(final).event) return final;
    const std::optional<std::size_t> e = event_index(deck_.number(*phase));
    if (!e)
      deck_.fail(phase->at, "the problem has no event " + DeckReading::number_name(deck_.number(*phase)),
                 "give the number of one of the problem's events");
    return *e;
  }

  /// The plus side of event `e`: the start of the phase it begins, or the trajectory's end.
  EventPoint event_point(std::size_t e) const {
    return e + 1 == deck_.event_count() ? EventPoint{} : EventPoint{.phase = deck_.event_name(e)};
  }

  /// Control `k`: INDVR(k) set at the event INDPH(k) to U(k). The names read: PITPCn, YAWPCn,
  /// ROLPCn (n = 1-4: the steering polynomial's coefficients, deg/s^(n-1)); at the first event
  /// WGTSG (the launch weight, lb) and the start's ALTITO, GCLAT, LONG, AZL and velocity (VELR,
  /// GAMMAR, AZVELR, or with NPC(3) = 2 VELI, GAMMAI, AZVELI; seed: "suppose the initial velocity
  /// (VELI) is to be used as a control parameter"); WJETT (the weight jettisoned at the event,
  /// lb); and CRITR (the VALUE of event INDPH(k)'s criterion).
  Control control(int k) const {
    const NamelistValue& name = element("INDVR", k, "the control's name");
    if (name.kind != NamelistValue::Kind::text)
      deck_.fail(name.at, "INDVR is a Hollerith name", "write it as nHNAME, e.g. 6HPITPC2");
    const std::string variable(name.trimmed_text());
    const NamelistValue& phase = element("INDPH", k, "the event where the control acts");
    const double number = deck_.number(phase);
    const std::optional<std::size_t> e = event_index(number);
    if (!e)
      deck_.fail(
          phase.at,
          "INDPH(" + std::to_string(k) + ") = " + DeckReading::number_name(number) + " is not an event of the problem",
          "give the number of the event where " + variable + " acts");
    Control control;
    control.name = variable + " at " + deck_.event_name(*e);
    control.initial = deck_.number(element("U", k, "the control's initial value"));
    control.perturbation = 1e-4;  // PERT's stored value (seed's vocabulary, docs/variables.md)
    if (const NamelistValue* perturbation = deck_.searched("PERT", k))
      control.perturbation = deck_.number(*perturbation);
    if (const NamelistValue* weight = deck_.searched("WU", k))
      control.scale = 1.0 / positive(*weight, DeckReading::indexed("WU", k));
    const auto polynomial = [&](std::string_view channel_name, SteeringChannel channel) -> bool {
      if (!variable.starts_with(channel_name) || variable.size() != channel_name.size() + 1) return false;
      const char n = variable.back();
      if (n < '1' || n > '4') return false;
      if (*e + 1 == deck_.event_count())
        deck_.fail(phase.at, variable + " at the final event steers no phase", "give an earlier event's number");
      control.handle = control::SteeringCoefficient{deck_.event_name(*e), channel, static_cast<std::size_t>(n - '1')};
      control.unit = kRadiansPerDegree<double>;
      return true;
    };
    if (polynomial("PITPC", SteeringChannel::pitch) || polynomial("YAWPC", SteeringChannel::yaw) ||
        polynomial("ROLPC", SteeringChannel::roll))
      return control;
    if (variable == "WGTSG" && *e == 0) {
      control.handle = control::LaunchMass{};
      control.unit = UnitConstants{}.kilograms_per_pound_mass;
      return control;
    }
    if (*e == 0)
      if (const std::optional<double LaunchSite<>::*> field =
              deck_start_field(variable, deck_.flag(0, "NPC", 3, 4) == 2)) {
        control.handle = control::Start{*field};
        control.unit = to_si(1.0, find_deck_variable("GENDAT", variable)->dimension, UnitSystem::english);
        return control;
      }
    if (variable == "WJETT" && *e > 0) {
      control.handle = control::JettisonMass{deck_.event_name(*e)};
      control.unit = UnitConstants{}.kilograms_per_pound_mass;
      return control;
    }
    if (variable == "CRITR" && *e > 0) {
      const NamelistValue* criterion = deck_.given(*e, "CRITR");
      const FlightVariableInfo<double>* info =
          criterion ? lookup_flight_variable<double>(criterion->trimmed_text()) : nullptr;
      if (info == nullptr) deck_.fail(phase.at, "event " + deck_.event_name(*e) + " has no criterion", "give CRITR");
      control.handle = control::EndValue{deck_.event_name(*e - 1)};
      control.unit = to_si(1.0, info->dimension, UnitSystem::english);
      return control;
    }
    deck_.fail(name.at,
               "INDVR(" + std::to_string(k) + ") = " + variable + " at event " + deck_.event_name(*e) +
                   " is not a control post run sets yet",
               "use PITPCn, YAWPCn or ROLPCn (a steering coefficient), WGTSG or a start value (ALTITO, "
               "GCLAT, LONG, AZL, the velocity NPC(3) selects) at the first event, WJETT, or CRITR (an "
               "event's VALUE)");
  }

  /// Dependent variable `k`.
  std::pair<Target, DeckQuantity> dependent(int k) const {
    const FlightVariableInfo<double>& info = output(element("DEPVR", k, "the variable's name"), "DEPVR");
    const double offset = to_si(0.0, info.dimension, UnitSystem::english);  // temperatures: degR 0 is not K 0
    const NamelistValue& value = element("DEPVAL", k, "the desired value");
    const NamelistValue& tolerance = element("DEPTL", k, "the tolerance");
    Target target;
    target.variable = std::string(info.name);
    const std::size_t at = event_of(deck_.searched("DEPPH", k));
    target.at = event_point(at);
    target.value = to_si(deck_.number(value), info.dimension, UnitSystem::english);
    target.tolerance =
        to_si(positive(tolerance, DeckReading::indexed("DEPTL", k)), info.dimension, UnitSystem::english) - offset;
    if (const NamelistValue* type = deck_.searched("IDEPVR", k)) {
      const int relation = deck_.whole(*type, DeckReading::indexed("IDEPVR", k));
      if (relation < -1 || relation > 1)
        deck_.fail(type->at, "IDEPVR is -1, 0 or 1", "give 0 (equality), 1 (upper bound) or -1 (lower bound)");
      target.relation = relation == 0 ? Relation::equal : relation > 0 ? Relation::at_most : Relation::at_least;
    }
    const NamelistValue& name = *deck_.searched("DEPVR", k);
    return {target, DeckQuantity{std::string(name.trimmed_text()), deck_.event_name(at), info.dimension}};
  }

  const DeckReading& deck_;
};

}  // namespace detail

/// \brief The search of `deck`'s $SEARCH.
/// \throws DeckError at the first input the run cannot take
inline DeckSearch deck_search(const DeckReading& deck) {
  return detail::DeckSearchReader(deck).read();
}

}  // namespace post
