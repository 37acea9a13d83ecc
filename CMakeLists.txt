cmake_minimum_required(VERSION 3.25)
project(post VERSION 0.1.0 DESCRIPTION "Program to Optimize Simulated Trajectories, as a C++20 header-only library" LANGUAGES CXX)

# Tests, examples and benchmarks are on when post is the top-level project, off when it is
# pulled in with add_subdirectory or FetchContent.
set(post_is_top_level ${PROJECT_IS_TOP_LEVEL})
option(POST_BUILD_TESTS "Build the doctest suite" ${post_is_top_level})
option(POST_BUILD_EXAMPLES "Build the example programs" ${post_is_top_level})
option(POST_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${post_is_top_level})
option(POST_BUILD_PROGRAM "Build the post program, decks from the command line (needs CLI11)" ${post_is_top_level})
option(POST_WARNINGS_AS_ERRORS "Treat warnings as errors in post's own targets" OFF)
option(POST_SANITIZE "Build post's own targets with AddressSanitizer and UBSan" OFF)
option(POST_CHECK_HEADERS "With the tests, compile every public header on its own" ON)
option(POST_BUILD_FUZZERS "Build the libFuzzer targets (needs clang; the fuzz preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(post INTERFACE)
add_library(post::post ALIAS post)
target_compile_features(post INTERFACE cxx_std_20)
target_include_directories(post INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(post INTERFACE Eigen3::Eigen Boost::headers)

install(TARGETS post EXPORT post-targets)
install(DIRECTORY include/post DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT post-targets NAMESPACE post:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/post)
configure_package_config_file(cmake/post-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/post-config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/post)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/post-config-version.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/post-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/post-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/post)

if(POST_BUILD_TESTS OR POST_BUILD_EXAMPLES OR POST_BUILD_BENCHMARKS)
  include(cmake/post-project-options.cmake)
  # MPI is optional: where found, the studies' MPI runs (post/study/mpi_study.hpp) are built and
  # tested; not under the sanitizers (Open MPI's own allocations are not ours to chase).
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND AND NOT POST_SANITIZE)
    set(POST_WITH_MPI ON)
    message(STATUS "post: MPI found (${MPIEXEC_EXECUTABLE}): the MPI study runs are built")
  else()
    set(POST_WITH_MPI OFF)
    message(STATUS "post: the MPI study runs are not built (MPI not found, or sanitizing)")
  endif()
  if(POST_BUILD_TESTS)
    enable_testing()
  endif()
  # The examples' shared parts (post_example_parts) serve the tests and benchmarks too.
  add_subdirectory(examples)
endif()
if(POST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(POST_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(POST_BUILD_PROGRAM)
  include(cmake/post-project-options.cmake)
  add_subdirectory(tools)
endif()
if(POST_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "post: the fuzzers need clang's libFuzzer; configure with the fuzz preset")
  endif()
  include(cmake/post-project-options.cmake)
  add_subdirectory(tests/fuzz)
endif()
