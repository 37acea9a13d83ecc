#pragma once
/// \file
/// \brief A study's trajectory: the phases and start of a simulator with each run's values
/// written through the study's input handles, flown as one run of the study.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "post/core/error.hpp"
#include "post/dynamics/launch_site.hpp"
#include "post/study/monte_carlo.hpp"
#include "post/trajectory/input_handle.hpp"
#include "post/trajectory/simulation_options.hpp"

namespace post {

/// \brief The phases `phases` flown by `simulator` (a `PhaseEngine` in double, which must outlive
/// this) with the values of `study`'s inputs that have a handle written through it (SI: the
/// input's `unit` times its value); the inputs without one are left to the caller.
template <class Simulator>
class StudyTrajectory {
 public:
  using Phase = typename Simulator::Phase;
  using Result = typename Simulator::Result;

  template <StudyDesign Study>
  StudyTrajectory(Simulator&&, std::vector<Phase>, const Study&, SimulationOptions = {}) = delete;
  /// Throws `InputError` for a handle these phases cannot take (run 0's values are written to
  /// check) and for a start that run 0's values make invalid.
  template <StudyDesign Study>
  StudyTrajectory(const Simulator& simulator, std::vector<Phase> phases, const Study& study,
                  SimulationOptions options = {})
      : simulator_(simulator),
        phases_(std::move(phases)),
        inputs_(study.size()),
        handles_(phases_, named_handles(study)),
        options_(options) {
    const auto values = study.draw(0);
    this->phases(values);
    if (handles_.moves_start()) site(values).validate();
  }

  /// The phases with run values `values` (one per study input, in the user's units) written.
  std::vector<Phase> phases(const std::vector<double>& values) const { return handles_.apply(phases_, si(values)); }
  /// The start with the values of the inputs that set it written.
  LaunchSite<> site(const std::vector<double>& values) const { return handles_.site(simulator_.site(), si(values)); }

  /// The run of `values`.
  Result fly(const std::vector<double>& values) const {
    if (!handles_.moves_start()) return simulator_.run(phases(values), options_);
    return simulator_.with_site(site(values)).run(phases(values), options_);
  }

 private:
  template <class Study>
  std::vector<NamedHandle> named_handles(const Study& study) {
    std::vector<NamedHandle> handles;
    const auto& inputs = study.inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (!inputs[i].handle) continue;
      handles.push_back({"the study input '" + inputs[i].name + "'", *inputs[i].handle});
      input_.push_back(i);
      unit_.push_back(inputs[i].unit);
    }
    return handles;
  }

  /// Handle j's value in SI; throws `InputError` for values that are not one per input.
  auto si(const std::vector<double>& values) const {
    if (values.size() != inputs_) {
      throw InputError("a run of the study has " + std::to_string(values.size()) + " values for " +
                           std::to_string(inputs_) + " inputs",
                       "fly the values the study draws for the run, one per input in their order");
    }
    return [&](std::size_t j) { return values[input_[j]] * unit_[j]; };
  }

  const Simulator& simulator_;
  std::vector<Phase> phases_;
  std::size_t inputs_;
  std::vector<std::size_t> input_;  ///< handle j writes input input_[j]
  std::vector<double> unit_;
  InputHandles<Phase> handles_;
  SimulationOptions options_;
};

}  // namespace post
