#pragma once
/// \file
/// \brief A parameter sweep: every combination of the listed values of its inputs, run k one
/// point of the grid, flown by the same machinery as a dispersion study.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/study/fingerprint.hpp"
#include "post/trajectory/input_handle.hpp"

namespace post {

/// \brief One swept input: its name, its values in the user's unit, and optionally the handle
/// its value is written through, in SI as `unit` times the value (as `DispersedInput`'s).
struct SweptInput {
  std::string name;
  std::vector<double> values;
  std::optional<ControlHandle> handle;
  double unit = 1.0;
};

/// \brief The grid of the inputs' values: run k is the point whose index in input j is digit j
/// of k in the mixed radix of the inputs' value counts, the last input's digit the fastest.
class ParameterSweep {
 public:
  explicit ParameterSweep(std::vector<SweptInput> inputs) : inputs_(std::move(inputs)) {
    if (inputs_.empty()) throw InputError("the sweep has no inputs", "give at least one swept input");
    for (const SweptInput& input : inputs_) {
      const std::string which = "the swept input '" + input.name + "'";
      if (input.values.empty()) throw InputError(which + " has no values", "give it at least one value");
      for (const double v : input.values)
        if (!std::isfinite(v)) throw InputError(which + " has a value that is not finite", "give finite values");
      if (!(input.unit > 0.0 && std::isfinite(input.unit)))
        throw InputError(which + " has the unit " + std::to_string(input.unit), "give a finite unit > 0");
      if (runs_ > (std::uint64_t{1} << 62) / input.values.size())
        throw InputError("the sweep has more than 2^62 points", "sweep fewer values");
      runs_ *= input.values.size();
    }
  }

  std::size_t size() const { return inputs_.size(); }
  const std::vector<SweptInput>& inputs() const { return inputs_; }
  /// The number of grid points: the product of the inputs' value counts.
  std::uint64_t runs() const { return runs_; }

  /// \brief Run `run`'s values of the inputs, in their order (`run` < `runs()`).
  std::vector<double> draw(std::uint64_t run) const {
    if (run >= runs_) {
      throw InputError("the sweep has no run " + std::to_string(run) + " (it has " + std::to_string(runs_) + ")",
                       "run the sweep's points 0 to runs() - 1");
    }
    std::vector<double> values(size());
    for (std::size_t j = size(); j-- > 0;) {
      const std::size_t n = inputs_[j].values.size();
      values[j] = inputs_[j].values[run % n];
      run /= n;
    }
    return values;
  }

  /// \brief A fingerprint of the inputs' names, values, handles' kinds and units.
  std::uint64_t fingerprint() const {
    Fingerprint f;
    for (const SweptInput& input : inputs_) {
      f.add(input.name).add(input.unit).add(static_cast<std::uint64_t>(input.handle ? input.handle->index() + 1 : 0));
      f.add(static_cast<std::uint64_t>(input.values.size()));
      for (const double v : input.values)
        f.add(v);
    }
    return f.value();
  }

 private:
  std::vector<SweptInput> inputs_;
  std::uint64_t runs_ = 1;
};

}  // namespace post
