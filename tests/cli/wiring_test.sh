#!/usr/bin/env bash
# Command-line tests of the scene wiring, against pendulum_cli (tests/cli/scenes/pendulum_cli.cpp): odesim's
# command line with one test scene, the pendulum, whose acceleration is not affine and whose flag table
# (tests/cli/scenes/pendulum_setup.hpp) is written nowhere else. The explicit methods run it; the others are
# refused by name. Its flags reach --help, the man page, the completion and the bad-number walk with no edit
# to any of them: each derives them from the table. (harness.sh: the helpers and the command line.)
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

PENDULUM_FLAGS=(--omega0 --theta0 --duration)

case_wiring_runs_explicit_methods() {
    run pendulum --method rk4 --dt 0.01 -o out.csv --summary s.json
    assert_rc 0
    py wiring_pendulum_run "$RUN/out.csv" "$RUN/s.json"
}
# Every explicit method of odesim's (built-in and library) that the scene allows converges to the
# pendulum's closed form at its order (two steps, dt and dt/2, where truncation sets the error).
case_wiring_explicit_methods_converge() { py wiring_convergence "$ODESIM" "$ODESIM_MAIN" "$RUN"; }
case_wiring_refuses_the_linearised_methods() {
    local m
    for m in backward-euler trapezoid verlet; do
        expect_usage_error "--method: '$m' solves with the scene's linearisation" "allowed: euler," \
            -- pendulum --method "$m" "${OUTS[@]}"
    done
}
case_wiring_flags_in_help() {
    run pendulum --help
    assert_rc 0
    py help_lists_flags "$OUT/stdout" "${PENDULUM_FLAGS[@]}"
}
case_wiring_flags_in_man() {
    "$ODESIM_SOURCE_DIR/scripts/manpage" "$ODESIM" "$IN/pendulum.1" 2>"$OUT/stderr" || fail "scripts/manpage failed"
    local page f
    page=$(MANWIDTH=160 man -l "$IN/pendulum.1" 2>/dev/null) || fail "man -l failed"
    grep -qE '^ +odesim pendulum$' <<<"$page" || fail "the man page has no section for the pendulum"
    for f in "${PENDULUM_FLAGS[@]}"; do
        grep -qF -- "$f" <<<"$page" || fail "the man page does not mention $f"
    done
}
case_wiring_flags_in_completion() {
    local f got
    for f in "${PENDULUM_FLAGS[@]}"; do
        got=$(bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _odesim
                       printf "%s\n" "${COMPREPLY[@]}"' \
            complete "$ODESIM_SOURCE_DIR/scripts/completion.bash" "$ODESIM" pendulum "${f:0:4}")
        grep -qxF -- "$f" <<<"$got" || fail "pendulum ${f:0:4}<TAB>: '$got', expected $f among them"
    done
}
case_wiring_bad_numbers() { py bad_numbers_walk "$ODESIM" "$RUN" pendulum; }

harness_main "$@"
