# The README's examples are tests: every ```console block of README.md is run with the odesim under test and
# its output compared (readme_test.py). It reads README.md at run time: editing it needs no re-configure.
find_program(ODESIM_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME readme.examples
         COMMAND ${ODESIM_PYTHON3} -I -S ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.py $<TARGET_FILE:odesim>)
# Leaks, sanitized, as for the CLI tests (tests/CMakeLists.txt): checked by the corpus instead.
set_tests_properties(readme.examples PROPERTIES LABELS readme COST 6 TIMEOUT 300 ENVIRONMENT "${cli_sanitizer_env}")
