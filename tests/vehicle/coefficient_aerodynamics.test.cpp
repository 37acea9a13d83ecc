#include <post/vehicle/coefficient_aerodynamics.hpp>
#include <post/vehicle/lift_drag_aerodynamics.hpp>

#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "support/simulators.hpp"

#include "../examples/sample_ascent_case.hpp"

namespace {

post::FlightVariables<> flight(double alpha, double mach, double q) {
  post::FlightVariables<> v{};
  v.angle_of_attack = alpha;
  v.mach = mach;
  v.dynamic_pressure = q;
  v.altitude = 12000.0;
  return v;
}

}  // namespace

TEST_CASE("axial and normal coefficients are sums of table terms with mnemonic multipliers (seed eq. 16)") {
  // C_A = C_A0(M) + C_A_alpha(M) alpha, C_N = C_N_alpha(M) alpha, C_Y = 0.01 (a constant table).
  const post::Table<1> ca0({0.0, 2.0}, {0.3, 0.5});
  const post::Table<1> ca_alpha({0.0, 2.0}, {0.1, 0.3});
  const post::Table<1> cn_alpha({0.0, 2.0}, {2.0, 3.0});
  const post::CoefficientAerodynamics<> aero(
      post::CoefficientAxes::axial_normal, 10.0, {{ca0, {"MACH"}, ""}, {ca_alpha, {"mach"}, "ALPHA"}},
      {{cn_alpha, {"mach"}, "angle_of_attack"}}, {{post::Table<0>(0.01), {}, ""}});
  const double alpha = 0.1, mach = 1.0, q = 5000.0;
  const auto f = aero.force(flight(alpha, mach, q));
  const double ca = 0.4 + 0.2 * alpha, cn = 2.5 * alpha;
  CHECK(f.x() == doctest::Approx(-q * 10.0 * ca).epsilon(1e-14));
  CHECK(f.z() == doctest::Approx(-q * 10.0 * cn).epsilon(1e-14));
  CHECK(f.y() == doctest::Approx(q * 10.0 * 0.01).epsilon(1e-14));
}

TEST_CASE("lift/drag coefficient terms equal the lift/drag table model, and fly the sample ascent alike") {
  const auto stage = sample_ascent::first_stage();
  const auto& tables = std::get<post::LiftDragAerodynamics<>>(*stage.aerodynamics);
  // The same C_D(alpha, M) and C_L(alpha, M) as coefficient terms.
  const post::CoefficientAerodynamics<> terms(post::CoefficientAxes::lift_drag, tables.reference_area(),
                                              {{tables.drag(), {"angle_of_attack", "mach"}, ""}},
                                              {{tables.lift(), {"angle_of_attack", "mach"}, ""}});
  for (const double alpha : {-0.2, 0.0, 0.05, 0.3}) {
    for (const double mach : {0.3, 1.1, 4.0}) {
      const auto a = tables.force(2.0e4, alpha, mach);
      const auto b = terms.force(flight(alpha, mach, 2.0e4));
      CHECK((a - b).norm() <= 1e-12 * a.norm());
    }
  }
  auto phases = sample_ascent::phases();
  phases.front().stage->aerodynamics = terms;
  const auto with_terms = sample_ascent::simulator().run(phases);
  const auto with_tables = sample_ascent::simulator().run(sample_ascent::phases());
  CHECK((with_terms.final.state.position - with_tables.final.state.position).norm() <=
        1e-9 * with_tables.final.state.position.norm());
}

TEST_CASE("coefficient terms that cannot be evaluated are refused") {
  const post::Table<1> t({0.0, 1.0}, {0.0, 1.0});
  CHECK_THROWS_WITH_AS(post::CoefficientAerodynamics<>(post::CoefficientAxes::axial_normal, 1.0, {{t, {}, ""}}, {}),
                       doctest::Contains("names 0 arguments for a 1-D table"), post::InputError);
  CHECK_THROWS_WITH_AS(
      post::CoefficientAerodynamics<>(post::CoefficientAxes::axial_normal, 1.0, {{t, {"throttle"}, ""}}, {}),
      doctest::Contains("computed from the forces"), post::InputError);
  CHECK_THROWS_WITH_AS(
      post::CoefficientAerodynamics<>(post::CoefficientAxes::axial_normal, 1.0, {{t, {"MACHH"}, ""}}, {}),
      doctest::Contains("unknown variable 'MACHH'"), post::InputError);
  CHECK_THROWS_AS(post::CoefficientAerodynamics<>(post::CoefficientAxes::lift_drag, -2.0, {}, {}), post::InputError);
}
