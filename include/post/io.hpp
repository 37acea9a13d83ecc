#pragma once
/// \file
/// \brief Everything in post/io: print blocks, profiles and summaries of runs; POST's input decks
/// (the namelist reader and writer, the deck's structure, vocabulary, tables and carried-over
/// data, and a deck's problem as the library's phases and search).

#include "post/io/deck_history.hpp"
#include "post/io/deck_listing.hpp"
#include "post/io/deck_output_names.hpp"
#include "post/io/deck_reading.hpp"
#include "post/io/deck_run.hpp"
#include "post/io/deck_search.hpp"
#include "post/io/deck_structure.hpp"
#include "post/io/deck_table.hpp"
#include "post/io/deck_text.hpp"
#include "post/io/deck_trajectory.hpp"
#include "post/io/deck_writer.hpp"
#include "post/io/deck_vocabulary.hpp"
#include "post/io/json.hpp"
#include "post/io/namelist.hpp"
#include "post/io/namelist_json.hpp"
#include "post/io/namelist_writer.hpp"
#include "post/io/nearest_names.hpp"
#include "post/io/print_block.hpp"
