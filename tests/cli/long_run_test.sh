#!/usr/bin/env bash
# Command-line tests of odesim: long runs: peak memory independent of the number of steps, and a progress
# line on stderr when (and only when) stderr is a terminal.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (long_run_test.sh --list | long_run_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# Peak memory does not grow with the run: 10^3 and 10^6 steps, every row written (to /dev/null, which is
# written in place), peak within 1 MB of each other; a byte kept per step or per row would show as
# megabytes. (The README's 10^8-step figure is measured with /usr/bin/time.)
case_memory_independent_of_steps() {
    py memory_independent_of_steps "$ODESIM" "$RUN"
}

# A run longer than a second shows its progress on stderr when stderr is a terminal (rewritten in place;
# tests/io/progress_test.cpp checks the erasing), and with stderr a file, nothing. The runs are far longer
# than needed and are interrupted once there is something to see, so the case stays short even under the
# sanitizers.
case_progress_on_terminal_only() {
    py progress_on_terminal_only "$ODESIM" "$RUN"
}

# A sweep of more than a million rows announces its size, time and output before it starts, and shows its
# progress with an estimate of the time left on a terminal; -q silences both.
case_big_sweep_announces_itself() {
    py big_sweep_announces_itself "$ODESIM" "$RUN"
}

# 10^7 steps of RK4 at 1e-6 s, where truncation (10^-23 m) is nothing beside round-off: --compensated
# lowers the final error at least tenfold (--every: the rows' formatting is not what is tested).
case_compensated_lowers_the_round_off() {
    run spring --method rk4 --dt 1e-6 --duration 10 -q --no-timing -o /dev/null --every 1000000 --summary plain.json
    assert_rc 0
    run spring --method rk4 --dt 1e-6 --duration 10 -q --no-timing -o /dev/null --every 1000000 --summary kahan.json --compensated
    assert_rc 0
    py compensated_floor "$RUN/plain.json" "$RUN/kahan.json"
}

harness_main "$@"
