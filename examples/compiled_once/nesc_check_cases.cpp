// The NESC 6-DOF check-cases 1-10 (nesc_check_cases_case.hpp), set up as
// ../shared/reference/nesc-6dof-check-cases.md describes them.
#include "../nesc_check_cases_case.hpp"

#include "../english_units.hpp"

#include <post/core/error.hpp>
#include <post/planet/planet_frames.hpp>
#include <post/planet/point_mass_gravity.hpp>
#include <post/planet/us_standard_1962.hpp>
#include <post/trajectory/simulation.hpp>
#include <post/vehicle/coefficient_aerodynamics.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

namespace example::nesc {
namespace {

using english::kFoot;
using english::kSquareFoot;
const double kSlug = english::kUnits.kilograms_per_slug();
const double kSlugFoot2 = kSlug * kSquareFoot;  // kg m^2
constexpr double kDegree = std::numbers::pi / 180.0;

/// Gravitation from GM and J2 only, on the aerodynamics the cases use (coefficient sums), with
/// RK4; the 1962 standard atmosphere (the 1976 one below 51 km).
using Models = post::ModelSet<post::Engines<>, post::Aerodynamics<post::CoefficientAerodynamics>, post::HeatRates<>,
                              post::Integrators<post::FixedStepRk4>>;
using EllipsoidSimulator =
    post::RigidBodySimulator<post::UsStandard1962<>, post::ZonalGravity<>, post::GeographicWind<>, Models>;
using RoundSimulator =
    post::RigidBodySimulator<post::UsStandard1962<>, post::PointMassGravity<>, post::NoWind<>, Models>;
using Stage = post::Stage<double, Models>;

/// WGS-84 with the check-cases' J2 = 1.08262982e-3 and no higher harmonics.
post::Planet<> wgs84_j2() {
  const double a = 6378137.0, f = 1.0 / 298.257223563;
  return {
      "WGS-84 (NESC check-cases: GM and J2)", a, a * (1.0 - f), 3.986004418e14, 1.08262982e-3, 0.0, 0.0, 7.292115e-5};
}

/// The round Earth of cases 4 and 5: the ellipsoid's equal-area radius, turning or not.
post::Planet<> round_earth(bool turning) {
  const double r = 6371007.18;
  return {"round Earth (NESC check-cases)", r, r, 3.986004418e14, 0.0, 0.0, 0.0, turning ? 7.292115e-5 : 0.0};
}

/// An eastward wind linear in altitude: `east(h) = at_ground + slope h` (m/s, h in m), over
/// 0-30 000 ft (held beyond, which these cases do not reach).
post::GeographicWind<> eastward_wind(double at_ground, double slope) {
  const double top = 30000.0 * kFoot;
  const post::Table<1> none({0.0, top}, {0.0, 0.0});
  return {none, post::Table<1>({0.0, top}, {at_ground, at_ground + slope * top}), none};
}

/// The sphere: 1 slug, 6 in across, I = 3.6 slug ft^2 about each axis, C_D = `drag` in the wind
/// axes (so the drag opposes the air-relative velocity however the sphere turns).
Stage sphere(double drag) {
  Stage s{1.0 * kSlug,
          0.0,
          {},
          std::nullopt,
          post::MassProperties<>({}, post::inertia_tensor(3.6 * kSlugFoot2, 3.6 * kSlugFoot2, 3.6 * kSlugFoot2))};
  if (drag > 0.0) {
    s.aerodynamics = post::CoefficientAerodynamics<>(post::CoefficientAxes::wind, 0.1963495 * kSquareFoot,
                                                     {{post::Table<0>(drag), {}, ""}}, {});
  }
  return s;
}

/// The brick: 5 lbm, 8 x 4 x 2.25 in, a uniform box's inertia; with `damping`, C_l = C_lp p b/2V,
/// C_m = C_mq q c/2V, C_n = C_nr r b/2V with the derivatives -1 per rad (case 3).
Stage brick(bool damping) {
  Stage s{0.155404754 * kSlug,
          0.0,
          {},
          std::nullopt,
          post::MassProperties<>(
              {}, post::inertia_tensor(0.00189422 * kSlugFoot2, 0.006211019 * kSlugFoot2, 0.007194665 * kSlugFoot2))};
  if (damping) {
    const auto derivative = [](const char* rate) {
      return std::vector<post::CoefficientTerm<>>{{post::Table<0>(-1.0), {}, rate}};
    };
    s.moments =
        post::AerodynamicMoments<>(0.22222 * kSquareFoot, {0.33333 * kFoot, 0.66667 * kFoot, 0.33333 * kFoot}, {},
                                   derivative("nondimensional_roll_rate"), derivative("nondimensional_pitch_rate"),
                                   derivative("nondimensional_yaw_rate"));
  }
  return s;
}

/// What differs between the cases.
struct Setup {
  std::string title;
  Stage stage;
  post::LaunchSite<> site;
  post::RigidBodyStart<> start;
  enum class Earth { ellipsoid, round_still, round_turning } earth = Earth::ellipsoid;
  std::optional<post::GeographicWind<>> wind;
};

Setup setup(int number) {
  const post::Vector3<post::Body> tumbling(10.0 * kDegree, 20.0 * kDegree, 30.0 * kDegree);
  post::LaunchSite<> dropped;  // latitude 0, longitude 0, 30 000 ft, at rest relative to the Earth
  dropped.altitude = 30000.0 * kFoot;
  const post::RigidBodyStart<> level{.angles = post::AttitudeAngles::relative_euler};
  post::RigidBodyStart<> turning = level;
  turning.body_rates = tumbling;
  // Launched from the ground at 1000 ft/s horizontally and 1000 ft/s up, heading `heading` (rad),
  // not turning relative to the Earth.
  const auto launched = [&](double heading) {
    post::LaunchSite<> site;
    site.relative_speed = std::sqrt(2.0) * 1000.0 * kFoot;
    site.relative_flight_path_angle = std::numbers::pi / 4.0;
    site.relative_heading = heading;
    return site;
  };
  const auto from_the_earth = [&](double heading) {
    post::RigidBodyStart<> start = level;
    start.yaw = heading;
    start.rates = post::StartRates::planet_relative;
    return start;
  };
  using E = Setup::Earth;
  switch (number) {
    case 1:
      return {"dropped sphere, no drag", sphere(0.0), dropped, level};
    case 2:
      return {"tumbling brick, no damping, no drag", brick(false), dropped, turning};
    case 3:
      return {"tumbling brick, dynamic damping", brick(true), dropped, turning};
    case 4:
      return {"sphere with drag, non-rotating round Earth", sphere(0.1), dropped, turning, E::round_still};
    case 5:
      return {"sphere with drag, rotating round Earth", sphere(0.1), dropped, turning, E::round_turning};
    case 6:
      return {"sphere with drag, rotating WGS-84 Earth", sphere(0.1), dropped, level};
    case 7:
      return {"sphere with drag, steady 20 ft/s wind to the east",
              sphere(0.1),
              dropped,
              level,
              E::ellipsoid,
              eastward_wind(20.0 * kFoot, 0.0)};
    case 8:
      return {"sphere with drag, eastward wind shear -20 + 90 h/30 000 ft/s",
              sphere(0.1),
              dropped,
              level,
              E::ellipsoid,
              eastward_wind(-20.0 * kFoot, 90.0 / 30000.0)};
    case 9:
      return {"sphere launched eastward", sphere(0.1), launched(std::numbers::pi / 2.0),
              from_the_earth(std::numbers::pi / 2.0)};
    case 10:
      return {"sphere launched northward (Coriolis)", sphere(0.1), launched(0.0), from_the_earth(0.0)};
    default:
      throw post::InputError("there is no NESC check-case " + std::to_string(number) + " here",
                             "give a case from 1 to 10 (cases 11-17 fly an F-16 and a rocket not modelled here)");
  }
}

/// The point of sample `s` of a run over `planet`.
template <class Sample>
Point point(const post::Planet<>& planet, const Sample& s) {
  const double t = s.variables.time;
  const auto& r = s.state.position;
  const post::Vector3<post::Ecr> r_ecr = post::ecr_from_eci(planet, t) * r;
  const post::GeodeticPosition<> where = planet.ellipsoid().geodetic(r_ecr);
  const post::Rotation<post::Geographic, post::Ecr> C_ned_ecr =
      post::geographic_from<post::Ecr>(where.latitude, where.longitude);
  const post::Vector3<post::Geographic> v = C_ned_ecr * post::ecr_velocity(planet, t, r, s.state.velocity);
  const auto& w = s.state.body_rates;
  // The 3-2-1 angles from the geodetic north-east-down axes.
  const post::Rotation<post::Body, post::Eci> C_body_eci = s.state.q_body_eci().to_rotation();
  const post::EulerAngles<> e =
      post::euler_from_rotation<post::YawPitchRoll>(C_body_eci * (C_ned_ecr * post::ecr_from_eci(planet, t)).inverse());
  return {t,
          where.altitude / kFoot,
          where.latitude / kDegree,
          where.longitude / kDegree,
          v.x() / kFoot,
          v.y() / kFoot,
          v.z() / kFoot,
          w.x() / kDegree,
          w.y() / kDegree,
          w.z() / kDegree,
          e.first / kDegree,
          e.second / kDegree,
          e.third / kDegree,
          s.variables.mach};
}

template <class Simulator>
Case fly_with(int number, const std::string& title, const Simulator& simulator, const Stage& stage, double step) {
  post::SimulationOptions options;
  options.sample_interval = 0.1 - 0.5 * step;
  const auto result = simulator.run({{.name = "30 s", .stage = stage, .step = step, .end = {"time", 30.0}}}, options);
  const auto& planet = simulator.dynamics().planet();
  Case flown{number, title, {}, 0.0, 0.0, 0.0, 0.0};
  for (const auto& s : result.samples) {
    if (flown.points.empty() || s.variables.time > flown.points.back().time_s + 0.5 * step)
      flown.points.push_back(point(planet, s));
  }
  const Eigen::Matrix3d inertia = stage.mass_properties->points().front().inertia;
  const auto invariants = [&](const auto& x, double& momentum, double& energy) {
    momentum = Simulator::dynamics_type::angular_momentum(x, inertia).norm() / kSlugFoot2;
    energy = post::rotational_energy(inertia, x.body_rates) / kSlugFoot2;
  };
  invariants(result.samples.front().state, flown.angular_momentum_start, flown.rotational_energy_start);
  invariants(result.final.state, flown.angular_momentum_end, flown.rotational_energy_end);
  return flown;
}

}  // namespace

Case fly(int number, double step) {
  Setup s = setup(number);
  if (s.earth == Setup::Earth::ellipsoid) {
    const post::Planet<> earth = wgs84_j2();
    const post::Table<1> calm({0.0, 1.0}, {0.0, 0.0});
    const EllipsoidSimulator simulator(earth, post::UsStandard1962<>(), s.site, earth.gravity(),
                                       s.wind ? *s.wind : post::GeographicWind<>(calm, calm, calm), s.start);
    return fly_with(number, s.title, simulator, s.stage, step);
  }
  const post::Planet<> earth = round_earth(s.earth == Setup::Earth::round_turning);
  const RoundSimulator simulator(earth, post::UsStandard1962<>(), s.site,
                                 post::PointMassGravity<>(earth.gravitational_parameter), post::NoWind<>(), s.start);
  return fly_with(number, s.title, simulator, s.stage, step);
}

}  // namespace example::nesc
