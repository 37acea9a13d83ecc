#pragma once
/// \file
/// \brief The model set a simulator is composed of: which engines, aerodynamic models, steering
/// laws, heat-rate models and phase integrators its phases may use. The default set has them
/// all, chosen per phase at run time as POST does; a vehicle known at compile time names fewer,
/// and a kind with one model is then the model itself (`OneOf`), with no dispatch left.
///
/// ```
/// // Rockets, lift/drag tables, polynomial steering, RK4: the sample ascent's first stage.
/// using AscentModels = post::ModelSet<post::Engines<post::RocketEngine>,
///                                     post::Aerodynamics<post::LiftDragAerodynamics>,
///                                     post::Steering<post::SteeringPolynomial>, post::HeatRates<>,
///                                     post::Integrators<post::FixedStepRk4>>;
/// ```
/// A kind not listed keeps all its models; an empty list (`HeatRates<>`) has none. The outputs
/// integrated with the state (`IntegratedOutputs`) are the exception: none unless listed.

#include <concepts>
#include <cstddef>
#include <type_traits>

#include <boost/hana/bool.hpp>
#include <boost/hana/contains.hpp>
#include <boost/hana/count_if.hpp>
#include <boost/hana/find_if.hpp>
#include <boost/hana/optional.hpp>
#include <boost/hana/prepend.hpp>
#include <boost/hana/remove_if.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>
#include <boost/hana/unpack.hpp>

#include "post/core/one_of.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"
#include "post/integrate/dop853.hpp"
#include "post/integrate/dormand_prince54.hpp"
#include "post/integrate/integrator_choice.hpp"
#include "post/integrate/rk4.hpp"
#include "post/vehicle/acceleration_steering.hpp"
#include "post/vehicle/air_breathing_engine.hpp"
#include "post/vehicle/body_rate_attitude.hpp"
#include "post/vehicle/coefficient_aerodynamics.hpp"
#include "post/vehicle/heat_rate.hpp"
#include "post/vehicle/lift_drag_aerodynamics.hpp"
#include "post/vehicle/rocket_engine.hpp"
#include "post/vehicle/steering.hpp"
#include "post/vehicle/velocity_losses.hpp"

namespace post {

namespace detail {
struct engines_kind {};
struct aerodynamics_kind {};
struct steering_kind {};
struct heat_rates_kind {};
struct integrators_kind {};
struct integrated_outputs_kind {};
}  // namespace detail

/// \brief The engine models a stage may have: `RocketEngine`, `Turbojet`, `Ramjet`.
template <template <Scalar> class... Models>
struct Engines {
  using kind = detail::engines_kind;
  template <Scalar T>
  using one_of = OneOf<Models<T>...>;
  static constexpr bool empty = sizeof...(Models) == 0;
};

/// \brief The aerodynamic models a stage may have: `LiftDragAerodynamics`, `CoefficientAerodynamics`.
template <template <Scalar> class... Models>
struct Aerodynamics {
  using kind = detail::aerodynamics_kind;
  template <Scalar T>
  using one_of = OneOf<Models<T>...>;
  static constexpr bool empty = sizeof...(Models) == 0;
};

/// \brief The steering a phase may give: the laws `SteeringPolynomial`, `SteeringTable`,
/// `SteeringToEvent`, `SteeringAtRate` and `SteeringFeedback`, and generalized acceleration steering
/// (`AccelerationSteering`). A channel no phase has steered holds its angle, as the constant
/// polynomial does, whatever the list.
template <template <Scalar> class... Laws>
struct Steering {
  using kind = detail::steering_kind;
  /// The laws proper (a Hana tuple type of types), without `AccelerationSteering`.
  template <Scalar T>
  using laws = decltype(detail::without<AccelerationSteering<T>>(boost::hana::tuple_t<Laws<T>...>));
  /// True when phases may steer by generalized acceleration steering.
  template <Scalar T>
  static constexpr bool by_equations = (std::same_as<Laws<T>, AccelerationSteering<T>> || ...);
};

/// \brief The heat-rate models a phase may give: `ChapmanHeating`, `TableHeating`, `UserHeating`
/// (`NoHeating` is always there).
template <template <Scalar> class... Models>
struct HeatRates {
  using kind = detail::heat_rates_kind;
  template <Scalar T>
  using one_of = OneOf<NoHeating<T>, Models<T>...>;
};

/// \brief The integrators a phase may name (integrate/integrator_choice.hpp); the first is the
/// default of a phase that names none.
template <class... Choices>
struct Integrators {
  using kind = detail::integrators_kind;
  using one_of = OneOf<Choices...>;
};

/// \brief What a 3DOF state integrates besides the motion, each at a cost every step, so none
/// unless listed: `VelocityLosses` (POST's NPC(25)), and `BodyRateAttitude`, the attitude
/// quaternion that phases steering by body rates integrate (seed eq. 19).
template <template <Scalar> class... Integrals>
struct IntegratedOutputs {
  using kind = detail::integrated_outputs_kind;
  template <Scalar T>
  static constexpr bool velocity_losses = (std::same_as<Integrals<T>, VelocityLosses<T>> || ...);
  template <Scalar T>
  static constexpr bool body_rate_attitude = (std::same_as<Integrals<T>, BodyRateAttitude<T>> || ...);
};

using AllEngines = Engines<RocketEngine, Turbojet, Ramjet>;
using AllAerodynamics = Aerodynamics<LiftDragAerodynamics, CoefficientAerodynamics>;
using AllSteering = Steering<SteeringPolynomial, SteeringTable, SteeringToEvent, SteeringAtRate, SteeringFeedback,
                             AccelerationSteering>;
using AllHeatRates = HeatRates<ChapmanHeating, TableHeating, UserHeating>;
using AllIntegrators = Integrators<FixedStepRk4, AdaptiveIntegration<DormandPrince54>, AdaptiveIntegration<Dop853>,
                                   AdamsIntegration, EnckeIntegration<ClassicalRungeKutta4>, LaplaceIntegration>;

/// \brief Any of the phase integrators (a phase's `integrator` in the default model set).
using PhaseIntegrator = AllIntegrators::one_of;

namespace detail {

/// The list of `Kind` among `Lists`, or `Default`.
template <class Kind, class Default, class... Lists>
using list_of_kind = typename std::remove_cvref_t<
    decltype(boost::hana::find_if(boost::hana::tuple_t<Lists...>, [](auto list) {
               return boost::hana::bool_c<std::same_as<typename decltype(list)::type::kind, Kind>>;
             }).value_or(boost::hana::type_c<Default>))>::type;

template <class Kind, class... Lists>
inline constexpr std::size_t lists_of_kind =
    decltype(boost::hana::count_if(boost::hana::tuple_t<Lists...>, [](auto list) {
      return boost::hana::bool_c<std::same_as<typename decltype(list)::type::kind, Kind>>;
    }))::value;

}  // namespace detail

/// \brief The models of a simulator, from `Engines`, `Aerodynamics`, `Steering`, `HeatRates` and
/// `Integrators` lists in any order, each kind at most once, and the `IntegratedOutputs`.
template <class... Lists>
struct ModelSet {
  static_assert(((detail::lists_of_kind<typename Lists::kind, Lists...> == 1) && ...),
                "a model set lists each kind of model at most once");

  using engines = detail::list_of_kind<detail::engines_kind, AllEngines, Lists...>;
  using aerodynamic_models = detail::list_of_kind<detail::aerodynamics_kind, AllAerodynamics, Lists...>;
  using steering = detail::list_of_kind<detail::steering_kind, AllSteering, Lists...>;
  using heat_rates = detail::list_of_kind<detail::heat_rates_kind, AllHeatRates, Lists...>;
  using integrators = detail::list_of_kind<detail::integrators_kind, AllIntegrators, Lists...>;
  using integrated_outputs = detail::list_of_kind<detail::integrated_outputs_kind, IntegratedOutputs<>, Lists...>;

  /// An engine of a stage.
  template <Scalar T>
  using engine = typename engines::template one_of<T>;
  /// A stage's aerodynamics.
  template <Scalar T>
  using aerodynamics = typename aerodynamic_models::template one_of<T>;
  /// A steering law a phase gives a channel.
  template <Scalar T>
  using steering_law = typename decltype(boost::hana::unpack(typename steering::template laws<T>{},
                                                             boost::hana::template_<OneOf>))::type;
  /// The law a channel holds: a given law, or the constant polynomial of a channel never steered.
  template <Scalar T>
  using channel_law = typename decltype(boost::hana::unpack(
      boost::hana::prepend(typename steering::template laws<T>{}, boost::hana::type_c<SteeringPolynomial<T>>),
      boost::hana::template_<OneOf>))::type;
  /// A phase's heat-rate model.
  template <Scalar T>
  using heat_rate = typename heat_rates::template one_of<T>;
  /// A phase's integrator.
  using integrator = typename integrators::one_of;

  static constexpr bool has_engines = !engines::empty;
  static constexpr bool has_aerodynamics = !aerodynamic_models::empty;
  /// True when `Model` is one of the set's engines (`has_engine<Turbojet<T>, T>`).
  template <class Model, Scalar T>
  static constexpr bool has_engine = can_hold<engine<T>, Model>;
  template <class Model, Scalar T>
  static constexpr bool has_aerodynamic_model = can_hold<aerodynamics<T>, Model>;
  template <class Law, Scalar T>
  static constexpr bool has_steering_law = can_hold<steering_law<T>, Law>;
  /// True when phases may steer by generalized acceleration steering.
  template <Scalar T>
  static constexpr bool has_acceleration_steering = steering::template by_equations<T>;
  template <Scalar T>
  static constexpr bool has_heating = !std::same_as<heat_rate<T>, NoHeating<T>>;
  template <class Choice>
  static constexpr bool has_integrator = can_hold<integrator, Choice>;
  static constexpr bool has_velocity_losses = integrated_outputs::template velocity_losses<double>;
  /// What a 3DOF state carries of the velocity losses.
  template <Scalar T>
  using losses = std::conditional_t<has_velocity_losses, VelocityLosses<T>, NoVelocityLosses>;
  /// True when phases may steer by body rates (`AttitudeAngles::body_rates`).
  static constexpr bool has_body_rate_attitude = integrated_outputs::template body_rate_attitude<double>;
  /// What a 3DOF state carries of the attitude.
  template <Scalar T>
  using attitude_state = std::conditional_t<has_body_rate_attitude, BodyRateAttitude<T>, NoBodyRateAttitude>;
};

}  // namespace post
