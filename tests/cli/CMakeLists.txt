# CLI tests: every case_<name> of the topic files *_test.sh below is its own CTest test, cli.<name>, run
# against the real odesim executable. Each file sources harness.sh (the helpers) and runs the Python checks
# of checks.py. The case list is read from each file at configure time (FILE --list); editing a file
# re-runs the configure step.
find_program(ODESIM_BASH bash REQUIRED)
find_program(ODESIM_PYTHON3 NAMES python3 REQUIRED)
# Resolve launcher shims (pyenv and the like cost most of a second per start) to the interpreter itself.
execute_process(COMMAND ${ODESIM_PYTHON3} -c "import sys; print(sys.executable)"
                OUTPUT_VARIABLE cli_python OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE cli_python_result)
if(NOT cli_python_result EQUAL 0 OR NOT EXISTS "${cli_python}")
  set(cli_python ${ODESIM_PYTHON3})
endif()

set(cli_topic_files
    help_test.sh
    trajectory_test.sh
    summary_test.sh
    output_test.sh
    bad_number_test.sh
    bad_input_test.sh
    config_test.sh
    divergence_test.sh
    long_run_test.sh
    studies_test.sh
    aim_test.sh
    tableau_test.sh
    grid_test.sh
    wiring_test.sh
    adaptive_test.sh)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness.sh)
# A topic file left out of the list above would silently not run.
file(GLOB cli_found_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh)
foreach(cli_file IN LISTS cli_found_files)
  if(NOT cli_file IN_LIST cli_topic_files AND NOT cli_file STREQUAL "sweep_script_test.sh")
    message(FATAL_ERROR "tests/cli: ${cli_file} is not in cli_topic_files (tests/cli/CMakeLists.txt)")
  endif()
endforeach()

# The sanitizers and the coverage build (-O0) make the executable several times slower.
if(ODESIM_SANITIZE OR ODESIM_COVERAGE)
  set(cli_timeout_s 150)
else()
  set(cli_timeout_s 30)
endif()

set(cli_all_cases sweep_script) # the names taken so far (cli.sweep_script is registered below)
foreach(cli_file IN LISTS cli_topic_files)
  set(cli_driver ${CMAKE_CURRENT_SOURCE_DIR}/${cli_file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cli_driver})
  execute_process(COMMAND ${ODESIM_BASH} ${cli_driver} --list
                  OUTPUT_VARIABLE cli_cases
                  RESULT_VARIABLE cli_list_result
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT cli_list_result EQUAL 0 OR cli_cases STREQUAL "")
    message(FATAL_ERROR "tests/cli: '${cli_driver} --list' failed (${cli_list_result})")
  endif()
  string(REPLACE "\n" ";" cli_cases "${cli_cases}")
  if(cli_file STREQUAL "wiring_test.sh" AND (ODESIM_SANITIZE OR ODESIM_COVERAGE))
    continue() # pendulum_cli is built for the Release pass only (tests/CMakeLists.txt)
  endif()
  foreach(cli_case IN LISTS cli_cases)
    if(cli_case IN_LIST cli_all_cases)
      message(FATAL_ERROR "tests/cli: case '${cli_case}' of ${cli_file} is defined in another file too")
    endif()
    list(APPEND cli_all_cases ${cli_case})
    # The cases that run the thread pool (io/ordered_rows.hpp: sweep grids, stability maps) are labelled
    # threads too: the sanitized pass runs them and no other CLI case (scripts/test), scripts/tsan runs them.
    if(cli_case MATCHES "^(grid_|bad_grid_|stability_map)")
      set(cli_labels "cli;threads")
    else()
      set(cli_labels cli)
    endif()
    # The wiring cases run the command line with the tests' own scene (pendulum_cli), the others odesim.
    if(cli_file STREQUAL "wiring_test.sh")
      set(cli_binary $<TARGET_FILE:pendulum_cli>)
    else()
      set(cli_binary $<TARGET_FILE:odesim>)
    endif()
    add_test(NAME cli.${cli_case}
             COMMAND ${ODESIM_BASH} ${cli_driver} ${cli_binary} ${PROJECT_SOURCE_DIR}/scenarios ${cli_case})
    set_tests_properties(cli.${cli_case} PROPERTIES
                         LABELS "${cli_labels}"
                         TIMEOUT ${cli_timeout_s}
                         ENVIRONMENT "PYTHON=${cli_python};ODESIM_VERSION_EXPECTED=${PROJECT_VERSION};ODESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};ODESIM_MAIN=$<TARGET_FILE:odesim>;${cli_sanitizer_env}")
    # The threaded cases again, against odesim_tsan (tests/CMakeLists.txt): any race ThreadSanitizer
    # reports ends the run with exit code 66, and fails the case.
    if(cli_labels MATCHES "threads" AND TARGET odesim_tsan)
      add_test(NAME tsan.${cli_case}
               COMMAND ${ODESIM_BASH} ${cli_driver} $<TARGET_FILE:odesim_tsan> ${PROJECT_SOURCE_DIR}/scenarios ${cli_case})
      set_tests_properties(tsan.${cli_case} PROPERTIES
                           LABELS tsan_grid
                           TIMEOUT ${cli_timeout_s}
                           ENVIRONMENT "PYTHON=${cli_python};TSAN_OPTIONS=halt_on_error=1:exitcode=66")
    endif()
  endforeach()
endforeach()

# scripts/sweep end to end (GNU parallel): grids by chunk against the in-process sweep, --resume, refusals,
# divergence, and --sshlogin through a real OpenSSH server on 127.0.0.1. ODESIM keeps the script from building.
add_test(NAME cli.sweep_script
         COMMAND ${ODESIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_script_test.sh
                 $<TARGET_FILE:odesim> ${PROJECT_SOURCE_DIR}/scripts/sweep)
# COST: the longest tests start first (CTest runs the costliest first when it has no timings yet, as in a
# clean clone), so that none is left running alone at the end of a pass on an otherwise idle core.
set_tests_properties(cli.sweep_script PROPERTIES
                     LABELS cli
                     COST 20
                     TIMEOUT 120
                     ENVIRONMENT "ODESIM=$<TARGET_FILE:odesim>;${cli_sanitizer_env}")
