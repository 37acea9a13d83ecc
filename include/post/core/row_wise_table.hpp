#pragma once
/// \file
/// \brief A bivariant table whose rows have their own breakpoints (POST's layout), on one grid.

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "post/core/scalar.hpp"
#include "post/core/table.hpp"

namespace post {

/// \brief One row of a bivariant table: the second argument's value and the row's own
/// breakpoints of the first argument with their values.
template <Scalar T = double>
struct TableRow {
  T second;
  std::vector<T> first;
  std::vector<T> values;
};

/// \brief The table `f(second, first)` of `rows` (in increasing `second`), each row linear in
/// its own breakpoints and held at its ends: the rows are sampled on the union of their
/// breakpoints, so that linear interpolation on that grid is exactly POST's, linear in the first
/// argument within each row and then linear between the rows. The axes are {second, first}.
/// \throws InputError for a row whose breakpoints do not increase or do not match its values,
/// or rows out of order (the message names `options.name`)
template <Scalar T = double>
Table<2, T> row_wise_table(const std::vector<TableRow<T>>& rows, TableOptions<T> options = {}) {
  std::vector<T> first;
  for (const TableRow<T>& row : rows)
    first.insert(first.end(), row.first.begin(), row.first.end());
  std::sort(first.begin(), first.end());
  first.erase(std::unique(first.begin(), first.end()), first.end());
  std::vector<T> second, values;
  second.reserve(rows.size());
  values.reserve(rows.size() * first.size());
  for (const TableRow<T>& row : rows) {
    second.push_back(row.second);
    TableOptions<T> row_options;
    row_options.name = options.name + " (row at " + std::to_string(static_cast<double>(row.second)) + ")";
    const Table<1, T> along(row.first, row.values, row_options);
    for (const T& x : first)
      values.push_back(along(x));
  }
  return Table<2, T>({std::move(second), std::move(first)}, std::move(values), std::move(options));
}

}  // namespace post
