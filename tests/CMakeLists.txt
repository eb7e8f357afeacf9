# Unit tests mirror the sources; CLI tests run the real executable through CTest.
include(GoogleTest)

# The unit tests, in two parts. The tests whose loops are compiled in their own files (every method run
# against the closed form, the predicted error and its measurement, the measured maps, the closed form
# along the run, the adaptive runs) are the executable's own sources, at the build's optimisation. The
# others call the core's compiled code; they are an object library, which the sanitized build compiles
# at -O0 (below).
add_executable(odesim_tests
  support.cpp
  analysis/error_coefficient_test.cpp
  analysis/exact_path_test.cpp
  analysis/prediction_test.cpp
  analysis/stability_map_test.cpp
  cli/scenes/measure_test.cpp
  core/adaptive_test.cpp
)
add_library(odesim_unit_tests OBJECT
  analysis/comparison_test.cpp
  analysis/convergence_test.cpp
  analysis/drift_test.cpp
  analysis/fire_control_test.cpp
  analysis/stability_test.cpp
  analysis/tableau_test.cpp
  analysis/timing_test.cpp
  analysis/verdict_test.cpp
  cli/app_test.cpp
  cli/commands_test.cpp
  cli/flags/flags_test.cpp
  cli/scenes/pendulum_setup_test.cpp
  cli/scenes/scene_flags_test.cpp
  cli/scenes/stability_limits_test.cpp
  cli/commands/study_test.cpp
  cli/base/tableau_methods_test.cpp
  cli/flags/validators_test.cpp
  cli/flags/words_test.cpp
  core/fixed_power_test.cpp
  core/ground_impact_test.cpp
  core/integrate_test.cpp
  core/step_times_test.cpp
  core/tableau_test.cpp
  io/ordered_rows_test.cpp
  io/output_file_test.cpp
  io/progress_test.cpp
  io/trajectory_csv_test.cpp
  io/summary_test.cpp
  io/tableau_file_test.cpp
  methods/convergence_test.cpp
  methods/prepared_test.cpp
  methods/registry_test.cpp
  methods/stability_test.cpp
  methods/tableau_rk_test.cpp
  scenes/cannon_test.cpp
  scenes/pendulum_test.cpp
  scenes/spring_test.cpp
)
target_include_directories(odesim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(odesim_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The sweep's thread pool (io/ordered_rows.hpp) under ThreadSanitizer: its test alone, built with clang's
# -fsanitize=thread in the Release build (ThreadSanitizer cannot share a build with AddressSanitizer);
# any data race it reports fails the test.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND NOT ODESIM_SANITIZE AND NOT ODESIM_COVERAGE AND NOT ODESIM_TSAN)
  add_executable(odesim_tsan_tests io/ordered_rows_test.cpp)
  target_include_directories(odesim_tsan_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(odesim_tsan_tests PRIVATE -fsanitize=thread -O1 -g)
  target_link_options(odesim_tsan_tests PRIVATE -fsanitize=thread)
  target_link_libraries(odesim_tsan_tests PRIVATE odesim_warnings GTest::gtest_main)
  add_test(NAME tsan.ordered_rows COMMAND odesim_tsan_tests)
  set_tests_properties(tsan.ordered_rows PROPERTIES LABELS tsan ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1")
  # odesim_tsan: odesim with the files that run on the pool's threads outside the integration itself
  # compiled with -fsanitize=thread — the pool (io/ordered_rows.hpp), the sweep's rows and the measured
  # map's (their grids, refusals, summaries and scene columns) — and the rest of odesim_core linked
  # uninstrumented from this build. ThreadSanitizer sees every thread, lock and allocation (through its
  # interceptors) and every access those files make; not the accesses inside each point's integration
  # (the setups' run loops, on objects of the point's own). tests/cli runs the threaded CLI cases against
  # it (tsan.<case>, label tsan_grid) and scripts/tsan runs them; scripts/tsan --whole instruments all of
  # odesim instead, in a build of its own.
  add_executable(odesim_tsan ${PROJECT_SOURCE_DIR}/src/main.cpp ${PROJECT_SOURCE_DIR}/src/cli/commands/sweep_command.cpp
                 ${PROJECT_SOURCE_DIR}/src/cli/commands/stability_command.cpp ${PROJECT_SOURCE_DIR}/src/cli/scenes/scene_setup.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/summary.cpp)
  target_compile_options(odesim_tsan PRIVATE -fsanitize=thread -gline-tables-only)
  target_link_options(odesim_tsan PRIVATE -fsanitize=thread)
  target_link_libraries(odesim_tsan PRIVATE odesim_core odesim_warnings)
  target_precompile_headers(odesim_tsan PRIVATE ${ODESIM_HEAVY_HEADERS})
endif()
# pendulum_cli: the command line with one test scene that is not affine (tests/cli/scenes/pendulum_cli.cpp);
# tests/cli/wiring_test.sh runs it, in the Release pass only (as every CLI case but the threaded ones).
if(NOT ODESIM_SANITIZE AND NOT ODESIM_COVERAGE)
  add_executable(pendulum_cli cli/scenes/pendulum_cli.cpp)
  target_include_directories(pendulum_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pendulum_cli PRIVATE odesim_core odesim_warnings)
  # Unoptimised: it compiles every method's loop for the pendulum, a third of the Release build's time at
  # -O3, for runs of a few thousand steps.
  set_source_files_properties(cli/scenes/pendulum_cli.cpp PROPERTIES COMPILE_OPTIONS -O0)
endif()
target_compile_definitions(odesim_unit_tests PRIVATE ODESIM_TABLEAU_LIBRARY="${PROJECT_SOURCE_DIR}/src/methods/tableaus"
                           ODESIM_TEST_TABLEAUS="${CMAKE_CURRENT_SOURCE_DIR}/methods/tableaus")
target_link_libraries(odesim_unit_tests PRIVATE odesim_core odesim_warnings GTest::gtest)
target_link_libraries(odesim_tests PRIVATE odesim_unit_tests odesim_core odesim_warnings GTest::gtest_main)
target_precompile_headers(odesim_tests PRIVATE ${ODESIM_HEAVY_HEADERS} <gtest/gtest.h>)
target_precompile_headers(odesim_unit_tests PRIVATE ${ODESIM_HEAVY_HEADERS} <gtest/gtest.h>)
if(ODESIM_SANITIZE)
  # Sanitized, the object library is compiled at -O0, its precompiled header with it: the tests took 110 s
  # of compiler CPU with all of them at -O2, 74 s so (clang 14, this 2-core machine; with src/'s CLI11 unit
  # at -O0 too, the sanitized build's compiles went from 230 to 182 s), and they run as fast, their time
  # being spent in the core. The numeric tests ran 30 times slower at -O0 (the predicted error's 27 s
  # each), so they keep -O2. The executable's own objects come first on the link line, and the linker
  # keeps the first copy of an inline function or template that both parts compile: the optimised one.
  # (With the -O0 objects first, the -O2 tests ran as slowly, through their -O0 copies.)
  target_compile_options(odesim_unit_tests PRIVATE -O0)
endif()
# The tests that call CLI11 are compiled as one translation unit, as its includers in src/ are.
set_target_properties(odesim_unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(cli/flags/flags_test.cpp cli/scenes/scene_flags_test.cpp cli/commands/study_test.cpp cli/flags/words_test.cpp
                            PROPERTIES UNITY_GROUP cli11)
# Without the precompiled header, as src/'s CLI11 unit: it compiles while the header does. And without
# optimisation: these tests parse a few command lines each, and the optimiser and code generator spent
# two thirds of the unit's compile on CLI11's inline functions (sanitized, 52 s at -O2, 50 at -O1, 16 at
# -O0, one compile each on this 2-core machine); the tests of this unit take the same time either way.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/odesim_unit_tests.dir/Unity/unity_cli11_cxx.cxx
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -O0)
if(ODESIM_SANITIZE)
  # Sanitized, a process costs about 100 ms to start and end (the runtime's set-up, the leak check): one
  # CTest test per case spent 24 s of the pass's CPU where the whole binary runs in 4 s. So the cases run
  # as two shards of the binary (GoogleTest's own sharding; every case in exactly one), unit.shard_1_of_2
  # and unit.shard_2_of_2; a failure names its case in the output. The Release build keeps one CTest test
  # per case (ctest -R NAME).
  foreach(shard 0 1)
    math(EXPR shard_number "${shard} + 1")
    add_test(NAME unit.shard_${shard_number}_of_2 COMMAND odesim_tests)
    set_tests_properties(unit.shard_${shard_number}_of_2 PROPERTIES
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=${shard}" TIMEOUT 600
                         LABELS unit COST 12)
  endforeach()
else()
  gtest_discover_tests(odesim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()
# Sanitized, the CLI cases and the README's examples (tests/cli, tests/readme) check what AddressSanitizer and
# UndefinedBehaviorSanitizer report, but not leaks: LeakSanitizer's check at exit costs about 30 ms a process
# here, and all the CLI cases (ctest -L cli) start about a thousand. Leaks stay checked where the same code
# runs: the behaviour corpus (every subcommand, scene and method, the refusals), the fuzzer's replay of its
# seeds and the unit tests, all with LeakSanitizer on. (scripts/test's sanitized pass runs only the CLI
# cases labelled threads.)
if(ODESIM_SANITIZE)
  set(cli_sanitizer_env "LSAN_OPTIONS=detect_leaks=0")
else()
  set(cli_sanitizer_env "")
endif()

add_subdirectory(cli)
add_subdirectory(install)
add_subdirectory(corpus)
add_subdirectory(readme)
if(NOT ODESIM_SANITIZE AND NOT ODESIM_COVERAGE)
  # Timings of instrumented code mean nothing. Not in the default build (scripts/bench builds it; .ci/run
  # builds it while the fuzzer runs on the other core): the tests do not need it.
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()
if(ODESIM_FUZZ)
  add_subdirectory(fuzz)
endif()
