#pragma once
// `post run --plot`: a PNG of a run's profile, each print variable against time, drawn by gnuplot.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "post/core/error.hpp"

namespace post_program {

/// Draws `png` from the profile `csv`, whose first column is the time and whose other columns
/// are named by `columns` (with their units), one panel each.
/// \throws post::InputError if gnuplot is missing or fails, saying how to get it
inline void plot_profile(const std::string& csv, const std::vector<std::string>& columns, const std::string& png,
                         const std::string& title) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw post::InputError("gnuplot is not installed, so " + png + " cannot be drawn",
                           "install it (apt-get install gnuplot-nox) or leave out --plot");
  const std::size_t panels = columns.size() > 1 ? columns.size() - 1 : 1;
  const std::size_t rows = (panels + 1) / 2;
  std::string script = "set terminal pngcairo size 1400," + std::to_string(330 * rows + 60) +
                       " font ',10' noenhanced\nset output '" + png +
                       "'\nset datafile separator ','\nset grid\nset key off\n" + "set multiplot layout " +
                       std::to_string(rows) + ",2 title '" + title + "'\n" + "set xlabel '" + columns.front() + "'\n";
  for (std::size_t k = 1; k < columns.size(); ++k)
    script += "set ylabel '" + columns[k] + "'\nplot '" + csv + "' every ::1 using 1:" + std::to_string(k + 1) +
              " with lines lw 2\n";
  script += "unset multiplot\n";
  FILE* gnuplot = popen("gnuplot", "w");
  if (gnuplot == nullptr) throw post::InputError("gnuplot could not be started", "check that gnuplot runs");
  std::fputs(script.c_str(), gnuplot);
  if (pclose(gnuplot) != 0)
    throw post::InputError("gnuplot failed to draw " + png, "check that the folder of " + png + " is writable");
}

}  // namespace post_program
