# Behaviour corpus: every line of invocations.txt is run with the odesim under test, and its exit code,
# stderr, stdout and written files are compared with expected.txt (recorded from the pre-refactor
# binary; timing figures masked). One CTest test for the whole corpus; it reads those two files at
# run time, so editing them needs no re-configure.
# Re-record after an intended behaviour change: python3 tests/corpus/corpus.py record build/odesim
#
# Risk: expected.txt was recorded with the Release g++ build. The numbers are printed in shortest
# round-trip form, so any difference in floating-point evaluation (contraction into FMA, a different
# libm, -O levels) between that build and another compiler's -- the clang build under the sanitizers,
# the coverage build -- shows up as a mismatch here even when nothing is wrong. That combination could
# not be run when the corpus was recorded; if it fails only in that build, compare with the Release
# build's result before suspecting the code.
# The same cache variable as tests/cli (find_program keeps the first result found).
find_program(ODESIM_PYTHON3 NAMES python3 REQUIRED)

add_test(NAME corpus.behaviour
         COMMAND ${ODESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/corpus.py check $<TARGET_FILE:odesim>)
set_tests_properties(corpus.behaviour PROPERTIES
                     LABELS corpus
                     TIMEOUT 300)
