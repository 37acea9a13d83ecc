find_package(doctest 2.4 REQUIRED)

add_library(post_doctest_main STATIC support/doctest_main.cpp support/compiled_once/vacuum_simulator.cpp
  support/compiled_once/point_mass_vacuum_simulator.cpp support/compiled_once/exponential_simulator.cpp)
target_link_libraries(post_doctest_main PUBLIC doctest::doctest post_example_parts post_project_options)
target_include_directories(post_doctest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(post_doctest_main PUBLIC POST_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# One executable per test file, tests/<area>/<name>.test.cpp -> test_<area>_<name>.
file(GLOB_RECURSE post_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
foreach(source IN LISTS post_test_sources)
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.test\\.cpp$" "" stem ${relative})
  string(REPLACE "/" "_" stem ${stem})
  add_executable(test_${stem} ${source})
  target_link_libraries(test_${stem} PRIVATE post_doctest_main)
  add_test(NAME ${stem} COMMAND test_${stem})
endforeach()

# The randomized bad-input suite runs 2000 cases, 400 under the sanitizers (50 times slower there).
if(POST_SANITIZE)
  set_tests_properties(trajectory_random_inputs PROPERTIES ENVIRONMENT POST_RANDOM_CASES=400)
endif()

# Every public header compiles on its own (the MPI one with MPI, where found). Compiled, never
# run: one build checks it (the sanitizer preset turns it off).
if(POST_CHECK_HEADERS)
  file(GLOB_RECURSE post_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/post/*.hpp)
  if(NOT POST_WITH_MPI)
    list(FILTER post_public_headers EXCLUDE REGEX "/study/mpi_study\\.hpp$")
  endif()
  set(header_check_sources)
  foreach(header IN LISTS post_public_headers)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR}/include ${header})
    string(MAKE_C_IDENTIFIER ${relative} id)
    set(check ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${check} CONTENT "#include <${relative}>\n#include <${relative}>\n")
    list(APPEND header_check_sources ${check})
  endforeach()
  add_library(post_header_check OBJECT ${header_check_sources})
  target_link_libraries(post_header_check PRIVATE post::post post_project_options)
  if(POST_WITH_MPI)
    target_link_libraries(post_header_check PRIVATE MPI::MPI_CXX)
  endif()
endif()
if(POST_WITH_MPI)
  # A study on 2 MPI processes: results bit-identical to 1 and 2 threads, disagreeing processes
  # refused, a failed run reported on every process.
  add_executable(test_study_mpi_study study/mpi_study.cpp)
  target_link_libraries(test_study_mpi_study PRIVATE post_example_simulators doctest::doctest post_project_options
    MPI::MPI_CXX)
  target_include_directories(test_study_mpi_study PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  add_test(NAME study_mpi_study
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:test_study_mpi_study>)
  set_tests_properties(study_mpi_study PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    TIMEOUT 300)
endif()

# find_package(post) works from an installed tree: install into a staging prefix, then
# configure, build and run tests/downstream against it.
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND}
    -DPOST_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 300)

# The C++ snippets of README.md and docs/*.md compile (each ```cpp block is one translation unit).
file(GLOB post_documents CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
set(snippet_sources)
foreach(document IN LISTS post_documents)
  file(READ ${document} text)
  # Semicolons would split the CMake list of blocks: carry them through as a placeholder.
  string(REPLACE ";" "@SEMICOLON@" text "${text}")
  get_filename_component(stem ${document} NAME_WE)
  string(REGEX MATCHALL "```cpp\n[^`]*```" blocks "${text}")
  set(index 0)
  foreach(block IN LISTS blocks)
    string(REGEX REPLACE "^```cpp\n" "" code "${block}")
    string(REGEX REPLACE "```$" "" code "${code}")
    string(REPLACE "@SEMICOLON@" ";" code "${code}")
    math(EXPR index "${index} + 1")
    set(snippet ${CMAKE_CURRENT_BINARY_DIR}/doc_snippets/${stem}_${index}.cpp)
    file(CONFIGURE OUTPUT ${snippet} CONTENT "// From ${document}, C++ block ${index}.\n${code}" @ONLY)
    list(APPEND snippet_sources ${snippet})
  endforeach()
endforeach()
add_library(post_doc_snippets OBJECT ${snippet_sources})
target_link_libraries(post_doc_snippets PRIVATE post::post)

# Code that must not compile (a model set, a frame, a concept refusing what is wrong): each file in
# compile_fail/ builds on demand twice, as it is (which must fail with the diagnostic its
# "// expect:" line names) and with POST_SHOULD_COMPILE (the valid twin, which must build), so a
# typo cannot pass for the refusal.
file(GLOB post_compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(source IN LISTS post_compile_fail_sources)
  get_filename_component(stem ${source} NAME_WE)
  file(STRINGS ${source} expect REGEX "^// expect: ")
  string(REGEX REPLACE "^// expect: " "" expect "${expect}")
  foreach(variant IN ITEMS fails compiles)
    add_library(compile_fail_${stem}_${variant} OBJECT EXCLUDE_FROM_ALL ${source})
    target_link_libraries(compile_fail_${stem}_${variant} PRIVATE post::post post_project_options)
    add_test(NAME compile_fail_${stem}_${variant}
      COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_${stem}_${variant})
    set_tests_properties(compile_fail_${stem}_${variant} PROPERTIES RESOURCE_LOCK post_build_tree)
  endforeach()
  target_compile_definitions(compile_fail_${stem}_compiles PRIVATE POST_SHOULD_COMPILE)
  set_tests_properties(compile_fail_${stem}_fails PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")
endforeach()

# Regression: each case's JSON output agrees, text exactly and numbers to 1e-12 relative, with
# the output of the last change meant to alter results (data/regression/README.md). These check
# that a change which should not move a result does not; the cases' tests check the results
# against POST and the published references.
if(POST_BUILD_EXAMPLES)
  add_executable(compare_output regression/compare_output.cpp)
  target_link_libraries(compare_output PRIVATE post_project_options)
  foreach(case sample_ascent ascent_optimization entry_targeting cruise_point_performance ssto_entry
      transtage_transfer)
    add_test(NAME regression_${case}
      COMMAND compare_output ${CMAKE_CURRENT_SOURCE_DIR}/data/regression/${case}.json $<TARGET_FILE:${case}> --json)
  endforeach()
endif()
