#pragma once
/// \file
/// \brief A trajectory as an `OptimizationModel` (seed, "Targeting and Optimization Input
/// (SEARCH)"): controls are handles onto the phase data, dependent variables and the objective
/// are dictionary or special variables at events, and a perturbed run restarts from the cached
/// start of the phase its control first acts in.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/fwd.hpp"
#include "post/optimize/nonlinear_program.hpp"
#include "post/trajectory/input_handle.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief An independent variable: what it sets, its initial value and perturbation in the
/// user's unit (`unit` SI units each, e.g. kRadiansPerDegree for a rate in deg/s), its scale
/// (the search moves u / scale; default |initial|, or 1000 perturbations for a zero start) and
/// its simple bounds in the user's unit (no search flies it outside them, its perturbed runs
/// included; a search reports the controls at a bound in each iteration's `at_bound`).
struct Control {
  std::string name;
  ControlHandle handle;
  double initial = 0.0;
  double perturbation = 0.0;
  double unit = 1.0;
  std::optional<double> scale;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// \brief Where a dependent variable or the objective is read: the plus side of the start event
/// of phase `phase` (by name); or of occurrence `occurrence` (0 the first) of the interrupt
/// named `event` (a secondary or roving event; a repeating one occurs many times); or, with
/// both empty, the end of the trajectory.
struct EventPoint {
  std::string phase;
  std::string event;
  std::size_t occurrence = 0;
};

/// \brief Where a path constraint holds: from the start of phase `from` to the end of phase `to`
/// (names; empty: the run's first phase, its last).
struct PathSpan {
  std::string from;
  std::string to;
};

/// \brief A dependent variable: a dictionary variable at an event, its relation, value and
/// tolerance (SI). With `over`, a path (functional) inequality constraint instead: the largest
/// value the variable takes over the span for `at_most`, the smallest for `at_least` (a maximum
/// dynamic pressure, a minimum altitude), from the run's samples, each interior extremum refined
/// by the parabola through it and its neighbours.
struct Target {
  std::string variable;
  EventPoint at;
  std::optional<PathSpan> over;
  Relation relation = Relation::equal;
  double value = 0.0;
  double tolerance = 1.0;
};

/// \brief The objective: a dictionary variable at an event, maximized or minimized, with a
/// weight (the search minimizes -weight times a maximized objective).
struct Objective {
  enum class Sense { minimize, maximize };
  std::string variable;
  EventPoint at;
  Sense sense = Sense::minimize;
  double weight = 1.0;
};

/// \brief A special variable (POST's): a name and a function of a run's sample (the dictionary
/// and the integrated state at an event point, or along a path) that targets, path constraints
/// and the objective read by its name as they read a dictionary variable. It is called on the
/// recorded samples after each run, never while integrating, so perturbed runs still restart
/// where their control acts. `Sample` is the simulator's (`Simulator::Sample`).
template <class Sample>
struct SpecialVariable {
  std::string name;
  std::function<double(const Sample&)> value;
};

/// \brief The whole formulation, POST's $SEARCH block.
struct SearchFormulation {
  std::vector<Control> controls;
  std::vector<Target> targets;
  std::optional<Objective> objective;  ///< none: targeting
};

/// \brief The trajectory of `phases` flown by `simulator` (a `PhaseEngine` in double; it must
/// outlive the problem), as a function of the controls.
template <class Simulator>
requires std::same_as<typename Simulator::scalar, double>
class TrajectoryProblem {
 public:
  using Phase = typename Simulator::Phase;
  using Result = typename Simulator::Result;
  using Sample = typename Result::Sample;
  using Special = SpecialVariable<Sample>;

  struct Nominal {
    Evaluation evaluation;
    Result result;
  };

  /// A problem refers to its simulator, which must outlive it: a temporary one does not compile.
  TrajectoryProblem(Simulator&& simulator, std::vector<Phase> phases, SearchFormulation formulation,
                    SimulationOptions options = {}, std::vector<Special> specials = {}) = delete;
  /// The targets and the objective name dictionary variables or the `specials`.
  TrajectoryProblem(const Simulator& simulator, std::vector<Phase> phases, SearchFormulation formulation,
                    SimulationOptions options = {}, std::vector<Special> specials = {})
      : simulator_(simulator),
        phases_(std::move(phases)),
        formulation_(std::move(formulation)),
        handles_(phases_, named_handles(formulation_)),
        options_(options),
        specials_(std::move(specials)) {
    if (formulation_.controls.empty()) throw InputError("the search has no controls", "give at least one control");
    for (std::size_t i = 0; i < specials_.size(); ++i)
      validate_special(i);
    for (std::size_t j = 0; j < formulation_.controls.size(); ++j)
      acts_from_.push_back(handles_.acts_from(j, phases_));
    for (const Control& c : formulation_.controls) {
      if (!(c.perturbation != 0.0) || !std::isfinite(c.perturbation) || !std::isfinite(c.initial) || !(c.unit > 0.0) ||
          (c.scale && !(*c.scale > 0.0))) {
        throw InputError("the control " + c.name +
                             " needs a finite initial value, a non-zero perturbation, and a "
                             "positive unit and scale",
                         "give them in the control's unit");
      }
    }
    for (const Target& t : formulation_.targets) {
      specs_.push_back({t.variable + (t.over ? describe(*t.over) : describe(t.at)), t.relation, t.value, t.tolerance});
      specs_.back().validate();
      readers_.push_back(t.over ? path_reader(t) : reader(t.variable, t.at));
    }
    if (formulation_.objective) {
      if (!(formulation_.objective->weight > 0.0 && std::isfinite(formulation_.objective->weight))) {
        throw InputError("the objective's weight is " + std::to_string(formulation_.objective->weight),
                         "give a finite weight > 0");
      }
      objective_reader_ = reader(formulation_.objective->variable, formulation_.objective->at);
    }
    // A perturbed run is read at events only, unless a path constraint reads its samples: it
    // stores no samples between events (storing them cost more than a run's arithmetic when two
    // threads fly perturbed runs: each grows a buffer mapped afresh, page faults serialize them).
    perturbed_options_ = options_;
    if (std::none_of(readers_.begin(), readers_.end(), [](const Reader& r) { return r.span.has_value(); }))
      perturbed_options_.sample_interval = std::numeric_limits<double>::max();
    // Check that every handle can be applied to these phases, and the start made.
    apply(initial());
    if (handles_.moves_start()) site(initial()).validate();
  }

  std::size_t control_count() const { return formulation_.controls.size(); }
  std::string control_name(std::size_t j) const { return formulation_.controls[j].name; }
  Eigen::VectorXd initial() const {
    return column([](const Control& c) { return c.initial; });
  }
  Eigen::VectorXd perturbations() const {
    return column([](const Control& c) { return c.perturbation; });
  }
  Eigen::VectorXd lower_bounds() const {
    return column([](const Control& c) { return c.lower; });
  }
  Eigen::VectorXd upper_bounds() const {
    return column([](const Control& c) { return c.upper; });
  }
  Eigen::VectorXd scales() const {
    return column([](const Control& c) {
      return c.scale ? *c.scale : (c.initial != 0.0 ? std::abs(c.initial) : 1000.0 * std::abs(c.perturbation));
    });
  }
  double objective_weight() const {
    if (!formulation_.objective) return 0.0;
    const double sign = formulation_.objective->sense == Objective::Sense::maximize ? -1.0 : 1.0;
    return sign * formulation_.objective->weight;
  }
  const std::vector<ConstraintSpec>& constraints() const { return specs_; }
  /// The phase (index) where control `j` first acts: perturbed runs restart there.
  std::size_t entry_phase(std::size_t j) const { return handles_.entry_phase(j); }
  const std::vector<Phase>& phases() const { return phases_; }
  const Simulator& simulator() const { return simulator_; }

  /// The phases with the controls `u` (user units) applied, each to the phase it enters.
  std::vector<Phase> apply(const Eigen::VectorXd& u) const { return handles_.apply(phases_, si(u)); }

  Nominal evaluate(const Eigen::VectorXd& u) const {
    Result result = fly(u, [&](const Simulator& s) { return s.run(apply(u), options_); });
    Evaluation evaluation = read(result);
    return {std::move(evaluation), std::move(result)};
  }

  /// The run at `u`, which differs from the nominal's controls in control `j` only: it restarts
  /// from the nominal's start of phase `restart_phase(nominal.result, j)`, and its objective and
  /// dependent variables equal a full run's to the bit.
  Evaluation evaluate_perturbed(const Nominal& nominal, const Eigen::VectorXd& u, std::size_t j) const {
    return read(fly(u, [&](const Simulator& s) {
      return s.rerun_from(nominal.result, restart_phase(nominal.result, j), apply(u), perturbed_options_);
    }));
  }

  /// The phase a run that changes control `j` only restarts at from `nominal`: its entry phase,
  /// or for a value of a steering table in time the first phase after those that were done
  /// evaluating before the value acts (`InputHandles::acts_from`, `SimulationResult::phase_reach`).
  std::size_t restart_phase(const Result& nominal, std::size_t j) const {
    std::size_t k = entry_phase(j);
    const std::optional<double>& from = acts_from_[j];
    if (!from) return k;
    while (k + 1 < nominal.phase_starts.size() && nominal.phase_reach[k] < *from)
      ++k;
    return k;
  }

  /// The start with the `control::Start` controls of `u` applied.
  LaunchSite<> site(const Eigen::VectorXd& u) const { return handles_.site(simulator_.site(), si(u)); }

  /// The objective and dependent variables of a flown trajectory.
  Evaluation read(const Result& result) const {
    Evaluation e;
    e.dependent.resize(static_cast<Eigen::Index>(readers_.size()));
    for (std::size_t i = 0; i < readers_.size(); ++i)
      e.dependent[static_cast<Eigen::Index>(i)] = value(result, readers_[i], specs_[i].name);
    if (objective_reader_) e.objective = value(result, *objective_reader_, "the objective");
    return e;
  }

 protected:
  /// A dictionary variable at an event: the field, and the phase whose start it is or the
  /// interrupt (none of them: the end).
  struct Reader {
    FlightVariable<double> field;
    std::optional<std::size_t> phase;
    EventPoint at;
    /// A path constraint's phases (first, last) and whether it takes the maximum.
    std::optional<std::pair<std::size_t, std::size_t>> span;
    bool maximum = false;
    std::optional<std::size_t> special;  ///< a special variable instead of `field`
  };

  /// Throws `DomainError` naming `what` when `result` stopped before its end.
  template <class AnyResult>
  static void require_flown(const AnyResult& result, const std::string& what) {
    if (!result.termination.empty()) {
      throw DomainError("the trajectory stopped early (" + result.termination + "), so " + what + " is not reached",
                        "bring the controls back into a range where the trajectory flies to its end");
    }
  }

  /// The value of `field` at `r`'s event point of `result`, a run in any scalar (`field` of its
  /// dictionary); not for path constraints.
  template <class AnyResult, class Field>
  auto read_at(const AnyResult& result, Field field, const Reader& r, const std::string& what) const {
    return sample_at(result, r, what).variables.*field;
  }

 private:
  /// The sample at `r`'s event point of `result`.
  template <class AnyResult>
  const typename AnyResult::Sample& sample_at(const AnyResult& result, const Reader& r, const std::string& what) const {
    require_flown(result, what);
    if (!r.at.event.empty()) {
      std::size_t seen = 0;
      for (const auto& event : result.events) {
        if (event.source.interrupt && event.name == r.at.event && seen++ == r.at.occurrence) return event.after;
      }
      throw DomainError("the event '" + r.at.event + "' occurred " + std::to_string(seen) + " times, so " + what +
                            " (at its occurrence " + std::to_string(r.at.occurrence) + ") is not reached",
                        "check the event's criterion and values, or read an occurrence that happens");
    }
    if (!r.phase) return result.final;
    if (*r.phase >= result.phase_starts.size()) {
      throw DomainError(
          "the event starting phase " + phases_[*r.phase].name + ", where " + what + " is read, did not occur",
          "check the phases' end criteria");
    }
    return result.phase_starts[*r.phase];
  }

 protected:
  /// The controls' handles, each named "the control NAME".
  static std::vector<NamedHandle> named_handles(const SearchFormulation& formulation) {
    std::vector<NamedHandle> handles;
    for (const Control& c : formulation.controls)
      handles.push_back({"the control " + c.name, c.handle});
    return handles;
  }

 private:
  /// Throws `InputError` for special variable `i` without a name or a function, with the name of
  /// a dictionary variable (which it would hide) or of another special variable.
  void validate_special(std::size_t i) const {
    const Special& v = specials_[i];
    if (v.name.empty() || !v.value) {
      throw InputError(
          "special variable " + std::to_string(i + 1) + (v.name.empty() ? " has no name" : " has no function"),
          "give each special variable a name and a function of the sample");
    }
    if (lookup_flight_variable<double>(v.name)) {
      throw InputError("the special variable '" + v.name + "' has the name of a dictionary variable",
                       "give it a name of its own");
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (specials_[k].name == v.name) {
        throw InputError("two special variables are named '" + v.name + "'", "give each its own name");
      }
    }
  }

  /// Special variable `i` of `sample`, refused when not finite.
  double special_value(std::size_t i, const Sample& sample, const std::string& what) const {
    const double y = specials_[i].value(sample);
    if (!std::isfinite(y)) {
      ErrorLocation where;
      where.time = sample.variables.time;
      throw DomainError(
          "the special variable '" + specials_[i].name + "' is " + std::to_string(y) + " where " + what + " reads it",
          "make its function finite over the trajectory", where);
    }
    return y;
  }

  /// The value `r` reads of `sample`: its dictionary variable or special variable.
  double value_of(const Reader& r, const Sample& sample, const std::string& what) const {
    return r.special ? special_value(*r.special, sample, what) : sample.variables.*r.field;
  }

  /// A path constraint's reader: its span's phases, in order, and its extremum.
  Reader path_reader(const Target& t) {
    const std::string what = "the path constraint on " + t.variable;
    if (t.relation == Relation::equal) {
      throw InputError(what + " is an equality", "give a path constraint Relation::at_most or at_least");
    }
    if (!t.at.phase.empty() || !t.at.event.empty()) {
      throw InputError(what + " is read at an event and over a span", "give a Target `at` or `over`, not both");
    }
    Reader r = reader(t.variable, {});
    const std::size_t from = t.over->from.empty() ? 0 : phase_index(t.over->from, what);
    const std::size_t to = t.over->to.empty() ? phases_.size() - 1 : phase_index(t.over->to, what);
    if (to < from) {
      throw InputError(what + " spans from phase '" + t.over->from + "' back to the earlier phase '" + t.over->to + "'",
                       "give the span's phases in flight order");
    }
    r.span = {from, to};
    r.maximum = t.relation == Relation::at_most;
    return r;
  }

  /// The extremum of `r`'s variable over its span of `result`: the phases' start samples and
  /// their steps' samples, an interior extremum refined by the parabola through it and its two
  /// neighbours when they are spaced in time (seed: functional inequality constraints).
  double path_extremum(const Result& result, const Reader& r, const std::string& what) const {
    const auto [from, to] = *r.span;
    if (to >= result.phase_starts.size()) {
      throw DomainError("the phase " + phases_[to].name + ", where " + what + " ends, did not start",
                        "check the phases' end criteria");
    }
    const double sense = r.maximum ? 1.0 : -1.0;
    const auto& samples = result.samples;
    const std::size_t first = result.phase_sample[from];
    const std::size_t end = to + 1 < result.phase_sample.size() ? result.phase_sample[to + 1] : samples.size();
    const auto at = [&](const Sample& sample) { return sense * value_of(r, sample, what); };
    double best = at(result.phase_starts[from]);
    std::vector<double> y(end - std::min(first, end));
    for (std::size_t i = first; i < end; ++i)
      y[i - first] = at(samples[i]);
    for (std::size_t i = first; i < end; ++i) {
      const double y1 = y[i - first];
      best = std::max(best, y1);
      if (i == first || i + 1 >= end) continue;
      const double t0 = samples[i - 1].variables.time, t1 = samples[i].variables.time;
      const double t2 = samples[i + 1].variables.time;
      const double y0 = y[i - 1 - first], y2 = y[i + 1 - first];
      if (!(t0 < t1 && t1 < t2) || !(y1 >= y0 && y1 >= y2)) continue;
      // p(t) = y1 + b (t - t1) + c/2 (t - t1)^2 through the three points; its vertex y1 - b^2/(2c).
      const double h0 = t1 - t0, h1 = t2 - t1, s0 = (y1 - y0) / h0, s1 = (y2 - y1) / h1;
      const double b = (s0 * h1 + s1 * h0) / (h0 + h1), c = 2.0 * (s1 - s0) / (h0 + h1);
      if (c < 0.0) best = std::max(best, y1 - b * b / (2.0 * c));
    }
    return sense * best;
  }

  /// (The samples compute the orbit variables when one is read, or when a special variable is:
  /// its function may read them.)
  Reader reader(const std::string& variable, const EventPoint& at) {
    if (!at.phase.empty() && !at.event.empty()) {
      throw InputError(variable + " is read at phase '" + at.phase + "' and at event '" + at.event + "'",
                       "give EventPoint a phase or an event, not both");
    }
    if (!at.event.empty()) require_interrupt(at.event, variable);
    Reader r{nullptr, at.phase.empty() ? std::nullopt : std::optional<std::size_t>(phase_index(at.phase, variable)),
             at};
    for (std::size_t i = 0; i < specials_.size(); ++i)
      if (specials_[i].name == variable) r.special = i;
    if (r.special) {
      options_.orbit_variables = true;
    } else if (!specials_.empty() && !lookup_flight_variable<double>(variable)) {
      std::string names;
      for (const Special& v : specials_)
        names += (names.empty() ? "" : ", ") + v.name;
      throw InputError(
          "unknown variable '" + variable + "'",
          "name a special variable (" + names + ") or a dictionary variable ('post variables' lists them)");
    } else {
      const FlightVariableInfo<double>& info = find_flight_variable(variable);
      options_.orbit_variables = options_.orbit_variables || info.orbit;
      r.field = info.field;
    }
    return r;
  }

  double value(const Result& result, const Reader& r, const std::string& what) const {
    if (!r.span) return value_of(r, sample_at(result, r, what), what);
    require_flown(result, what);
    return path_extremum(result, r, what);
  }

  static std::string describe(const PathSpan& over) {
    return " over " + (over.from.empty() ? std::string("the start") : over.from) + " to " +
           (over.to.empty() ? std::string("the end") : over.to);
  }
  static std::string describe(const EventPoint& at) {
    if (!at.event.empty()) return " at " + at.event + " (" + std::to_string(at.occurrence) + ")";
    return at.phase.empty() ? " at the end" : " at " + at.phase;
  }

  void require_interrupt(const std::string& name, const std::string& what) const {
    for (const Phase& phase : phases_)
      for (const auto& event : phase.interrupts)
        if (event.name == name) return;
    throw InputError("there is no interrupt event named '" + name + "' (used by " + what + ")",
                     "name one of the phases' interrupts");
  }

  std::size_t phase_index(const std::string& name, const std::string& what) const {
    for (std::size_t k = 0; k < phases_.size(); ++k)
      if (phases_[k].name == name) return k;
    throw InputError("there is no phase named '" + name + "' (used by " + what + ")", "name one of the phases");
  }

  /// Control j's value of `u` in SI units.
  auto si(const Eigen::VectorXd& u) const {
    return [&](std::size_t j) { return u[static_cast<Eigen::Index>(j)] * formulation_.controls[j].unit; };
  }

  template <class F>
  Eigen::VectorXd column(const F& f) const {
    Eigen::VectorXd v(static_cast<Eigen::Index>(formulation_.controls.size()));
    for (std::size_t j = 0; j < formulation_.controls.size(); ++j)
      v[static_cast<Eigen::Index>(j)] = f(formulation_.controls[j]);
    return v;
  }

  /// `flight(simulator)` on the simulator, or, when controls move the start, on a copy from there.
  template <class Flight>
  Result fly(const Eigen::VectorXd& u, const Flight& flight) const {
    if (!handles_.moves_start()) return flight(simulator_);
    return flight(simulator_.with_site(site(u)));
  }

 protected:
  const Simulator& simulator_;
  std::vector<Phase> phases_;
  SearchFormulation formulation_;
  InputHandles<Phase> handles_;
  SimulationOptions options_;
  SimulationOptions perturbed_options_;
  std::vector<ConstraintSpec> specs_;
  std::vector<Reader> readers_;
  std::optional<Reader> objective_reader_;
  std::vector<Special> specials_;
  /// Per control, the time before which it changes nothing, where the phases tell it (the
  /// controls write values, never the tables' breakpoints, so it is found once).
  std::vector<std::optional<double>> acts_from_;
};

}  // namespace post
