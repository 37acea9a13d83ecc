#pragma once
/// \file
/// \brief The 3DOF equations of motion (seed eq. 26): the translational equations, with the
/// attitude set by the steering channels, user guidance or generalized acceleration steering
/// (POST's perfect autopilot).

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "post/core/error.hpp"
#include "post/core/frames.hpp"
#include "post/core/quaternion.hpp"
#include "post/core/rotation.hpp"
#include "post/core/scalar.hpp"
#include "post/core/vector.hpp"
#include "post/dynamics/attitude.hpp"
#include "post/dynamics/flight_environment.hpp"
#include "post/dynamics/force_assembly.hpp"
#include "post/dynamics/guidance.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/dynamics/model_piece.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/dynamics/rate_along.hpp"
#include "post/dynamics/rotation_variables.hpp"
#include "post/dynamics/state3.hpp"
#include "post/dynamics/steering_by_equations.hpp"
#include "post/planet/concepts.hpp"
#include "post/planet/gravity.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/wind.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/model_set.hpp"
#include "post/vehicle/steering.hpp"
#include "post/vehicle/velocity_losses.hpp"

namespace post {

/// \brief Translational motion in ECI of a vehicle whose attitude follows its steering: in the
/// atmosphere `A` (its scalar type is the dynamics'), with gravity `G` (the planet's zonal field
/// by default, `PointMassGravity` for a spherical planet), winds `W` (none by default), user
/// guidance `Guide` (none by default) and the model set `Models` (all models by default).
/// `dr/dt = v`, `dv/dt = C_eci_body (F_thrust + F_aero) / m + g(r)`, `dm/dt = -m_dot`, with the
/// attitude from the channels' angles, each engine's thrust along its incidence, aerodynamics
/// on the velocity relative to the air, an optional limit on the sensed acceleration that
/// throttles the engines, and the ground constraints of seed Table 9; the heat load and heating
/// indicator are integrated alongside, and the velocity losses where `Models` lists them
/// (`IntegratedOutputs<VelocityLosses>`). A `Dynamics` (concepts.hpp).
template <Atmosphere A, class G = ZonalGravity<typename A::scalar>, WindModel W = NoWind<typename A::scalar>,
          class Guide = NoGuidance, class Models = AllModels>
requires GravityModel<G, typename A::scalar> && GuidanceLaw<Guide, typename A::scalar>
class Translational3 {
 public:
  using scalar = typename A::scalar;
  using State =
      State3<scalar, typename Models::template losses<scalar>, typename Models::template attitude_state<scalar>>;
  using models = Models;
  using Data = PhaseData<scalar, Models>;
  using Environment = FlightEnvironment<scalar, A, G, W>;
  using Piece = ModelPiece;
  /// The attitude follows the steering channels.
  static constexpr bool steers_attitude = true;
  static constexpr bool has_guidance = !std::same_as<Guide, NoGuidance>;

  /// \brief The dynamics with the planet's zonal gravity field.
  Translational3(Planet<scalar> planet, A atmosphere,
                 LaunchSite<scalar> site) requires std::same_as<G, ZonalGravity<scalar>>
      : Translational3(planet, std::move(atmosphere), site, planet.gravity()) {}

  Translational3(Planet<scalar> planet, A atmosphere, LaunchSite<scalar> site, G gravity, W wind = {},
                 Guide guidance = {})
      : environment_(std::move(planet), std::move(atmosphere), site, std::move(gravity), std::move(wind)),
        guidance_(std::move(guidance)) {}

  Translational3(Environment environment, Guide guidance)
      : environment_(std::move(environment)), guidance_(std::move(guidance)) {}

  const Environment& environment() const { return environment_; }
  const Planet<scalar>& planet() const { return environment_.planet(); }
  const LaunchSite<scalar>& site() const { return environment_.site(); }

  /// \brief The same dynamics starting from `site`.
  Translational3 with_site(const LaunchSite<scalar>& site) const {
    return Translational3(environment_.with_site(site), guidance_);
  }

  /// \brief The same dynamics with user guidance `guidance`, which steers the phases whose
  /// `PhaseInput::guidance` mode is nonzero.
  template <GuidanceLaw<scalar> Other>
  Translational3<A, G, W, Other, Models> with_guidance(Other guidance) const {
    return {environment_, std::move(guidance)};
  }

  /// \brief The time of the initial state, s.
  const scalar& start_time() const { return environment_.site().time; }

  /// \brief The state at the start with mass `mass` (kg), as the launch site gives it.
  State initial_state(const scalar& mass) const {
    const auto [r, v] = environment_.initial_position_velocity();
    return {r, v, mass};
  }

  /// \brief `x`: an event changes nothing of the 3DOF state beyond what the phases give.
  const State& at_event(const State& x) const { return x; }

  /// \brief Throws `InputError` for a phase that steers by body rates in a model set that does not
  /// integrate the attitude, or together with user guidance or generalized acceleration steering
  /// (which command angles); the phase engine checks each phase's data with it.
  void check_phase(const Data& active) const {
    if (active.attitude != AttitudeAngles::body_rates) return;
    if (!Models::has_body_rate_attitude) {
      throw InputError("the phase steers by body rates, but the simulator's model set does not integrate the attitude",
                       "list IntegratedOutputs<BodyRateAttitude> in the model set (vehicle/model_set.hpp)");
    }
    if (active.guidance_mode != 0 || active.acceleration_steering) {
      throw InputError(
          "the phase steers by body rates, and " +
              std::string(active.guidance_mode != 0 ? "user guidance" : "generalized acceleration steering") +
              " would command its attitude angles",
          "steer the phase by attitude angles, or turn the guidance or acceleration steering off");
    }
  }

  /// \brief `x` with the attitude of a phase that steers by body rates set to `C_body_eci` (the
  /// phase engine starts it at the phase's start event).
  State with_attitude(State x, const Rotation<Body, Eci, scalar>& C_body_eci) const
      requires(Models::has_body_rate_attitude) {
    x.attitude.coefficients = Quaternion<Body, Eci, scalar>::from_rotation(C_body_eci).coefficients();
    return x;
  }

  /// \brief The right-hand side at time `t` (s) and state `x` under `active`; fills the whole
  /// dictionary when `out` is given. Allocates nothing.
  State derivative(const Data& active, const scalar& t, const State& x, FlightVariables<scalar>* out = nullptr) const {
    if (out) return evaluate<true>(active, t, x, *out);
    FlightVariables<scalar> local;
    return evaluate<false>(active, t, x, local);
  }

  /// \brief The dictionary's variables known before the attitude (all of them, the angles
  /// included), as the steering laws read them at an event.
  void variables_before_attitude(const Data& active, const scalar& t, const State& x,
                                 FlightVariables<scalar>& f) const {
    environment_.variables_before_attitude(active, t, x, true, f);
  }

  /// \brief Which smooth piece of the right-hand side (t, x) lies in (`model_piece`).
  Piece piece(const Data& active, const scalar& t, const State& x) const {
    FlightVariables<scalar> v;
    evaluate<false>(active, t, x, v);
    return model_piece(environment_.atmosphere(), active, v);
  }

 private:
  using T = scalar;
  using Angles = std::array<T, 3>;  // roll, yaw, pitch

  static constexpr bool kFeedback = Models::template has_steering_law<SteeringFeedback<T>, T>;
  static constexpr bool kHeating = Models::template has_heating<T>;
  static constexpr bool kBodyRates = Models::has_body_rate_attitude;

  /// The right-hand side, filling into `known` what it computes: the whole dictionary when
  /// `Full`, else what the models need and the throttle.
  template <bool Full>
  State evaluate(const Data& active, const T& t, const State& x, FlightVariables<T>& known) const {
    const Vector3<Eci, T> v_air = environment_.variables_before_attitude(active, t, x, Full, known);
    if (kFeedback && active.feedback_after_attitude) {
      // The feedback variables that follow from the attitude, at the laws' nominal angles.
      forces<true>(active, t, x, v_air,
                   {active.channel[0].nominal_angle(known), active.channel[1].nominal_angle(known),
                    active.channel[2].nominal_angle(known)},
                   std::nullopt, known);
    }
    const Angles angles{active.channel[0].angle(known), active.channel[1].angle(known), active.channel[2].angle(known)};
    if constexpr (has_guidance) {
      if (active.guidance_mode != 0) return guided<Full>(active, t, x, v_air, angles, known);
    }
    if constexpr (Models::template has_acceleration_steering<T>) {
      if (active.acceleration_steering) {
        return steer_by_equations(*active.acceleration_steering, active.steering_equation_fields, angles, t, known,
                                  [&](const Angles& at, const std::optional<T>& throttle) {
                                    return forces<true>(active, t, x, v_air, at, throttle, known);
                                  });
      }
    }
    return forces<Full>(active, t, x, v_air, angles, std::nullopt, known);
  }

  /// The right-hand side with the user guidance's commands at (t, x): its angles replace those
  /// of the channels' `angles` it gives, and its throttle full throttle. Non-finite angles and a
  /// throttle outside [0, 1] are `DomainError`s.
  template <bool Full>
  State guided(const Data& active, const T& t, const State& x, const Vector3<Eci, T>& v_air, Angles angles,
               FlightVariables<T>& known) const {
    using std::isfinite;
    const GuidanceCommand<T> command = guidance_(GuidanceInput<T>{active.guidance_mode, t, motion(x), known});
    const std::optional<T>* given[3] = {&command.roll, &command.yaw, &command.pitch};
    ErrorLocation where;
    where.time = to_double(t);
    for (std::size_t i = 0; i < 3; ++i) {
      if (!*given[i]) continue;
      if (!isfinite(**given[i])) {
        throw DomainError("the guidance (mode " + std::to_string(active.guidance_mode) +
                              ") commands a non-finite angle on channel " + std::to_string(i) + " (roll, yaw, pitch)",
                          "check the guidance law for this state", where);
      }
      angles[i] = **given[i];
    }
    if (command.throttle && !(*command.throttle >= T(0) && *command.throttle <= T(1))) {
      std::ostringstream problem;
      problem << "the guidance (mode " << active.guidance_mode << ") commands a throttle of " << *command.throttle
              << ", outside [0, 1]";
      throw DomainError(problem.str(), "command a throttle in [0, 1]", where);
    }
    return forces<Full>(active, t, x, v_air, angles, command.throttle, known);
  }

  /// The rest of the right-hand side once the angles (roll, yaw, pitch) are known: the attitude,
  /// the forces and the derivative, at the throttle `throttle_given` or, when none is given, full
  /// throttle within the acceleration limit.
  template <bool Full>
  State forces(const Data& active, const T& t, const State& x, const Vector3<Eci, T>& v_air, const Angles& angles,
               const std::optional<T>& throttle_given, FlightVariables<T>& known) const {
    const bool by_rates = kBodyRates && active.attitude == AttitudeAngles::body_rates;
    const Rotation<Body, Eci, T> C_body_eci = attitude(active, angles, x, v_air);
    if (by_rates) {
      inertial_euler_variables(C_body_eci, environment_.launch_frame(), known);
    } else {
      known.roll = angles[0];
      known.yaw = angles[1];
      known.pitch = angles[2];
    }
    if (Full) environment_.pointing_variables(active, t, x.position, C_body_eci, known);
    const TranslationalRates<T> rates =
        assemble_forces(environment_, active, x, v_air, C_body_eci, throttle_given, known, Full);
    if (Full) {
      steered_rotation_variables(active.stage, x.mass, C_body_eci, x.position,
                                 by_rates ? std::optional(body_rates(angles)) : std::nullopt, known);
    }
    const bool heats = kHeating && active.heats;
    State derivative{x.velocity, rates.acceleration, -rates.mass_flow};
    if constexpr (kBodyRates) {
      if (by_rates) derivative.attitude.coefficients = x.attitude.q_body_eci().derivative(body_rates(angles));
    }
    if (heats) {
      derivative.heat_load = known.heat_rate;
      derivative.heating_indicator = active.heating.indicator_rate(known);
    } else {
      known.heat_rate_rate = T(0);
    }
    if constexpr (Models::has_velocity_losses) {
      derivative.losses = velocity_loss_rates(
          LossRateInputs<T>{x.position, x.velocity, rates.acceleration, C_body_eci.inverse_times(rates.thrust),
                            C_body_eci.inverse_times(rates.aerodynamic), x.mass, rates.ideal_thrust,
                            rates.pressure_thrust, planet().rotation_rate});
    }
    if (Full) {
      if (heats) known.heat_rate_rate = heat_rate_rate(active, t, x, derivative);
      known.sensed_acceleration_rate = load_rate(active, t, x, derivative, angles, known.throttle);
    }
    return derivative;
  }

  /// The attitude: that of the channels' angles in the phase's angle set, or when the phase steers
  /// by body rates the state's quaternion.
  [[gnu::always_inline]] Rotation<Body, Eci, T> attitude(const Data& active, const Angles& angles, const State& x,
                                                         const Vector3<Eci, T>& v_air) const {
    if constexpr (kBodyRates) {
      if (active.attitude == AttitudeAngles::body_rates) return x.attitude.q_body_eci().to_rotation();
    }
    const auto& [roll, yaw, pitch] = angles;
    return steered_attitude(active.attitude, roll, yaw, pitch, environment_.launch_frame(), x.position, x.velocity,
                            v_air);
  }

  /// The body rates (p, q, r) the channels' values (roll, yaw, pitch) give.
  static Vector3<Body, T> body_rates(const Angles& channels) { return {channels[0], channels[2], channels[1]}; }

  /// `sensed_acceleration_rate` where the phase computes it, else NaN.
  T load_rate(const Data& active, const T& t, const State& x, const State& f, const Angles& angles,
              const T& throttle) const {
    if (!active.computes_load_rate) return T(std::numeric_limits<double>::quiet_NaN());
    // d|A_s|/dt along the motion with the attitude angles and the throttle held.
    return rate_along(t, x, f, [&](const T& s, const State& y) {
      FlightVariables<T> at;
      const Vector3<Eci, T> v_air = environment_.variables_before_attitude(active, s, y, true, at);
      forces<false>(active, s, y, v_air, angles, throttle, at);
      return at.sensed_acceleration;
    });
  }

  /// d(heat rate)/dt along the motion `f`.
  T heat_rate_rate(const Data& active, const T& t, const State& x, const State& f) const {
    return rate_along(t, x, f, [&](const T& s, const State& y) {
      FlightVariables<T> at;
      environment_.variables_before_attitude(active, s, y, false, at);
      return at.heat_rate;
    });
  }

  /// The state without the velocity losses, as guidance reads it.
  static const State3<T>& motion(const State3<T>& x) { return x; }
  template <class WithLosses>
  static State3<T> motion(const WithLosses& x) {
    return {x.position, x.velocity, x.mass, x.heat_load, x.heating_indicator};
  }

  Environment environment_;
  Guide guidance_;
};

}  // namespace post
