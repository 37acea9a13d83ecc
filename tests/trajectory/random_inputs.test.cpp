// Randomized, seeded inputs from valid and invalid ranges (stages, engines, aerodynamic tables,
// steering laws and tables, integrators, steps, end criteria, interrupts, start states, options)
// through the 3DOF run. The invariant: a run either returns a trajectory that passes the physical
// checks (finite states, positive mass, no propellant below zero, within the altitude bounds, in
// a vacuum over a point mass an energy change bounded by the work thrust can do) or throws
// post::Error with a fix. Anything else (another exception, a crash, a sanitizer report: CI runs
// this under AddressSanitizer and UBSan) fails. Case k draws from its own generator, so a failing
// case replays alone: POST_RANDOM_CASE=k (POST_RANDOM_CASES=n runs the first n).

#include <post/planet/presets.hpp>
#include <post/trajectory.hpp>
#include <post/vehicle/lift_drag_aerodynamics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The draws of one case, each written to `log` (shown when the case fails).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : bits_(seed) {}

  /// Uniform in [lo, hi), from the generator's bits (the standard fixes mt19937_64's sequence,
  /// not its distributions').
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(bits_() >> 11) * 0x1p-53; }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(uniform(0.0, static_cast<double>(n))); }

  /// A value in [lo, hi), or with probability `p_bad` one of `bad`, logged as `name`.
  double value(const char* name, double lo, double hi, std::initializer_list<double> bad, double p_bad = 0.015) {
    const double v = bad.size() > 0 && chance(p_bad) ? *(bad.begin() + below(bad.size())) : uniform(lo, hi);
    log << name << '=' << v << ' ';
    return v;
  }
  /// One of `names`, or with probability `p_bad` a misspelled one, logged as `what`.
  std::string name(const char* what, const std::vector<std::string>& names, double p_bad = 0.015) {
    const std::string choice = chance(p_bad) ? "ALTITUD" : names[below(names.size())];
    log << what << '=' << choice << ' ';
    return choice;
  }

  std::ostringstream log;

 private:
  std::mt19937_64 bits_;
};

post::Table<1> steering_table(Draw& d) {
  std::vector<double> x{0.0, d.value("table_x1", 1.0, 50.0, {0.0, -1.0, kNaN}), 200.0};
  std::vector<double> y{d.value("table_y0", -1.0, 1.0, {kNaN}), d.value("table_y1", -1.0, 1.0, {kInf}), 0.0};
  return post::Table<1>(std::move(x), std::move(y));
}

template <class Law>
Law steering_law(Draw& d) {
  switch (d.below(5)) {
    case 0:
      return post::SteeringPolynomial<>{
          std::nullopt,
          {d.value("c1", -0.01, 0.01, {kNaN, kInf}), d.value("c2", -1e-4, 1e-4, {kNaN}), 0.0},
          d.name("poly_variable", {"time_since_event", "altitude"})};
    case 1:
      return post::SteeringToEvent<>{d.value("target", -1.5, 1.5, {kNaN, kInf})};
    case 2:
      return post::SteeringTable<>{steering_table(d), d.name("table_variable", {"time_since_event", "mach"})};
    case 3:
      return post::SteeringAtRate<>{d.value("turn_target", -1.5, 1.5, {kInf}),
                                    d.value("turn_rate", 1e-3, 0.1, {0.0, -0.01, kNaN})};
    default:
      return post::SteeringPolynomial<>{d.value("c0", -1.5, 1.5, {kNaN}), {0.0, 0.0, 0.0}, "time_since_event"};
  }
}

/// A rocket's thrust or Isp table in time or altitude over [lo, hi] (or with a bad value, or in
/// a variable that follows from the attitude).
post::PerformanceTable<> performance_table(Draw& d, const char* what, double lo, double hi, double bad) {
  const std::string name(what);
  return {post::Table<1>({0.0, 100.0}, {d.value((name + "_table_0").c_str(), lo, hi, {bad, kNaN}),
                                        d.value((name + "_table_1").c_str(), lo, hi, {})}),
          d.name((name + "_table_variable").c_str(), d.chance(0.1)
                                                         ? std::vector<std::string>{"angle_of_attack"}
                                                         : std::vector<std::string>{"time_since_event", "altitude"})};
}

std::vector<post::Engine<>> engines(Draw& d) {
  std::vector<post::Engine<>> list;
  const std::size_t n = d.chance(0.02) ? 16 : d.below(4);
  for (std::size_t i = 0; i < n; ++i) {
    post::RocketEngine<> rocket{
        d.value("thrust", 0.0, 3.0e6, {-1.0e5, kNaN, kInf}), d.value("isp", 150.0, 460.0, {0.0, -300.0, kNaN}),
        d.value("exit_area", 0.0, 5.0, {-1.0, kNaN}), d.value("incidence", -0.1, 0.1, {kNaN}), 0.0};
    if (d.chance(0.03)) rocket.vacuum_thrust_table = performance_table(d, "thrust", 0.0, 3.0e6, -1.0e5);
    if (d.chance(0.03)) rocket.specific_impulse_table = performance_table(d, "isp", 150.0, 460.0, 0.0);
    list.push_back(rocket);
  }
  return list;
}

template <class Models>
std::optional<typename Models::template aerodynamics<double>> aerodynamics(Draw& d, bool in_air) {
  if (!in_air || d.chance(0.3)) return std::nullopt;
  const std::vector<double> alpha{-0.5, d.value("alpha_node", 0.0, 0.5, {-0.6, kNaN})}, mach{0.0, 30.0};
  const double cd = d.value("cd", 0.0, 2.0, {kNaN, -1.0}), cl = d.value("cl", -1.0, 1.0, {kInf});
  return post::LiftDragAerodynamics<>(d.value("area", 0.1, 50.0, {0.0, -1.0, kNaN}),
                                      post::Table<2>({alpha, mach}, {cd, cd, cd, cd}),
                                      post::Table<2>({alpha, mach}, {-cl, -cl, cl, cl}));
}

template <class Models>
post::Stage<double, Models> stage(Draw& d, bool in_air) {
  return {d.value("structure", 100.0, 1.0e5, {0.0, -10.0, kNaN}), d.value("propellant", 0.0, 2.0e5, {-1.0, kNaN}),
          engines(d), aerodynamics<Models>(d, in_air)};
}

post::PhaseIntegrator integrator(Draw& d) {
  post::StepControl control;
  control.relative_tolerance = d.value("rtol", 1e-10, 1e-4, {0.0, -1.0, kNaN});
  control.absolute_tolerance = d.value("atol", 1e-10, 1e-4, {0.0, kInf});
  switch (d.below(4)) {
    case 0:
      d.log << "integrator=dp54 ";
      return post::AdaptiveIntegration<post::DormandPrince54>{control};
    case 1:
      d.log << "integrator=adams ";
      return post::AdamsIntegration{control};
    default:
      d.log << "integrator=rk4 ";
      return post::FixedStepRk4{};
  }
}

post::EndCriterion<double> end_criterion(Draw& d) {
  // Mostly a duration, which always occurs; the others may not within the time limit.
  const std::string variable =
      d.chance(0.6)
          ? d.name("end", {"time_since_event"})
          : d.name("end", {"time", "altitude", "inertial_speed", "propellant_mass", "mass", "dynamic_pressure"});
  const auto range = [&](double lo, double hi) {
    return post::EndCriterion<double>{variable, d.value("end_value", lo, hi, {kNaN, -5.0, kInf})};
  };
  if (variable == "time_since_event") return range(0.0, 60.0);
  if (variable == "time") return range(0.0, 300.0);
  if (variable == "altitude") return range(-1.0e3, 3.0e5);
  if (variable == "inertial_speed") return range(0.0, 9.0e3);
  if (variable == "dynamic_pressure") return range(0.0, 5.0e4);
  return range(0.0, 2.0e5);
}

template <class Models>
std::vector<post::PhaseInput<double, Models>> phases(Draw& d, bool in_air) {
  std::vector<post::PhaseInput<double, Models>> list;
  const std::size_t n = 1 + d.below(5);
  using Law = typename Models::template steering_law<double>;
  for (std::size_t k = 0; k < n; ++k) {
    post::PhaseInput<double, Models> p;
    p.name = d.chance(0.01) && k > 0 ? "phase 1" : "phase " + std::to_string(k + 1);
    if (k == 0 ? !d.chance(0.02) : d.chance(0.25)) p.stage = stage<Models>(d, in_air);
    if (k > 0 && d.chance(0.15)) p.engines = engines(d);
    if (d.chance(0.6)) p.pitch = steering_law<Law>(d);
    if (d.chance(0.2)) p.yaw = steering_law<Law>(d);
    if (d.chance(0.4)) p.integrator = integrator(d);
    if (d.chance(0.7)) p.step = d.value("step", 0.05, 5.0, {0.0, -1.0, 1e-300, kNaN, kInf});
    if (d.chance(0.1)) p.jettison_mass = d.value("jettison", 0.0, 500.0, {-1.0, 1.0e7, kNaN});
    if (d.chance(0.03)) p.propellant_jettison = d.value("propellant_jettison", 0.0, 1.0e4, {-1.0, 1.0e7, kNaN});
    if (d.chance(0.05)) p.payload_mass = d.value("payload", 0.0, 5.0e3, {-1.0, kNaN});
    if (d.chance(0.03)) {
      p.throttle = post::ThrottleTable<double>{
          post::Table<1>({0.0, 50.0},
                         {d.value("throttle_0", 0.0, 1.0, {1.5, kNaN}), d.value("throttle_1", 0.0, 1.0, {-0.5})}),
          d.name("throttle_variable", d.chance(0.1) ? std::vector<std::string>{"throttle"}
                                                    : std::vector<std::string>{"time_since_event", "mach"})};
    }
    if (d.chance(0.1)) p.max_acceleration = d.value("max_acceleration", 5.0, 60.0, {kNaN});
    if (d.chance(0.05)) p.density_multiplier = d.value("density_multiplier", 0.5, 2.0, {0.0, -1.0, kNaN, kInf});
    if (d.chance(0.05)) p.wind_multiplier = d.value("wind_multiplier", -2.0, 2.0, {kNaN, kInf});
    if (d.chance(0.03)) p.attitude = post::AttitudeAngles::body_rates;
    if (d.chance(0.03)) {
      p.body_attitude =
          post::InertialAttitude<>{d.value("body_roll", -3.0, 3.0, {kNaN}), d.value("body_yaw", -3.0, 3.0, {kInf}),
                                   d.value("body_pitch", -3.0, 3.0, {})};
    }
    if (d.chance(0.05)) {
      post::ImpulsiveBurn<> burn{.specific_impulse = d.value("impulse_isp", 0.0, 450.0, {-1.0, kNaN}),
                                 .pitch = d.value("impulse_pitch", -1.5, 1.5, {kInf}),
                                 .yaw = d.value("impulse_yaw", -1.5, 1.5, {})};
      switch (d.below(3)) {
        case 0:
          burn.delta_v = d.value("impulse_delta_v", 0.0, 3.0e3, {-1.0, kNaN});
          break;
        case 1:
          burn.propellant = d.value("impulse_propellant", 0.0, 2.0e4, {-1.0, kInf});
          break;
        default:
          burn.target_speed = d.value("impulse_target_speed", 0.0, 9.0e3, {-1.0, kNaN});
      }
      if (d.chance(0.02)) burn.delta_v = 10.0;  // sized two ways
      p.impulse = burn;
    }
    p.end = end_criterion(d);
    if (d.chance(0.2)) {
      post::InterruptEvent<double, Models> cut;
      cut.name = "cut";
      cut.kind = d.chance(0.5) ? post::EventKind::roving : post::EventKind::secondary;
      cut.variable = d.name("interrupt", {"time_since_event", "time", "altitude", "TDURP"});
      cut.values = {d.value("interrupt_value", 0.0, 100.0, {kNaN, -1.0})};
      if (d.chance(cut.kind == post::EventKind::roving ? 0.3 : 0.03))
        cut.values.push_back(d.value("interrupt_value_2", 0.0, 200.0, {kNaN}));
      cut.changes.engines = std::vector<typename Models::template engine<double>>{};
      if (d.chance(0.02)) cut.changes.end = {"time", 1.0};  // an interrupt may not end a phase
      p.interrupts.push_back(std::move(cut));
    }
    list.push_back(std::move(p));
  }
  return list;
}

post::LaunchSite<> site(Draw& d) {
  post::LaunchSite<> s{d.value("latitude", -1.5, 1.5, {2.0, kNaN}),
                       d.value("longitude", -3.0, 3.0, {kInf}),
                       d.value("site_altitude", 0.0, 2.0e5, {-100.0, -1.3e7, kNaN}),
                       d.value("azimuth", 0.0, 6.0, {kNaN}),
                       d.value("speed", 0.0, 8.0e3, {-1.0, kInf}),
                       d.value("flight_path", -0.5, 0.5, {kNaN}),
                       d.value("heading", 0.0, 6.0, {})};
  if (d.chance(0.1)) s.time = d.value("start_time", 0.0, 100.0, {kNaN, -kInf, 1.0e6}, 0.1);
  if (d.chance(0.2)) s.velocity = static_cast<post::StartVelocity>(d.below(3));
  if (d.chance(0.1)) {
    // An orbit, or one that is open, inside the planet, or not one at all.
    s.elements = post::ConicElements<double>{d.value("p", 6.4e6, 4.0e7, {0.0, 1.0e6, kNaN}, 0.1),
                                             d.value("e", 0.0, 1.5, {-0.1, kInf}, 0.1),
                                             d.value("i", 0.0, 3.1, {4.0}, 0.1),
                                             d.value("node", 0.0, 6.0, {kNaN}),
                                             d.value("argp", 0.0, 6.0, {}),
                                             d.value("nu", -1.0, 1.0, {3.0})};
  } else if (d.chance(0.1)) {
    s.inertial_state =
        post::ConicState<post::Eci>{{d.value("x", 6.4e6, 8.0e6, {kNaN}, 0.1), d.value("y", -1.0e6, 1.0e6, {}), 0.0},
                                    {0.0, d.value("vy", 0.0, 1.0e4, {kInf}, 0.1), d.value("vz", -1.0e3, 1.0e3, {})}};
    if (d.chance(0.05)) s.elements = post::ConicElements<double>{7.0e6, 0.0, 0.0, 0.0, 0.0, 0.0};  // two ways
  }
  if (d.chance(0.05)) s.julian_date = d.value("julian_date", 2.4e6, 2.5e6, {kNaN, kInf});
  if (d.chance(0.05)) {
    // A tracking station, or one below the surface, beyond a pole or not there at all.
    s.tracking_station = post::TrackingStation<double>{
        d.value("station_latitude", -1.5, 1.5, {2.0, kNaN}), d.value("station_longitude", -3.0, 3.0, {kInf}),
        d.value("station_height", 0.0, 3.0e3, {-5.0, kNaN}), d.value("station_frequency", 0.0, 1.0e10, {-1.0, kInf})};
  }
  return s;
}

post::SimulationOptions options(Draw& d) {
  post::SimulationOptions o;
  // Bounds that keep a case short (a chattering right-hand side can take millions of steps).
  o.max_steps = 50'000;
  o.max_samples = 20'000;
  o.max_time = d.value("max_time", 10.0, 600.0, {0.0, kInf, kNaN});
  if (d.chance(0.3)) o.event_tolerance = d.value("event_tolerance", 1e-10, 1e-2, {0.0, 2.0, kNaN}, 0.2);
  if (d.chance(0.2)) o.min_altitude = d.value("min_altitude", -1.0e3, 0.0, {kNaN, 1.0e9}, 0.2);
  if (d.chance(0.2)) o.max_altitude = d.value("max_altitude", 1.0e5, 1.0e7, {-1.0});
  if (d.chance(0.1)) o.max_samples = static_cast<std::size_t>(d.value("max_samples", 0.0, 500.0, {}));
  if (d.chance(0.2)) o.sample_interval = d.value("sample_interval", 0.0, 10.0, {-1.0, kNaN}, 0.2);
  return o;
}

/// The total vacuum thrust of the largest engine list in `phases` (a thrust table's largest
/// value), N.
template <class Phases>
double largest_thrust(const Phases& phases) {
  double largest = 0.0;
  const auto total = [&](const auto& list) {
    double sum = 0.0;
    for (const auto& engine : list) {
      const auto& rocket = std::get<post::RocketEngine<>>(engine);
      const auto& table = rocket.vacuum_thrust_table;
      sum += table ? *std::max_element(table->table.values().begin(), table->table.values().end())
                   : std::abs(rocket.vacuum_thrust);
    }
    largest = std::max(largest, sum);
  };
  for (const auto& p : phases) {
    if (p.stage) total(p.stage->engines);
    if (p.engines) total(*p.engines);
  }
  return largest;
}

struct Tally {
  std::size_t flown = 0, refused = 0, stopped = 0;
};

/// Checks a returned trajectory: finite, positive mass, propellant not below zero, within the
/// altitude bounds (to the event tolerance), and with `mu` (a point mass in a vacuum) a change of
/// specific energy E = v^2/2 - mu/r no larger than thrust can make: |dE/dt| = |a_T . v| <= T/m |v|.
template <class Result, class Phases>
void check_physics(const Result& result, const Phases& phases, const post::SimulationOptions& o, double mu) {
  std::vector<const typename Result::Sample*> points;
  for (const auto& s : result.samples)
    points.push_back(&s);
  for (const auto& e : result.events) {
    points.push_back(&e.before);
    points.push_back(&e.after);
  }
  const double tolerance = o.event_tolerance * 1.001 + 1e-6;
  double lightest = kInf, fastest = 0.0;
  for (const auto* s : points) {
    const auto& v = s->variables;
    REQUIRE(s->state.finite());
    REQUIRE(v.mass > 0.0);
    CHECK(v.propellant_mass >= -tolerance);
    // (The bound drawn, or the default, the surface: never below 1 km underground.)
    CHECK(v.altitude >= std::max(o.min_altitude, -1.0e3) - tolerance);
    // (At a bound of thousands of km the altitude carries the radius's rounding, 1e-12 of it.)
    CHECK(v.altitude <= o.max_altitude * (1.0 + 1e-12) + tolerance);
    CHECK(v.time <= o.max_time);
    lightest = std::min(lightest, v.mass);
    fastest = std::max(fastest, v.inertial_speed);
  }
  if (mu > 0.0) {
    const auto energy = [&](const auto& s) {
      return 0.5 * s.state.velocity.squared_norm() - mu / s.state.position.norm();
    };
    const auto& first = result.samples.front();
    const double duration = result.final.variables.time - first.variables.time;
    // The speed between samples may exceed the fastest sample's: 10 % of slack, and the
    // integration error of a coast (relative 1e-6 of the potential).
    // An impulsive burn of dV changes v^2/2 by at most (v + dV) dV.
    const double impulses = result.final.variables.impulsive_delta_v;
    const double work = largest_thrust(phases) / lightest * fastest * 1.1 * duration + (fastest + impulses) * impulses;
    CHECK(std::abs(energy(result.final) - energy(first)) <= work + 1e-6 * mu / first.state.position.norm());
  }
}

template <class Sim>
void fly(Draw& d, bool in_air, double mu, Tally& tally) {
  using Models = typename Sim::models;
  try {
    const auto start = site(d);
    std::optional<Sim> sim;
    if constexpr (std::is_same_v<Sim, post::test::ExponentialSimulator>) {
      sim.emplace(post::planets::wgs84(),
                  post::ExponentialAtmosphere<>(1.225, d.value("scale_height", 5.0e3, 9.0e3, {0.0, kNaN}), 250.0),
                  start);
    } else {
      sim.emplace(post::planets::spherical_earth(), post::NoAtmosphere<>(), start, post::PointMassGravity<>(mu));
    }
    const auto input = phases<Models>(d, in_air);
    const auto o = options(d);
    const auto result = sim->run(input, o);
    check_physics(result, input, o, mu);
    ++(result.termination.empty() ? tally.flown : tally.stopped);
  } catch (const post::Error& error) {
    INFO(error.what());
    CHECK(!error.fix().empty());
    CHECK(std::string(error.what()).find("Fix: ") != std::string::npos);
    ++tally.refused;
  }
}

}  // namespace

TEST_CASE("random inputs: a run returns a physical trajectory or throws post::Error with a fix") {
  constexpr std::uint64_t kSeed = 20261217;
  // 2000 cases, or POST_RANDOM_CASES (the sanitizer build runs fewer: it is 50 times slower).
  const char* cases = std::getenv("POST_RANDOM_CASES");
  const std::size_t count = cases ? std::strtoull(cases, nullptr, 10) : 2000;
  std::size_t first = 0, last = count;
  if (const char* one = std::getenv("POST_RANDOM_CASE")) {
    first = std::strtoull(one, nullptr, 10);
    last = first + 1;
  }
  Tally tally;
  const double mu = post::planets::spherical_earth().gravitational_parameter;
  for (std::size_t k = first; k < last; ++k) {
    Draw d(kSeed + 0x9E3779B97F4A7C15ull * k);
    CAPTURE(k);
    INFO(d.log.str());
    try {
      if (d.chance(0.5)) {
        fly<post::test::PointMassVacuumSimulator>(d, false, mu, tally);
      } else {
        fly<post::test::ExponentialSimulator>(d, true, 0.0, tally);
      }
    } catch (const std::exception& other) {
      FAIL("case " << k << " threw an exception that is not post::Error: " << other.what() << "\n" << d.log.str());
    }
  }
  std::printf(
      "random inputs: %zu cases (seed %llu): %zu flown and checked, %zu stopped at an altitude bound, %zu "
      "refused with post::Error\n",
      last - first, static_cast<unsigned long long>(kSeed), tally.flown, tally.stopped, tally.refused);
  if (last - first >= 100) {
    // Both kinds of case are drawn often enough for the invariant to be tested on each.
    CHECK(tally.flown + tally.stopped >= (last - first) / 5);
    CHECK(tally.refused >= (last - first) / 5);
  }
}
