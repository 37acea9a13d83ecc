// libFuzzer target: any bytes given to the namelist reader, the deck-structure and names checks,
// the table reader and the mapping of each problem onto a run (without flying it) either pass or
// raise a DeckError that points into the deck; nothing else may escape, crash or leak. A deck that reads is written
// back and must read again to the same namelists.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "post/io/deck_history.hpp"
#include "post/io/deck_output_names.hpp"
#include "post/io/deck_run.hpp"
#include "post/io/deck_structure.hpp"
#include "post/io/deck_table.hpp"
#include "post/io/deck_vocabulary.hpp"
#include "post/io/namelist.hpp"
#include "post/io/namelist_writer.hpp"
#include "support/namelists.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const post::NamelistDeck deck = post::read_namelist_deck(text, "fuzz.inp");
    const post::NamelistDeck again = post::read_namelist_deck(post::write_namelist_deck(deck.groups), "written.inp");
    if (!test_support::same_namelists(deck.groups, again.groups)) std::abort();
    const post::DeckHistory history(deck, post::deck_problems(deck));
    post::check_deck_names(deck);
    for (const post::UnknownDeckName& unknown : post::unknown_deck_names(deck))
      if (unknown.at.line < 1 || unknown.name.empty()) std::abort();
    post::check_deck_tables(deck);
    for (std::size_t p = 0; p < history.problems().size(); ++p)
      (void)post::deck_run(history, p);
  } catch (const post::DeckError& error) {
    // An error points at a card and column and says something.
    const auto& where = error.where();
    if (where.line < 1 || where.column < 1 || std::string_view(error.what()).empty()) std::abort();
  }
  return 0;
}
