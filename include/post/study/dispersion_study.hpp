#pragma once
/// \file
/// \brief A dispersion study's draws: each run's values of the dispersed inputs, correlated as
/// given, from a counter-based generator keyed by the study's seed and the run's index, so run k
/// draws the same values on any number of threads or processes and can be replayed alone.

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "post/core/counter_random.hpp"
#include "post/core/error.hpp"
#include "post/study/distribution.hpp"
#include "post/study/fingerprint.hpp"
#include "post/trajectory/input_handle.hpp"

namespace post {

/// \brief One dispersed input: its name (for messages and output), its distribution in the
/// user's unit, and optionally the handle its value is written through (`StudyTrajectory`), in SI
/// as `unit` times the drawn value (e.g. kRadiansPerDegree for a heading drawn in degrees). An
/// input without a handle is the `fly` function's to use (a density multiplier, say).
struct DispersedInput {
  std::string name;
  Distribution distribution;
  std::optional<ControlHandle> handle;
  double unit = 1.0;
};

/// \brief The draws of a study: run k's value of input j is the quantile of input j's
/// distribution at `Phi(z_j)`, `z = L n` with `n` standard normals drawn at counters j of the
/// key (seed, k) and `L L^T` the inputs' correlation matrix (a Gaussian copula: a normal input is
/// `mean + deviation z_j` exactly, and two normal inputs have the correlation given).
class DispersionStudy {
 public:
  /// \param correlation the inputs' correlation matrix (symmetric, unit diagonal, positive
  /// semi-definite); empty: independent inputs
  DispersionStudy(std::uint64_t seed, std::vector<DispersedInput> inputs, const Eigen::MatrixXd& correlation = {})
      : seed_(seed), inputs_(std::move(inputs)) {
    for (const DispersedInput& input : inputs_) {
      validate(input.distribution, "the dispersed input '" + input.name + "'");
      if (!(input.unit > 0.0 && std::isfinite(input.unit)))
        throw InputError("the dispersed input '" + input.name + "' has the unit " + std::to_string(input.unit),
                         "give a finite unit > 0 (SI units per the input's unit)");
    }
    factor_ = correlation.size() == 0 ? Eigen::MatrixXd::Identity(size(), size()) : factor(correlation);
  }

  std::size_t size() const { return inputs_.size(); }
  const std::vector<DispersedInput>& inputs() const { return inputs_; }
  std::uint64_t seed() const { return seed_; }

  /// \brief A fingerprint of the study's seed, inputs (names, distributions, handles' kinds,
  /// units) and correlation: equal for equal studies.
  std::uint64_t fingerprint() const {
    Fingerprint f;
    f.add(seed_).add(static_cast<std::uint64_t>(size()));
    for (const DispersedInput& input : inputs_) {
      f.add(input.name).add(static_cast<std::uint64_t>(input.distribution.index())).add(input.unit);
      f.add(static_cast<std::uint64_t>(input.handle ? input.handle->index() + 1 : 0));
      std::visit([&](const auto& d) { add_parameters(f, d); }, input.distribution);
    }
    for (Eigen::Index k = 0; k < factor_.size(); ++k)
      f.add(factor_.data()[k]);
    return f.value();
  }

  /// \brief Run `run`'s values of the inputs, in their order.
  std::vector<double> draw(std::uint64_t run) const {
    const std::uint64_t key = splitmix64(seed_ + splitmix64(run));
    Eigen::VectorXd n(static_cast<Eigen::Index>(size()));
    for (Eigen::Index j = 0; j < n.size(); ++j)
      n[j] = counter_normal(key, static_cast<std::uint64_t>(j));
    const Eigen::VectorXd z = factor_ * n;
    std::vector<double> values(size());
    for (std::size_t j = 0; j < size(); ++j) {
      const double zj = z[static_cast<Eigen::Index>(j)];
      const Distribution& d = inputs_[j].distribution;
      const auto* normal = std::get_if<Normal>(&d);
      values[j] = normal ? normal->mean + normal->deviation * zj : quantile(d, standard_normal_cdf(zj));
    }
    return values;
  }

 private:
  static void add_parameters(Fingerprint& f, const Normal& d) { f.add(d.mean).add(d.deviation); }
  static void add_parameters(Fingerprint& f, const Uniform& d) { f.add(d.low).add(d.high); }
  static void add_parameters(Fingerprint& f, const TruncatedNormal& d) {
    f.add(d.mean).add(d.deviation).add(d.low).add(d.high);
  }
  static void add_parameters(Fingerprint& f, const TabulatedDistribution& d) {
    for (std::size_t i = 0; i < d.values.size(); ++i)
      f.add(d.values[i]).add(d.probabilities[i]);
  }

  /// `L` with `L L^T = C` for a positive semi-definite `C`: `V sqrt(Lambda)` of its eigenvectors.
  Eigen::MatrixXd factor(const Eigen::MatrixXd& c) const {
    const auto n = static_cast<Eigen::Index>(size());
    if (c.rows() != n || c.cols() != n) {
      std::ostringstream problem;
      problem << "the correlation matrix is " << c.rows() << " x " << c.cols() << " for " << n << " dispersed inputs";
      throw InputError(problem.str(), "give one row and one column per dispersed input, in their order");
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const bool ok =
            std::isfinite(c(i, j)) && c(i, j) == c(j, i) && (i != j || c(i, j) == 1.0) && std::abs(c(i, j)) <= 1.0;
        if (!ok) {
          std::ostringstream problem;
          problem << "the correlation between '" << inputs_[static_cast<std::size_t>(i)].name << "' and '"
                  << inputs_[static_cast<std::size_t>(j)].name << "' is " << c(i, j)
                  << (i == j ? " on the diagonal" : "") << (c(i, j) != c(j, i) ? ", not symmetric" : "");
          throw InputError(problem.str(), "give a symmetric matrix with ones on its diagonal and entries in [-1, 1]");
        }
      }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(c);
    const double smallest = eigen.eigenvalues().minCoeff();
    if (smallest < -1e-12) {
      std::ostringstream problem;
      problem << "the correlation matrix is not positive semi-definite (its smallest eigenvalue is " << smallest << ")";
      throw InputError(problem.str(), "give correlations that some joint distribution can have");
    }
    return eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }

  std::uint64_t seed_;
  std::vector<DispersedInput> inputs_;
  Eigen::MatrixXd factor_;
};

}  // namespace post
