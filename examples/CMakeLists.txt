# What the examples, their tests and the benchmarks share, compiled once (compiled_once.hpp): the
# cases' simulators; the searches over them and their least-squares kernels; the SSTO entry's study.
add_library(post_example_simulators STATIC compiled_once/ascent_simulator.cpp compiled_once/entry_simulator.cpp
  compiled_once/orbit_simulator.cpp)
target_link_libraries(post_example_simulators PUBLIC post::post PRIVATE post_project_options)
add_library(post_example_parts STATIC
  compiled_once/least_squares_solution.cpp compiled_once/least_squares_projection.cpp
  compiled_once/ascent_optimization.cpp compiled_once/entry_optimization.cpp compiled_once/orbit_optimization.cpp
  compiled_once/decomposition.cpp
  compiled_once/entry_targeting.cpp compiled_once/nesc_check_cases.cpp compiled_once/sixdof_entry.cpp
  ssto_entry_study.cpp)
target_link_libraries(post_example_parts PUBLIC post_example_simulators PRIVATE post_project_options)

if(NOT POST_BUILD_EXAMPLES)
  return()
endif()

# One program per capability; each writes its results (CSV/JSON) and a plot.
foreach(example atmosphere_profile sample_ascent ascent_optimization entry_targeting cruise_point_performance
    ssto_entry orbital_elements transtage_transfer geostationary_decomposition nesc_check_cases sixdof_entry
    ascent_dispersions ascent_sweep)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE post_example_parts post_project_options)
endforeach()
if(POST_WITH_MPI)
  target_link_libraries(ascent_dispersions PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ascent_dispersions PRIVATE POST_HAVE_MPI)
endif()

if(POST_BUILD_TESTS)
  # The JSON interface: 5003.9359 m geometric is 5 km' geopotential, T_M = 288.15 - 6.5 x 5 K.
  add_test(NAME example_atmosphere_profile_json COMMAND atmosphere_profile --model us1962 --json 0 5003.9359)
  set_tests_properties(example_atmosphere_profile_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"temperature_K\": 255\\.6(49|50)")
  add_test(NAME example_atmosphere_profile_unknown_model COMMAND atmosphere_profile --model venus --json 0)
  set_tests_properties(example_atmosphere_profile_unknown_model PROPERTIES WILL_FAIL TRUE)
  add_test(NAME example_atmosphere_profile_bad_altitude COMMAND atmosphere_profile --model us1962 --json 1e3x)
  set_tests_properties(example_atmosphere_profile_bad_altitude PROPERTIES WILL_FAIL TRUE)
  add_test(NAME example_atmosphere_profile_files
    COMMAND atmosphere_profile --output-dir ${CMAKE_CURRENT_BINARY_DIR}/atmosphere_profile_output)
  set_tests_properties(example_atmosphere_profile_files PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*patrick1963.csv")
  # Vallado's example 2-5 (Fundamentals of Astrodynamics and Applications): e = 0.83285, i = 87.87 deg.
  add_test(NAME example_orbital_elements_json
    COMMAND orbital_elements 6524.834 6862.875 6448.296 4.901327 5.533756 -1.976341 --json)
  set_tests_properties(example_orbital_elements_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"kind\": \"ellipse\", \"a_km\": 3612[67]\\.[0-9]+, \"e\": 0\\.83285[0-9]*, \"i_deg\": 87\\.8[67]")
  add_test(NAME example_orbital_elements_files COMMAND orbital_elements 7000 0 0 0 7.5 1 --output-dir
                                                       ${CMAKE_CURRENT_BINARY_DIR}/orbital_elements_output)
  set_tests_properties(example_orbital_elements_files PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*orbit.csv")
  add_test(NAME example_sample_ascent_json COMMAND sample_ascent --json)
  set_tests_properties(example_sample_ascent_json PROPERTIES PASS_REGULAR_EXPRESSION "\"burnout\": {\"time_s\"")
  add_test(NAME example_ascent_optimization_json COMMAND ascent_optimization --json)
  set_tests_properties(example_ascent_optimization_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"status\": \"converged\", \"iterations\": [0-9]+, \"trajectory_runs\"")
  add_test(NAME example_ascent_optimization_files
    COMMAND ascent_optimization --output-dir ${CMAKE_CURRENT_BINARY_DIR}/ascent_optimization_output --threads 2)
  set_tests_properties(example_ascent_optimization_files PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*profile.csv")
  # Example 3: both variants converge; the loss of the finite burns is positive and below 100 lb.
  add_test(NAME example_transtage_transfer_json COMMAND transtage_transfer --json)
  set_tests_properties(example_transtage_transfer_json PROPERTIES
    PASS_REGULAR_EXPRESSION "^\\{\"finite\": \\{\"status\": \"converged\".*\"impulsive\": \\{\"status\": \"converged\".*\"finite_burn_loss_lb\": [1-9][0-9]?\\.")
  add_test(NAME example_transtage_transfer_files
    COMMAND transtage_transfer --output-dir ${CMAKE_CURRENT_BINARY_DIR}/transtage_transfer_output)
  set_tests_properties(example_transtage_transfer_files PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*impulsive/search.json.*wrote .*profile.csv")
  # Example 5: both formulations converge, to payloads of 2700-2899 lb (the seed's is 2784.66 lb)
  # that agree to 1e-4 (docs/orbit.md, "Example 5").
  add_test(NAME example_geostationary_decomposition_json COMMAND geostationary_decomposition --json)
  set_tests_properties(example_geostationary_decomposition_json PROPERTIES
    PASS_REGULAR_EXPRESSION "^\\{\"decomposition\": \\{\"status\": \"converged\", .*\"payload_lb\": 2[78][0-9][0-9]\\..*\"whole\": \\{\"status\": \"converged\", .*\"payload_lb\": 2[78][0-9][0-9]\\..*\"payload_difference\": ([0-9.]+e-(0[5-9]|[1-9][0-9])|0)\\}")
  add_test(NAME example_geostationary_decomposition_files
    COMMAND geostationary_decomposition --output-dir ${CMAKE_CURRENT_BINARY_DIR}/geostationary_decomposition_output)
  set_tests_properties(example_geostationary_decomposition_files PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*whole/search.json.*wrote .*profile.csv")
  # Its 5000 trajectories take minutes in the -O0 sanitizer build; decomposition.hpp's own test runs there.
  if(POST_SANITIZE)
    set_tests_properties(example_geostationary_decomposition_json example_geostationary_decomposition_files
      PROPERTIES DISABLED TRUE)
  endif()
  # The NESC 6-DOF check-cases: ten objects; case 2's body rates at 30 s within the tools' 0.003 deg/s.
  add_test(NAME example_nesc_check_cases_json COMMAND nesc_check_cases --json)
  set_tests_properties(example_nesc_check_cases_json PROPERTIES
    PASS_REGULAR_EXPRESSION "^\\[\\{\"case\": 1, \"time_s\": 30,.*\\{\"case\": 2, [^}]*\"p_deg_s\": 12\\.6(1[5-9]|2[01])[^}]*\"r_deg_s\": 31\\.1(1[7-9]|2[0-3]).*\\{\"case\": 10, [^}]*\\}\\]")
  add_test(NAME example_nesc_check_cases_files
    COMMAND nesc_check_cases --output-dir ${CMAKE_CURRENT_BINARY_DIR}/nesc_check_cases_output)
  set_tests_properties(example_nesc_check_cases_files PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*cases.csv")
  # Example 6 reaches the terminal area's 2500 ft/s (the end event, to the event tolerance).
  add_test(NAME example_sixdof_entry_json COMMAND sixdof_entry --json)
  set_tests_properties(example_sixdof_entry_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"relative_speed_fps\": (2499\\.9999|2500[,.])")
  add_test(NAME example_sixdof_entry_files
    COMMAND sixdof_entry --output-dir ${CMAKE_CURRENT_BINARY_DIR}/sixdof_entry_output)
  set_tests_properties(example_sixdof_entry_files PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*entry.csv")
  add_test(NAME example_entry_targeting_json COMMAND entry_targeting --json)
  set_tests_properties(example_entry_targeting_json PROPERTIES PASS_REGULAR_EXPRESSION "\"status\": \"converged\"")
  add_test(NAME example_cruise_point_performance_json COMMAND cruise_point_performance --json)
  set_tests_properties(example_cruise_point_performance_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"status\": \"converged\", \"iterations\": [0-9]+, \"trajectory_runs\"")
  add_test(NAME example_cruise_point_performance_files
    COMMAND cruise_point_performance --output-dir ${CMAKE_CURRENT_BINARY_DIR}/cruise_point_performance_output)
  set_tests_properties(example_cruise_point_performance_files PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*search.json.*wrote .*envelope.csv")
  # Under the sanitizers the regression tests (tests/CMakeLists.txt) run these two --json commands
  # again and compare every number: once is enough there (a minute of the -O0 build's CI time).
  if(POST_SANITIZE)
    set_tests_properties(example_transtage_transfer_json example_cruise_point_performance_json
      PROPERTIES DISABLED TRUE)
  endif()
  add_test(NAME example_ssto_entry_json COMMAND ssto_entry --json)
  set_tests_properties(example_ssto_entry_json PROPERTIES
    PASS_REGULAR_EXPRESSION "^\\{\"status\": \"converged\", \"runs\": \\[\\{\"name\": \"pull_out\", \"status\": \"converged\".*\"crossrange_nmi\": -1(09[5-9]|10[0-4])")
  add_test(NAME example_ssto_entry_files COMMAND ssto_entry --output-dir ${CMAKE_CURRENT_BINARY_DIR}/ssto_entry_output)
  set_tests_properties(example_ssto_entry_files PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*run_2_departure/search.json.*wrote .*profile.csv")
  # The dispersion study: its summary, its files, and 2 MPI processes bit-identical to 1 thread.
  add_test(NAME example_ascent_dispersions_json COMMAND ascent_dispersions --runs 40 --json)
  set_tests_properties(example_ascent_dispersions_json PROPERTIES
    PASS_REGULAR_EXPRESSION "^\\{\"runs\": 40, \"failed\": 0, \"outputs\": \\{\"time_s\": \\{\"mean\": ")
  add_test(NAME example_ascent_dispersions_files
    COMMAND ascent_dispersions --runs 40 --output-dir ${CMAKE_CURRENT_BINARY_DIR}/ascent_dispersions_output)
  set_tests_properties(example_ascent_dispersions_files PROPERTIES
    PASS_REGULAR_EXPRESSION "bit-identical on 1 and 2 threads.*wrote .*runs.csv.*wrote .*summary.json")
  # The sweep: due east from 28.5 deg latitude the orbit's inclination is the latitude.
  add_test(NAME example_ascent_sweep_json COMMAND ascent_sweep --json)
  set_tests_properties(example_ascent_sweep_json PROPERTIES PASS_REGULAR_EXPRESSION
    "\"launch_azimuth_deg\": 90, \"payload_kg\": 0, [^}]*\"inclination_deg\": 28\\.(5}|50000|49999)")
  add_test(NAME example_ascent_sweep_files COMMAND ascent_sweep --output-dir ${CMAKE_CURRENT_BINARY_DIR}/ascent_sweep_output)
  set_tests_properties(example_ascent_sweep_files PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*sweep.csv")
  if(POST_WITH_MPI)
    add_test(NAME example_ascent_dispersions_mpi
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:ascent_dispersions>
        --runs 200 --output-dir ${CMAKE_CURRENT_BINARY_DIR}/ascent_dispersions_mpi_output)
    set_tests_properties(example_ascent_dispersions_mpi PROPERTIES
      PASS_REGULAR_EXPRESSION "bit-identical on 1 thread and 2 MPI processes"
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endif()
  # Bad command lines and unwritable folders are reported errors (exit 1 or 2), never crashes or
  # false "wrote" lines.
  set(expect_error ${PROJECT_SOURCE_DIR}/tests/support/expect_error.cmake)
  foreach(threads two 99999999999999999999 0)
    add_test(NAME example_ascent_optimization_threads_${threads}
      COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:ascent_optimization>;--threads;${threads}"
        "-DEXPECT=--threads needs a positive whole number, not '${threads}'" -P ${expect_error})
  endforeach()
  add_test(NAME example_atmosphere_profile_exponential_too_deep
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:atmosphere_profile>;--model;exponential;--json;-1e7"
      "-DEXPECT=altitude -1e\\+07 m is outside the model's range" -P ${expect_error})
  add_test(NAME example_orbital_elements_rectilinear
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:orbital_elements>;7000;0;0;3;0;0;--json"
      "-DEXPECT=the orbit is rectilinear" -P ${expect_error})
  add_test(NAME example_orbital_elements_five_numbers
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:orbital_elements>;7000;0;0;3;0"
      "-DEXPECT=six numbers, not 5" -P ${expect_error})
  foreach(example sample_ascent atmosphere_profile entry_targeting)
    add_test(NAME example_${example}_unwritable_folder
      COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:${example}>;--output-dir;/proc"
        "-DEXPECT=cannot write /proc/[a-z0-9_]+\\.(csv|gp)" -P ${expect_error})
  endforeach()
endif()
