# The installed odesim (issue 15): cmake --install into a temporary prefix, the installed binary run from
# another folder with a scenario by name, the man page rendered, the bash completion sourced and asked, and
# the Debian package built with cpack and its contents listed. Release only: the sanitized build installs
# nothing different and cpack would package its instrumented binary.
if(NOT ODESIM_SANITIZE AND NOT ODESIM_COVERAGE AND ODESIM_HELP2MAN)
  add_test(NAME install.prefix_man_completion_deb
           COMMAND ${ODESIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                   $<TARGET_FILE:odesim> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
  set_tests_properties(install.prefix_man_completion_deb PROPERTIES LABELS install COST 18 TIMEOUT 120)
endif()
# Every program the scripts and tests call is in scripts/programs.txt, the table scripts/setup.sh installs
# from, and is on the PATH from the package the table names (issue 27: cpack's `file` was missing on a bare
# Debian). In the Release pass, with the install test.
find_program(ODESIM_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME install.programs COMMAND ${ODESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/programs_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(install.programs PROPERTIES LABELS install TIMEOUT 120)
# The layers of src/ and of src/cli/: each file includes only its own layer and those it may use.
add_test(NAME install.layers COMMAND ${ODESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(install.layers PROPERTIES LABELS install TIMEOUT 60)
