# The `post` program: decks from the command line (CLI11 parses its arguments; the library itself
# does not depend on CLI11).
find_package(CLI11 2.1 CONFIG REQUIRED)
add_executable(post_program post.cpp run_spherical.cpp run_oblate.cpp)
set_target_properties(post_program PROPERTIES OUTPUT_NAME post)
target_link_libraries(post_program PRIVATE post::post CLI11::CLI11 post_project_options)

if(POST_BUILD_TESTS)
  # Figure 29's deck flown: Example 1's optimum, as the C++ example reaches it (tests/io/deck_run).
  add_test(NAME post_run_sample_ascent COMMAND post_program run ${PROJECT_SOURCE_DIR}/examples/decks/sample_ascent.inp
    --profile ${CMAKE_CURRENT_BINARY_DIR}/sample_ascent_profile.csv --plot ${CMAKE_CURRENT_BINARY_DIR}/sample_ascent.png)
  set_tests_properties(post_run_sample_ascent PROPERTIES
    PASS_REGULAR_EXPRESSION "status: converged.*objective: WEIGHT at 12 = 310510\\.4.*ev 9 \\+.*wrote .*sample_ascent_profile.csv\nwrote .*sample_ascent.png")
  add_test(NAME post_run_sample_ascent_json
    COMMAND post_program run ${PROJECT_SOURCE_DIR}/examples/decks/sample_ascent.inp --json --metric --threads 2)
  set_tests_properties(post_run_sample_ascent_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"objective\": {\"name\": \"WEIGHT\", \"event\": \"12\", \"value\": 1381219[0-9.]+}")
  # Figure 32's deck asks for what a run does not read yet: the first such input is named.
  add_test(NAME post_run_ssto_entry_refused COMMAND post_program run ${PROJECT_SOURCE_DIR}/examples/decks/ssto_entry.inp)
  set_tests_properties(post_run_ssto_entry_refused PROPERTIES
    PASS_REGULAR_EXPRESSION "ssto_entry.inp:19:14: NPC\\(1\\) is not read by post run yet")
  add_test(NAME post_check_ssto_entry COMMAND post_program check ${PROJECT_SOURCE_DIR}/examples/decks/ssto_entry.inp)
  set_tests_properties(post_check_ssto_entry PROPERTIES
    PASS_REGULAR_EXPRESSION "37 namelists in [0-9]+ cards, 2 problems.*problem 1: 16 events: 1 \\(3 tables\\) 10 ")
  add_test(NAME post_check_ssto_entry_json
    COMMAND post_program check ${PROJECT_SOURCE_DIR}/examples/decks/ssto_entry.inp --json)
  set_tests_properties(post_check_ssto_entry_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"name\": \"DEPVAL\", \"first_index\": 1, \"line\": [0-9]+, \"column\": 5, \"values\": \\[-1200\\]")
  add_test(NAME post_check_sixdof_entry COMMAND post_program check ${PROJECT_SOURCE_DIR}/examples/decks/sixdof_entry.inp)
  set_tests_properties(post_check_sixdof_entry PROPERTIES
    PASS_REGULAR_EXPRESSION "3 namelists in [0-9]+ cards, 1 problem.*problem 1: 2 events: 1 10")
  # A deck in error: the message names the card and column and shows the card with a caret.
  add_test(NAME post_check_deck_in_error COMMAND post_program check ${PROJECT_SOURCE_DIR}/tests/data/decks/missing_equals.inp)
  set_tests_properties(post_check_deck_in_error PROPERTIES
    PASS_REGULAR_EXPRESSION "missing_equals.inp:4:12: expected '=' after CRITR, found a value.*\\^")
  add_test(NAME post_check_missing_file COMMAND post_program check no_such_deck.inp)
  set_tests_properties(post_check_missing_file PROPERTIES WILL_FAIL TRUE)
  add_test(NAME post_variables_page
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:post_program> -DPAGE=${PROJECT_SOURCE_DIR}/docs/variables.md
      -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/variables.md -P ${CMAKE_CURRENT_SOURCE_DIR}/check_variables_page.cmake)
  add_test(NAME post_variables_deck COMMAND post_program variables --deck altitude)
  set_tests_properties(post_variables_deck PROPERTIES PASS_REGULAR_EXPRESSION "GENDAT +ALTITO +real +ft +the initial altitude")
  add_test(NAME post_variables COMMAND post_program variables alti)
  set_tests_properties(post_variables PROPERTIES PASS_REGULAR_EXPRESSION "ALTITO +altitude +ft")
endif()
