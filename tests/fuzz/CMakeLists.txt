# The libFuzzer target (ODESIM_FUZZ, clang): scripts/fuzz SECONDS fuzzes from the seed corpus; here every
# seed and every regression input (a past finding) runs once as a test.
add_executable(odesim_fuzz fuzz_cli.cpp)
target_link_libraries(odesim_fuzz PRIVATE odesim_core odesim_warnings)
target_compile_options(odesim_fuzz PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(odesim_fuzz PRIVATE -fsanitize=fuzzer)

add_test(NAME fuzz.seeds_and_regressions
         COMMAND odesim_fuzz -runs=0 -close_fd_mask=2 ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                 ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz.seeds_and_regressions PROPERTIES LABELS fuzz TIMEOUT 300)
