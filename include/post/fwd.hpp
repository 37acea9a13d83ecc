#pragma once
/// \file
/// \brief Forward declarations of post's class templates. Default template arguments are
/// declared here, once; the defining headers include this file.

#include <cstddef>

#include "post/core/frames.hpp"
#include "post/core/scalar.hpp"

namespace post {

// core/euler.hpp
template <Scalar T = double>
struct EulerAngles;
// core/quaternion.hpp
template <Frame To, Frame From, Scalar T = double>
class Quaternion;
// core/rotation.hpp
template <Frame To, Frame From, Scalar T = double>
class Rotation;
// core/table.hpp
template <Scalar T = double>
struct TableOptions;
template <std::size_t N, Scalar T = double>
requires(N <= 3) class Table;
// core/vector.hpp
template <Frame F, Scalar T = double>
class Vector3;
// planet/atmosphere_state.hpp
template <Scalar T = double>
struct AtmosphereState;
template <Scalar T = double>
struct GasConstants;
template <Scalar T = double>
struct AltitudeRange;
// planet/ellipsoid.hpp
template <Scalar T = double>
struct GeodeticPosition;
template <Scalar T = double>
class Ellipsoid;
// planet/exponential_atmosphere.hpp
template <Scalar T = double>
class ExponentialAtmosphere;
// planet/gravity.hpp
template <Scalar T = double>
class ZonalGravity;
// planet/no_atmosphere.hpp
template <Scalar T = double>
class NoAtmosphere;
// planet/point_mass_gravity.hpp
template <Scalar T = double>
class PointMassGravity;
// planet/planet.hpp
template <Scalar T = double>
struct Planet;
// planet/post_standard_1962.hpp
template <Scalar T = double>
class PostStandard1962;
// planet/table_atmosphere.hpp
template <Scalar T = double>
struct AtmosphereColumns;
template <Scalar T = double>
struct TableAtmosphereOptions;
template <Scalar T = double>
class TableAtmosphere;
// planet/us_standard_1962.hpp
template <Scalar T = double>
class UsStandard1962;
// planet/wind.hpp
template <Scalar T = double>
struct NoWind;
template <Scalar T = double>
class GeographicWind;
template <Scalar T = double>
class MeteorologicWind;

// vehicle/velocity_losses.hpp
template <Scalar T = double>
struct VelocityLosses;
struct NoVelocityLosses;
// vehicle/body_rate_attitude.hpp
template <Scalar T = double>
struct BodyRateAttitude;
struct NoBodyRateAttitude;
// vehicle/model_set.hpp
template <class... Lists>
struct ModelSet;
/// \brief The default model set: every engine, aerodynamic model, steering law, heat-rate model
/// and integrator, chosen per phase at run time.
using AllModels = ModelSet<>;

// vehicle/
template <Scalar T = double>
struct EngineConditions;
template <Scalar T = double>
struct Turbojet;
template <Scalar T = double>
struct Ramjet;
template <Scalar T = double>
struct PerformanceTable;
template <Scalar T = double>
struct RocketEngine;
template <Scalar T = double>
class LiftDragAerodynamics;
template <Scalar T = double>
struct CoefficientTerm;
template <Scalar T = double>
class CoefficientAerodynamics;
template <Scalar T = double>
class CoefficientSum;
template <Scalar T = double>
class CoefficientTriple;
template <Scalar T = double>
struct ReferenceLengths;
template <Scalar T = double>
class AerodynamicMoments;
template <Scalar T = double>
struct MassPoint;
template <Scalar T = double>
struct MassPropertiesAt;
template <Scalar T = double>
class MassProperties;
template <Scalar T = double>
struct SteeringPolynomial;
template <Scalar T = double>
struct SteeringTable;
template <Scalar T = double>
struct SteeringToEvent;
template <Scalar T = double>
struct SteeringAtRate;
template <Scalar T = double>
struct SteeringFeedback;
template <Scalar T = double>
struct SteeringEquation;
template <Scalar T = double>
struct AccelerationSteering;
template <Scalar T = double>
struct ImpulsiveBurn;
template <Scalar T = double>
struct VariablesBeforeAttitude;
template <Scalar T = double>
struct VariablesAfterAttitude;
template <Scalar T = double>
struct ConicVariables;
template <Scalar T = double>
struct SkyVariables;
template <Scalar T = double>
struct PointingVariables;
template <Scalar T = double>
struct OrbitVariables;
template <Scalar T = double>
struct VelocityLossVariables;
template <Scalar T = double>
struct RotationVariables;
template <Scalar T = double>
struct ControlVariables;
template <Scalar T = double>
struct FlightVariables;
template <Scalar T = double>
struct FlightVariableInfo;
template <Scalar T = double>
class VariableTable;
template <Scalar T = double>
struct NoHeating;
template <Scalar T = double>
struct ChapmanHeating;
template <Scalar T = double>
struct TableHeating;
template <Scalar T = double>
struct UserHeating;
template <Scalar T = double>
struct ThermalProtectionPanel;
template <Scalar T = double, class Models = AllModels>
struct Aeroheating;
template <Scalar T = double, class Models = AllModels>
struct Stage;
template <Scalar T = double>
struct ReactionJet;
template <Scalar T = double>
struct JetEffect;

// dynamics/
template <Scalar T = double>
struct LaunchSite;
template <Scalar T = double>
struct InertialAttitude;
template <Scalar T = double, class Losses = NoVelocityLosses, class Attitude = NoBodyRateAttitude>
struct State3;
template <Scalar T = double, std::size_t K = 0>
struct State6;
template <Scalar T = double>
struct GuidanceInput;
template <Scalar T = double>
struct GuidanceCommand;
template <Scalar T = double>
struct RigidBodyStart;
template <Scalar T = double>
struct AttitudeAutopilot;
template <Scalar T = double>
struct Actuator;
template <Scalar T = double>
struct RateGyro;
template <Scalar T = double>
struct AttitudeRateLaw;
template <Scalar T = double>
struct Effector;
template <Scalar T = double, class Models = AllModels>
struct PhaseData;

// trajectory/
template <Scalar T = double>
struct EndCriterion;
template <Scalar T = double>
struct TimeReference;
template <Scalar T = double, class Models = AllModels>
struct PhaseInput;
template <Scalar T = double, class Models = AllModels>
struct InterruptEvent;
template <Scalar T = double, class State = State3<T>>
struct TrajectorySample;
template <Scalar T = double, class State = State3<T>>
struct EventRecord;
template <Scalar T = double, class State = State3<T>>
struct SimulationResult;

}  // namespace post
