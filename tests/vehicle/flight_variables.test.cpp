#include <post/vehicle/flight_variables.hpp>

#include <string>

#include <doctest/doctest.h>
#include <boost/hana/for_each.hpp>
#include <boost/hana/keys.hpp>
#include <boost/hana/size.hpp>
#include <boost/hana/string.hpp>

TEST_CASE("every reflected field of FlightVariables has its dictionary entry, in order") {
  namespace hana = boost::hana;
  constexpr auto kBefore = hana::keys(post::VariablesBeforeAttitude<>{});
  constexpr auto kAfter = hana::keys(post::VariablesAfterAttitude<>{});
  constexpr auto kConic = hana::keys(post::ConicVariables<>{});
  constexpr auto kSky = hana::keys(post::SkyVariables<>{});
  constexpr auto kPointing = hana::keys(post::PointingVariables<>{});
  constexpr auto kLosses = hana::keys(post::VelocityLossVariables<>{});
  constexpr auto kRotation = hana::keys(post::RotationVariables<>{});
  constexpr auto kControl = hana::keys(post::ControlVariables<>{});
  static_assert(decltype(hana::size(kBefore))::value + decltype(hana::size(kAfter))::value +
                    decltype(hana::size(kConic))::value + decltype(hana::size(kSky))::value +
                    decltype(hana::size(kPointing))::value + decltype(hana::size(kLosses))::value +
                    decltype(hana::size(kRotation))::value + decltype(hana::size(kControl))::value ==
                post::kFlightVariableInfo<>.size());
  std::size_t i = 0;
  const auto check = [&](auto key, bool before_attitude, bool orbit, bool loss = false) {
    CAPTURE(i);
    CHECK(std::string(hana::to<const char*>(key)) == post::kFlightVariableInfo<>[i].name);
    CHECK(post::kFlightVariableInfo<>[i].before_attitude == before_attitude);
    CHECK(post::kFlightVariableInfo<>[i].orbit == orbit);
    CHECK(post::kFlightVariableInfo<>[i].loss == loss);
    CHECK_FALSE(post::kFlightVariableInfo<>[i].description.empty());
    ++i;
  };
  hana::for_each(kBefore, [&](auto key) { check(key, true, false); });
  hana::for_each(kAfter, [&](auto key) { check(key, false, false); });
  hana::for_each(kConic, [&](auto key) { check(key, true, true); });
  hana::for_each(kSky, [&](auto key) { check(key, true, true); });
  hana::for_each(kPointing, [&](auto key) { check(key, false, true); });
  hana::for_each(kLosses, [&](auto key) { check(key, true, false, true); });
  hana::for_each(kRotation, [&](auto key) { check(key, false, false); });
  hana::for_each(kControl, [&](auto key) { check(key, false, false); });
}

TEST_CASE("names and POST's short names resolve to the same field; unknown names are refused") {
  CHECK(post::find_flight_variable("ALTITO").field == &post::FlightVariables<>::altitude);
  CHECK(post::find_flight_variable("altitude").field == &post::FlightVariables<>::altitude);
  CHECK(post::find_flight_variable("TDURP").field == &post::FlightVariables<>::time_since_event);
  CHECK(post::find_flight_variable("WPROP").field == &post::FlightVariables<>::propellant_mass);
  CHECK(post::find_flight_variable("ECCEN").field == &post::FlightVariables<>::eccentricity);
  CHECK(post::find_flight_variable("HAPO").field == &post::FlightVariables<>::apoapsis_altitude);
  CHECK(post::find_flight_variable("PITR").field == &post::FlightVariables<>::relative_pitch);
  CHECK_THROWS_WITH_AS(post::find_flight_variable("ALTITUD"), doctest::Contains("unknown variable 'ALTITUD'"),
                       post::InputError);
  CHECK_THROWS_WITH_AS(post::find_flight_variable("ALTITUD"), doctest::Contains("use one of: time, "),
                       post::InputError);
  CHECK_THROWS_AS(post::find_flight_variable(""), post::InputError);
}
