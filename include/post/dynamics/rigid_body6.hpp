#pragma once
/// \file
/// \brief The 6DOF equations of motion of a rigid body (6D POST): the translational equations of
/// 3DOF with the attitude integrated instead of steered, the quaternion kinematics (seed eq. 19)
/// and Euler's equations with a varying inertia (seed eq. 27), turned by the aerodynamic and
/// thrust moments about the centre of mass.

#include <Eigen/Dense>

#include <cmath>
#include <concepts>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "post/core/error.hpp"
#include "post/core/euler.hpp"
#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude.hpp"
#include "post/dynamics/attitude_autopilot.hpp"
#include "post/dynamics/flight_control.hpp"
#include "post/dynamics/flight_environment.hpp"
#include "post/dynamics/force_assembly.hpp"
#include "post/dynamics/ground_constraint.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/dynamics/model_piece.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/dynamics/rate_along.hpp"
#include "post/dynamics/rotation_variables.hpp"
#include "post/dynamics/state6.hpp"
#include "post/fwd.hpp"
#include "post/planet/concepts.hpp"
#include "post/planet/gravity.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/planet_frames.hpp"
#include "post/planet/wind.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/mass_properties.hpp"
#include "post/vehicle/model_set.hpp"
#include "post/vehicle/rocket_engine.hpp"
#include "post/vehicle/thrust_direction.hpp"

namespace post {

/// \brief What a rigid body's start rates are relative to.
enum class StartRates {
  inertial,         ///< the body's rates relative to the inertial frame
  planet_relative,  ///< relative to the turning planet: omega = omega_R + C_body_eci Omega_p
  /// from the rates of the start's three angles (`RigidBodyStart::roll_rate` ...): the body's
  /// rate relative to the angle set's reference frame, plus that frame's own (north-east-down
  /// turns as the vehicle moves over the planet); inertial and relative Euler angles only
  angle_rates,
};

/// \brief How a rigid body starts turning: its attitude as three angles of one of the angle sets
/// steering knows (`AttitudeAngles`: inertial Euler from the launch frame, relative Euler from
/// north-east-down, aerodynamic from the air-relative velocity; rad) and its body rates p, q, r
/// (rad/s, body axes) relative to the inertial frame or to the planet, or the three angles' rates
/// (rad/s). The mass properties come from each phase's stage.
template <Scalar T>
struct RigidBodyStart {
  AttitudeAngles angles = AttitudeAngles::inertial_euler;
  T roll{};
  T yaw{};
  T pitch{};
  Vector3<Body, T> body_rates;
  StartRates rates = StartRates::inertial;
  T roll_rate{};   ///< rad/s, with `StartRates::angle_rates`
  T yaw_rate{};    ///< rad/s
  T pitch_rate{};  ///< rad/s

  /// \brief Throws `InputError` unless the angles and rates are finite, and for angle rates given
  /// with body rates or with the aerodynamic angles (whose frame turns with the forces).
  const RigidBodyStart& validate() const {
    using std::isfinite;
    if (!(isfinite(roll) && isfinite(yaw) && isfinite(pitch) && body_rates.components().allFinite() &&
          isfinite(roll_rate) && isfinite(yaw_rate) && isfinite(pitch_rate))) {
      std::ostringstream problem;
      problem << "the rigid body's start angles (roll " << roll << ", yaw " << yaw << ", pitch " << pitch
              << " rad), body rates (" << body_rates.x() << ", " << body_rates.y() << ", " << body_rates.z()
              << " rad/s) or angle rates (" << roll_rate << ", " << yaw_rate << ", " << pitch_rate
              << " rad/s) are not finite";
      throw InputError(problem.str(), "give finite angles in rad and rates in rad/s");
    }
    if (angles == AttitudeAngles::body_rates) {
      throw InputError("the rigid body's start gives its attitude as body rates, which set no attitude",
                       "give the start attitude as inertial or relative Euler or aerodynamic angles, and the "
                       "rates as body_rates");
    }
    const bool angle_rates = !(roll_rate == T(0) && yaw_rate == T(0) && pitch_rate == T(0));
    if (rates == StartRates::angle_rates) {
      if (!(body_rates.x() == T(0) && body_rates.y() == T(0) && body_rates.z() == T(0))) {
        throw InputError("the rigid body's start gives both body rates and angle rates",
                         "give the angle rates (roll_rate, yaw_rate, pitch_rate) or the body rates, not both");
      }
      if (angles == AttitudeAngles::aerodynamic) {
        throw InputError(
            "the rigid body's start gives the aerodynamic angles' rates, whose frame turns with the "
            "air-relative velocity and so with forces not known before the first phase",
            "give the body rates, or the angles and their rates as inertial or relative Euler angles");
      }
    } else if (angle_rates) {
      throw InputError("the rigid body's start gives angle rates, but its rates are not StartRates::angle_rates",
                       "set rates = StartRates::angle_rates, or give the body rates instead");
    }
    return *this;
  }
};

/// \brief Rigid-body motion (seed eqs. 19 and 27): translation as in `Translational3` (the same
/// force assembly, with the attitude from the state), the quaternion kinematics
/// `dq/dt = 1/2 q ⊗ (0, omega)` and Euler's equations `I domega/dt = M - omega x I omega - I' omega`
/// with the stage's inertia tensor `I` at the vehicle's mass and `I' = dI/dm dm/dt`. The moment
/// about the centre of mass r_cg is the thrust's, each engine's force acting at its gimbal point,
/// `sum (r_e - r_cg) x F_e`, plus the aerodynamic one moved from the moment reference point,
/// `M_ref + (r_ref - r_cg) x F_A`. The equations use the unit quaternion `q / |q|`; the phase
/// engine renormalizes the state's quaternion at every event (`at_event`). Each phase's stage
/// must give its mass properties. A `Dynamics` (concepts.hpp). Without an autopilot (`NoAutopilot`)
/// its phases do not steer; with a `FlightControl` (an `AttitudeAutopilot`, a
/// `FlightControlSystem`, a user's own) their steering laws are the guidance: they command the
/// attitude the control tracks, through its commanded moment or its effectors (surface
/// deflections the aerodynamic terms read, reaction-jet forces and moments, engine gimbals), whose
/// actuator states the state carries.
template <Atmosphere A, class G = ZonalGravity<typename A::scalar>, WindModel W = NoWind<typename A::scalar>,
          class Models = AllModels, class Autopilot = NoAutopilot>
requires GravityModel<G, typename A::scalar>
class RigidBody6 {
  static_assert(std::same_as<Autopilot, NoAutopilot> || FlightControl<Autopilot, typename A::scalar>,
                "the autopilot must be NoAutopilot or model FlightControl (dynamics/flight_control.hpp)");
  static_assert(!Models::has_velocity_losses,
                "the 6DOF state does not integrate the velocity losses: list IntegratedOutputs<VelocityLosses> in "
                "a 3DOF simulator's model set");

 public:
  using scalar = typename A::scalar;
  static constexpr bool kAutopilot = !std::same_as<Autopilot, NoAutopilot>;
  /// The flight control's states (its actuators'), integrated with the vehicle's.
  static constexpr std::size_t kControlStates = [] {
    if constexpr (kAutopilot)
      return std::size_t{Autopilot::states};
    else
      return std::size_t{0};
  }();
  using State = State6<scalar, kControlStates>;
  using models = Models;
  using Data = PhaseData<scalar, Models>;
  using Environment = FlightEnvironment<scalar, A, G, W>;
  /// The 3DOF models' piece and the mass-property table's interval.
  using Piece = std::pair<ModelPiece, int>;
  /// The attitude is integrated: the phases' steering commands the autopilot, if there is one.
  static constexpr bool steers_attitude = kAutopilot;
  static constexpr bool has_guidance = false;
  /// s: how far past its time an evaluation reads the steering. The commanded attitude's rate
  /// looks 1 ms ahead, and the load's rate evaluates 1 ms ahead again (dynamics/rate_along.hpp).
  static constexpr double evaluation_lookahead = kAutopilot ? 2e-3 : 0.0;

  RigidBody6(Planet<scalar> planet, A atmosphere, LaunchSite<scalar> site, G gravity, W wind,
             RigidBodyStart<scalar> start, Autopilot autopilot = {})
      : environment_(std::move(planet), std::move(atmosphere), site, std::move(gravity), std::move(wind)),
        start_(start.validate()),
        autopilot_(validated(std::move(autopilot))) {}

  const Environment& environment() const { return environment_; }
  const Planet<scalar>& planet() const { return environment_.planet(); }
  const LaunchSite<scalar>& site() const { return environment_.site(); }
  const RigidBodyStart<scalar>& start() const { return start_; }
  const Autopilot& autopilot() const { return autopilot_; }

  /// \brief The same dynamics starting from `site`.
  RigidBody6 with_site(const LaunchSite<scalar>& site) const {
    return RigidBody6(environment_.planet(), environment_.atmosphere(), site, environment_.gravity(),
                      environment_.wind(), start_, autopilot_);
  }

  /// \brief The time of the initial state, s.
  const scalar& start_time() const { return environment_.site().time; }

  /// \brief The state at the start with mass `mass` (kg): as the launch site gives it, with the
  /// start's attitude and body rates and the flight control's initial states.
  State initial_state(const scalar& mass) const {
    const auto [r, v] = environment_.initial_position_velocity();
    State x;
    x.position = r;
    x.velocity = v;
    x.mass = mass;
    FlightVariables<T> at;
    const Vector3<Eci, T> v_air = environment_.variables_before_attitude(Data{}, start_time(), x, false, at);
    const Rotation<Body, Eci, T> C_body_eci = steered_attitude(start_.angles, start_.roll, start_.yaw, start_.pitch,
                                                               environment_.launch_frame(), r, v, v_air);
    x.attitude = Quaternion<Body, Eci, T>::from_rotation(C_body_eci).coefficients();
    x.body_rates = start_.body_rates;
    if (start_.rates == StartRates::planet_relative) x.body_rates += C_body_eci * planet_angular_velocity(planet());
    if (start_.rates == StartRates::angle_rates) x.body_rates = rates_of_angles(r, v, v_air);
    if constexpr (kAutopilot) x.controls = autopilot_.initial_controls();
    return x;
  }

  /// \brief `x` with its quaternion renormalized, as each event leaves it.
  State at_event(State x) const {
    x.attitude = x.q_body_eci().coefficients();
    return x;
  }

  /// \brief Throws `InputError` for a phase whose stage gives no mass properties, that steers by
  /// generalized acceleration (whose equations solve for the attitude the forces need, which an
  /// autopilot cannot follow) or by body rates (the body's own), or that lacks a constant-thrust rocket the flight
  /// control gimbals; the phase engine checks each phase's data with it.
  void check_phase(const Data& active) const {
    if constexpr (kGimbals) {
      for (std::size_t e = 0; e < active.gimbal_point.size(); ++e) {  // the 15 engines a phase may have
        if (!autopilot_.gimbals(e)) continue;
        const RocketEngine<T>* rocket =
            e < active.stage.engines.size() ? model_if<RocketEngine<T>>(active.stage.engines[e]) : nullptr;
        if (!rocket || rocket->tabulated()) {
          throw InputError("the flight control gimbals engine " + std::to_string(e + 1) +
                               ", which the phase's stage does not have as a rocket of constant thrust (it has " +
                               std::to_string(active.stage.engines.size()) + " engines)",
                           "gimbal the stage's constant-thrust rockets only, counting its engines from 0");
        }
      }
    }
    if (!active.stage.mass_properties) {
      throw InputError("the phase's stage gives no mass properties, which a rigid-body (6DOF) run needs",
                       "give the stage its MassProperties (centre of mass and inertia tensor)");
    }
    if (active.acceleration_steering) {
      throw InputError("the phase steers by generalized acceleration, which the 6DOF autopilot does not track",
                       "command the attitude with steering laws (polynomial, table, feedback, ...)");
    }
    if (active.attitude == AttitudeAngles::body_rates) {
      throw InputError("the phase steers by body rates, which are the rigid body's own states (6DOF)",
                       "command attitude angles for the autopilot to track (inertial or relative Euler, aerodynamic)");
    }
  }

  /// \brief The right-hand side at time `t` (s) and state `x` under `active`; fills the whole
  /// dictionary when `out` is given (the roll, yaw and pitch as inertial Euler angles from the
  /// launch frame). Allocates nothing.
  State derivative(const Data& active, const scalar& t, const State& x, FlightVariables<scalar>* out = nullptr) const {
    if (out) return evaluate<true>(active, t, x, *out);
    FlightVariables<scalar> local;
    return evaluate<false>(active, t, x, local);
  }

  void variables_before_attitude(const Data& active, const scalar& t, const State& x,
                                 FlightVariables<scalar>& f) const {
    environment_.variables_before_attitude(active, t, x, true, f);
  }

  Piece piece(const Data& active, const scalar& t, const State& x) const {
    FlightVariables<scalar> v;
    evaluate<false>(active, t, x, v);
    return {model_piece(environment_.atmosphere(), active, v), active.stage.mass_properties->piece(x.mass)};
  }

  /// \brief The angular momentum `C_eci_body I omega` (kg m^2/s, ECI) of `x` with inertia
  /// `inertia` (kg m^2, body axes).
  static Vector3<Eci, scalar> angular_momentum(const State& x, const Eigen::Matrix<scalar, 3, 3>& inertia) {
    return x.q_body_eci().inverse() * Vector3<Body, scalar>(inertia * x.body_rates.components());
  }

 private:
  using T = scalar;

  /// Without engines, aerodynamics or moments, no force acts but gravity and no moment at all,
  /// and no model reads the dictionary: an evaluation that does not fill it is gravity and the
  /// rotation alone.
  static constexpr bool kForces = Models::has_engines || Models::has_aerodynamics;
  static constexpr bool kHeating = Models::template has_heating<T>;
  /// The flight control can gimbal the model set's rockets.
  static constexpr bool kGimbals = [] {
    if constexpr (kAutopilot && Models::template has_engine<RocketEngine<T>, T>)
      return requires(const Autopilot& c, const State& x) {
        c.gimbal(x.controls, std::size_t{});
      };
    else
      return false;
  }();

  /// The body's inertial rates (body axes) from the start's angle rates: the rotation
  /// between the attitudes 1 ms either side, the angles moved along their rates and the position
  /// along the velocity `v` (which turns north-east-down), over 2 ms.
  Vector3<Body, T> rates_of_angles(const Vector3<Eci, T>& r, const Vector3<Eci, T>& v,
                                   const Vector3<Eci, T>& v_air) const {
    const T d = T(1e-3);
    const auto attitude_at = [&](const T& s) {
      return steered_attitude(start_.angles, start_.roll + s * start_.roll_rate, start_.yaw + s * start_.yaw_rate,
                              start_.pitch + s * start_.pitch_rate, environment_.launch_frame(),
                              Vector3<Eci, T>(r + v * s), v, v_air);
    };
    const Rotation<Body, Eci, T> behind = attitude_at(-d);
    return attitude_error(attitude_at(d), behind) / (T(2) * d);
  }

  /// The right-hand side, filling into `known` what it computes: the whole dictionary when
  /// `Full`, else what the models need.
  template <bool Full>
  State evaluate(const Data& active, const T& t, const State& x, FlightVariables<T>& known) const {
    MassPropertiesAt<T> scratch;
    const MassPropertiesAt<T>& mass = active.stage.mass_properties->at(x.mass, scratch);
    if constexpr (!Full && !kForces && !kHeating && !kAutopilot) {
      if (!active.stage.moments) return free_motion(active, x, mass);  // gravity and the rotation alone
    }
    return forced<Full>(active, t, x, mass, known);
  }

  /// The same with the mass properties `mass` at the state's mass.
  template <bool Full>
  State forced(const Data& active, const T& t, const State& x, const MassPropertiesAt<T>& mass,
               FlightVariables<T>& known) const {
    const Vector3<Eci, T> v_air = environment_.variables_before_attitude(active, t, x, Full, known);
    const Quaternion<Body, Eci, T> q = unit(x.attitude);
    const Rotation<Body, Eci, T> C_body_eci = q.to_rotation();
    if (Full) {
      inertial_euler_variables(C_body_eci, environment_.launch_frame(), known);
      environment_.pointing_variables(active, t, x.position, C_body_eci, known);
      attitude_variables(C_body_eci, x.position, known);
      mass_property_variables(mass, known);
    }
    rate_variables(active, x, C_body_eci, known);
    ControlEffect<T> effect;
    if constexpr (kAutopilot) effect = autopilot_.effect(x.controls, mass, known);
    const TranslationalRates<T> rates =
        assemble_forces<T, true>(environment_, active, x, v_air, C_body_eci, std::optional<T>(), known, Full);
    Vector3<Body, T> moment = moment_about_center_of_mass(active, rates, mass, known, Full);
    State derivative;
    derivative.position = x.velocity;
    derivative.velocity = rates.acceleration;
    derivative.mass = -rates.mass_flow;
    if constexpr (kAutopilot) {
      controlled<Full>(active, t, x, v_air, C_body_eci, mass, rates, effect, known, moment, derivative);
    } else if (Full) {
      const T nan = T(std::numeric_limits<double>::quiet_NaN());
      known.attitude_error = known.roll_command = known.pitch_command = known.yaw_command = nan;
      known.reaction_control_thrust = nan;
    }
    derivative.attitude = q.derivative(x.body_rates);
    derivative.body_rates = body_acceleration(x.body_rates, moment, mass, derivative.mass);
    if (active.heats) {
      derivative.heat_load = known.heat_rate;
      derivative.heating_indicator = active.heating.indicator_rate(known);
    }
    if (Full) {
      known.heat_rate_rate = active.heats ? heat_rate_rate(active, t, x, derivative) : T(0);
      known.sensed_acceleration_rate =
          active.computes_load_rate ? load_rate(active, t, x, derivative) : T(std::numeric_limits<double>::quiet_NaN());
    }
    return derivative;
  }

  /// Adds the flight control's part to `moment` and `derivative`: its effectors' force (within
  /// the ground constraint), moment and propellant flow, then its response to the guidance's
  /// attitude error (a commanded moment, its states' rates); jets firing on a stage whose
  /// propellant is gone are a `DomainError`; the sensed acceleration in `known`
  /// includes the effectors' force, and with `Full` the attitude error and the total moment go in.
  template <bool Full>
  void controlled(const Data& active, const T& t, const State& x, const Vector3<Eci, T>& v_air,
                  const Rotation<Body, Eci, T>& C_body_eci, const MassPropertiesAt<T>& mass,
                  const TranslationalRates<T>& rates, const ControlEffect<T>& effect, FlightVariables<T>& known,
                  Vector3<Body, T>& moment, State& derivative) const {
    ControlEffect<T> effected = effect;
    if constexpr (kGimbals) add_gimbals(active, x, mass, known, effected);
    moment += effected.moment;
    derivative.velocity += C_body_eci.inverse_times(effected.force) / x.mass;
    constrain(active.constraint, environment_.planet(), x.position, x.velocity, derivative.velocity);
    if (effected.mass_flow > T(0) && x.mass <= active.stage.structure_mass) {
      std::ostringstream problem;
      problem << "the flight control's jets have burned the stage's propellant: its mass is " << x.mass
              << " kg at t = " << t << " s, its structure " << active.stage.structure_mass << " kg";
      throw DomainError(problem.str(), "give the stage the jets' propellant (Stage::propellant_mass)");
    }
    derivative.mass -= effected.mass_flow;
    if (Full || active.computes_load_rate) {
      const Vector3<Body, T> sensed = (rates.thrust + rates.aerodynamic + effected.force) / x.mass;
      known.sensed_acceleration = sensed.norm();
      if (Full) {
        known.sensed_acceleration_x = sensed.x();
        known.sensed_acceleration_y = sensed.y();
        known.sensed_acceleration_z = sensed.z();
      }
    }
    const Vector3<Body, T> phi = attitude_error(commanded_attitude(active, x, v_air, known), C_body_eci);
    const Vector3<Body, T> command_rate = autopilot_.command_rate() == CommandRate::fed_forward
                                              ? commanded_rate(active, t, x, derivative, known)
                                              : Vector3<Body, T>();
    const ControlResponse<T, kControlStates> response = autopilot_.respond(
        ControlInputs<T>{t, phi, x.body_rates, command_rate, mass, derivative.mass, moment}, x.controls, known, Full);
    moment += response.moment;
    derivative.controls = response.state_rates;
    if (Full) {
      known.attitude_error = phi.norm();
      known.roll_moment = moment.x();
      known.pitch_moment = moment.y();
      known.yaw_moment = moment.z();
    }
  }

  /// The attitude the steering channels command: their angles from the dictionary `known` (the
  /// actual attitude's, so that feedback laws read the angles flown), in the phase's angle set.
  Rotation<Body, Eci, T> commanded_attitude(const Data& active, const State& x, const Vector3<Eci, T>& v_air,
                                            const FlightVariables<T>& known) const {
    return steered_attitude(active.attitude, active.channel[0].angle(known), active.channel[1].angle(known),
                            active.channel[2].angle(known), environment_.launch_frame(), x.position, x.velocity, v_air);
  }

  /// Adds to `effect` what the gimbals' deflections change of the constant rockets' thrust, at
  /// the throttle and pressure in `known`: `dF = |F_e| (u(dp + d_p, dy + d_y) - u(dp, dy))` acting
  /// at the engine's gimbal point, `dM = (r_e - r_cg) x dF` (seed eq. 14's direction).
  void add_gimbals(const Data& active, const State& x, const MassPropertiesAt<T>& mass, const FlightVariables<T>& known,
                   ControlEffect<T>& effect) const {
    for (std::size_t e = 0; e < active.stage.engines.size(); ++e) {
      const GimbalDeflection<T> d = autopilot_.gimbal(x.controls, e);
      if (d.pitch == T(0) && d.yaw == T(0)) continue;
      const RocketEngine<T>& rocket = *model_if<RocketEngine<T>>(active.stage.engines[e]);  // check_phase's
      const Vector3<Body, T> turn =
          thrust_direction(T(rocket.pitch_incidence + d.pitch), T(rocket.yaw_incidence + d.yaw)) - rocket.direction();
      const Vector3<Body, T> force = turn * rocket.thrust(known.pressure, known.throttle);
      effect.force += force;
      effect.moment += cross(Vector3<Body, T>(rocket.gimbal_point - mass.center_of_mass), force);
    }
  }

  /// The commanded attitude's angular velocity (rad/s, in its own axes) along the motion: the
  /// rotation between the commands at `t -+ d` (d = 1 ms), the state moved along its translational
  /// rates `f` (position, velocity and mass), over `2 d`; a feedback law reads the after-attitude
  /// variables of `known` at both.
  Vector3<Body, T> commanded_rate(const Data& active, const T& t, const State& x, const State& f,
                                  const FlightVariables<T>& known) const {
    const T d = T(1e-3);
    FlightVariables<T> at = known;
    const auto command_at = [&](const T& sign) {
      State y = x;
      y.position += f.position * (sign * d);
      y.velocity += f.velocity * (sign * d);
      y.mass += f.mass * (sign * d);
      const Vector3<Eci, T> v_air = environment_.variables_before_attitude(active, t + sign * d, y, false, at);
      return commanded_attitude(active, y, v_air, at);
    };
    const Rotation<Body, Eci, T> behind = command_at(T(-1));
    return attitude_error(command_at(T(1)), behind) / (T(2) * d);
  }

  static Autopilot validated(Autopilot autopilot) {
    if constexpr (kAutopilot) autopilot.validate();
    return autopilot;
  }

  /// The body rates, inertial and relative to the turning planet (and so to the air, which turns
  /// with it), and the nondimensional rates the damping terms multiply: `p_R b / 2V_A`,
  /// `q_R c / 2V_A`, `r_R b / 2V_A` with the moment coefficients' reference lengths (zero at rest
  /// in the air or without moment coefficients).
  void rate_variables(const Data& active, const State& x, const Rotation<Body, Eci, T>& C_body_eci,
                      FlightVariables<T>& f) const {
    const Vector3<Body, T>& w = x.body_rates;
    const Vector3<Body, T> w_relative = w - C_body_eci * planet_angular_velocity(planet());
    f.body_roll_rate = w.x();
    f.body_pitch_rate = w.y();
    f.body_yaw_rate = w.z();
    f.relative_roll_rate = w_relative.x();
    f.relative_pitch_rate = w_relative.y();
    f.relative_yaw_rate = w_relative.z();
    f.nondimensional_roll_rate = f.nondimensional_pitch_rate = f.nondimensional_yaw_rate = T(0);
    if (active.stage.moments && f.atmosphere_speed > T(0)) {
      const ReferenceLengths<T>& l = active.stage.moments->lengths();
      const T half_over_speed = T(0.5) / f.atmosphere_speed;
      f.nondimensional_roll_rate = w_relative.x() * l.roll * half_over_speed;
      f.nondimensional_pitch_rate = w_relative.y() * l.pitch * half_over_speed;
      f.nondimensional_yaw_rate = w_relative.z() * l.yaw * half_over_speed;
    }
  }

  /// The moment about the centre of mass (N m, body axes): the thrust's `M_T0 - r_cg x F_T`
  /// (M_T0 about the reference frame's origin) and the aerodynamic coefficients' moved from the
  /// reference point, `M_ref + (r_ref - r_cg) x F_A` (without moment coefficients the
  /// aerodynamic force acts through the centre of mass); recorded in the dictionary when `full`.
  Vector3<Body, T> moment_about_center_of_mass(const Data& active, const TranslationalRates<T>& rates,
                                               const MassPropertiesAt<T>& mass, FlightVariables<T>& known,
                                               bool full) const {
    const Vector3<Body, T>& cg = mass.center_of_mass;
    Vector3<Body, T> moment = rates.thrust_moment - cross(cg, rates.thrust);
    const T nan = T(std::numeric_limits<double>::quiet_NaN());
    std::array<T, 3> c{nan, nan, nan};
    if (active.stage.moments) {
      const AerodynamicMoments<T>& aero = *active.stage.moments;
      c = aero.coefficients(known);
      moment += aero.moment(c, known.dynamic_pressure) +
                cross(Vector3<Body, T>(aero.reference_point() - cg), rates.aerodynamic);
    }
    if (full) {
      known.roll_moment_coefficient = c[0];
      known.pitch_moment_coefficient = c[1];
      known.yaw_moment_coefficient = c[2];
      known.roll_moment = moment.x();
      known.pitch_moment = moment.y();
      known.yaw_moment = moment.z();
    }
    return moment;
  }

  /// The derivative under gravity alone (within the ground constraint), with no mass flow and no
  /// moment; flattened, so that an integrator's stage inlines it whole (the 6DOF line of
  /// benchmarks/simulator_ratios: 1.32 times the hand-written instructions, 1.53 without).
  [[gnu::flatten]] State free_motion(const Data& active, const State& x, const MassPropertiesAt<T>& mass) const {
    Vector3<Eci, T> gravity = environment_.gravity().acceleration(x.position);
    constrain(active.constraint, environment_.planet(), x.position, x.velocity, gravity);
    return {x.velocity,
            gravity,
            T(0),
            T(0),
            T(0),
            unit(x.attitude).derivative(x.body_rates),
            torque_free_acceleration(x.body_rates, mass),
            {}};
  }

  /// `q / |q|`, unchecked: a collapsed quaternion gives a non-finite derivative, which the step
  /// that took it reports.
  static Quaternion<Body, Eci, T> unit(const typename State::Coefficients& q) {
    return Quaternion<Body, Eci, T>(typename State::Coefficients(q / q.norm()));
  }

  /// Euler's equations (seed eq. 27): `domega/dt = I^-1 (M - omega x I omega - I' omega)` with
  /// `I' = dI/dm dm/dt`.
  static Vector3<Body, T> body_acceleration(const Vector3<Body, T>& omega, const Vector3<Body, T>& moment,
                                            const MassPropertiesAt<T>& mass, const T& mass_rate) {
    Eigen::Matrix<T, 3, 1> torque = moment.components();
    if (mass.varies) torque -= (mass.inertia_per_mass * omega.components()) * mass_rate;
    return torque_free_acceleration(omega, mass) + Vector3<Body, T>(mass.inverse_inertia * torque);
  }

  /// Euler's equations without a moment or a varying inertia: `domega/dt = I^-1 (-omega x I omega)`.
  static Vector3<Body, T> torque_free_acceleration(const Vector3<Body, T>& omega, const MassPropertiesAt<T>& mass) {
    const Vector3<Body, T> momentum(mass.inertia * omega.components());
    return Vector3<Body, T>(mass.inverse_inertia * (-cross(omega, momentum)).components());
  }

  /// d|A_s|/dt along the motion `f`, the attitude moving with it.
  T load_rate(const Data& active, const T& t, const State& x, const State& f) const {
    if constexpr (!kForces) return T(0);  // no force acts but gravity: the sensed acceleration is 0
    return rate_along(t, x, f, [&](const T& s, const State& y) {
      FlightVariables<T> at;
      evaluate<false>(active, s, y, at);
      return at.sensed_acceleration;
    });
  }

  T heat_rate_rate(const Data& active, const T& t, const State& x, const State& f) const {
    return rate_along(t, x, f, [&](const T& s, const State& y) {
      FlightVariables<T> at;
      environment_.variables_before_attitude(active, s, y, false, at);
      return at.heat_rate;
    });
  }

  Environment environment_;
  RigidBodyStart<T> start_;
  Autopilot autopilot_;
};

}  // namespace post
