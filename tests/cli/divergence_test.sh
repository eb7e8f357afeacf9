#!/usr/bin/env bash
# Command-line tests of odesim: a run that diverges: exit 3, one line on stderr, no NaN or Inf in the
# trajectory or the summary, and the trajectory kept up to the divergence limit.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (divergence_test.sh --list | divergence_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

case_diverged_spring_euler() {
    run spring --method euler --dt 1.9 --duration 2000 --k 15 --mass 5 -q --summary s.json
    assert_rc 3
    assert_one_line "$OUT/stderr"
    assert_contains "$OUT/stderr" "diverged"
    assert_not_contains_ci "$OUT/stdout" nan
    assert_not_contains_ci "$OUT/stdout" inf
    assert_file "$RUN/s.json"
    assert_not_contains_ci "$RUN/s.json" nan
    assert_not_contains_ci "$RUN/s.json" inf
    py diverged_run "$OUT/stdout" "$RUN/s.json"
}

harness_main "$@"
