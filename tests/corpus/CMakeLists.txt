# Behaviour corpus: every line of invocations.txt is run with the odesim under test, and its exit code,
# stderr, stdout and written files are compared with expected.txt (recorded from the pre-refactor
# binary, a3fcbf6, then re-recorded at each intended change; timing figures masked). One CTest test for the whole corpus; it reads those two files at
# run time, so editing them needs no re-configure.
# Re-record after an intended behaviour change: python3 tests/corpus/corpus.py record build/odesim
#
# expected.txt was recorded with the Release build (clang since ba116be, g++ before; both gave the same
# bytes). The numbers are printed in shortest round-trip form, so a difference in floating-point
# evaluation between builds (contraction into FMA, another libm, -O levels) would show up here even when
# nothing is wrong; the sanitized clang build reproduces it exactly. If it fails in one build only,
# compare with the Release build's result before suspecting the code.
# The same cache variable as tests/cli (find_program keeps the first result found).
find_program(ODESIM_PYTHON3 NAMES python3 REQUIRED)

add_test(NAME corpus.behaviour
         COMMAND ${ODESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/corpus.py check $<TARGET_FILE:odesim>)
set_tests_properties(corpus.behaviour PROPERTIES
                     LABELS corpus
                     COST 15
                     TIMEOUT 300)
