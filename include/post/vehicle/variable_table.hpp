#pragma once
/// \file
/// \brief A table in dictionary variables: a constant or a 1-, 2- or 3-D table whose arguments
/// are named flight variables, resolved once. The aerodynamic coefficient terms and the
/// aeroheating tables are made of these.

#include <array>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/core/table.hpp"
#include "post/fwd.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief A table of up to three dictionary variables, in any of them known before the forces.
template <Scalar T>
class VariableTable {
 public:
  using Tables = std::variant<Table<0, T>, Table<1, T>, Table<2, T>, Table<3, T>>;

  /// \param table the values; \param arguments one name (or POST short name) per dimension;
  /// \param where what the table is, for error messages
  VariableTable(Tables table, const std::vector<std::string>& arguments, const std::string& where)
      : table_(std::move(table)) {
    const std::size_t dimensions =
        std::visit([](const auto& t) { return std::decay_t<decltype(t)>::dimensions; }, table_);
    if (arguments.size() != dimensions) {
      throw InputError(where + " names " + std::to_string(arguments.size()) + " arguments for a " +
                           std::to_string(dimensions) + "-D table",
                       "name one dictionary variable per table dimension");
    }
    for (std::size_t a = 0; a < dimensions; ++a)
      argument_[a] = known_before_forces(arguments[a], where);
  }

  /// \brief The table's value for the dictionary `v`.
  T operator()(const FlightVariables<T>& v) const {
    return std::visit(
        [&](const auto& t) {
          constexpr std::size_t n = std::decay_t<decltype(t)>::dimensions;
          if constexpr (n == 0)
            return t();
          else if constexpr (n == 1)
            return t(v.*argument_[0]);
          else if constexpr (n == 2)
            return t(v.*argument_[0], v.*argument_[1]);
          else
            return t(v.*argument_[0], v.*argument_[1], v.*argument_[2]);
        },
        table_);
  }

  /// \brief True when an argument is the dictionary field `variable`.
  bool uses(FlightVariable<T> variable) const {
    for (const auto field : argument_)
      if (field && field == variable) return true;
    return false;
  }

  /// \brief Sets the table's multiplier, as POST's input or the optimizer does.
  void set_multiplier(const T& multiplier) {
    std::visit([&](auto& t) { t.set_multiplier(multiplier); }, table_);
  }

  /// \brief The field of `name`, which must be known before the forces are: not thrust, mass
  /// flow, throttle, sensed acceleration or a rate computed from the acceleration.
  static FlightVariable<T> known_before_forces(const std::string& name, const std::string& where) {
    using V = FlightVariables<T>;
    const auto f = find_flight_variable<T>(name).field;
    if (f == &V::thrust || f == &V::mass_flow || f == &V::throttle || f == &V::sensed_acceleration ||
        f == &V::sensed_acceleration_x || f == &V::sensed_acceleration_y || f == &V::sensed_acceleration_z ||
        f == &V::relative_speed_rate || f == &V::heat_rate_rate || f == &V::relative_flight_path_angle_rate) {
      throw InputError(where + " depends on '" + name + "', which is computed from the forces",
                       "use a variable known before the forces (Mach, angle of attack, altitude, ...)");
    }
    return f;
  }

 private:
  Tables table_;
  std::array<FlightVariable<T>, 3> argument_{};
};

}  // namespace post
