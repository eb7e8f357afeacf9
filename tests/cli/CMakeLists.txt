# CLI tests: every case_<name> of cli_test.sh is its own CTest test, cli.<name>, run against the real
# odesim executable. The case list is read from the driver at configure time; editing the driver
# re-runs the configure step.
find_program(ODESIM_BASH bash REQUIRED)
find_program(ODESIM_PYTHON3 NAMES python3 REQUIRED)
# Resolve launcher shims (pyenv and the like cost most of a second per start) to the interpreter itself.
execute_process(COMMAND ${ODESIM_PYTHON3} -c "import sys; print(sys.executable)"
                OUTPUT_VARIABLE cli_python OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE cli_python_result)
if(NOT cli_python_result EQUAL 0 OR NOT EXISTS "${cli_python}")
  set(cli_python ${ODESIM_PYTHON3})
endif()

set(cli_driver ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cli_driver})

execute_process(COMMAND ${ODESIM_BASH} ${cli_driver} --list
                OUTPUT_VARIABLE cli_cases
                RESULT_VARIABLE cli_list_result
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT cli_list_result EQUAL 0 OR cli_cases STREQUAL "")
  message(FATAL_ERROR "tests/cli: '${cli_driver} --list' failed (${cli_list_result})")
endif()
string(REPLACE "\n" ";" cli_cases "${cli_cases}")

# The sanitizers and the coverage build (-O0) make the executable several times slower.
if(ODESIM_SANITIZE OR ODESIM_COVERAGE)
  set(cli_timeout_s 150)
else()
  set(cli_timeout_s 30)
endif()

foreach(cli_case IN LISTS cli_cases)
  add_test(NAME cli.${cli_case}
           COMMAND ${ODESIM_BASH} ${cli_driver} $<TARGET_FILE:odesim> ${PROJECT_SOURCE_DIR}/scenarios ${cli_case})
  set_tests_properties(cli.${cli_case} PROPERTIES
                       LABELS cli
                       TIMEOUT ${cli_timeout_s}
                       ENVIRONMENT "PYTHON=${cli_python};ODESIM_VERSION_EXPECTED=${PROJECT_VERSION}")
endforeach()

# scripts/sweep end to end (GNU parallel): a spring grid against direct runs, --resume, refusals, divergence,
# --sshlogin through a stand-in ssh. ODESIM keeps the script from building the project itself.
add_test(NAME cli.sweep_script
         COMMAND ${ODESIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_script_test.sh
                 $<TARGET_FILE:odesim> ${PROJECT_SOURCE_DIR}/scripts/sweep)
set_tests_properties(cli.sweep_script PROPERTIES
                     LABELS cli
                     TIMEOUT 60
                     ENVIRONMENT "ODESIM=$<TARGET_FILE:odesim>")
