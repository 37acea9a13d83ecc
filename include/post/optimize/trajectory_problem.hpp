#pragma once
/// \file
/// \brief A trajectory as an `OptimizationModel` (seed, "Targeting and Optimization Input
/// (SEARCH)"): controls are handles onto the phase data, dependent variables and the objective
/// are dictionary variables at events, and a perturbed run restarts from the cached start of the
/// phase its control first acts in.

#include <Eigen/Core>

#include <algorithm>
#include <concepts>
#include <cstddef>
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

  struct Nominal {
    Evaluation evaluation;
    Result result;
  };

  /// A problem refers to its simulator, which must outlive it: a temporary one does not compile.
  TrajectoryProblem(Simulator&& simulator, std::vector<Phase> phases, SearchFormulation formulation,
                    SimulationOptions options = {}) = delete;
  TrajectoryProblem(const Simulator& simulator, std::vector<Phase> phases, SearchFormulation formulation,
                    SimulationOptions options = {})
      : simulator_(simulator),
        phases_(std::move(phases)),
        formulation_(std::move(formulation)),
        handles_(phases_, named_handles(formulation_)),
        options_(options) {
    if (formulation_.controls.empty()) throw InputError("the search has no controls", "give at least one control");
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
  /// from the nominal's start of the phase where `j` first acts, and its objective and dependent
  /// variables equal a full run's to the bit.
  Evaluation evaluate_perturbed(const Nominal& nominal, const Eigen::VectorXd& u, std::size_t j) const {
    return read(fly(u, [&](const Simulator& s) {
      return s.rerun_from(nominal.result, entry_phase(j), apply(u), perturbed_options_);
    }));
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
    require_flown(result, what);
    if (!r.at.event.empty()) {
      std::size_t seen = 0;
      for (const auto& event : result.events) {
        if (event.source.interrupt && event.name == r.at.event && seen++ == r.at.occurrence)
          return event.after.variables.*field;
      }
      throw DomainError("the event '" + r.at.event + "' occurred " + std::to_string(seen) + " times, so " + what +
                            " (at its occurrence " + std::to_string(r.at.occurrence) + ") is not reached",
                        "check the event's criterion and values, or read an occurrence that happens");
    }
    if (!r.phase) return result.final.variables.*field;
    if (*r.phase >= result.phase_starts.size()) {
      throw DomainError(
          "the event starting phase " + phases_[*r.phase].name + ", where " + what + " is read, did not occur",
          "check the phases' end criteria");
    }
    return result.phase_starts[*r.phase].variables.*field;
  }

  /// The controls' handles, each named "the control NAME".
  static std::vector<NamedHandle> named_handles(const SearchFormulation& formulation) {
    std::vector<NamedHandle> handles;
    for (const Control& c : formulation.controls)
      handles.push_back({"the control " + c.name, c.handle});
    return handles;
  }

 private:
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
    double best = sense * (result.phase_starts[from].variables.*r.field);
    for (std::size_t i = first; i < end; ++i) {
      const double y = sense * (samples[i].variables.*r.field);
      best = std::max(best, y);
      if (i == first || i + 1 >= end) continue;
      const double t0 = samples[i - 1].variables.time, t1 = samples[i].variables.time;
      const double t2 = samples[i + 1].variables.time;
      const double y0 = sense * (samples[i - 1].variables.*r.field), y2 = sense * (samples[i + 1].variables.*r.field);
      if (!(t0 < t1 && t1 < t2) || !(y >= y0 && y >= y2)) continue;
      // p(t) = y + b (t - t1) + c/2 (t - t1)^2 through the three points; its vertex y - b^2/(2c).
      const double h0 = t1 - t0, h1 = t2 - t1, s0 = (y - y0) / h0, s1 = (y2 - y) / h1;
      const double b = (s0 * h1 + s1 * h0) / (h0 + h1), c = 2.0 * (s1 - s0) / (h0 + h1);
      if (c < 0.0) best = std::max(best, y - b * b / (2.0 * c));
    }
    return sense * best;
  }

  /// (The samples compute the orbit variables when one is read.)
  Reader reader(const std::string& variable, const EventPoint& at) {
    const FlightVariableInfo<double>& info = find_flight_variable(variable);
    options_.orbit_variables = options_.orbit_variables || info.orbit;
    if (!at.phase.empty() && !at.event.empty()) {
      throw InputError(variable + " is read at phase '" + at.phase + "' and at event '" + at.event + "'",
                       "give EventPoint a phase or an event, not both");
    }
    if (!at.event.empty()) require_interrupt(at.event, variable);
    return {info.field, at.phase.empty() ? std::nullopt : std::optional<std::size_t>(phase_index(at.phase, variable)),
            at};
  }

  double value(const Result& result, const Reader& r, const std::string& what) const {
    if (!r.span) return read_at(result, r.field, r, what);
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
};

}  // namespace post
