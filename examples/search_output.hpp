#pragma once
// What the search examples write: the iteration summary (CSV) and the whole search with its
// detailed trace (JSON).

#include <post/optimize/search.hpp>
#include <post/optimize/search_json.hpp>

#include <filesystem>
#include <iostream>
#include <string>

#include "example_output.hpp"

namespace example {

/// Writes `folder`/iterations.csv (iteration, step, `objective_column` as the objective over
/// `objective_unit`, p2, ctha_deg, scaled_step, runs, cpu_s, then the controls by name) and
/// `folder`/search.json (`post::write_json`), and says so.
template <class Model>
void write_search(const std::filesystem::path& folder, const post::SearchResult& result, const Model& model,
                  const std::string& objective_column, double objective_unit) {
  std::filesystem::create_directories(folder);
  write_reported(folder / "iterations.csv", [&](std::ostream& csv) {
    csv << "iteration,step," << objective_column << ",p2,ctha_deg,scaled_step,runs,cpu_s";
    for (std::size_t j = 0; j < model.control_count(); ++j)
      csv << ',' << model.control_name(j);
    csv << '\n';
    for (const auto& r : result.iterations) {
      csv << r.iteration << ',' << post::to_string(r.kind) << ',' << shortest(r.objective / objective_unit) << ','
          << shortest(r.p2) << ',' << (r.ctha_deg ? shortest(*r.ctha_deg) : "") << ',' << shortest(r.step) << ','
          << r.runs << ',' << shortest(r.cpu_seconds);
      for (const double u : r.controls)
        csv << ',' << shortest(u);
      csv << '\n';
    }
  });
  write_reported(
      folder / "search.json", [&](std::ostream& json) { post::write_json(json, result, model); },
      " (the whole search, with its detailed trace)");
}

}  // namespace example
