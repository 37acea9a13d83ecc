#pragma once
/// \file
/// \brief A 3DOF trajectory run phase by phase between events (seed, "Trajectory Simulation").

#include <Eigen/Dense>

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
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude_frames.hpp"
#include "post/dynamics/flight_path_rates.hpp"
#include "post/dynamics/guidance.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/dynamics/range_reference.hpp"
#include "post/dynamics/state3.hpp"
#include "post/fwd.hpp"
#include "post/integrate/adams.hpp"
#include "post/integrate/adaptive_runge_kutta.hpp"
#include "post/integrate/encke.hpp"
#include "post/integrate/kepler.hpp"
#include "post/integrate/rk4.hpp"
#include "post/planet/concepts.hpp"
#include "post/planet/gravity.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/planet_frames.hpp"
#include "post/planet/wind.hpp"
#include "post/trajectory/find_event.hpp"
#include "post/trajectory/phase.hpp"
#include "post/trajectory/simulation_options.hpp"
#include "post/trajectory/simulation_result.hpp"
#include "post/vehicle/acceleration_limit.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/engine.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/steering.hpp"

namespace post {

/// \brief A 3DOF simulator over a planet, an atmosphere (any type satisfying `Atmosphere`), a
/// gravity model (`GravityModel`: the planet's zonal field by default, `PointMassGravity` for a
/// spherical planet) and a wind model (`WindModel`, none by default), composed at compile time.
/// Translational equations in ECI (seed eq. 26): `dr/dt = v`,
/// `dv/dt = C_eci_body (F_thrust + F_aero) / m + g(r)`, `dm/dt = -m_dot`, with the attitude from
/// the steering channels' angles, each engine's thrust along its incidence, aerodynamics on the
/// velocity relative to the air, an optional limit on the sensed acceleration that throttles the
/// engines, and the ground constraints of seed Table 9.
///
/// User guidance (`GuidanceLaw`, none by default) steers the phases whose `guidance` mode is
/// nonzero; `with_guidance` composes a simulator with one.
///
/// Events: each phase ends at its primary event; secondary and roving events (`InterruptEvent`)
/// interrupt it, apply their changes and let it go on. Events at one instant occur primary first,
/// then the interrupts that are met, in the order they were armed.
template <Atmosphere A, class G = ZonalGravity<double>, WindModel W = NoWind<double>, GuidanceLaw Guide = NoGuidance>
requires GravityModel<G, double>
class Simulator {
 public:
  /// \brief One attitude channel in force: its law and what the law needs, resolved at the
  /// event that set it (the argument's field, the angle and argument there, the end value).
  struct SteeringChannel {
    SteeringLaw<double> law = SteeringPolynomial<double>{};
    double FlightVariables::*argument = &FlightVariables::time_since_event;
    double start_angle = 0.0;     ///< rad: c0 of a polynomial, c1 of a piecewise-linear law
    double start_argument = 0.0;  ///< y1 of a piecewise-linear law
    double slope = 0.0;           ///< (c2 - c1) / (y2 - y1) of a piecewise-linear law
    /// A feedback law's nominal argument, F_a, desired argument and Fdot_a (null: no rate term).
    std::array<double FlightVariables::*, 4> feedback{};
    bool zero = true;  ///< a polynomial that is 0 throughout (an unused channel)

    /// \brief The channel's angle (rad) given the variables known before the attitude.
    double angle(const FlightVariables& known) const {
      if (zero) return 0.0;
      const double y = known.*argument;
      if (const auto* p = std::get_if<SteeringPolynomial<double>>(&law)) return p->angle(start_angle, y);
      if (const auto* table = std::get_if<SteeringTable<double>>(&law)) return table->table(y);
      if (const auto* f = std::get_if<SteeringFeedback<double>>(&law)) {
        return f->angle(known.*feedback[0], known.*feedback[1], known.*feedback[2],
                        feedback[3] ? known.*feedback[3] : 0.0);
      }
      return start_angle + slope * (y - start_argument);
    }

    /// \brief The angle without a feedback law's feedback terms: its nominal profile c1, within
    /// its limits; any other law's angle.
    double nominal_angle(const FlightVariables& known) const {
      if (const auto* f = std::get_if<SteeringFeedback<double>>(&law)) {
        return std::clamp(f->nominal(known.*feedback[0]), f->min_angle, f->max_angle);
      }
      return angle(known);
    }
  };

  /// \brief The phase data in force: what was last given for each item, and what follows from it.
  struct PhaseData {
    Stage<double> stage;
    /// The rocket engines' full-throttle thrust is `rocket_vacuum_thrust - p rocket_exit_area`
    /// (the sums of u_e T_vac,e and of u_e A_e,e over the rockets, body axes).
    Vector3<Body> rocket_vacuum_thrust;
    Vector3<Body> rocket_exit_area;
    double rocket_mass_flow = 0.0;                     ///< kg/s at full throttle
    std::array<Vector3<Body>, 15> thrust_direction{};  ///< of each engine
    std::array<std::size_t, 15> air_breathing{};       ///< indices of the turbojets and ramjets
    std::size_t air_breathing_count = 0;
    std::optional<std::vector<std::size_t>> propellant_engines;  ///< counted in propellant_consumed
    /// propellant_consumed = consumed_at_event + (mass_at_event - m) consumed_fraction (seed
    /// eq. 9): every engine burns at the common throttle, so the counted engines' share of the
    /// flow is constant between events.
    double consumed_at_event = 0.0;
    double mass_at_event = 0.0;
    double consumed_fraction = 1.0;
    SteeringChannel channel[3]{};  ///< roll, yaw, pitch
    AttitudeAngles attitude = AttitudeAngles::inertial_euler;
    GroundConstraint constraint = GroundConstraint::none;
    PhaseIntegrator integrator = FixedStepRk4{};
    double step = 1.0;              ///< s
    double max_acceleration = 0.0;  ///< m/s^2; <= 0: none
    double event_time = 0.0;        ///< s, the latest event
    /// The time references: each is base + rate (t - since).
    std::array<double, 3> time_reference_base{}, time_reference_rate{1.0, 1.0, 1.0}, time_reference_since{};
    bool steering_needs_angles = false;          ///< a law's argument is a latitude, longitude or path angle
    bool aerodynamics_need_angles = false;       ///< so is a coefficient term's argument or multiplier
    bool aerodynamics_need_wind_angles = false;  ///< a term uses the sideslip or bank angle
    Aeroheating heating;                         ///< the heat rate model and TPS panels
    bool heats = false;                          ///< the heat rate model is not NoHeating
    bool heating_needs_angles = false;           ///< a heating table reads a latitude, longitude or path angle
    /// A feedback law's F_a or Fdot_a follows from the attitude: it is read at the nominal angles.
    bool feedback_after_attitude = false;
    std::optional<AccelerationSteering> acceleration_steering;  ///< solves the steering by equations
    std::array<double FlightVariables::*, 4> steering_equation_fields{};
    int guidance_mode = 0;  ///< nonzero: the user guidance steers, in this mode
    /// `sensed_acceleration_rate` is computed: from the first event whose steering, end criterion
    /// or interrupts use it on (NaN before).
    bool computes_load_rate = false;
  };

  /// \brief A simulator with the planet's zonal gravity field.
  Simulator(Planet<double> planet, A atmosphere, LaunchSite site) requires std::same_as<G, ZonalGravity<double>>
      : Simulator(planet, std::move(atmosphere), site, planet.gravity()) {}

  Simulator(Planet<double> planet, A atmosphere, LaunchSite site, G gravity, W wind = {}, Guide guidance = {})
      : planet_(validated(std::move(planet))),
        gravity_(std::move(gravity)),
        wind_(std::move(wind)),
        guidance_(std::move(guidance)),
        ellipsoid_(planet_.ellipsoid()),
        atmosphere_(std::move(atmosphere)),
        site_(site.validate()),
        C_launch_eci_(launch_from_eci(ellipsoid_.geodetic_latitude_on_surface(site.geocentric_latitude), site.longitude,
                                      site.azimuth)),
        range_(RangeReference<double>::through(site.geocentric_latitude, site.longitude, site.relative_heading)) {}

  /// \brief The state at t = 0 with mass `mass` (kg): at the site, moving with the rotating
  /// planet plus the site's relative velocity, `V (cos(gamma) cos(psi), cos(gamma) sin(psi),
  /// -sin(gamma))` in the geocentric north-east-down axes.
  State3<double> initial_state(double mass) const {
    const double radius = ellipsoid_.surface_radius(site_.geocentric_latitude) + site_.altitude;
    const double c = std::cos(site_.geocentric_latitude);
    const Vector3<Eci> r(radius * c * std::cos(site_.longitude), radius * c * std::sin(site_.longitude),
                         radius * std::sin(site_.geocentric_latitude));
    const double v = site_.relative_speed, gamma = site_.relative_flight_path_angle, psi = site_.relative_heading;
    const Vector3<Geographic> v_ned(v * std::cos(gamma) * std::cos(psi), v * std::cos(gamma) * std::sin(psi),
                                    -v * std::sin(gamma));
    return {r, cross(planet_angular_velocity(planet_), r) + geographic_from_eci(r).inverse() * v_ned, mass};
  }

  const LaunchSite& site() const { return site_; }

  /// \brief The same simulator starting from `site` (the optimizer's controls on the initial state).
  Simulator with_site(const LaunchSite& site) const {
    return Simulator(planet_, atmosphere_, site, gravity_, wind_, guidance_);
  }

  /// \brief The same simulator with user guidance `guidance`, which steers the phases whose
  /// `PhaseInput::guidance` mode is nonzero.
  template <GuidanceLaw Other>
  Simulator<A, G, W, Other> with_guidance(Other guidance) const {
    return {planet_, atmosphere_, site_, gravity_, wind_, std::move(guidance)};
  }

  /// \brief The phase data in force at the start of a run whose first phase is `input`, and the
  /// state on the pad in `x`: what `derivative` needs to drive another integrator.
  PhaseData first_phase(const PhaseInput<double>& input, State3<double>& x) const {
    Run run;
    apply(input, input.end, run, true);
    x = run.x;
    return run.active;
  }

  /// \brief Runs `phases` in order from the pad. The first phase must give a stage.
  SimulationResult run(const std::vector<PhaseInput<double>>& phases, const SimulationOptions& options = {}) const {
    if (phases.empty()) throw InputError("there are no phases to fly", "give at least one phase");
    options.validate();
    SimulationResult result;
    Run run;
    fly(phases, 0, options, result, run);
    return result;
  }

  /// \brief Reruns from the start of phase `k` of `previous`, a run of the same phases before
  /// `k` (phase `k` and later may differ): the phase data in force and the armed events are
  /// rebuilt by replaying the recorded events, and the trajectory before phase `k` is copied.
  /// The result equals a full `run(phases)` to the last bit, at the cost of the phases from `k` on.
  SimulationResult rerun_from(const SimulationResult& previous, std::size_t k,
                              const std::vector<PhaseInput<double>>& phases,
                              const SimulationOptions& options = {}) const {
    if (k == 0) return run(phases, options);
    options.validate();
    if (!(k < phases.size() && k < previous.phase_starts.size())) {
      throw InputError("cannot restart at phase " + std::to_string(k + 1) + ": the previous run has " +
                           std::to_string(previous.phase_starts.size()) + " phase starts and there are " +
                           std::to_string(phases.size()) + " phases",
                       "restart at a phase that both runs reach");
    }
    const auto first = [](const auto& items, std::size_t n) {
      return std::decay_t<decltype(items)>(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(n));
    };
    const std::size_t start_event = previous.phase_event[k];
    SimulationResult result;
    result.samples = first(previous.samples, previous.phase_sample[k]);
    result.events = first(previous.events, start_event);
    result.phase_starts = first(previous.phase_starts, k);
    result.phase_sample = first(previous.phase_sample, k);
    result.phase_event = first(previous.phase_event, k);
    result.phase_names = first(previous.phase_names, k);
    result.phase_evaluations = first(previous.phase_evaluations, k);
    Run run;
    std::size_t current = 0;
    replay(phases, 0, run, [&] { begin_phase(phases, 0, run); });
    for (std::size_t e = 0; e < start_event; ++e) {
      const EventRecord& record = previous.events[e];
      run.x = record.before.state;
      run.t = record.before.variables.time;
      if (record.source.interrupt) {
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

  /// \brief Which smooth piece of the right-hand side the state lies in: the atmosphere's layer
  /// (for atmospheres that tell), the (alpha, Mach) intervals of lift/drag tables, the intervals
  /// of steering tables, and whether the acceleration limit throttles. Within a piece the
  /// equations are smooth; an adaptive integrator given this (`AdaptiveRungeKutta::integrate`)
  /// ends its steps at the changes.
  using Piece = std::array<std::ptrdiff_t, 9>;
  Piece piece(const PhaseData& active, double t, const State3<double>& x) const {
    FlightVariables v;
    evaluate(active, t, x, v, false);
    Piece key{};
    if constexpr (requires { atmosphere_.piece(v.altitude); }) {
      key[0] = static_cast<std::ptrdiff_t>(atmosphere_.piece(v.altitude));
    }
    if (active.stage.aerodynamics) {
      if (const auto* tables = std::get_if<LiftDragAerodynamics<double>>(&*active.stage.aerodynamics)) {
        const auto drag = tables->drag().piece(v.angle_of_attack, v.mach);
        const auto lift = tables->lift().piece(v.angle_of_attack, v.mach);
        key[1] = drag[0];
        key[2] = drag[1];
        key[3] = lift[0];
        key[4] = lift[1];
      }
    }
    key[5] = v.throttle < 1.0;
    for (int c = 0; c < 3; ++c) {
      if (const auto* table = std::get_if<SteeringTable<double>>(&active.channel[c].law)) {
        key[6 + c] = table->table.piece(v.*active.channel[c].argument)[0];
      }
    }
    return key;
  }

  /// \brief The right-hand side of seed eq. 26 at time `t` (s) and state `x` under `active`;
  /// fills the dictionary when `out` is given. Allocates nothing.
  State3<double> derivative(const PhaseData& active, double t, const State3<double>& x,
                            FlightVariables* out = nullptr) const {
    FlightVariables local;
    return evaluate(active, t, x, out ? *out : local, out != nullptr);
  }

 private:
  /// The right-hand side, filling into `known` what it computes: the whole dictionary when
  /// `full`, else what the models need and the throttle.
  State3<double> evaluate(const PhaseData& active, double t, const State3<double>& x, FlightVariables& known,
                          bool full) const {
    const Vector3<Eci> v_air = variables_before_attitude(
        active, t, x,
        full || active.steering_needs_angles || active.aerodynamics_need_angles || active.heating_needs_angles, known);
    if (active.feedback_after_attitude) {
      // The feedback variables that follow from the attitude, at the laws' nominal angles.
      forces(active, t, x, v_air,
             {active.channel[0].nominal_angle(known), active.channel[1].nominal_angle(known),
              active.channel[2].nominal_angle(known)},
             std::nullopt, known, true);
    }
    const std::array<double, 3> angles{active.channel[0].angle(known), active.channel[1].angle(known),
                                       active.channel[2].angle(known)};
    if constexpr (!std::same_as<Guide, NoGuidance>) {
      if (active.guidance_mode != 0) return guided(active, t, x, v_air, angles, known, full);
    }
    if (active.acceleration_steering) return steer_by_equations(active, t, x, v_air, angles, known);
    return forces(active, t, x, v_air, angles, std::nullopt, known, full);
  }

  /// The right-hand side with the user guidance's commands at (t, x): its angles replace those
  /// of the channels' `angles` it gives, and its throttle full throttle. Non-finite angles and a
  /// throttle outside [0, 1] are `DomainError`s.
  State3<double> guided(const PhaseData& active, double t, const State3<double>& x, const Vector3<Eci>& v_air,
                        std::array<double, 3> angles, FlightVariables& known, bool full) const {
    const GuidanceCommand command = guidance_(GuidanceInput{active.guidance_mode, t, x, known});
    const std::optional<double>* given[3] = {&command.roll, &command.yaw, &command.pitch};
    ErrorLocation where;
    where.time = t;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!*given[i]) continue;
      if (!std::isfinite(**given[i])) {
        throw DomainError("the guidance (mode " + std::to_string(active.guidance_mode) +
                              ") commands a non-finite angle on channel " + std::to_string(i) + " (roll, yaw, pitch)",
                          "check the guidance law for this state", where);
      }
      angles[i] = **given[i];
    }
    if (command.throttle && !(*command.throttle >= 0.0 && *command.throttle <= 1.0)) {
      throw DomainError("the guidance (mode " + std::to_string(active.guidance_mode) + ") commands a throttle of " +
                            std::to_string(*command.throttle) + ", outside [0, 1]",
                        "command a throttle in [0, 1]", where);
    }
    return forces(active, t, x, v_air, angles, command.throttle, known, full);
  }

  /// The rest of the right-hand side once the angles (roll, yaw, pitch) are known: the attitude,
  /// the forces and the derivative, at the throttle `throttle_given` or, when none is given, full
  /// throttle within the acceleration limit.
  State3<double> forces(const PhaseData& active, double t, const State3<double>& x, const Vector3<Eci>& v_air,
                        const std::array<double, 3>& angles, std::optional<double> throttle_given,
                        FlightVariables& known, bool full) const {
    const auto [roll, yaw, pitch] = angles;
    const Rotation<Body, Eci> C_body_eci = attitude(active.attitude, roll, yaw, pitch, x, v_air);
    const Vector3<Body> v_body = C_body_eci * v_air;
    const double alpha = known.atmosphere_speed > 0.0 ? std::atan2(v_body.z(), v_body.x()) : 0.0;
    known.angle_of_attack = alpha;
    known.pitch = pitch;
    known.yaw = yaw;
    known.roll = roll;
    if (full || active.aerodynamics_need_wind_angles) {
      known.sideslip_angle =
          known.atmosphere_speed > 0.0 ? std::atan2(v_body.y(), std::hypot(v_body.x(), v_body.z())) : 0.0;
      const auto C_wind_eci = wind_axes(v_air, x.position);
      known.bank_angle = C_wind_eci ? euler_from_rotation<RollYawPitch>(C_body_eci * C_wind_eci->inverse()).first : 0.0;
    }
    Vector3<Body> aero;
    if (active.stage.aerodynamics) {
      if (const auto* tables = std::get_if<LiftDragAerodynamics<double>>(&*active.stage.aerodynamics)) {
        aero = tables->force(known.dynamic_pressure, alpha, known.mach);
      } else {
        aero = std::get<CoefficientAerodynamics>(*active.stage.aerodynamics).force(known);
      }
    }
    Vector3<Body> full_thrust = active.rocket_vacuum_thrust - active.rocket_exit_area * known.pressure;
    double full_flow = active.rocket_mass_flow;
    if (active.air_breathing_count > 0) {
      const EngineConditions<double> air{known.pressure, known.temperature, known.mach, known.dynamic_pressure};
      for (std::size_t i = 0; i < active.air_breathing_count; ++i) {
        const std::size_t e = active.air_breathing[i];
        std::visit(
            [&](const auto& engine) {
              if constexpr (!std::same_as<std::decay_t<decltype(engine)>, RocketEngine<double>>) {
                full_thrust += active.thrust_direction[e] * engine.thrust(air, 1.0);
                full_flow += engine.mass_flow(air, 1.0);
              }
            },
            active.stage.engines[e]);
      }
    }
    const double throttle = throttle_given ? *throttle_given
                            : active.stage.engines.empty()
                                ? 0.0
                                : throttle_for_acceleration_limit(active.max_acceleration, full_thrust, aero, x.mass);
    const Vector3<Body> force = full_thrust * throttle + aero;
    const double mass_flow = throttle * full_flow;
    Vector3<Eci> acceleration = C_body_eci.inverse_times(force) / x.mass + gravity_.acceleration(x.position);
    constrain(active.constraint, x, acceleration);
    known.throttle = throttle;
    if (full || active.computes_load_rate) known.sensed_acceleration = force.norm() / x.mass;
    if (full) {
      known.thrust = throttle * full_thrust.norm();
      known.mass_flow = mass_flow;
      known.sensed_acceleration_x = force.x() / x.mass;
      known.sensed_acceleration_y = force.y() / x.mass;
      known.sensed_acceleration_z = force.z() / x.mass;
      const FlightPathRates<double> rates = flight_path_rates(planet_, x.position, x.velocity, acceleration);
      known.relative_speed_rate = rates.relative_speed_rate;
      known.relative_flight_path_angle_rate = rates.relative_flight_path_angle_rate;
    }
    if (!active.heats) {
      known.heat_rate_rate = 0.0;
      if (full)
        known.sensed_acceleration_rate =
            load_rate(active, t, x, {x.velocity, acceleration, -mass_flow}, angles, throttle);
      return {x.velocity, acceleration, -mass_flow};
    }
    const State3<double> derivative{x.velocity, acceleration, -mass_flow, known.heat_rate,
                                    active.heating.indicator_rate(known)};
    if (full) {
      known.heat_rate_rate = heat_rate_rate(active, t, x, derivative);
      known.sensed_acceleration_rate = load_rate(active, t, x, derivative, angles, throttle);
    }
    return derivative;
  }

  /// `sensed_acceleration_rate` where the phase computes it, else NaN.
  double load_rate(const PhaseData& active, double t, const State3<double>& x, const State3<double>& f,
                   const std::array<double, 3>& angles, double throttle) const {
    return active.computes_load_rate ? sensed_acceleration_rate(active, t, x, f, angles, throttle)
                                     : std::numeric_limits<double>::quiet_NaN();
  }

  /// The rate along the motion `f` at (t, x) of `value(t, x)`: the central difference at
  /// (t +- d, x +- d f) with d = 1 ms, whose error d^2 value''' / 6 is far below the models'.
  template <class Value>
  static double rate_along(double t, const State3<double>& x, const State3<double>& f, const Value& value) {
    constexpr double d = 1e-3;
    return (value(t + d, x + f * d) - value(t - d, x - f * d)) / (2.0 * d);
  }

  /// d|A_s|/dt along the motion `f` with the attitude angles `angles` and the throttle held.
  double sensed_acceleration_rate(const PhaseData& active, double t, const State3<double>& x, const State3<double>& f,
                                  const std::array<double, 3>& angles, double throttle) const {
    return rate_along(t, x, f, [&](double s, const State3<double>& y) {
      FlightVariables at;
      const Vector3<Eci> v_air = variables_before_attitude(active, s, y, true, at);
      forces(active, s, y, v_air, angles, throttle, at, false);
      return at.sensed_acceleration;
    });
  }

  /// d(heat rate)/dt along the motion `f`.
  double heat_rate_rate(const PhaseData& active, double t, const State3<double>& x, const State3<double>& f) const {
    return rate_along(t, x, f, [&](double s, const State3<double>& y) {
      FlightVariables at;
      variables_before_attitude(active, s, y, active.heating_needs_angles, at);
      return at.heat_rate;
    });
  }

  /// Generalized acceleration steering (seed eq. 24): Newton's iteration on the unknowns, from
  /// the channels' angles `angles` and full throttle, until every equation is within its
  /// tolerance; the derivative there. The system is held in 4 x 4 fixed-size form (the unused
  /// part the identity), so nothing is allocated.
  State3<double> steer_by_equations(const PhaseData& active, double t, const State3<double>& x,
                                    const Vector3<Eci>& v_air, std::array<double, 3> angles,
                                    FlightVariables& known) const {
    const AccelerationSteering& system = *active.acceleration_steering;
    const std::size_t n = system.unknowns.size();
    Eigen::Vector4d theta = Eigen::Vector4d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const SteeringUnknown u = system.unknowns[i];
      theta[static_cast<Eigen::Index>(i)] = u == SteeringUnknown::throttle ? 1.0 : angles[static_cast<std::size_t>(u)];
    }
    std::optional<double> throttle;
    // The derivative at `at`, with the equations' errors in tolerances.
    const auto fly = [&](const Eigen::Vector4d& at, Eigen::Vector4d& error) {
      for (std::size_t i = 0; i < n; ++i) {
        const SteeringUnknown u = system.unknowns[i];
        const double value = at[static_cast<Eigen::Index>(i)];
        if (u == SteeringUnknown::throttle) {
          throttle = value;
        } else {
          angles[static_cast<std::size_t>(u)] = value;
        }
      }
      const State3<double> derivative = forces(active, t, x, v_air, angles, throttle, known, true);
      error.setZero();
      for (std::size_t i = 0; i < n; ++i) {
        const SteeringEquation& e = system.equations[i];
        error[static_cast<Eigen::Index>(i)] = (known.*active.steering_equation_fields[i] - e.value) / e.tolerance;
      }
      return derivative;
    };
    Eigen::Vector4d error, perturbed, best_theta = theta;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t iteration = 0; iteration <= system.max_iterations; ++iteration) {
      const State3<double> derivative = fly(theta, error);
      const double worst = error.lpNorm<Eigen::Infinity>();
      if (worst <= 1.0) {
        if (!throttle || (*throttle >= 0.0 && *throttle <= 1.0)) return derivative;
        std::ostringstream problem;
        problem << "generalized acceleration steering needs throttle " << *throttle << ", outside [0, 1]";
        ErrorLocation where;
        where.time = t;
        throw DomainError(problem.str(), "ask for accelerations the engines can give", where);
      }
      if (worst < best) {
        best = worst;
        best_theta = theta;
      }
      if (iteration == system.max_iterations) break;
      Eigen::Matrix4d jacobian = Eigen::Matrix4d::Identity();
      for (std::size_t j = 0; j < n; ++j) {
        const auto c = static_cast<Eigen::Index>(j);
        Eigen::Vector4d step = theta;
        step[c] += system.perturbation;
        fly(step, perturbed);
        jacobian.col(c).head(static_cast<Eigen::Index>(n)) =
            (perturbed - error).head(static_cast<Eigen::Index>(n)) / system.perturbation;
      }
      theta -= jacobian.fullPivLu().solve(error);
      if (!theta.allFinite()) break;
    }
    std::ostringstream problem;
    problem << "generalized acceleration steering found no solution of its " << n << " equations: the best residual is "
            << best << " tolerances, at unknowns (";
    for (std::size_t i = 0; i < n; ++i)
      problem << (i ? ", " : "") << best_theta[static_cast<Eigen::Index>(i)];
    problem << ")";
    ErrorLocation where;
    where.time = t;
    throw DomainError(problem.str(),
                      "check that the equations depend on the unknowns and ask for values the vehicle can reach",
                      where);
  }

  /// An interrupt being monitored: which one, its next value, its criterion and its distance
  /// (criterion minus value) at the current point.
  struct ArmedEvent {
    std::size_t phase = 0;
    std::size_t index = 0;
    std::size_t next = 0;
    const FlightVariableInfo* criterion = nullptr;
    double distance = 0.0;
  };

  /// Where a run is: the data in force, the time, the state and the armed interrupts.
  struct Run {
    PhaseData active;
    double t = 0.0;
    State3<double> x;
    std::vector<ArmedEvent> armed;
  };

  static constexpr std::size_t kPrimary = std::numeric_limits<std::size_t>::max();

  /// Flies phases `k` on from `run` (the data of phase k - 1 in force at its end).
  void fly(const std::vector<PhaseInput<double>>& phases, std::size_t k, const SimulationOptions& options,
           SimulationResult& result, Run& run) const {
    for (; k < phases.size(); ++k) {
      ErrorLocation where;
      where.phase = phase_name(phases, k);
      try {
        start_phase(phases, k, result, run);
        if (!fly_phase(phases, k, options, run, result)) {
          std::ostringstream reason;
          reason << "altitude " << result.samples.back().variables.altitude << " m left the bounds ["
                 << options.min_altitude << ", " << options.max_altitude << "] m in phase " << where.phase
                 << " at t = " << run.t << " s";
          result.termination = reason.str();
          break;
        }
      } catch (Error& error) {
        if (!error.where().time) where.time = run.t;
        where.event = describe(phases[k].end.variable, phases[k].end.value);
        error.locate(where);
        throw;
      }
    }
    result.final = result.samples.back();
  }

  /// Records the start event of phase `k` (its minus and plus sides) and begins the phase.
  void start_phase(const std::vector<PhaseInput<double>>& phases, std::size_t k, SimulationResult& result,
                   Run& run) const {
    const bool first = k == 0;
    TrajectorySample before;
    if (!first) before = sample(run.active, run.t, run.x);
    begin_phase(phases, k, run);
    const TrajectorySample after = sample(run.active, run.t, run.x);
    if (first) result.samples.push_back(after);
    result.phase_event.push_back(result.events.size());
    if (!first) result.events.push_back({phase_name(phases, k), {k}, before, after});
    result.phase_starts.push_back(after);
    result.phase_sample.push_back(result.samples.size());
    result.phase_names.push_back(phase_name(phases, k));
    result.phase_evaluations.push_back(0);
  }

  /// Applies phase `k`'s input, cancels the secondary events of the phase before and arms the
  /// phase's interrupts.
  void begin_phase(const std::vector<PhaseInput<double>>& phases, std::size_t k, Run& run) const {
    const PhaseInput<double>& input = phases[k];
    apply(input, input.end, run, k == 0);
    std::erase_if(run.armed, [&](const ArmedEvent& a) { return kind(phases, a) == EventKind::secondary; });
    for (std::size_t i = 0; i < input.interrupts.size(); ++i) {
      run.armed.push_back({k, i, 0, &validated_interrupt(input.interrupts[i], run.t)});
      run.active.computes_load_rate = run.active.computes_load_rate || is_load_rate(input.interrupts[i].variable);
    }
  }

  /// Applies the interrupt `source` in phase `k` and updates the armed events: a secondary event
  /// cancels itself and the phase's secondary events listed before it; a roving event moves to
  /// its next value or, after its last, is done.
  void begin_interrupt(const std::vector<PhaseInput<double>>& phases, std::size_t k, const EventSource& source,
                       Run& run) const {
    const InterruptEvent<double>& event = phases[source.phase].interrupts[*source.interrupt];
    const auto is_source = [&](const ArmedEvent& a) { return a.phase == source.phase && a.index == *source.interrupt; };
    if (event.kind == EventKind::secondary) {
      std::erase_if(run.armed, [&](const ArmedEvent& a) {
        return a.phase == source.phase && a.index <= *source.interrupt && kind(phases, a) == EventKind::secondary;
      });
    } else {
      const auto armed = std::find_if(run.armed.begin(), run.armed.end(), is_source);
      if (armed == run.armed.end()) {
        throw InputError("the interrupt '" + event.name + "' is not armed here",
                         "restart a run only from a run of the same phases");
      }
      if (++armed->next == event.values.size()) run.armed.erase(armed);
    }
    apply(event.changes, phases[k].end, run, false);
  }

  /// Runs `begin` (an event's changes) in a replay, locating its errors in phase `k`.
  template <class Begin>
  void replay(const std::vector<PhaseInput<double>>& phases, std::size_t k, Run& run, const Begin& begin) const {
    try {
      begin();
    } catch (Error& error) {
      ErrorLocation where;
      where.phase = phase_name(phases, k);
      where.time = run.t;
      error.locate(where);
      throw;
    }
  }

  /// Records interrupt `armed` (an index into `run.armed`) firing at the current point, whose
  /// minus side is `before`.
  void fire_interrupt(const std::vector<PhaseInput<double>>& phases, std::size_t k, std::size_t armed, Run& run,
                      SimulationResult& result, TrajectorySample before) const {
    const ArmedEvent a = run.armed[armed];
    const InterruptEvent<double>& event = phases[a.phase].interrupts[a.index];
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
  void fire_met_interrupts(const std::vector<PhaseInput<double>>& phases, std::size_t k,
                           const SimulationOptions& options, Run& run, SimulationResult& result,
                           FlightVariables& now) const {
    while (true) {
      std::size_t met = run.armed.size();
      for (std::size_t i = 0; i < run.armed.size(); ++i) {
        ArmedEvent& a = run.armed[i];
        a.distance = now.*a.criterion->field - value(phases, a);
        if (met == run.armed.size() && std::abs(a.distance) <= options.event_tolerance) met = i;
      }
      if (met == run.armed.size()) return;
      fire_interrupt(phases, k, met, run, result, {now, run.x});
      now = variables(run.active, run.t, run.x);
    }
  }

  /// Integrates phase `k` until its end criterion is met, firing the interrupts met on the way;
  /// leaves `run` at the end event. Returns false when a step ends outside the altitude bounds.
  bool fly_phase(const std::vector<PhaseInput<double>>& phases, std::size_t k, const SimulationOptions& options,
                 Run& run, SimulationResult& result) const {
    const EndCriterion<double>& end = phases[k].end;
    const FlightVariableInfo& criterion = find_flight_variable(end.variable);
    FlightVariables now = variables(run.active, run.t, run.x);
    fire_met_interrupts(phases, k, options, run, result, now);
    double g = now.*criterion.field - end.value;
    if (std::abs(g) <= options.event_tolerance) return true;
    if (is_time(criterion.field) && g > 0.0) {
      std::ostringstream problem;
      problem << "the phase ends at " << criterion.name << " = " << end.value << " s, which has already passed ("
              << criterion.name << " is " << end.value + g << " s at its start)";
      throw InputError(problem.str(), "give an end time later than the phase's start");
    }
    const Leg leg{phases, k, criterion, end.value, options};
    std::size_t steps = 0;
    while (true) {
      // The integrator in force flies to the next event, statically typed within.
      const std::optional<std::size_t> event =
          std::visit([&](const auto& integrator) { return fly_to_event(integrator, leg, run, result, g, steps); },
                     run.active.integrator);
      if (!event) return false;
      if (*event == kPrimary) return true;
      fire_interrupt(phases, k, *event, run, result, TrajectorySample(result.samples.back()));
      now = variables(run.active, run.t, run.x);
      fire_met_interrupts(phases, k, options, run, result, now);
      g = now.*criterion.field - end.value;
      if (std::abs(g) <= options.event_tolerance) return true;
    }
  }

  /// What a phase flies to: its end criterion and value, the options, and (through `phases`) the
  /// armed interrupts' values.
  struct Leg {
    const std::vector<PhaseInput<double>>& phases;
    std::size_t k;
    const FlightVariableInfo& criterion;
    double value;
    const SimulationOptions& options;
  };

  /// Where an event lies within a step: which (the primary or an armed interrupt), after what part
  /// of the step, and the state there.
  struct StepEvent {
    std::optional<std::size_t> which;
    double h = std::numeric_limits<double>::infinity();
    State3<double> at;
  };

  /// RK4 with the phase's step to the next event (an index into `run.armed`, or kPrimary), or
  /// none when a step leaves the altitude bounds. `g` is the primary criterion's distance.
  std::optional<std::size_t> fly_to_event(const FixedStepRk4&, const Leg& leg, Run& run, SimulationResult& result,
                                          double& g, std::size_t& steps) const {
    const auto rhs = counted_derivative(run, result);
    return fly_steps(
        leg, run, result, g, steps, [&] { return run.active.step; },
        [&](double t, const State3<double>& x, double h) { return rk4_step(rhs, t, x, h); });
  }

  /// Fixed (non-adaptive) steps to the next event: `nominal()` gives each step, shortened to land
  /// on criteria in time, and `advance(t, x, h)` takes it; a step that brackets another criterion
  /// is retaken to the event time the secant iteration finds.
  template <class Nominal, class Advance>
  std::optional<std::size_t> fly_steps(const Leg& leg, Run& run, SimulationResult& result, double& g,
                                       std::size_t& steps, const Nominal& nominal, const Advance& advance) const {
    while (true) {
      count_step(leg, run.t, steps);
      const auto [h, landing] = landing_step(leg, run, g, nominal());
      if (!(run.t + h > run.t)) {
        throw DomainError("the step of " + std::to_string(h) + " s no longer advances the time",
                          "give the phase a longer step");
      }
      const double t = run.t;
      const State3<double> x = run.x;
      const auto retaken = [&](double c) { return advance(t, x, c); };
      if (const auto stop = finish_step(leg, run, result, g, h, landing, advance(t, x, h), retaken)) return *stop;
    }
  }

  /// The step of a conic integrator: `step` seconds, or the time to the next `true_anomaly_step`.
  double conic_step(const State3<double>& x, double step, double true_anomaly_step) const {
    if (!(true_anomaly_step > 0.0)) return step;
    return time_of_true_anomaly_change(ConicState<Eci>{x.position, x.velocity}, planet_.gravitational_parameter,
                                       true_anomaly_step);
  }

  /// Encke's method over a coast to the next event (steps in time or in true anomaly), with the
  /// phase's total acceleration as the perturbed motion.
  template <class Method>
  std::optional<std::size_t> fly_to_event(const EnckeIntegration<Method>& choice, const Leg& leg, Run& run,
                                          SimulationResult& result, double& g, std::size_t& steps) const {
    const auto rhs = counted_derivative(run, result);
    if (!(rhs(run.t, run.x).mass == 0.0)) {
      throw InputError("Encke's method integrates coasts, and the phase's engines burn",
                       "give the phase no engines, or another integrator");
    }
    require_no_heating(run.active, "Encke's method");
    if (!(choice.step > 0.0) || !(choice.true_anomaly_step >= 0.0)) {
      throw InputError("Encke's method needs a positive step (s) and a non-negative true-anomaly step (rad)",
                       "give EnckeIntegration a step > 0");
    }
    const double mass = run.x.mass;
    const EnckeStep<Method> encke{planet_.gravitational_parameter};
    const auto acceleration = [&](double time, const Vector3<Eci>& r, const Vector3<Eci>& v) {
      return rhs(time, State3<double>{r, v, mass}).velocity;
    };
    const auto advance = [&](double t, const State3<double>& x, double h) {
      const ConicState<Eci> end = encke.step(acceleration, t, ConicState<Eci>{x.position, x.velocity}, h);
      return State3<double>{end.position, end.velocity, mass, x.heat_load, x.heating_indicator};
    };
    const auto nominal = [&] { return conic_step(run.x, choice.step, choice.true_anomaly_step); };
    return fly_steps(leg, run, result, g, steps, nominal, advance);
  }

  /// Laplace's method over an unperturbed coast to the next event: exact two-body steps in time
  /// or in true anomaly. Each step's end is checked to be two-body motion still.
  std::optional<std::size_t> fly_to_event(const LaplaceIntegration& choice, const Leg& leg, Run& run,
                                          SimulationResult& result, double& g, std::size_t& steps) const {
    if (!(choice.step > 0.0) || !(choice.true_anomaly_step >= 0.0)) {
      throw InputError("Laplace's method needs a positive step (s) and a non-negative true-anomaly step (rad)",
                       "give LaplaceIntegration a step > 0");
    }
    require_no_heating(run.active, "Laplace's method");
    const double mu = planet_.gravitational_parameter;
    const double mass = run.x.mass;
    const auto rhs = counted_derivative(run, result);
    const auto advance = [&](double t, const State3<double>& x, double h) {
      require_two_body(rhs, t, x);
      const ConicState<Eci> end = kepler_propagate(ConicState<Eci>{x.position, x.velocity}, mu, h);
      return State3<double>{end.position, end.velocity, mass, x.heat_load, x.heating_indicator};
    };
    const auto nominal = [&] { return conic_step(run.x, choice.step, choice.true_anomaly_step); };
    return fly_steps(leg, run, result, g, steps, nominal, advance);
  }

  /// Time reference `i` (s) at `t`.
  static double time_reference(const PhaseData& active, std::size_t i, double t) {
    return active.time_reference_base[i] + active.time_reference_rate[i] * (t - active.time_reference_since[i]);
  }

  /// Throws `InputError` when the conic integrator `method` is asked to fly a heating phase: it
  /// integrates only the motion.
  static void require_no_heating(const PhaseData& active, const char* method) {
    if (active.heats) {
      throw InputError(std::string(method) + " integrates only the motion, and the phase computes a heat load",
                       "give the phase NoHeating, or a Runge-Kutta or Adams integrator");
    }
  }

  /// Throws `DomainError` unless the motion at (t, x) under the right-hand side `rhs` is two-body:
  /// no mass flow, and an acceleration within 1e-9 of the planet's point-mass field.
  template <class Rhs>
  void require_two_body(const Rhs& rhs, double t, const State3<double>& x) const {
    const State3<double> d = rhs(t, x);
    const double r = x.position.norm();
    const Vector3<Eci> two_body = x.position * (-planet_.gravitational_parameter / (r * r * r));
    const double departure = (d.velocity - two_body).norm();
    if (!(d.mass == 0.0) || !(departure <= 1e-9 * two_body.norm())) {
      std::ostringstream problem;
      problem << "Laplace's method integrates two-body motion, but the acceleration departs from it by " << departure
              << " m/s^2 and the mass flow is " << -d.mass << " kg/s";
      ErrorLocation where;
      where.time = t;
      throw DomainError(problem.str(), "use Encke's method or another integrator for perturbed or powered flight",
                        where);
    }
  }

  template <class Method>
  static AdaptiveRungeKutta<Method> integrator_for(const AdaptiveIntegration<Method>& choice) {
    return AdaptiveRungeKutta<Method>(choice.control);
  }
  static AdamsPredictorCorrector integrator_for(const AdamsIntegration& choice) {
    return AdamsPredictorCorrector(choice.control);
  }

  /// An adaptive integrator (a pair or Adams) to the next event: its steps land on criteria in
  /// time and end where the model changes piece, and in a step that brackets another criterion
  /// the secant iteration runs on the step's dense output (no step is retaken).
  template <class Choice>
  std::optional<std::size_t> fly_to_event(const Choice& choice, const Leg& leg, Run& run, SimulationResult& result,
                                          double& g, std::size_t& steps) const {
    const auto rhs = counted_derivative(run, result);
    const auto piece_of = [&](double time, const State3<double>& state) { return piece(run.active, time, state); };
    auto integrator = integrator_for(choice);
    auto session = integrator.begin(rhs, run.t, run.x, leg.options.max_time, piece_of);
    while (true) {
      count_step(leg, run.t, steps);
      const auto [due, landing] = landing_step(leg, run, g, leg.options.max_time - run.t);
      const bool landed = integrator.advance(rhs, session, run.t + due, piece_of);
      const auto step = integrator.last_step(rhs, session);
      const double t0 = run.t;
      const auto dense = [&](double c) { return step.at(t0 + c); };
      if (const auto stop =
              finish_step(leg, run, result, g, session.t - t0, landed ? landing : std::nullopt, session.x, dense)) {
        return *stop;
      }
    }
  }

  /// The right-hand side of the phase in force in `run`, counting its evaluations in the phase's
  /// entry of `result.phase_evaluations`.
  auto counted_derivative(const Run& run, SimulationResult& result) const {
    return [this, &active = run.active, &count = result.phase_evaluations.back()](double t, const State3<double>& x) {
      ++count;
      return derivative(active, t, x);
    };
  }

  void count_step(const Leg& leg, double t, std::size_t& steps) const {
    if (!(t <= leg.options.max_time) || ++steps > leg.options.max_steps) {
      std::ostringstream problem;
      problem << "the event " << leg.criterion.name << " = " << leg.value
              << " did not occur within t = " << leg.options.max_time << " s and " << leg.options.max_steps << " steps";
      throw DomainError(problem.str(), "check the criterion's value, or raise SimulationOptions::max_time");
    }
  }

  /// The step (at most `h`) and, when it lands on one, the criterion in time due first: criteria
  /// in time grow at 1 s/s, so the step that reaches one is made to end on it, leaving no sliver
  /// step to rounding (within the event tolerance).
  std::pair<double, std::optional<std::size_t>> landing_step(const Leg& leg, const Run& run, double g, double h) const {
    std::optional<std::size_t> landing;
    const double tolerance = leg.options.event_tolerance;
    if (is_time(leg.criterion.field) && -g <= h + tolerance) {
      h = -g;
      landing = kPrimary;
    }
    for (std::size_t i = 0; i < run.armed.size(); ++i) {
      const double due = -run.armed[i].distance;
      if (is_time(run.armed[i].criterion->field) && due <= h + tolerance && (!landing || due < h)) {
        h = due;
        landing = i;
      }
    }
    return {h, landing};
  }

  /// Ends a step of `h` from `run` to `next`: finds the earliest event in it (a landing, or a sign
  /// change located by the secant iteration on `state_at(c)`, the state a time `c` into the step
  /// from a retaken step or the dense output), records the sample at the step's end or at the
  /// event, and moves `run` there. Returns the event (see `fly_to_event`) when the step ends on
  /// one or leaves the altitude bounds, else nothing.
  template <class StateAt>
  std::optional<std::optional<std::size_t>> finish_step(const Leg& leg, Run& run, SimulationResult& result, double& g,
                                                        double h, std::optional<std::size_t> landing,
                                                        const State3<double>& next, const StateAt& state_at) const {
    require_finite(next, run.t + h);
    TrajectorySample end_sample = sample(run.active, run.t + h, next);
    StepEvent first;
    const auto consider = [&](std::size_t which, double FlightVariables::*field, double target, double g0, double g1) {
      if (std::isnan(g1)) {
        throw DomainError("the event criterion " + std::string(find_name(field)) + " became NaN",
                          "check the state and the criterion");
      }
      double event_h = h;
      State3<double> at = next;
      if (landing == which) {
        g1 = 0.0;
      } else if (is_time(field) || !(g1 == 0.0 || (g0 < 0.0) != (g1 < 0.0))) {
        return g1;
      } else {
        const double t = run.t;
        const auto distance = [&](double c, const State3<double>& state) {
          return variables(run.active, t + c, state).*field - target;
        };
        at = find_event(state_at, distance, g0, next, g1, leg.options.event_tolerance, event_h);
      }
      if (event_h < first.h) first = {which, event_h, at};
      return g1;
    };
    const double g_next =
        consider(kPrimary, leg.criterion.field, leg.value, g, end_sample.variables.*leg.criterion.field - leg.value);
    for (std::size_t i = 0; i < run.armed.size(); ++i) {
      ArmedEvent& a = run.armed[i];
      const double target = value(leg.phases, a);
      a.distance =
          consider(i, a.criterion->field, target, a.distance, end_sample.variables.*a.criterion->field - target);
    }
    if (first.which) end_sample = sample(run.active, run.t + first.h, first.at);
    run.t += first.which ? first.h : h;
    run.x = first.which ? first.at : next;
    g = g_next;
    const double altitude = end_sample.variables.altitude;
    result.samples.push_back(std::move(end_sample));
    if (altitude < leg.options.min_altitude || altitude > leg.options.max_altitude) {
      return std::optional<std::size_t>();
    }
    if (first.which) return first.which;
    return std::nullopt;
  }

  static Planet<double> validated(Planet<double> planet) {
    planet.validate();
    return planet;
  }

  static std::string phase_name(const std::vector<PhaseInput<double>>& phases, std::size_t k) {
    return phases[k].name.empty() ? std::to_string(k + 1) : phases[k].name;
  }

  static std::string describe(const std::string& variable, double value) {
    std::ostringstream text;
    text << variable << " = " << value;
    return text.str();
  }

  static EventKind kind(const std::vector<PhaseInput<double>>& phases, const ArmedEvent& a) {
    return phases[a.phase].interrupts[a.index].kind;
  }

  static double value(const std::vector<PhaseInput<double>>& phases, const ArmedEvent& a) {
    return phases[a.phase].interrupts[a.index].values[a.next];
  }

  static bool is_load_rate(const std::string& variable) {
    return find_flight_variable(variable).field == &FlightVariables::sensed_acceleration_rate;
  }

  static bool is_time(double FlightVariables::*field) {
    return field == &FlightVariables::time || field == &FlightVariables::time_since_event;
  }

  static std::string_view find_name(double FlightVariables::*field) {
    for (const auto& info : kFlightVariableInfo)
      if (info.field == field) return info.name;
    return "?";
  }

  /// The criterion of `event` after checking it can be monitored from time `t` (s).
  static const FlightVariableInfo& validated_interrupt(const InterruptEvent<double>& event, double t) {
    const std::string what = "the interrupt '" + event.name + "'";
    const PhaseInput<double>& changes = event.changes;
    if (!changes.name.empty() || !changes.end.variable.empty() || !changes.interrupts.empty()) {
      throw InputError(what + "'s changes give a name, an end criterion or interrupts, which an interrupt does not use",
                       "name the interrupt in InterruptEvent::name, and arm further events in a phase");
    }
    const FlightVariableInfo& criterion = find_flight_variable(event.variable);
    if (event.values.empty()) throw InputError(what + " has no value", "give the criterion's value(s)");
    if (event.kind == EventKind::secondary && event.values.size() > 1) {
      throw InputError(what + " is secondary but has " + std::to_string(event.values.size()) + " values",
                       "make it a roving event to repeat it");
    }
    for (std::size_t i = 0; i < event.values.size(); ++i) {
      const double v = event.values[i];
      const double earliest = criterion.field == &FlightVariables::time ? t : 0.0;
      if (!std::isfinite(v) || (is_time(criterion.field) && (v <= earliest || (i > 0 && v <= event.values[i - 1])))) {
        std::ostringstream problem;
        problem << what << "'s value " << v << " of " << criterion.name << " cannot occur";
        throw InputError(problem.str(), is_time(criterion.field)
                                            ? "give finite times that lie ahead, in increasing order"
                                            : "give finite values");
      }
    }
    return criterion;
  }

  /// Fills the dictionary's variables that do not depend on the attitude into `f` and returns the
  /// velocity relative to the air; the latitude, longitude, flight-path angles and altitude rate
  /// only `with_angles`, else 0.
  Vector3<Eci> variables_before_attitude(const PhaseData& active, double t, const State3<double>& x, bool with_angles,
                                         FlightVariables& f) const {
    const Vector3<Eci>& r = x.position;
    const Vector3<Eci>& v = x.velocity;
    f.time = t;
    f.time_since_event = t - active.event_time;
    f.time_reference_1 = time_reference(active, 0, t);
    f.time_reference_2 = time_reference(active, 1, t);
    f.time_reference_3 = time_reference(active, 2, t);
    f.mass = x.mass;
    f.weight = x.mass * kStandardGravity;
    f.propellant_mass = x.mass - active.stage.structure_mass;
    f.propellant_consumed = active.consumed_at_event + (active.mass_at_event - x.mass) * active.consumed_fraction;
    f.altitude = ellipsoid_.radial_altitude(r);
    const AtmosphereState<double> air = atmosphere_(f.altitude);
    f.pressure = air.pressure;
    f.temperature = air.temperature;
    f.density = air.density;
    const Vector3<Eci> v_relative = earth_relative_velocity(planet_, r, v);
    const Vector3<Eci> v_air = atmosphere_velocity(x, v_relative, f.altitude);
    f.relative_speed = v_relative.norm();
    f.atmosphere_speed = std::same_as<W, NoWind<double>> ? f.relative_speed : v_air.norm();
    f.inertial_speed = v.norm();
    f.mach = air.speed_of_sound > 0.0 ? f.atmosphere_speed / air.speed_of_sound : 0.0;
    f.dynamic_pressure = 0.5 * air.density * f.atmosphere_speed * f.atmosphere_speed;
    if (with_angles) {
      const Vector3<Ecr> r_ecr = ecr_from_eci(planet_, t) * r;
      f.geocentric_latitude = Ellipsoid<double>::geocentric_latitude(r);
      f.longitude = std::atan2(r_ecr.y(), r_ecr.x());
      f.downrange = range_.downrange(r_ecr, planet_.equatorial_radius);
      f.crossrange = range_.crossrange(r_ecr, planet_.equatorial_radius);
      // atan2 of the radial and horizontal components: no asin of a ratio rounded past 1.
      f.inertial_flight_path_angle = std::atan2(dot(r, v), cross(r, v).norm());
      f.relative_flight_path_angle = std::atan2(dot(r, v_relative), cross(r, v_relative).norm());
      f.altitude_rate = dot(r, v) / r.norm();
    } else {
      f.geocentric_latitude = f.longitude = f.downrange = f.crossrange = f.inertial_flight_path_angle =
          f.relative_flight_path_angle = f.altitude_rate = 0.0;
    }
    f.heat_load = x.heat_load;
    f.heating_indicator = x.heating_indicator;
    if (active.heats) {
      f.heat_rate = active.heating.heat_rate(f);
      f.tps_mass = active.heating.tps_mass(x.heat_load);
    } else {
      f.heat_rate = f.tps_mass = 0.0;
    }
    return v_air;
  }

  /// Applies an event's `input` (a phase's, or an interrupt's changes) at `run`'s point, with
  /// `end` the criterion of the phase's end (for piecewise-linear steering).
  void apply(const PhaseInput<double>& input, const EndCriterion<double>& end, Run& run, bool first) const {
    PhaseData& active = run.active;
    // The variables at the end of what went before, from which the new data carry on.
    const FlightVariables previous = first ? FlightVariables{} : variables(active, run.t, run.x);
    if (first && !input.stage) {
      throw InputError("the first phase gives no stage", "give the first phase a Stage (masses, engines)");
    }
    if (!std::isfinite(end.value)) {
      throw InputError("the end value of " + end.variable + " is not finite", "give a finite end value");
    }
    active.computes_load_rate = active.computes_load_rate || is_load_rate(end.variable);
    apply_vehicle(input, active, run.x, first, previous.propellant_consumed);
    if (input.step) {
      if (!(0.0 < *input.step)) throw InputError("the integration step is not positive", "give a step in s > 0");
      active.step = *input.step;
    }
    if (input.max_acceleration) {
      if (std::isnan(*input.max_acceleration)) {
        throw InputError("the acceleration limit is NaN", "give a limit in m/s^2, or 0 for none");
      }
      active.max_acceleration = *input.max_acceleration;
    }
    if (input.attitude) active.attitude = *input.attitude;
    if (input.acceleration_steering) {
      if (input.acceleration_steering->unknowns.empty() && input.acceleration_steering->equations.empty()) {
        active.acceleration_steering.reset();
      } else {
        active.acceleration_steering = input.acceleration_steering->validate();
        for (std::size_t i = 0; i < active.acceleration_steering->equations.size(); ++i) {
          active.steering_equation_fields[i] =
              find_flight_variable(active.acceleration_steering->equations[i].variable).field;
        }
      }
    }
    if (input.guidance) {
      if (*input.guidance != 0 && std::same_as<Guide, NoGuidance>) {
        throw InputError("the phase turns guidance on (mode " + std::to_string(*input.guidance) +
                             "), but the simulator has no guidance",
                         "compose the simulator with one: simulator.with_guidance(your_guidance)");
      }
      active.guidance_mode = *input.guidance;
    }
    if (active.guidance_mode != 0 && active.acceleration_steering) {
      throw InputError("both the user guidance and generalized acceleration steering would steer the phase",
                       "turn one of them off (guidance = 0, or an empty AccelerationSteering)");
    }
    if (input.constraint) active.constraint = *input.constraint;
    if (input.integrator) {
      std::visit(
          [](const auto& integrator) {
            if constexpr (requires { integrator.control; }) integrator.control.validate();
          },
          *input.integrator);
      active.integrator = *input.integrator;
    }
    active.event_time = run.t;
    for (std::size_t i = 0; i < 3; ++i) {
      if (const auto& change = input.time_references[i]) {
        const double value = change->value.value_or(time_reference(active, i, run.t));
        const double rate = change->rate.value_or(active.time_reference_rate[i]);
        if (!(std::isfinite(value) && std::isfinite(rate))) {
          throw InputError("time reference " + std::to_string(i + 1) + " is given a value or rate that is not finite",
                           "give finite values in s and rates in s/s");
        }
        active.time_reference_base[i] = value;
        active.time_reference_rate[i] = rate;
        active.time_reference_since[i] = run.t;
      }
    }
    apply_steering(input, end, active, run.t, run.x, {previous.roll, previous.yaw, previous.pitch});
  }

  /// The stage, engines, jettison and propellant accounting of `input` (seed eqs. 5-10).
  void apply_vehicle(const PhaseInput<double>& input, PhaseData& active, State3<double>& x, bool first,
                     double consumed) const {
    if (input.stage && !(input.stage->structure_mass >= 0.0 && input.stage->propellant_mass >= 0.0 &&
                         std::isfinite(input.stage->structure_mass) && std::isfinite(input.stage->propellant_mass))) {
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
        x.mass = active.stage.structure_mass + active.stage.propellant_mass;
        if (first) x = initial_state(x.mass);
      }
    }
    if (input.engines) active.stage.engines = *input.engines;
    if (input.heating) {
      active.heating = input.heating->validate();
      active.heats = !std::holds_alternative<NoHeating>(active.heating.rate);
      active.heating_needs_angles =
          std::any_of(kAngleFields.begin(), kAngleFields.end(), [&](auto field) { return active.heating.uses(field); });
    }
    const auto* coefficients =
        active.stage.aerodynamics ? std::get_if<CoefficientAerodynamics>(&*active.stage.aerodynamics) : nullptr;
    const auto uses = [&](double FlightVariables::*field) { return coefficients && coefficients->uses(field); };
    active.aerodynamics_need_angles = std::any_of(kAngleFields.begin(), kAngleFields.end(), uses);
    active.aerodynamics_need_wind_angles = uses(&FlightVariables::sideslip_angle) || uses(&FlightVariables::bank_angle);
    if (input.jettison_mass && input.jettison_mass_fraction) {
      throw InputError("the phase gives both a jettison mass and a jettison mass-fraction table", "give one of them");
    }
    std::optional<double> dropped = input.jettison_mass;
    if (input.jettison_mass_fraction) {
      const double initial = active.stage.propellant_mass;
      const double lambda = (*input.jettison_mass_fraction)(initial);
      if (!(0.0 < lambda && lambda <= 1.0)) {
        throw InputError("the stage mass fraction " + std::to_string(lambda) + " at the stage's initial propellant " +
                             std::to_string(initial) + " kg is not in (0, 1]",
                         "give mass fractions propellant / (propellant + structure) in (0, 1]");
      }
      dropped = initial * (1.0 / lambda - 1.0);  // seed eq. 10
    }
    if (dropped) {
      if (!(0.0 <= *dropped && *dropped < active.stage.structure_mass)) {
        throw InputError("the jettison mass " + std::to_string(*dropped) + " kg is not between 0 and the structure's " +
                             std::to_string(active.stage.structure_mass) + " kg",
                         "jettison part of the structure, or give a new stage");
      }
      active.stage.structure_mass -= *dropped;
      x.mass -= *dropped;
    }
    if (keeps_mass) {
      if (!(active.stage.propellant_mass < active.stage.structure_mass)) {
        throw InputError("the stage's propellant of " + std::to_string(active.stage.propellant_mass) +
                             " kg is not less than the vehicle's mass of " +
                             std::to_string(active.stage.structure_mass) + " kg after the jettison",
                         "load less propellant, or jettison less");
      }
      active.stage.structure_mass -= active.stage.propellant_mass;
    }
    if (!(0.0 < x.mass)) throw InputError("the vehicle's mass is not positive", "give positive stage masses");
    set_engines(active);
    if (input.propellant_engines) active.propellant_engines = *input.propellant_engines;
    active.consumed_at_event = input.propellant_consumed ? *input.propellant_consumed : consumed;
    if (!std::isfinite(active.consumed_at_event)) {
      throw InputError("the initial propellant consumed is not finite", "give it in kg");
    }
    active.mass_at_event = x.mass;
    active.consumed_fraction = counted_fraction(active);
  }

  /// Validates the stage's engines and sums the rockets' thrust terms.
  static void set_engines(PhaseData& active) {
    const std::vector<Engine<double>>& engines = active.stage.engines;
    if (engines.size() > 15) {
      throw InputError("the stage has " + std::to_string(engines.size()) + " engines",
                       "give at most 15 engines per phase, as POST allows");
    }
    active.rocket_vacuum_thrust = active.rocket_exit_area = Vector3<Body>();
    active.rocket_mass_flow = 0.0;
    active.air_breathing_count = 0;
    for (std::size_t e = 0; e < engines.size(); ++e) {
      std::visit(
          [&](const auto& engine) {
            const Vector3<Body> u = engine.validate().direction();
            active.thrust_direction[e] = u;
            if constexpr (std::same_as<std::decay_t<decltype(engine)>, RocketEngine<double>>) {
              active.rocket_vacuum_thrust += u * engine.vacuum_thrust;
              active.rocket_exit_area += u * engine.exit_area;
              active.rocket_mass_flow += engine.mass_flow(1.0);
            } else {
              active.air_breathing[active.air_breathing_count++] = e;
            }
          },
          engines[e]);
    }
  }

  /// The counted engines' share of the flow; constant between events when it is 1 or all are rockets.
  static double counted_fraction(const PhaseData& active) {
    if (!active.propellant_engines) return 1.0;
    const std::vector<Engine<double>>& engines = active.stage.engines;
    std::vector<bool> counted(engines.size(), false);
    for (const std::size_t e : *active.propellant_engines) {
      if (e >= engines.size()) {
        throw InputError("the propellant accounting counts engine " + std::to_string(e) + " of a stage with " +
                             std::to_string(engines.size()) + " engines",
                         "give engine indices from 0 for the stage in force");
      }
      counted[e] = true;
    }
    double total = 0.0, share = 0.0;
    bool all = true;
    for (std::size_t e = 0; e < engines.size(); ++e) {
      all = all && counted[e];
      if (const auto* rocket = std::get_if<RocketEngine<double>>(&engines[e])) {
        total += rocket->mass_flow(1.0);
        if (counted[e]) share += rocket->mass_flow(1.0);
      } else if (!std::all_of(counted.begin(), counted.end(), [](bool c) { return c; })) {
        throw InputError("the propellant accounting counts only some engines of a stage with air-breathing engines",
                         "count all engines, or only rocket engines in a stage without turbojets and ramjets");
      }
    }
    if (all || total == 0.0) return 1.0;
    return share / total;
  }

  /// Resolves the three steering channels at the event: a given law replaces the channel's, and
  /// every law carries on from the angles `carried` (roll, yaw, pitch) at the event.
  void apply_steering(const PhaseInput<double>& input, const EndCriterion<double>& end, PhaseData& active, double t,
                      const State3<double>& x, const std::array<double, 3>& carried) const {
    FlightVariables start;
    variables_before_attitude(active, t, x, true, start);
    const std::optional<SteeringLaw<double>>* given[3] = {&input.roll, &input.yaw, &input.pitch};
    active.steering_needs_angles = active.feedback_after_attitude = false;
    for (int c = 0; c < 3; ++c) {
      SteeringChannel& channel = active.channel[c];
      if (*given[c]) channel.law = **given[c];
      channel.start_angle = carried[c];
      channel.zero = false;
      if (const auto* p = std::get_if<SteeringPolynomial<double>>(&channel.law)) {
        channel.argument = steering_argument(p->variable, "steering by");
        // c0 given, or chosen so that the angle is continuous across the event.
        channel.start_angle = *given[c] && p->c0 ? *p->c0 : carried[c] - p->angle(0.0, start.*channel.argument);
        channel.zero = channel.start_angle == 0.0 && p->coefficients == std::array<double, 3>{};
      } else if (const auto* table = std::get_if<SteeringTable<double>>(&channel.law)) {
        channel.argument = steering_argument(table->variable, "steering by");
      } else if (const auto* f = std::get_if<SteeringFeedback<double>>(&channel.law)) {
        f->validate();
        channel.feedback = {steering_argument(f->nominal_variable, "a nominal steering profile in"),
                            find_flight_variable(f->variable).field,
                            steering_argument(f->desired_variable, "a desired feedback profile in"),
                            f->rate_variable.empty() ? nullptr : find_flight_variable(f->rate_variable).field};
        for (const std::size_t k : {1, 3}) {
          if (channel.feedback[k] && !find_flight_variable(k == 1 ? f->variable : f->rate_variable).before_attitude) {
            active.feedback_after_attitude = true;
          }
        }
        for (const auto field : channel.feedback) {
          active.steering_needs_angles = active.steering_needs_angles || (field && needs_angles(field));
          active.computes_load_rate = active.computes_load_rate || field == &FlightVariables::sensed_acceleration_rate;
        }
        channel.argument = channel.feedback[0];
      } else {
        channel.argument = steering_argument(end.variable, "a piecewise-linear steering law ending on");
        channel.start_argument = start.*channel.argument;
        if (end.value == channel.start_argument) {
          throw InputError("a piecewise-linear steering law ends where it starts (" + end.variable + " = " +
                               std::to_string(end.value) + " at the phase's start)",
                           "give the phase an end event that lies ahead");
        }
        const double target = std::get<SteeringToEvent<double>>(channel.law).target;
        channel.slope = (target - channel.start_angle) / (end.value - channel.start_argument);
      }
      active.steering_needs_angles = active.steering_needs_angles || needs_angles(channel.argument);
    }
  }

  /// The velocity relative to the air in ECI, `V_A = V_I - Omega_p x r - V_W` (seed eq. 4 and the
  /// equation after it), from the Earth-relative velocity; the wind's north-east-down axes come
  /// from the position (geocentric).
  Vector3<Eci> atmosphere_velocity(const State3<double>& x, const Vector3<Eci>& v_relative, double altitude) const {
    if constexpr (std::same_as<W, NoWind<double>>) {
      return v_relative;
    } else {
      const Vector3<Geographic> w = wind_(altitude);
      return v_relative - geographic_from_eci(x.position).inverse_times(w);
    }
  }

  /// `C_body_eci` from the channels' angles (rad) as `angles` says: inertial Euler angles from the
  /// launch frame, relative Euler angles from the geographic axes, or bank, sideslip and angle
  /// of attack from the wind axes of the velocity relative to the air (`v_air`) or the inertial one.
  [[gnu::always_inline]] Rotation<Body, Eci> attitude(AttitudeAngles angles, double roll, double yaw, double pitch,
                                                      const State3<double>& x, const Vector3<Eci>& v_air) const {
    switch (angles) {
      case AttitudeAngles::inertial_euler:
        return body_from_eci(roll, yaw, pitch, C_launch_eci_);
      case AttitudeAngles::relative_euler:
        return rotation_from_euler<YawPitchRoll, Body>(EulerAngles<double>{yaw, pitch, roll},
                                                       geographic_from_eci(x.position));
      case AttitudeAngles::aerodynamic:
        return body_from_eci(roll, -yaw, pitch, wind_from_eci(v_air, x.position));
      case AttitudeAngles::inertial_aerodynamic:
        return body_from_eci(roll, -yaw, pitch, wind_from_eci(x.velocity, x.position));
    }
    throw InputError("unknown attitude angles", "use one of AttitudeAngles");
  }

  /// The ground constraints of seed Table 9 on the inertial acceleration `a`: holddown
  /// `A_I = omega x V_I`; horizontal takeoff keeps the horizontal part of `a` and sets the radial
  /// one to `-(v_xG^2 + v_yG^2) / r`.
  void constrain(GroundConstraint constraint, const State3<double>& x, Vector3<Eci>& a) const {
    if (constraint == GroundConstraint::vertical_holddown) {
      a = cross(planet_angular_velocity(planet_), x.velocity);
    } else if (constraint == GroundConstraint::horizontal_takeoff) {
      const double r = x.position.norm();
      const Vector3<Eci> up = x.position / r;
      const double climb = dot(x.velocity, up);
      const double horizontal2 = x.velocity.squared_norm() - climb * climb;
      a -= up * (dot(a, up) + horizontal2 / r);
    }
  }

  /// The field of a steering law's argument; it must be known before the attitude. The latitude,
  /// longitude, flight-path angles and altitude rate are computed only when a law needs them.
  static double FlightVariables::*steering_argument(const std::string& name, const std::string& use) {
    const FlightVariableInfo& info = find_flight_variable(name);
    if (!info.before_attitude) {
      throw InputError(use + " '" + name + "', which depends on the attitude it would set",
                       "steer by a variable known before the attitude (time, altitude, speeds, Mach, ...)");
    }
    return info.field;
  }

  /// The variables computed only when a model needs them (`variables_before_attitude`).
  static constexpr std::array<double FlightVariables::*, 7> kAngleFields{&FlightVariables::geocentric_latitude,
                                                                         &FlightVariables::longitude,
                                                                         &FlightVariables::downrange,
                                                                         &FlightVariables::crossrange,
                                                                         &FlightVariables::inertial_flight_path_angle,
                                                                         &FlightVariables::relative_flight_path_angle,
                                                                         &FlightVariables::altitude_rate};

  static bool needs_angles(double FlightVariables::*field) {
    return std::find(kAngleFields.begin(), kAngleFields.end(), field) != kAngleFields.end();
  }

  static void require_finite(const State3<double>& x, double t) {
    if (!x.finite()) {
      ErrorLocation where;
      where.time = t;
      throw DomainError("the state became non-finite", "check the vehicle data and the step size", where);
    }
  }

  TrajectorySample sample(const PhaseData& active, double t, const State3<double>& x) const {
    return {variables(active, t, x), x};
  }

  FlightVariables variables(const PhaseData& active, double t, const State3<double>& x) const {
    FlightVariables v;
    derivative(active, t, x, &v);
    return v;
  }

  Planet<double> planet_;
  G gravity_;
  W wind_;
  Guide guidance_;
  Ellipsoid<double> ellipsoid_;
  A atmosphere_;
  LaunchSite site_;
  Rotation<Launch, Eci> C_launch_eci_;
  RangeReference<double> range_;
};

}  // namespace post
