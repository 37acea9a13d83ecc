#pragma once
/// \file
/// \brief POST's general tables (GENTAB): constant, 1-D, 2-D and 3-D lookup with a multiplier.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/core/scalar.hpp"
#include "post/fwd.hpp"

namespace post {

/// \brief How a table interpolates between breakpoints, along every axis.
enum class Interpolation {
  step,    ///< piecewise constant: the value at the breakpoint at or below the argument
  linear,  ///< piecewise linear; error O(h^2)
  cubic,   ///< the cubic through the four nearest breakpoints (Lagrange form); error O(h^4).
           ///< With three breakpoints it is the quadratic, with two the line.
};

/// \brief What a table does with an argument outside its breakpoints.
enum class OutOfRange {
  clamp,        ///< use the end value (the default, as POST does)
  extrapolate,  ///< extend the end interval's straight line (step tables and single
                ///< breakpoints hold the end value)
  error,        ///< throw `DomainError`
};

/// \brief Options of a table.
template <Scalar T>
struct TableOptions {
  Interpolation interpolation = Interpolation::linear;
  OutOfRange out_of_range = OutOfRange::clamp;
  T multiplier = T(1);         ///< every result is multiplied by this (POST's table multiplier)
  std::string name = "table";  ///< used in error messages
};

/// \brief An `N`-dimensional table over arbitrary strictly increasing breakpoints (N = 0: a
/// constant). The value is `multiplier * f(x_0, ..., x_{N-1})` with f interpolated as
/// `Interpolation` says, one axis after the other (tensor product).
///
/// Construction validates everything (empty axes, breakpoints not strictly increasing,
/// non-finite numbers, a size mismatch) and throws `InputError` saying which entry is wrong.
/// Evaluation does not allocate.
/// \tparam N number of independent variables, 0 to 3
/// \tparam T scalar type of breakpoints, values and arguments
template <std::size_t N, Scalar T>
requires(N <= 3) class Table {
 public:
  using scalar = T;
  static constexpr std::size_t dimensions = N;

  /// \brief A table over `axes` with `values` in row-major order (the last axis varies
  /// fastest): for N = 2, `values[i * axes[1].size() + j] = f(axes[0][i], axes[1][j])`.
  Table(std::array<std::vector<T>, N> axes, std::vector<T> values, TableOptions<T> options = {}) requires(N > 0)
      : axes_(std::move(axes)), values_(std::move(values)), options_(std::move(options)) {
    validate();
  }

  /// \brief A one-dimensional table `y(x)`.
  Table(std::vector<T> x, std::vector<T> y, TableOptions<T> options = {}) requires(N == 1)
      : Table(std::array<std::vector<T>, 1>{std::move(x)}, std::move(y), std::move(options)) {}

  /// \brief A constant.
  explicit Table(const T& value, TableOptions<T> options = {}) requires(N == 0)
      : values_{value}, options_(std::move(options)) {
    validate();
  }

  /// \brief The interpolated value times the multiplier.
  template <class... Args>
  requires(sizeof...(Args) == N && (std::convertible_to<Args, T> && ...)) T operator()(const Args&... args) const {
    return options_.multiplier * interpolate(std::array<T, N>{T(args)...});
  }

  /// \brief The same as `operator()`, with the arguments in an array.
  T evaluate(const std::array<T, N>& args) const { return options_.multiplier * interpolate(args); }

  /// \brief Which piece of the table the arguments lie in: along each axis the index i of the
  /// interval [b_i, b_i+1) holding the argument, -1 below the first breakpoint and n - 1 at or
  /// above the last. The table is smooth within a piece; integrators stop at the changes.
  template <class... Args>
  requires(sizeof...(Args) == N &&
           (std::convertible_to<Args, T> && ...)) std::array<std::ptrdiff_t, N> piece(const Args&... args)
  const {
    const std::array<T, N> x{T(args)...};
    std::array<std::ptrdiff_t, N> index{};
    for (std::size_t axis = 0; axis < N; ++axis) {
      const std::vector<T>& b = axes_[axis];
      index[axis] = std::upper_bound(b.begin(), b.end(), x[axis]) - b.begin() - 1;
    }
    return index;
  }

  const std::vector<T>& breakpoints(std::size_t axis) const { return axes_.at(axis); }
  const std::vector<T>& values() const { return values_; }
  const TableOptions<T>& options() const { return options_; }
  const T& multiplier() const { return options_.multiplier; }
  /// \brief Sets the value at flat index `index` (the last axis fastest), as a control of the
  /// optimizer does.
  void set_value(std::size_t index, const T& value) {
    if (index >= values_.size()) {
      throw InputError(
          "the table has no value " + std::to_string(index) + " (it has " + std::to_string(values_.size()) + ")",
          "give an index below the number of values");
    }
    require_finite(value, "a value");
    values_[index] = value;
  }
  /// \brief Sets the multiplier (POST lets input or the optimizer change it).
  void set_multiplier(const T& multiplier) {
    require_finite(multiplier, "the multiplier");
    options_.multiplier = multiplier;
  }

 private:
  /// The breakpoints and weights along one axis that contribute to a value.
  struct Stencil {
    std::size_t first = 0;
    std::size_t count = 0;
    std::array<T, 4> weight;
  };

  T interpolate(const std::array<T, N>& args) const {
    if constexpr (N == 0) {
      return values_[0];
    } else {
      std::array<Stencil, N> stencils;
      for (std::size_t axis = 0; axis < N; ++axis)
        stencils[axis] = stencil(axis, args[axis]);
      return accumulate<0>(stencils, 0);
    }
  }

  template <std::size_t Axis>
  T accumulate(const std::array<Stencil, N>& stencils, std::size_t offset) const {
    const Stencil& s = stencils[Axis];
    T sum = T(0);
    for (std::size_t m = 0; m < s.count; ++m) {
      const std::size_t index = offset * axes_[Axis].size() + s.first + m;
      if constexpr (Axis + 1 == N) {
        sum += s.weight[m] * values_[index];
      } else {
        sum += s.weight[m] * accumulate<Axis + 1>(stencils, index);
      }
    }
    return sum;
  }

  Stencil stencil(std::size_t axis, T x) const {
    using std::isfinite;
    const std::vector<T>& b = axes_[axis];
    const std::size_t n = b.size();
    Stencil s;
    if (!isfinite(x)) throw_not_finite(axis, x);
    const bool below = x < b.front();
    const bool above = b.back() < x;
    if (below || above) {
      switch (options_.out_of_range) {
        case OutOfRange::error:
          throw_out_of_range(axis, x);
        case OutOfRange::clamp:
          x = below ? b.front() : b.back();
          break;
        case OutOfRange::extrapolate:
          if (options_.interpolation != Interpolation::step && n > 1) {
            const std::size_t i = below ? 0 : n - 2;
            const T t = (x - b[i]) / (b[i + 1] - b[i]);
            s.first = i;
            s.count = 2;
            s.weight[0] = T(1) - t;
            s.weight[1] = t;
            return s;
          }
          x = below ? b.front() : b.back();
          break;
      }
    }
    if (n == 1) {
      s.first = 0;
      s.count = 1;
      s.weight[0] = T(1);
      return s;
    }
    // i: the interval [b[i], b[i+1]] that holds x (the last interval for x == b.back()).
    const std::size_t i =
        std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), x) - b.begin()), n - 1) - 1;
    switch (options_.interpolation) {
      case Interpolation::step:
        s.first = (x == b.back()) ? n - 1 : i;
        s.count = 1;
        s.weight[0] = T(1);
        return s;
      case Interpolation::linear: {
        const T t = (x - b[i]) / (b[i + 1] - b[i]);
        s.first = i;
        s.count = 2;
        s.weight[0] = T(1) - t;
        s.weight[1] = t;
        return s;
      }
      case Interpolation::cubic: {
        s.count = std::min<std::size_t>(4, n);
        // Centre the stencil on the interval, shifted inward at the ends.
        s.first = (i == 0) ? 0 : std::min(i - 1, n - s.count);
        for (std::size_t m = 0; m < s.count; ++m) {
          T w = T(1);
          for (std::size_t l = 0; l < s.count; ++l) {
            if (l != m) w *= (x - b[s.first + l]) / (b[s.first + m] - b[s.first + l]);
          }
          s.weight[m] = w;
        }
        return s;
      }
    }
    return s;
  }

  [[noreturn, gnu::cold, gnu::noinline]] void throw_not_finite(std::size_t axis, const T& x) const {
    std::ostringstream problem;
    problem << axis_label(axis) << " argument is " << x << ", not a finite number";
    throw DomainError(problem.str(), "check the variable that feeds this table", where());
  }

  [[noreturn, gnu::cold, gnu::noinline]] void throw_out_of_range(std::size_t axis, const T& x) const {
    std::ostringstream problem;
    problem << axis_label(axis) << " argument " << x << " lies outside the breakpoints [" << axes_[axis].front() << ", "
            << axes_[axis].back() << "]";
    throw DomainError(problem.str(),
                      "extend the table's breakpoints, or choose OutOfRange::clamp or "
                      "OutOfRange::extrapolate for this table",
                      where());
  }

  ErrorLocation where() const { return ErrorLocation::in_model("table '" + options_.name + "'"); }

  std::string axis_label(std::size_t axis) const {
    return N == 1 ? std::string("the") : "the axis-" + std::to_string(axis);
  }

  void require_finite(const T& v, const std::string& what) const {
    using std::isfinite;
    if (!isfinite(v)) {
      std::ostringstream problem;
      problem << what << " is " << v << ", not a finite number";
      throw InputError(problem.str(), "give finite numbers only", where());
    }
  }

  void validate() const {
    require_finite(options_.multiplier, "the multiplier");
    std::size_t expected = 1;
    for (std::size_t axis = 0; axis < N; ++axis) {
      const std::vector<T>& b = axes_[axis];
      if (b.empty()) {
        throw InputError(axis_label(axis) + " axis has no breakpoints", "give at least one breakpoint per axis",
                         where());
      }
      for (std::size_t m = 0; m < b.size(); ++m) {
        require_finite(b[m], "breakpoint " + std::to_string(m) + " of " + axis_label(axis) + " axis");
        if (m > 0 && !(b[m - 1] < b[m])) {
          std::ostringstream problem;
          problem << "breakpoint " << m << " (" << b[m] << ") of " << axis_label(axis)
                  << " axis is not greater than breakpoint " << m - 1 << " (" << b[m - 1] << ")";
          throw InputError(problem.str(), "list the breakpoints in strictly increasing order, without repeats",
                           where());
        }
      }
      expected *= b.size();
    }
    if (values_.size() != expected) {
      std::ostringstream problem;
      problem << "the table has " << values_.size() << " values but its breakpoints call for " << expected;
      throw InputError(problem.str(), "give one value per combination of breakpoints, last axis fastest", where());
    }
    for (std::size_t m = 0; m < values_.size(); ++m)
      require_finite(values_[m], "value " + std::to_string(m));
  }

  std::array<std::vector<T>, N> axes_;
  std::vector<T> values_;
  TableOptions<T> options_;
};

/// \brief A table whose independent variables are computed from a context (the state, or the
/// variable dictionary) by callables bound once at setup: `bound(context)` evaluates
/// `table(argument_0(context), ..., argument_{N-1}(context))`. The callables are stored by
/// value and called directly, with no type erasure.
template <class TableType, class... Arguments>
class BoundTable {
 public:
  BoundTable(TableType table, Arguments... arguments) : table_(std::move(table)), arguments_(std::move(arguments)...) {}

  template <class Context>
  auto operator()(const Context& context) const {
    return std::apply([&](const auto&... argument) { return table_(argument(context)...); }, arguments_);
  }

  const TableType& table() const { return table_; }
  TableType& table() { return table_; }

 private:
  TableType table_;
  std::tuple<Arguments...> arguments_;
};

/// \brief Binds one callable per independent variable of `table`.
template <std::size_t N, Scalar T, class... Arguments>
requires(sizeof...(Arguments) == N) BoundTable<Table<N, T>, Arguments...> bind(Table<N, T> table,
                                                                               Arguments... arguments) {
  return BoundTable<Table<N, T>, Arguments...>(std::move(table), std::move(arguments)...);
}

}  // namespace post
