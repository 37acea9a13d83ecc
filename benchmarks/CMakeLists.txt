# Benchmarks: plain programs that print RATIO/COUNT lines (ratio.hpp) and Google Benchmark
# programs for absolute costs.
find_package(benchmark QUIET)

add_executable(planet_ratios planet_ratios.cpp)
target_link_libraries(planet_ratios PRIVATE post::post post_project_options)

add_executable(simulator_ratios simulator_ratios/main.cpp simulator_ratios/composed.cpp simulator_ratios/hand_written.cpp)
target_link_libraries(simulator_ratios PRIVATE post_example_simulators post_project_options)

# The optimizer on Example 1; NLopt's SLSQP (Debian libnlopt-cxx-dev) is its peer when found.
find_library(POST_NLOPT_LIBRARY nlopt)
find_path(POST_NLOPT_INCLUDE nlopt.hpp)
add_executable(optimizer_ratios optimizer_ratios.cpp)
target_link_libraries(optimizer_ratios PRIVATE post_example_parts post_project_options)
if(POST_NLOPT_LIBRARY AND POST_NLOPT_INCLUDE)
  target_link_libraries(optimizer_ratios PRIVATE ${POST_NLOPT_LIBRARY})
  target_include_directories(optimizer_ratios SYSTEM PRIVATE ${POST_NLOPT_INCLUDE})
  target_compile_definitions(optimizer_ratios PRIVATE POST_HAVE_NLOPT=1)
else()
  message(STATUS "post: NLopt not found (libnlopt-cxx-dev); optimizer_ratios runs without SLSQP")
  target_compile_definitions(optimizer_ratios PRIVATE POST_HAVE_NLOPT=0)
endif()

# The memory of long and many runs, and Example 1 repeated in one process.
add_executable(long_runs long_runs.cpp)
target_link_libraries(long_runs PRIVATE post_example_parts post_project_options)

if(benchmark_FOUND)
  add_executable(planet_costs planet_costs.cpp)
  target_link_libraries(planet_costs PRIVATE post::post post_project_options benchmark::benchmark)
else()
  message(STATUS "post: Google Benchmark not found (libbenchmark-dev); planet_costs is not built")
endif()

if(POST_BUILD_TESTS)
  # A short exploratory run so that every test run prints the RATIO/COUNT lines; it fails only
  # on the deterministic COUNT checks (ratios report NOISY/FAIL without failing: no --check).
  add_test(NAME benchmark_planet_ratios_quick COMMAND planet_ratios --quick)
  add_test(NAME benchmark_simulator_ratios_quick COMMAND simulator_ratios --quick)
  add_test(NAME benchmark_integrators_quick COMMAND integrators --quick --output-dir
                                                    ${CMAKE_CURRENT_BINARY_DIR}/integrators_output)
  add_test(NAME benchmark_optimizer_ratios_quick COMMAND optimizer_ratios --quick)
  add_test(NAME benchmark_long_runs_quick COMMAND long_runs --quick)
  set_tests_properties(benchmark_planet_ratios_quick benchmark_simulator_ratios_quick benchmark_integrators_quick
                       benchmark_optimizer_ratios_quick benchmark_long_runs_quick PROPERTIES FAIL_REGULAR_EXPRESSION "COUNT [^\n]* status=FAIL")
endif()

# The integrator work-precision suite; CVODE (Debian libsundials-dev) is a peer when found.
find_package(SUNDIALS QUIET)
add_executable(integrators integrators/main.cpp)
target_link_libraries(integrators PRIVATE post_example_simulators post_project_options)
# odeint's steppers copy their uninitialized std::array temporaries when made controlled.
target_compile_options(integrators PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
if(TARGET SUNDIALS::cvode_shared AND TARGET SUNDIALS::nvecserial_shared)
  target_link_libraries(integrators PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                                            SUNDIALS::sunnonlinsolfixedpoint_shared)
  target_compile_definitions(integrators PRIVATE POST_HAVE_CVODE=1)
else()
  message(STATUS "post: SUNDIALS CVODE not found (libsundials-dev); the integrator suite runs without it")
  target_compile_definitions(integrators PRIVATE POST_HAVE_CVODE=0)
endif()
