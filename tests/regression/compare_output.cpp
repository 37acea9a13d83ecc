// compare_output BASELINE COMMAND [ARGS...]: runs COMMAND and compares what it prints with the
// file BASELINE, token by token: the text between numbers must be the same, and each number must
// agree to 1e-12 relative (|a - b| <= 1e-12 |b|). Exits 0 when they agree, 1 naming the first
// difference, 2 when the command cannot run. The regression checks of tests/CMakeLists.txt.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double kRelativeTolerance = 1e-12;

/// A run of text between numbers, or a number.
struct Token {
  std::string text;
  bool number = false;
};

bool starts_number(const std::string& s, std::size_t i) {
  const auto digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  return digit(i) || (s[i] == '-' && digit(i + 1));
}

std::vector<Token> tokens(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (starts_number(s, i)) {
      std::size_t end = 0;
      std::stod(s.substr(i), &end);
      out.push_back({s.substr(i, end), true});
      i += end;
    } else {
      if (out.empty() || out.back().number) out.push_back({});
      out.back().text += s[i++];
    }
  }
  return out;
}

std::string quoted(std::string command, const std::string& argument) {
  command += " '";
  for (char c : argument)
    command += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return command + "'";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: compare_output BASELINE COMMAND [ARGS...]\n";
    return 2;
  }
  std::ifstream file(argv[1]);
  if (!file) {
    std::cerr << "cannot read the baseline " << argv[1] << "\n";
    return 2;
  }
  std::stringstream baseline_text;
  baseline_text << file.rdbuf();
  std::string command;
  for (int k = 2; k < argc; ++k)
    command = quoted(command, argv[k]);
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    std::cerr << "cannot run" << command << "\n";
    return 2;
  }
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    output.append(buffer, n);
  if (pclose(pipe) != 0) {
    std::cerr << "the command" << command << " failed\n";
    return 2;
  }
  const std::vector<Token> expected = tokens(baseline_text.str()), actual = tokens(output);
  for (std::size_t i = 0; i < std::max(expected.size(), actual.size()); ++i) {
    if (i >= expected.size() || i >= actual.size()) {
      std::cerr << "the output has " << actual.size() << " tokens, the baseline " << expected.size() << "\n";
      return 1;
    }
    const Token &e = expected[i], &a = actual[i];
    const bool same = e.number && a.number ? std::abs(std::stod(a.text) - std::stod(e.text)) <=
                                                 kRelativeTolerance * std::abs(std::stod(e.text))
                                           : e.number == a.number && e.text == a.text;
    if (!same) {
      std::cerr << "token " << i << " differs: baseline \"" << e.text << "\", output \"" << a.text << "\"\n";
      return 1;
    }
  }
  std::cout << "the output agrees with " << argv[1] << " (" << expected.size() << " tokens, numbers to "
            << kRelativeTolerance << " relative)\n";
  return 0;
}
