#pragma once
/// \file
/// \brief A trajectory problem with exact sensitivities: beside its runs in double, the same
/// phases flown in dual numbers with one direction per control, so that one run gives the
/// gradient of the objective and the Jacobian of the dependent variables (`ExactDifference`).

#include <Eigen/Core>

#include <concepts>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "post/core/dual.hpp"
#include "post/core/error.hpp"
#include "post/optimize/sensitivities.hpp"
#include "post/optimize/trajectory_problem.hpp"
#include "post/trajectory/input_handle.hpp"
#include "post/vehicle/flight_variables.hpp"

namespace post {

/// \brief `TrajectoryProblem<Simulator>` that also flies `DualSimulator` (the same models in
/// `Dual<N>`, N the number of controls, which both simulators must outlive) over `dual_phases`
/// (the same phases in `Dual<N>`: build both from one factory templated on the scalar). The
/// controls are written into the dual phases seeded, control j along direction j in its user
/// unit, so the run's derivatives are those of the search's controls. Path constraints are not
/// differentiated (their extremum's derivative is not built): a formulation with one is refused.
template <class Simulator, class DualSimulator>
class DifferentiatedProblem : public TrajectoryProblem<Simulator> {
  using Base = TrajectoryProblem<Simulator>;

 public:
  using D = typename DualSimulator::scalar;
  using DualPhase = typename DualSimulator::Phase;
  using typename Base::Nominal;
  using typename Base::Phase;

  /// The problem refers to both simulators, which must outlive it: temporaries do not compile.
  DifferentiatedProblem(Simulator&&, std::vector<Phase>, const DualSimulator&, std::vector<DualPhase>,
                        SearchFormulation, SimulationOptions = {}) = delete;
  DifferentiatedProblem(const Simulator&, std::vector<Phase>, DualSimulator&&, std::vector<DualPhase>,
                        SearchFormulation, SimulationOptions = {}) = delete;
  DifferentiatedProblem(const Simulator& simulator, std::vector<Phase> phases, const DualSimulator& dual_simulator,
                        std::vector<DualPhase> dual_phases, SearchFormulation formulation,
                        SimulationOptions options = {})
      : Base(simulator, std::move(phases), std::move(formulation), options),
        dual_simulator_(dual_simulator),
        dual_phases_(std::move(dual_phases)),
        dual_handles_(dual_phases_, Base::named_handles(this->formulation_)) {
    static_assert(is_dual<D>, "the second simulator must compute in post::Dual<N>");
    if (dual_phases_.size() != this->phases_.size()) {
      throw InputError("the dual phases are " + std::to_string(dual_phases_.size()) + " where the phases are " +
                           std::to_string(this->phases_.size()),
                       "build both lists of phases from one factory templated on the scalar");
    }
    if (D().d.size() != this->control_count()) {
      throw InputError("the dual numbers carry " + std::to_string(D().d.size()) + " derivatives for " +
                           std::to_string(this->control_count()) + " controls",
                       "fly the dual simulator in post::Dual<N> with N the number of controls");
    }
    for (const Target& t : this->formulation_.targets) {
      if (t.over) {
        throw InputError("the path constraint on " + t.variable + " has no exact sensitivity",
                         "use a difference policy for a formulation with path constraints");
      }
    }
    for (const Target& t : this->formulation_.targets)
      fields_.push_back(find_flight_variable<D>(t.variable).field);
    if (this->formulation_.objective)
      objective_field_ = find_flight_variable<D>(this->formulation_.objective->variable).field;
  }

  /// The gradient of the objective and the Jacobian of the dependent variables at `u` (user
  /// units) from one run in dual numbers, which stores samples at events only (like the perturbed
  /// runs); `nominal` is not read.
  Sensitivities exact_sensitivities(const Nominal&, const Eigen::VectorXd& u) const {
    const std::vector<Control>& controls = this->formulation_.controls;
    const auto seeded = [&](std::size_t j) {
      D x(u[static_cast<Eigen::Index>(j)] * controls[j].unit);
      x.d[j] = controls[j].unit;
      return x;
    };
    const std::vector<DualPhase> phases = dual_handles_.apply(dual_phases_, seeded);
    const auto result = dual_handles_.moves_start()
                            ? dual_simulator_.with_site(dual_handles_.site(dual_simulator_.site(), seeded))
                                  .run(phases, this->perturbed_options_)
                            : dual_simulator_.run(phases, this->perturbed_options_);
    const auto m = static_cast<Eigen::Index>(controls.size());
    Sensitivities s;
    s.gradient = Eigen::VectorXd::Zero(m);
    s.jacobian.resize(static_cast<Eigen::Index>(fields_.size()), m);
    s.runs = 1;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const D y = this->read_at(result, fields_[i], this->readers_[i], this->specs_[i].name);
      for (Eigen::Index j = 0; j < m; ++j)
        s.jacobian(static_cast<Eigen::Index>(i), j) = y.d[static_cast<std::size_t>(j)];
    }
    if (objective_field_) {
      const D f = this->read_at(result, objective_field_, *this->objective_reader_, "the objective");
      for (Eigen::Index j = 0; j < m; ++j)
        s.gradient[j] = f.d[static_cast<std::size_t>(j)];
    }
    return s;
  }

 private:
  const DualSimulator& dual_simulator_;
  std::vector<DualPhase> dual_phases_;
  InputHandles<DualPhase> dual_handles_;
  std::vector<FlightVariable<D>> fields_;
  FlightVariable<D> objective_field_ = nullptr;
};

}  // namespace post
