// The `post` program: POST's input decks from the command line, over the header library.
//   post run DECK [--json] [--metric] [--profile FILE.csv] [--plot FILE.png] [--threads N]
//                              fly each problem of a deck with its search
//   post check DECK [--json]   read a deck, list it as its list options ask, check its
//                              namelists, their sequence, their names and their tables
//   post variables [PATTERN]   look up the output variables by name (--deck: the deck's inputs)
#include <CLI/CLI.hpp>

#include <cctype>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>

#include "post/io/deck_history.hpp"
#include "post/io/deck_listing.hpp"
#include "post/io/deck_output_names.hpp"
#include "post/io/deck_structure.hpp"
#include "post/io/deck_table.hpp"
#include "post/io/deck_vocabulary.hpp"
#include "post/io/json.hpp"
#include "post/io/namelist.hpp"
#include "post/io/namelist_json.hpp"
#include "post/vehicle/flight_variables.hpp"
#include "run_settings.hpp"

namespace {

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw post::InputError("cannot open the deck " + path, "give the path of a readable deck file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int check(const std::string& path, bool json) {
  const post::NamelistDeck deck = post::read_namelist_deck(read_file(path), path);
  const post::DeckHistory history(deck, post::deck_problems(deck));
  const std::vector<post::DeckProblemInput>& problems = history.problems();
  post::check_deck_names(deck);
  post::check_deck_tables(deck);
  if (json) {
    std::cout << post::namelist_deck_json(deck, problems) << '\n';
    return 0;
  }
  std::cout << post::deck_listing(deck);
  // Names as values that the library does not have: notes, not errors, until a run needs them.
  for (const post::UnknownDeckName& unknown : post::unknown_deck_names(deck))
    std::cout << path << ':' << unknown.at.line << ':' << unknown.at.column << ": note: " << unknown.variable
              << " names " << unknown.name << ", which the library's dictionary does not have"
              << (unknown.nearest.empty() ? "" : "; " + unknown.nearest) << '\n';
  std::cout << path << ": " << deck.groups.size() << " namelists in " << deck.text.card_count() << " cards, "
            << problems.size() << (problems.size() == 1 ? " problem\n" : " problems\n");
  for (std::size_t p = 0; p < problems.size(); ++p) {
    std::cout << "  problem " << p + 1 << ": ";
    if (problems[p].events.empty()) {
      const auto flown = static_cast<std::size_t>(&history.flown(p) - problems.data());
      std::cout << "its $SEARCH only (the events of problem " << flown + 1 << " carried over)\n";
      continue;
    }
    std::cout << problems[p].events.size() << " events:";
    for (const post::DeckEventInput& event : problems[p].events) {
      std::cout << ' ' << event.event;
      if (!event.tables.empty())
        std::cout << " (" << event.tables.size() << (event.tables.size() == 1 ? " table)" : " tables)");
    }
    std::cout << '\n';
  }
  return 0;
}

int run(const std::string& path, const post_program::RunSettings& settings) {
  const post::NamelistDeck deck = post::read_namelist_deck(read_file(path), path);
  const post::DeckHistory history(deck, post::deck_problems(deck));
  post::check_deck_names(deck);
  post::check_deck_tables(deck);
  if (!settings.json) std::cout << post::deck_listing(deck);
  std::string json = "{\"deck\": " + post::json_string(path) + ", \"problems\": [";
  for (std::size_t p = 0; p < history.problems().size(); ++p) {
    const post::DeckRun problem = post::deck_run(history, p);
    json += (p ? ",\n  " : "\n  ") + post_program::run_deck_problem(problem, p, settings).json;
  }
  if (settings.json) std::cout << json << "]}\n";
  return 0;
}

bool matches(std::string_view name, std::string_view other, const std::string& wanted) {
  return wanted.empty() || upper(name).find(wanted) != std::string::npos ||
         upper(other).find(wanted) != std::string::npos;
}

std::string size_suffix(int elements) {
  return elements == 1 ? "" : elements == 0 ? "(n)" : "(" + std::to_string(elements) + ")";
}

std::string_view unit_or_blank(post::Dimension dimension, post::UnitSystem units) {
  const std::string_view unit = post::unit_symbol(dimension, units);
  return unit == "-" ? "" : unit;
}

int deck_variables(const std::string& wanted, post::UnitSystem units) {
  int shown = 0;
  for (const post::DeckVariable& variable : post::kDeckVariables) {
    if (!matches(variable.name, variable.description, wanted)) continue;
    const std::string_view unit =
        variable.type == post::DeckValueType::real ? unit_or_blank(variable.dimension, units) : "";
    std::cout << std::left << std::setw(7) << variable.namelist << ' ' << std::setw(11)
              << std::string(variable.name) + size_suffix(variable.elements) << ' ' << std::setw(8)
              << post::deck_value_type_word(variable.type) << ' ' << std::setw(8) << unit << ' ' << variable.description
              << '\n';
    ++shown;
  }
  for (const post::DeckTable& table : post::kDeckTables) {
    if (!matches(table.name, table.description, wanted)) continue;
    const std::string multiplier = std::string(table.name.substr(0, table.name.size() - 1)) + 'M';
    std::cout << std::left << std::setw(7) << "TAB" << ' ' << std::setw(11) << table.name << ' ' << std::setw(8)
              << "table" << ' ' << std::setw(8) << "" << ' ' << table.description << " (multiplier " << multiplier
              << " in $TBLMLT)\n";
    ++shown;
  }
  return shown;
}

// docs/variables.md, written from the tables the program reads (a test keeps the page current).
void markdown_page() {
  using post::UnitSystem;
  std::cout << "# Variables\n\n"
               "Generated by `post variables --markdown` from the library's tables; a test checks that this "
               "page and the code agree.\n\n"
               "## Output variables\n\n"
               "What a trajectory computes: event criteria, print blocks, targets and objectives name them, by "
               "the descriptive name or by POST's name where the library gives one.\n\n"
               "| POST | name | English | metric | meaning |\n|---|---|---|---|---|\n";
  for (const auto& info : post::kFlightVariableInfo<>)
    std::cout << "| " << info.alias << " | " << info.name << " | " << unit_or_blank(info.dimension, UnitSystem::english)
              << " | " << unit_or_blank(info.dimension, UnitSystem::metric) << " | " << info.description << " |\n";
  std::cout << "\n## Deck variables\n\n"
               "What each namelist of a deck takes (`post check` refuses any other name). Elements: (n) is an "
               "array whose length the seed does not state. Units are the deck's, English unless the deck "
               "selects metric.\n\n"
               "| namelist | name | type | English | metric | meaning |\n|---|---|---|---|---|---|\n";
  for (const post::DeckVariable& variable : post::kDeckVariables) {
    const bool real = variable.type == post::DeckValueType::real;
    std::cout << "| " << variable.namelist << " | " << variable.name << size_suffix(variable.elements) << " | "
              << post::deck_value_type_word(variable.type) << " | "
              << (real ? unit_or_blank(variable.dimension, UnitSystem::english) : "") << " | "
              << (real ? unit_or_blank(variable.dimension, UnitSystem::metric) : "") << " | " << variable.description
              << " |\n";
  }
  std::cout << "\n## Tables\n\nThe tables a $TAB may give; each has a numeric multiplier in $TBLMLT, its name "
               "with the final T made M.\n\n| table | multiplier | holds |\n|---|---|---|\n";
  for (const post::DeckTable& table : post::kDeckTables)
    std::cout << "| " << table.name << " | " << table.name.substr(0, table.name.size() - 1) << "M | "
              << table.description << " |\n";
  std::cout << "\nThe mnemonic multipliers of $TBLMLT (a Hollerith name of the variable that multiplies an "
               "aerodynamic table):";
  for (const std::string_view name : post::kMnemonicMultipliers)
    std::cout << ' ' << name;
  std::cout << ".\n";
}

int variables(const std::string& pattern, bool metric, bool deck) {
  const std::string wanted = upper(pattern);
  const post::UnitSystem units = metric ? post::UnitSystem::metric : post::UnitSystem::english;
  if (deck) {
    if (deck_variables(wanted, units) > 0) return 0;
    std::cerr << "post: no deck variable matches '" << pattern << "'\n";
    return 1;
  }
  int shown = 0;
  for (const auto& info : post::kFlightVariableInfo<>) {
    if (!matches(info.name, info.alias, wanted) && !matches(info.description, "", wanted)) continue;
    std::cout << std::left << std::setw(8) << (info.alias.empty() ? "-" : info.alias) << ' ' << std::setw(32)
              << info.name << ' ' << std::setw(14) << unit_or_blank(info.dimension, units) << ' ' << info.description
              << '\n';
    ++shown;
  }
  if (shown == 0) {
    std::cerr << "post: no variable matches '" << pattern << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"post: POST's input decks, over the post library"};
  app.require_subcommand(1);

  std::string deck;
  bool json = false;
  post_program::RunSettings run_settings;
  bool run_metric = false;
  CLI::App* run_command = app.add_subcommand("run", "fly each problem of a deck with its search");
  run_command->add_option("deck", deck, "the input deck")->required();
  run_command->add_flag("--json", run_settings.json, "print the results as one JSON object (progress on stderr)");
  run_command->add_flag("--metric", run_metric, "print in metric rather than the deck's English units");
  run_command->add_option("--profile", run_settings.profile, "write the final trajectory's print variables as CSV");
  run_command->add_option("--plot", run_settings.plot,
                          "draw the final trajectory's print variables against time into this PNG (gnuplot)");
  run_command->add_option("--threads", run_settings.threads, "threads for the perturbed trajectories")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}));
  CLI::App* check_command = app.add_subcommand("check", "read a deck and check its namelists and their sequence");
  check_command->add_option("deck", deck, "the input deck")->required();
  check_command->add_flag("--json", json, "print the read deck as one JSON object");

  std::string pattern;
  bool metric = false, deck_names = false, markdown = false;
  CLI::App* variables_command = app.add_subcommand(
      "variables", "list the output variables (or with --deck the deck's input variables) matching PATTERN");
  variables_command->add_option("pattern", pattern, "part of a name or of a description (any case)");
  variables_command->add_flag("--metric", metric, "give the units in metric rather than English");
  variables_command->add_flag("--deck", deck_names, "the variables a deck's namelists take, and its tables");
  variables_command->add_flag("--markdown", markdown, "print docs/variables.md: every variable and table");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*run_command) {
      if (run_metric) run_settings.units = post::UnitSystem::metric;
      return run(deck, run_settings);
    }
    if (*check_command) return check(deck, json);
    if (markdown) {
      markdown_page();
      return 0;
    }
    return variables(pattern, metric, deck_names);
  } catch (const std::exception& error) {
    std::cerr << "post: " << error.what() << '\n';
    return 1;
  }
}
