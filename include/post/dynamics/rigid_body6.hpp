#pragma once
/// \file
/// \brief The 6DOF equations of motion of a rigid body: the translational equations of 3DOF
/// with the attitude integrated instead of steered, the quaternion kinematics (seed eq. 19) and
/// Euler's equations (seed eq. 27). This is the skeleton of 6D POST: the forces are 3DOF's, the
/// moments are zero (torque-free rotation) and the inertia tensor is constant; the moments,
/// mass properties and flight control system come with the 6D POST issue.

#include <Eigen/Dense>

#include <cmath>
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
#include "post/dynamics/flight_environment.hpp"
#include "post/dynamics/force_assembly.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/dynamics/model_piece.hpp"
#include "post/dynamics/phase_data.hpp"
#include "post/dynamics/rate_along.hpp"
#include "post/dynamics/state6.hpp"
#include "post/fwd.hpp"
#include "post/planet/concepts.hpp"
#include "post/planet/gravity.hpp"
#include "post/planet/planet.hpp"
#include "post/planet/wind.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "post/vehicle/model_set.hpp"

namespace post {

/// \brief The rotational data of a rigid body: its inertia tensor about the centre of mass in
/// body axes (kg m^2; symmetric positive definite, products of inertia off the diagonal with
/// POST's sign, `I_xy = -integral of x y dm`), its attitude at the start relative to the inertial
/// launch frame (the frame of 3DOF's inertial Euler angles) and its body rates at the start (rad/s).
template <Scalar T>
struct RigidBodyStart {
  Eigen::Matrix<T, 3, 3> inertia = Eigen::Matrix<T, 3, 3>::Identity();
  Quaternion<Body, Launch, T> attitude;
  Vector3<Body, T> body_rates;

  /// \brief Throws `InputError` unless the inertia tensor is finite, symmetric and positive
  /// definite and the rates and attitude are finite.
  const RigidBodyStart& validate() const {
    using std::abs;
    const bool finite =
        inertia.allFinite() && attitude.coefficients().allFinite() && body_rates.components().allFinite();
    const T scale = inertia.cwiseAbs().maxCoeff();
    const bool symmetric = finite && (inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= T(1e-12) * scale;
    if (!symmetric || Eigen::LLT<Eigen::Matrix<T, 3, 3>>(inertia).info() != Eigen::Success) {
      std::ostringstream problem;
      problem << "the rigid body's inertia tensor [" << inertia.row(0) << "; " << inertia.row(1) << "; "
              << inertia.row(2) << "] kg m^2 is not finite, symmetric and positive definite, or its attitude or "
              << "rates are not finite";
      throw InputError(problem.str(), "give the inertia about the centre of mass in body axes, in kg m^2");
    }
    return *this;
  }
};

/// \brief Rigid-body motion: translation as in `Translational3` (the same force assembly, with
/// the attitude from the state), the quaternion kinematics `dq/dt = 1/2 q ⊗ (0, omega)` (seed
/// eq. 19) and Euler's equations `I domega/dt = M - omega x I omega` (seed eq. 27 with a
/// constant inertia, `I' = 0`, and `M = 0` in this skeleton). The equations use the unit
/// quaternion `q / |q|`; the phase engine renormalizes the state's quaternion at every event
/// (`at_event`). A `Dynamics` (concepts.hpp); its phases do not steer.
template <Atmosphere A, class G = ZonalGravity<typename A::scalar>, WindModel W = NoWind<typename A::scalar>,
          class Models = AllModels>
requires GravityModel<G, typename A::scalar>
class RigidBody6 {
  static_assert(!Models::has_velocity_losses,
                "the 6DOF state does not integrate the velocity losses: list IntegratedOutputs<VelocityLosses> in "
                "a 3DOF simulator's model set");

 public:
  using scalar = typename A::scalar;
  using State = State6<scalar>;
  using models = Models;
  using Data = PhaseData<scalar, Models>;
  using Environment = FlightEnvironment<scalar, A, G, W>;
  using Piece = ModelPiece;
  /// The attitude is integrated: phases give no steering.
  static constexpr bool steers_attitude = false;
  static constexpr bool has_guidance = false;

  RigidBody6(Planet<scalar> planet, A atmosphere, LaunchSite<scalar> site, G gravity, W wind,
             RigidBodyStart<scalar> start)
      : environment_(std::move(planet), std::move(atmosphere), site, std::move(gravity), std::move(wind)),
        start_(start.validate()),
        inverse_inertia_(start_.inertia.inverse()) {}

  const Environment& environment() const { return environment_; }
  const Planet<scalar>& planet() const { return environment_.planet(); }
  const LaunchSite<scalar>& site() const { return environment_.site(); }
  const RigidBodyStart<scalar>& start() const { return start_; }

  /// \brief The same dynamics starting from `site`.
  RigidBody6 with_site(const LaunchSite<scalar>& site) const {
    return RigidBody6(environment_.planet(), environment_.atmosphere(), site, environment_.gravity(),
                      environment_.wind(), start_);
  }

  /// \brief The time of the initial state, s.
  const scalar& start_time() const { return environment_.site().time; }

  /// \brief The state at the start with mass `mass` (kg): as the launch site gives it, with the start's
  /// attitude (`q_body_eci = q_body_launch ⊗ q_launch_eci`) and body rates.
  State initial_state(const scalar& mass) const {
    const auto [r, v] = environment_.initial_position_velocity();
    const auto q_launch_eci = Quaternion<Launch, Eci, scalar>::from_rotation(environment_.launch_frame());
    State x;
    x.position = r;
    x.velocity = v;
    x.mass = mass;
    x.attitude = (start_.attitude * q_launch_eci).coefficients();
    x.body_rates = start_.body_rates;
    return x;
  }

  /// \brief `x` with its quaternion renormalized, as each event leaves it.
  State at_event(State x) const {
    x.attitude = x.q_body_eci().coefficients();
    return x;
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
    return model_piece(environment_.atmosphere(), active, v);
  }

  /// \brief The rotational kinetic energy `omega . I omega / 2` (J) of `x`.
  scalar rotational_energy(const State& x) const {
    const auto& w = x.body_rates.components();
    return w.dot(start_.inertia * w) / scalar(2);
  }

  /// \brief The angular momentum `C_eci_body I omega` (kg m^2/s, ECI) of `x`.
  Vector3<Eci, scalar> angular_momentum(const State& x) const {
    return x.q_body_eci().inverse() * Vector3<Body, scalar>(start_.inertia * x.body_rates.components());
  }

 private:
  using T = scalar;

  /// Without engines and aerodynamics in the model set, no force acts but gravity, and no model
  /// reads the dictionary: an evaluation that does not fill it is gravity and the rotation alone.
  static constexpr bool kForces = Models::has_engines || Models::has_aerodynamics;
  static constexpr bool kHeating = Models::template has_heating<T>;

  template <bool Full>
  State evaluate(const Data& active, const T& t, const State& x, FlightVariables<T>& known) const {
    if constexpr (!Full && !kForces && !kHeating) return free_motion(active, x);
    const Vector3<Eci, T> v_air = environment_.variables_before_attitude(active, t, x, Full, known);
    const Quaternion<Body, Eci, T> q = unit(x.attitude);
    const Rotation<Body, Eci, T> C_body_eci = q.to_rotation();
    if (Full) {
      const EulerAngles<T> euler =
          euler_from_rotation<RollYawPitch>(C_body_eci * environment_.launch_frame().inverse());
      known.roll = euler.first;
      known.yaw = euler.second;
      known.pitch = euler.third;
      environment_.pointing_variables(active, t, x.position, C_body_eci, known);
    }
    const TranslationalRates<T> rates =
        assemble_forces(environment_, active, x, v_air, C_body_eci, std::optional<T>(), known, Full);
    State derivative;
    derivative.position = x.velocity;
    derivative.velocity = rates.acceleration;
    derivative.mass = -rates.mass_flow;
    derivative.attitude = q.derivative(x.body_rates);
    derivative.body_rates = body_acceleration(x.body_rates);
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

  /// The derivative under gravity alone (within the ground constraint), with no mass flow.
  State free_motion(const Data& active, const State& x) const {
    Vector3<Eci, T> gravity = environment_.gravity().acceleration(x.position);
    constrain(active.constraint, environment_.planet(), x.position, x.velocity, gravity);
    return {x.velocity,
            gravity,
            T(0),
            T(0),
            T(0),
            unit(x.attitude).derivative(x.body_rates),
            body_acceleration(x.body_rates)};
  }

  /// `q / |q|`, unchecked: a collapsed quaternion gives a non-finite derivative, which the step
  /// that took it reports.
  static Quaternion<Body, Eci, T> unit(const typename State::Coefficients& q) {
    return Quaternion<Body, Eci, T>(typename State::Coefficients(q / q.norm()));
  }

  /// Euler's equations without moments: `domega/dt = I^-1 (-omega x I omega)`.
  Vector3<Body, T> body_acceleration(const Vector3<Body, T>& omega) const {
    const Vector3<Body, T> momentum(start_.inertia * omega.components());
    return Vector3<Body, T>(inverse_inertia_ * (-cross(omega, momentum)).components());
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
  Eigen::Matrix<T, 3, 3> inverse_inertia_;
};

}  // namespace post
