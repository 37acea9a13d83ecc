#pragma once
// What the examples share: their command line (--json, --output-dir, --help and their own
// options), the shortest round-trip decimal of a double for JSON, writing files that are checked
// to have been written, and drawing a gnuplot script into a PNG inside the output folder.

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include <post/io/json.hpp>

namespace example {

/// What every example's command line gives.
struct CommandLine {
  bool json = false;
  std::filesystem::path folder;
};

/// Parses `--json`, `--output-dir DIR` and `--help` (which prints `usage`), passing any other
/// argument to `option(argument, next)`, which consumes the value `next()` returns and says
/// whether it knew the argument. Returns the exit status when the program should stop: 0 after
/// --help, 2 for a bad argument.
template <class Option>
std::optional<int> parse(int argc, char** argv, const std::string& program, const std::string& usage, CommandLine& line,
                         const Option& option) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::optional<std::string> {
      if (i + 1 >= argc) return std::nullopt;
      return std::string(argv[++i]);
    };
    if (a == "--json") {
      line.json = true;
    } else if (a == "--output-dir") {
      const auto dir = next();
      if (!dir) {
        std::cerr << program << ": --output-dir needs a folder\n";
        return 2;
      }
      line.folder = *dir;
    } else if (a == "--help" || a == "-h") {
      std::cout << usage;
      return 0;
    } else if (!option(a, next)) {
      std::cerr << program << ": unexpected argument '" << a << "'\nRun " << program << " --help for usage.\n";
      return 2;
    }
  }
  return std::nullopt;
}

/// The shortest decimal that reads back as the same double (`null` when not finite).
inline std::string shortest(double value) {
  return post::json_number(value);
}

/// Writes the file `path` with `write(stream)`; throws `std::runtime_error` naming the path and the
/// system's reason when it cannot be opened or written.
template <class Write>
void write_checked(const std::filesystem::path& path, const Write& write) {
  errno = 0;
  std::ofstream file(path);
  if (file) write(file);
  if (file) file.close();
  if (!file) {
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             (errno ? std::strerror(errno) : "the stream failed") + " (give another --output-dir)");
  }
}

/// `write_checked`, then reports the file: "wrote PATH" and `note`.
template <class Write>
void write_reported(const std::filesystem::path& path, const Write& write, const std::string& note = "") {
  write_checked(path, write);
  std::cout << "wrote " << path.string() << note << '\n';
}

/// Runs `gnuplot script` in `folder` (so that no path needs quoting for the shell) and reports
/// the PNG it draws; without gnuplot it says how to get it. Returns the exit status to use.
inline int draw(const std::filesystem::path& folder, const std::string& script, const std::string& png) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    std::cout << "gnuplot not found: install it (apt-get install gnuplot-nox) to draw " << (folder / png).string()
              << '\n';
    return 0;
  }
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(folder);
  const int status = std::system(("gnuplot " + script).c_str());
  std::filesystem::current_path(here);
  if (status != 0) {
    std::cerr << "gnuplot failed on " << (folder / script).string() << '\n';
    return 1;
  }
  std::cout << "wrote " << (folder / png).string() << '\n';
  return 0;
}

}  // namespace example
