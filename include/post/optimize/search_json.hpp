#pragma once
/// \file
/// \brief A whole search as one JSON object: the result, the iteration summary and, when kept,
/// the detailed trace.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>

#include "post/io/json.hpp"
#include "post/optimize/search.hpp"
#include "post/optimize/sensitivities.hpp"

namespace post {

namespace detail {

inline std::string json_array(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + json_number(v[i]);
  return out + "]";
}

inline std::string json_rows(const Eigen::MatrixXd& m) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    out += (i ? ", " : "") + json_array(m.row(i).transpose());
  return out + "]";
}

}  // namespace detail

/// \brief Writes `result`, found on `model`, as one JSON object:
/// - `status`, `message`, `trajectory_runs`, `objective`, `p2`, `ctha_deg` (null before an
///   optimization step);
/// - `controls` and `constraints`: the final point, by name (the dependent variables' achieved
///   values, SI);
/// - `iterations`: per iteration `iteration`, `kind`, `objective`, `p2`, `ctha_deg`, `step`,
///   `runs`, `cpu_seconds`, `controls`, the weighted constraint `errors`, in the model's order,
///   and the names of the controls `frozen` there (they moved nothing) and `at_bound`;
/// - `warnings`: what the search went around (`SearchResult::warnings`);
/// - `trace` (empty unless `SearchOptions::trace`): per entry `kind` (start, sensitivities or
///   trial), `iteration`, `runs`, and for trials `alpha`, `controls`, `objective`, `p2` and
///   `failure`, for sensitivities `controls`, `gradient` and `jacobian` (rows: dependent
///   variables; SI per user unit of each control).
template <OptimizationModel Model>
void write_json(std::ostream& out, const SearchResult& result, const Model& model) {
  using detail::json_array;
  const auto optional = [](const std::optional<double>& x) { return x ? json_number(*x) : std::string("null"); };
  out << "{\"status\": " << json_string(to_string(result.status)) << ", \"message\": " << json_string(result.message)
      << ", \"trajectory_runs\": " << result.trajectory_runs
      << ", \"objective\": " << json_number(result.evaluation.objective) << ", \"p2\": " << json_number(result.p2)
      << ", \"ctha_deg\": " << optional(result.ctha_deg) << ", \"controls\": {";
  for (std::size_t j = 0; j < model.control_count(); ++j) {
    out << (j ? ", " : "") << json_string(model.control_name(j)) << ": "
        << json_number(result.controls[static_cast<Eigen::Index>(j)]);
  }
  out << "}, \"constraints\": {";
  const auto& specs = model.constraints();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    out << (i ? ", " : "") << json_string(specs[i].name) << ": "
        << json_number(result.evaluation.dependent[static_cast<Eigen::Index>(i)]);
  }
  out << "}, \"iterations\": [";
  for (std::size_t k = 0; k < result.iterations.size(); ++k) {
    const IterationRecord& r = result.iterations[k];
    out << (k ? ", " : "") << "{\"iteration\": " << r.iteration << ", \"kind\": " << json_string(to_string(r.kind))
        << ", \"objective\": " << json_number(r.objective) << ", \"p2\": " << json_number(r.p2)
        << ", \"ctha_deg\": " << optional(r.ctha_deg) << ", \"step\": " << json_number(r.step)
        << ", \"runs\": " << r.runs << ", \"cpu_seconds\": " << json_number(r.cpu_seconds)
        << ", \"controls\": " << json_array(r.controls) << ", \"errors\": " << json_array(r.errors)
        << ", \"frozen\": [";
    for (std::size_t j = 0; j < r.frozen.size(); ++j)
      out << (j ? ", " : "") << json_string(model.control_name(r.frozen[j]));
    out << "], \"at_bound\": [";
    for (std::size_t j = 0; j < r.at_bound.size(); ++j)
      out << (j ? ", " : "") << json_string(model.control_name(r.at_bound[j]));
    out << "]}";
  }
  out << "], \"warnings\": [";
  for (std::size_t k = 0; k < result.warnings.size(); ++k)
    out << (k ? ", " : "") << json_string(result.warnings[k]);
  out << "], \"trace\": [";
  for (std::size_t k = 0; k < result.trace.size(); ++k) {
    const TraceEntry& e = result.trace[k];
    out << (k ? ", " : "") << "{\"kind\": " << json_string(to_string(e.kind)) << ", \"iteration\": " << e.iteration
        << ", \"runs\": " << e.runs << ", \"controls\": " << json_array(e.controls);
    if (e.kind == TraceEntry::Kind::sensitivities) {
      out << ", \"gradient\": " << json_array(e.gradient) << ", \"jacobian\": " << detail::json_rows(e.jacobian);
    } else {
      out << ", \"alpha\": " << json_number(e.alpha) << ", \"objective\": " << json_number(e.objective)
          << ", \"p2\": " << json_number(e.p2) << ", \"failure\": " << json_string(e.failure);
    }
    out << "}";
  }
  out << "]}";
}

}  // namespace post
