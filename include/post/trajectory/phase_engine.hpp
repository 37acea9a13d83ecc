#pragma once
/// \file
/// \brief The phase engine (seed, "Trajectory Simulation"): a trajectory flown phase by phase
/// between events, for any `Dynamics`. Each phase ends at its primary event; secondary and roving
/// events (`InterruptEvent`) interrupt it, apply their changes and let it go on. Events at one
/// instant occur primary first, then the interrupts that are met, in the order they were armed.
/// Both sides of every event are recorded, and a run restarts from any phase to the last bit.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/one_of.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/dynamics/concepts.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/trajectory/leg.hpp"
#include "post/trajectory/leg_integrators.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/phase_setup.hpp"
#include "post/trajectory/phase_validation.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/steering.hpp"
#include "post/vehicle/velocity_losses.hpp"

namespace post {

/// \brief Flies phases (`PhaseInput`) with the equations of motion `D`, which it is constructed
/// from (its constructor's arguments are the dynamics'). The members that fly are defined out of
/// the class, so that a program may compile them once: `template class post::PhaseEngine<D>;` in
/// one file and `extern template class post::PhaseEngine<D>;` where it is used.
template <Dynamics D>
class PhaseEngine {
 public:
  using dynamics_type = D;
  using scalar = typename D::scalar;
  using State = typename D::State;
  using models = typename D::models;
  /// The input of a phase.
  using Phase = PhaseInput<scalar, models>;
  /// The data in force, as the dynamics read it.
  using PhaseData = typename D::Data;
  using Result = SimulationResult<scalar, State>;
  /// The smooth piece of the right-hand side (`Dynamics::piece`).
  using Piece = decltype(std::declval<const D&>().piece(std::declval<const PhaseData&>(), std::declval<const scalar&>(),
                                                        std::declval<const State&>()));

  template <class... Args>
  requires std::constructible_from<D, Args...>
  explicit(sizeof...(Args) == 1) PhaseEngine(Args&&... args) : dynamics_(std::forward<Args>(args)...) {}

  const D& dynamics() const { return dynamics_; }
  const LaunchSite<scalar>& site() const { return dynamics_.site(); }

  /// \brief The same engine starting from `site` (the optimizer's controls on the initial state).
  PhaseEngine with_site(const LaunchSite<scalar>& site) const { return PhaseEngine(dynamics_.with_site(site)); }

  /// \brief The same engine with user guidance `guidance`, which steers the phases whose
  /// `PhaseInput::guidance` mode is nonzero.
  template <class Guidance>
  requires requires(const D& d, Guidance g) { d.with_guidance(std::move(g)); }
  auto with_guidance(Guidance guidance) const {
    return PhaseEngine<decltype(dynamics_.with_guidance(std::move(guidance)))>(
        dynamics_.with_guidance(std::move(guidance)));
  }

  /// \brief The state at the start with mass `mass` (kg).
  State initial_state(const scalar& mass) const { return dynamics_.initial_state(mass); }

  /// \brief The phase data in force at the start of a run whose first phase is `input`, and the
  /// initial state in `x`: what `derivative` needs to drive another integrator.
  PhaseData first_phase(const Phase& input, State& x) const;

  /// \brief Runs `phases` in order from the start. The first phase must give a stage.
  Result run(const std::vector<Phase>& phases, const SimulationOptions& options = {}) const;

  /// \brief Reruns from the start of phase `k` of `previous`, a run of the same phases before
  /// `k` (phase `k` and later may differ): the phase data in force and the armed events are
  /// rebuilt by replaying the recorded events, and the trajectory before phase `k` is copied.
  /// The result equals a full `run(phases)` to the last bit, at the cost of the phases from `k` on.
  Result rerun_from(const Result& previous, std::size_t k, const std::vector<Phase>& phases,
                    const SimulationOptions& options = {}) const;

  /// \brief Which smooth piece of the right-hand side (t, x) lies in (`Dynamics::piece`).
  Piece piece(const PhaseData& active, const scalar& t, const State& x) const { return dynamics_.piece(active, t, x); }

  /// \brief The right-hand side at (t, x) under `active`.
  State derivative(const PhaseData& active, const scalar& t, const State& x) const {
    return dynamics_.derivative(active, t, x);
  }
  /// \brief The same, filling the dictionary `out`.
  State derivative(const PhaseData& active, const scalar& t, const State& x, FlightVariables<scalar>* out) const {
    return dynamics_.derivative(active, t, x, out);
  }

 private:
  using T = scalar;
  using Sample = TrajectorySample<T, State>;

  /// An interrupt being monitored: which one, its next value, its criterion, its distance
  /// (criterion minus value) at the current point, and when it last occurred (a repeating
  /// event's next value is not met again at that instant).
  struct ArmedEvent {
    std::size_t phase = 0;
    std::size_t index = 0;
    std::size_t next = 0;
    const FlightVariableInfo<T>* criterion = nullptr;
    T distance{};
    T occurred_at = T(std::numeric_limits<double>::quiet_NaN());
  };

  /// Where a run is: the data in force, the time, the state, the armed interrupts, and the
  /// criteria of the leg in flight (kept to reuse their storage).
  struct Run {
    PhaseData active;
    LegSettings<T, models> leg;
    T t{};
    State x;
    std::vector<ArmedEvent> armed;
    std::vector<Crossing<T>> criteria;
  };

  void apply(const Phase& input, const EndCriterion<T>& end, Run& run, bool first) const;
  void start_body_rates(const Phase& input, bool first, bool was_by_rates, const FlightVariables<T>& previous,
                        Run& run) const;
  /// The stage's propellant is gone at `run`'s point (to within the event tolerance): the mass
  /// becomes the structure's and the engines stop.
  static void deplete(Run& run) {
    run.x.mass = run.active.stage.structure_mass;
    detail::cut_engines(run.active);
  }
  void fly(const std::vector<Phase>& phases, std::size_t k, const SimulationOptions& options, Result& result,
           Run& run) const;
  void start_phase(const std::vector<Phase>& phases, std::size_t k, Result& result, Run& run) const;
  void begin_phase(const std::vector<Phase>& phases, std::size_t k, Run& run) const;
  void begin_interrupt(const std::vector<Phase>& phases, std::size_t k, const EventSource& source, Run& run) const;
  template <class Begin>
  void replay(const std::vector<Phase>& phases, std::size_t k, Run& run, const Begin& begin) const;
  void fire_interrupt(const std::vector<Phase>& phases, std::size_t k, std::size_t armed, Run& run, Result& result,
                      Sample before) const;
  void fire_met_interrupts(const std::vector<Phase>& phases, std::size_t k, const SimulationOptions& options, Run& run,
                           Result& result, FlightVariables<T>& now) const;
  std::optional<double> fly_phase(const std::vector<Phase>& phases, std::size_t k, const SimulationOptions& options,
                                  Run& run, Result& result) const;

  FlightVariables<T> variables(const PhaseData& active, const T& t, const State& x) const {
    FlightVariables<T> v;
    dynamics_.derivative(active, t, x, &v);
    return v;
  }
  Sample sample(const PhaseData& active, const T& t, const State& x) const { return {variables(active, t, x), x}; }

  static std::string phase_name(const std::vector<Phase>& phases, std::size_t k) {
    return phases[k].name.empty() ? std::to_string(k + 1) : phases[k].name;
  }
  static std::string describe(const std::string& variable, const T& value) {
    std::ostringstream text;
    text << variable << " = " << value;
    return text.str();
  }
  static const InterruptEvent<T, models>& interrupt(const std::vector<Phase>& phases, const ArmedEvent& a) {
    return phases[a.phase].interrupts[a.index];
  }
  static const T& value(const std::vector<Phase>& phases, const ArmedEvent& a) {
    return interrupt(phases, a).values[a.next];
  }

  D dynamics_;
};

template <Dynamics D>
auto PhaseEngine<D>::first_phase(const Phase& input, State& x) const -> PhaseData {
  Run run;
  apply(input, input.end, run, true);
  x = run.x;
  return run.active;
}

template <Dynamics D>
auto PhaseEngine<D>::run(const std::vector<Phase>& phases, const SimulationOptions& options) const -> Result {
  if (phases.empty()) throw InputError("there are no phases to fly", "give at least one phase");
  require_distinct_names(phases);
  options.validate();
  Result result;
  Run run;
  run.active.records_orbit = options.orbit_variables || criteria_read_orbit(phases);
  fly(phases, 0, options, result, run);
  return result;
}

template <Dynamics D>
auto PhaseEngine<D>::rerun_from(const Result& previous, std::size_t k, const std::vector<Phase>& phases,
                                const SimulationOptions& options) const -> Result {
  if (k == 0) return run(phases, options);
  require_distinct_names(phases);
  options.validate();
  if (!(k < phases.size() && k < previous.phase_starts.size())) {
    throw InputError("cannot restart at phase " + std::to_string(k + 1) + ": the previous run has " +
                         std::to_string(previous.phase_starts.size()) + " phase starts and there are " +
                         std::to_string(phases.size()) + " phases",
                     "restart at a phase that both runs reach");
  }
  if (!(previous.phase_sample[k] <= previous.samples.size())) {
    throw InputError("cannot restart at phase " + std::to_string(k + 1) + ": the previous run's samples were dropped",
                     "restart from a run recorded whole (RunRecording::everything)");
  }
  const auto first = [](const auto& items, std::size_t n) {
    return std::decay_t<decltype(items)>(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(n));
  };
  const std::size_t start_event = previous.phase_event[k];
  Result result;
  result.samples = first(previous.samples, previous.phase_sample[k]);
  result.events = first(previous.events, start_event);
  result.phase_starts = first(previous.phase_starts, k);
  result.phase_sample = first(previous.phase_sample, k);
  result.phase_event = first(previous.phase_event, k);
  result.phase_names = first(previous.phase_names, k);
  result.phase_evaluations = first(previous.phase_evaluations, k);
  result.phase_reach = first(previous.phase_reach, k);
  Run run;
  run.active.records_orbit = options.orbit_variables || criteria_read_orbit(phases);
  std::size_t current = 0;
  replay(phases, 0, run, [&] { begin_phase(phases, 0, run); });
  for (std::size_t e = 0; e < start_event; ++e) {
    const auto& record = previous.events[e];
    run.x = record.before.state;
    run.t = record.before.variables.time;
    if (record.source.depletion) {
      deplete(run);
    } else if (record.source.interrupt) {
      replay(phases, current, run, [&] { begin_interrupt(phases, current, record.source, run); });
    } else {
      current = record.source.phase;
      replay(phases, current, run, [&] { begin_phase(phases, current, run); });
    }
  }
  run.x = previous.events[start_event].before.state;
  run.t = previous.events[start_event].before.variables.time;
  fly(phases, k, options, result, run);
  return result;
}

/// Applies an event's `input` (a phase's, or an interrupt's changes) at `run`'s point, with
/// `end` the criterion of the phase's end (for piecewise-linear steering).
template <Dynamics D>
void PhaseEngine<D>::apply(const Phase& input, const EndCriterion<T>& end, Run& run, bool first) const {
  if (first) {
    if (!input.stage)
      throw InputError("the first phase gives no stage", "give the first phase a Stage (masses, engines)");
    run.x = dynamics_.initial_state(T(input.stage->structure_mass + input.stage->propellant_mass));
    if constexpr (requires { dynamics_.start_time(); }) run.t = dynamics_.start_time();
  }
  // The variables at the end of what went before, from which the new data carry on.
  const FlightVariables<T> previous = first ? FlightVariables<T>{} : variables(run.active, run.t, run.x);
  const Vector3<Eci, T> velocity_before = run.x.velocity;
  const T impulses_before = run.active.impulsive_delta_v;
  const bool was_by_rates = !first && run.active.attitude == AttitudeAngles::body_rates;
  apply_phase_input(input, end, run.active, run.leg, run.t, run.x, first, previous.propellant_consumed,
                    D::steers_attitude, D::has_guidance);
  if constexpr (requires { run.x.losses.ideal_velocity; }) {
    if (input.impulse) {
      run.x.losses = after_impulse(run.x.losses, T(run.active.impulsive_delta_v - impulses_before), run.x.position,
                                   velocity_before, run.x.velocity, dynamics_.planet().rotation_rate);
    }
  }
  run.x = dynamics_.at_event(run.x);
  if constexpr (requires { dynamics_.check_phase(run.active); }) dynamics_.check_phase(run.active);
  start_body_rates(input, first, was_by_rates, previous, run);
  if constexpr (D::steers_attitude) {
    FlightVariables<T> start;
    dynamics_.variables_before_attitude(run.active, run.t, run.x, start);
    // Laws carry on from the angles at the event; body rates from those of a body-rate phase
    // before, else from rest.
    std::array<T, 3> carried{previous.roll, previous.yaw, previous.pitch};
    if (run.active.attitude == AttitudeAngles::body_rates) {
      carried = was_by_rates
                    ? std::array<T, 3>{previous.body_roll_rate, previous.body_yaw_rate, previous.body_pitch_rate}
                    : std::array<T, 3>{};
    }
    resolve_steering(input, end, run.active, start, carried);
  }
  run.active.reads = dictionary_reads(run.active, D::has_guidance && run.active.guidance_mode != 0);
}

/// Starts the attitude quaternion of a phase that steers by body rates (its data in `run`): from
/// the input's `body_attitude`, else, unless the phase before steered by body rates too, from the
/// attitude in force at the event (`previous`, the variables before it). The first phase has no
/// attitude before it and must give one.
template <Dynamics D>
void PhaseEngine<D>::start_body_rates(const Phase& input, bool first, bool was_by_rates,
                                      const FlightVariables<T>& previous, Run& run) const {
  using std::isfinite;
  const bool by_rates = run.active.attitude == AttitudeAngles::body_rates;
  if (input.body_attitude && !by_rates) {
    throw InputError("the phase gives a body attitude, but it does not steer by body rates",
                     "give body_attitude only to a 3DOF phase that steers by body rates "
                     "(attitude = AttitudeAngles::body_rates)");
  }
  if (!by_rates || (was_by_rates && !input.body_attitude)) return;
  if constexpr (requires(const Rotation<Body, Eci, T>& C) { dynamics_.with_attitude(run.x, C); }) {
    Rotation<Body, Eci, T> C_body_eci;
    if (const auto& given = input.body_attitude) {
      if (!(isfinite(given->roll) && isfinite(given->yaw) && isfinite(given->pitch))) {
        std::ostringstream problem;
        problem << "the body attitude (roll " << given->roll << ", yaw " << given->yaw << ", pitch " << given->pitch
                << " rad) is not finite";
        throw InputError(problem.str(), "give finite inertial Euler angles from the launch frame, rad");
      }
      C_body_eci = body_from_eci(given->roll, given->yaw, given->pitch, dynamics_.environment().launch_frame());
    } else if (first) {
      throw InputError("the first phase steers by body rates and gives no attitude to start from",
                       "give the phase its body_attitude (inertial Euler angles from the launch frame)");
    } else {
      C_body_eci = Quaternion<Body, Eci, T>(previous.quaternion_0, previous.quaternion_1, previous.quaternion_2,
                                            previous.quaternion_3)
                       .to_rotation();
    }
    run.x = dynamics_.with_attitude(run.x, C_body_eci);
  } else {
    throw InputError(
        "the phase steers by body rates, but these dynamics do not integrate an attitude from them",
        "steer by body rates in a 3DOF simulator whose model set lists IntegratedOutputs<BodyRateAttitude>");
  }
}

/// Flies phases `k` on from `run` (the data of phase k - 1 in force at its end).
template <Dynamics D>
void PhaseEngine<D>::fly(const std::vector<Phase>& phases, std::size_t k, const SimulationOptions& options,
                         Result& result, Run& run) const {
  for (; k < phases.size(); ++k) {
    ErrorLocation where;
    where.phase = phase_name(phases, k);
    try {
      start_phase(phases, k, result, run);
      if (const std::optional<double> bound = fly_phase(phases, k, options, run, result)) {
        std::ostringstream reason;
        reason << "the altitude reached its " << (*bound == options.min_altitude ? "lower" : "upper") << " bound of "
               << *bound << " m" << (*bound == SimulationOptions{}.min_altitude ? " (the surface: impact)" : "")
               << " in phase " << where.phase << " at t = " << run.t << " s";
        result.termination = reason.str();
        break;
      }
    } catch (Error& error) {
      if (!error.where().time) where.time = to_double(run.t);
      where.event = describe(phases[k].end.variable, phases[k].end.value);
      error.locate(where);
      throw;
    }
  }
  result.final = result.samples.back();
}

/// Records the start event of phase `k` (its minus and plus sides) and begins the phase.
template <Dynamics D>
void PhaseEngine<D>::start_phase(const std::vector<Phase>& phases, std::size_t k, Result& result, Run& run) const {
  const bool first = k == 0;
  Sample before;
  if (!first) before = sample(run.active, run.t, run.x);
  begin_phase(phases, k, run);
  const Sample after = sample(run.active, run.t, run.x);
  if (first) result.samples.push_back(after);
  result.phase_event.push_back(result.events.size());
  if (!first) result.events.push_back({phase_name(phases, k), {k}, before, after});
  result.phase_starts.push_back(after);
  result.phase_sample.push_back(result.samples.size());
  result.phase_names.push_back(phase_name(phases, k));
  result.phase_evaluations.push_back(0);
  result.phase_reach.push_back(to_double(run.t));
}

/// Applies phase `k`'s input, cancels the secondary events of the phase before and arms the
/// phase's interrupts.
template <Dynamics D>
void PhaseEngine<D>::begin_phase(const std::vector<Phase>& phases, std::size_t k, Run& run) const {
  const Phase& input = phases[k];
  apply(input, input.end, run, k == 0);
  std::erase_if(run.armed, [&](const ArmedEvent& a) { return interrupt(phases, a).kind == EventKind::secondary; });
  for (std::size_t i = 0; i < input.interrupts.size(); ++i) {
    run.armed.push_back({k, i, 0, &validated_interrupt(input.interrupts[i], run.t)});
    run.active.computes_load_rate = run.active.computes_load_rate || is_load_rate<T>(input.interrupts[i].variable);
  }
}

/// Applies the interrupt `source` in phase `k` and updates the armed events: a secondary event
/// cancels itself and the phase's secondary events listed before it; a roving event moves to
/// its next value or, after its last, is done.
template <Dynamics D>
void PhaseEngine<D>::begin_interrupt(const std::vector<Phase>& phases, std::size_t k, const EventSource& source,
                                     Run& run) const {
  if (!(source.phase < phases.size() && *source.interrupt < phases[source.phase].interrupts.size())) {
    throw InputError(
        "the previous run applied interrupt " + std::to_string(*source.interrupt + 1) + " of phase " +
            (source.phase < phases.size() ? phase_name(phases, source.phase) : std::to_string(source.phase + 1)) +
            ", which the phases given do not have",
        "restart a run only from a run of the same phases before the restart");
  }
  const InterruptEvent<T, models>& event = phases[source.phase].interrupts[*source.interrupt];
  const auto is_source = [&](const ArmedEvent& a) { return a.phase == source.phase && a.index == *source.interrupt; };
  if (event.kind == EventKind::secondary) {
    std::erase_if(run.armed, [&](const ArmedEvent& a) {
      return a.phase == source.phase && a.index <= *source.interrupt &&
             interrupt(phases, a).kind == EventKind::secondary;
    });
  } else {
    const auto armed = std::find_if(run.armed.begin(), run.armed.end(), is_source);
    if (armed == run.armed.end()) {
      throw InputError("the interrupt '" + event.name + "' is not armed here",
                       "restart a run only from a run of the same phases");
    }
    armed->occurred_at = run.t;
    if (++armed->next == event.values.size()) run.armed.erase(armed);
  }
  apply(event.changes, phases[k].end, run, false);
}

/// Runs `begin` (an event's changes) in a replay, locating its errors in phase `k`.
template <Dynamics D>
template <class Begin>
void PhaseEngine<D>::replay(const std::vector<Phase>& phases, std::size_t k, Run& run, const Begin& begin) const {
  try {
    begin();
  } catch (Error& error) {
    ErrorLocation where;
    where.phase = phase_name(phases, k);
    where.time = to_double(run.t);
    error.locate(where);
    throw;
  }
}

/// Records interrupt `armed` (an index into `run.armed`) firing at the current point, whose
/// minus side is `before`.
template <Dynamics D>
void PhaseEngine<D>::fire_interrupt(const std::vector<Phase>& phases, std::size_t k, std::size_t armed, Run& run,
                                    Result& result, Sample before) const {
  const ArmedEvent a = run.armed[armed];
  const InterruptEvent<T, models>& event = interrupt(phases, a);
  const EventSource source{a.phase, a.index, a.next};
  try {
    begin_interrupt(phases, k, source, run);
  } catch (Error& error) {
    ErrorLocation where;
    where.event = event.name + " (" + describe(event.variable, event.values[a.next]) + ")";
    error.locate(where);
    throw;
  }
  result.events.push_back({event.name, source, std::move(before), sample(run.active, run.t, run.x)});
}

/// Updates the armed events' distances at `now`, and fires those that are met (within the
/// tolerance) there, in the order they were armed; leaves `now` at the last one's plus side.
template <Dynamics D>
void PhaseEngine<D>::fire_met_interrupts(const std::vector<Phase>& phases, std::size_t k,
                                         const SimulationOptions& options, Run& run, Result& result,
                                         FlightVariables<T>& now) const {
  using std::abs;
  while (true) {
    std::size_t met = run.armed.size();
    for (std::size_t i = 0; i < run.armed.size(); ++i) {
      ArmedEvent& a = run.armed[i];
      a.distance = criterion_distance(now.*a.criterion->field, value(phases, a), is_angle(*a.criterion));
      if (met == run.armed.size() && abs(a.distance) <= T(options.event_tolerance) && !(a.occurred_at == run.t))
        met = i;
    }
    if (met == run.armed.size()) return;
    fire_interrupt(phases, k, met, run, result, {now, run.x});
    now = variables(run.active, run.t, run.x);
  }
}

/// Integrates phase `k` until its end criterion is met, firing the interrupts met on the way;
/// leaves `run` at the end event. Returns the altitude bound (m) when the flight reaches one
/// first, and stops there.
template <Dynamics D>
std::optional<double> PhaseEngine<D>::fly_phase(const std::vector<Phase>& phases, std::size_t k,
                                                const SimulationOptions& options, Run& run, Result& result) const {
  using std::abs;
  const EndCriterion<T>& end = phases[k].end;
  const FlightVariableInfo<T>& criterion = find_flight_variable<T>(end.variable);
  if (to_double(run.t) > options.max_time) {
    std::ostringstream problem;
    problem << "the phase starts at t = " << run.t << " s, past SimulationOptions::max_time = " << options.max_time
            << " s";
    throw InputError(problem.str(), "raise max_time above the start time (LaunchSite::time) and the phases' ends");
  }
  FlightVariables<T> now = variables(run.active, run.t, run.x);
  if (!(to_double(now.altitude) >= options.min_altitude && to_double(now.altitude) <= options.max_altitude)) {
    std::ostringstream problem;
    problem << "the phase starts at an altitude of " << now.altitude << " m, outside the bounds ["
            << options.min_altitude << ", " << options.max_altitude << "] m (the lower one the surface by default)";
    throw InputError(problem.str(), "start above the surface, or change SimulationOptions::min_altitude");
  }
  fire_met_interrupts(phases, k, options, run, result, now);
  if (detail::burns(run.active) && now.propellant_mass <= T(options.event_tolerance)) {
    // The phase starts at depletion (within the tolerance): the engines stop at once.
    deplete(run);
    now = variables(run.active, run.t, run.x);
  }
  const bool angle = is_angle(criterion);
  T g = criterion_distance(now.*criterion.field, end.value, angle);
  if (abs(g) <= T(options.event_tolerance)) return std::nullopt;
  if (is_time(criterion.field) && g > T(0)) {
    std::ostringstream problem;
    problem << "the phase ends at " << criterion.name << " = " << end.value << " s, which has already passed ("
            << criterion.name << " is " << end.value + g << " s at its start)";
    throw InputError(problem.str(), "give an end time later than the phase's start");
  }
  std::size_t steps = 0;
  while (true) {
    // The criteria this leg watches: the phase's end, the armed interrupts, then the depletion
    // of the stage's propellant while the engines burn.
    run.criteria.clear();
    run.criteria.push_back({criterion.field, end.value, g, angle});
    for (const ArmedEvent& a : run.armed)
      run.criteria.push_back({a.criterion->field, value(phases, a), a.distance, is_angle(*a.criterion),
                              a.occurred_at == run.t && abs(a.distance) <= T(options.event_tolerance)});
    const std::size_t depletion = run.criteria.size();
    if (detail::burns(run.active))
      run.criteria.push_back({&FlightVariables<T>::propellant_mass, T(0), now.propellant_mass});
    // And the altitude bounds.
    const std::size_t bounds = run.criteria.size();
    for (const double bound : {options.min_altitude, options.max_altitude})
      run.criteria.push_back({&FlightVariables<T>::altitude, T(bound), now.altitude - T(bound)});
    Leg<D> leg{dynamics_,      run.active,
               run.criteria,   options,
               result.samples, result.phase_evaluations.back(),
               steps,          result.phase_reach.back(),
               run.t,          run.x};
    // The integrator in force flies to the next event, statically typed within.
    const LegEnd event =
        visit_model([&](const auto& integrator) { return fly_leg(leg, integrator, run.leg.step); }, run.leg.integrator);
    if (event == 0) return std::nullopt;
    // (Tested before the depletion: without a burn, `depletion` is the lower bound's index.)
    if (event >= bounds) return event == bounds ? options.min_altitude : options.max_altitude;
    if (event == depletion) {
      Sample before = result.samples.back();
      deplete(run);
      result.events.push_back(
          {"propellant depleted", {k, std::nullopt, 0, true}, std::move(before), sample(run.active, run.t, run.x)});
    } else {
      fire_interrupt(phases, k, event - 1, run, result, Sample(result.samples.back()));
    }
    now = variables(run.active, run.t, run.x);
    fire_met_interrupts(phases, k, options, run, result, now);
    g = criterion_distance(now.*criterion.field, end.value, angle);
    if (abs(g) <= T(options.event_tolerance)) return std::nullopt;
  }
}

}  // namespace post
