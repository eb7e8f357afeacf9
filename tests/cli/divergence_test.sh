#!/usr/bin/env bash
# Command-line tests of odesim: a run that diverges: exit 3, the verdict's warning and one line saying
# so on stderr, no NaN or Inf in the trajectory or the summary, and the trajectory kept up to the
# divergence limit. And the verdict: a run far from the exact solution (error above --warn-above percent of
# the motion's scale) warns on stderr, with the reasons the theory gives, on each side of each threshold,
# on both scenes and for aim; a run close to it prints nothing.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (divergence_test.sh --list | divergence_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

case_diverged_spring_euler() {
    run spring --method euler --dt 1.9 --duration 2000 --k 15 --mass 5 -q --summary s.json
    assert_rc 3
    [[ $(wc -l <"$OUT/stderr") == 2 ]] || fail "stderr: not the warning and the divergence"
    [[ $(head -n 1 "$OUT/stderr") == "odesim: warning: euler at dt 1.9 s is far from the exact solution"* ]] ||
        fail "the first line is not the warning"
    assert_contains "$OUT/stderr" "growth: |R(dt·λ)| = 3.43948 per step > 1"
    assert_contains "$OUT/stderr" "diverged"
    assert_not_contains_ci "$OUT/stdout" nan
    assert_not_contains_ci "$OUT/stdout" inf
    assert_file "$RUN/s.json"
    assert_not_contains_ci "$RUN/s.json" nan
    assert_not_contains_ci "$RUN/s.json" inf
    py diverged_run "$OUT/stdout" "$RUN/s.json"
}

# ---------------------------------------------------------------------------------------------------------
# The verdict: a run whose error exceeds --warn-above percent (10) of the motion's scale warns, on stderr,
# whatever -q says, with the reasons the theory gives; the exit code is the run's.

# expect_warning WORDS -- ARGS...: the run exits 0 with exactly one stderr line, the warning, containing WORDS.
expect_warning() {
    local needles=()
    while [[ "$1" != "--" ]]; do
        needles+=("$1")
        shift
    done
    shift
    run "$@" -q -o /dev/null
    assert_rc 0
    assert_one_line "$OUT/stderr"
    assert_contains "$OUT/stderr" "odesim: warning: "
    local n
    for n in "${needles[@]}"; do
        assert_contains "$OUT/stderr" "$n"
    done
}
# expect_no_warning ARGS...: the run exits 0 and writes nothing on stderr.
expect_no_warning() {
    run "$@" -q -o /dev/null
    assert_rc 0
    assert_empty "$OUT/stderr"
}
# expect_without WORD -- ARGS...: the run warns, and its warning does not contain WORD.
expect_without() {
    local word=$1
    shift 2
    expect_warning -- "$@"
    ! grep -qF -- "$word" "$OUT/stderr" || fail "the warning names '$word': $(cat "$OUT/stderr")"
}

# Good runs stay silent, on both scenes and with several methods.
case_verdict_good_runs_silent() {
    expect_no_warning cannon --method rk4 --dt 0.01
    expect_no_warning cannon --method midpoint --dt 0.001
    expect_no_warning spring --method verlet --dt 0.01
    expect_no_warning spring --method rk4 --dt 0.1
    expect_no_warning spring --method backward-euler --dt 0.001 --damping 3
}
# The threshold, on each side: the run's own error_of_scale_pct just above and just below --warn-above.
case_verdict_threshold_either_side() {
    run spring --method rk4 --dt 0.5 -q -o /dev/null --summary s.json
    local pct
    pct=$(py_json_value "$RUN/s.json" error_of_scale_pct)
    expect_warning "its error is" "--warn-above $(awk -v p="$pct" 'BEGIN { printf "%.6g", p * 0.99 }') %" -- \
        spring --method rk4 --dt 0.5 --warn-above "$(awk -v p="$pct" 'BEGIN { printf "%.6g", p * 0.99 }')"
    expect_no_warning spring --method rk4 --dt 0.5 --warn-above "$(awk -v p="$pct" 'BEGIN { printf "%.6g", p * 1.01 }')"
}
# Growth, |R(dt·λ)| > 1: the 5 kg spring of k 15 (λ = ±i·√3 /s), RK4 stable for dt <= 2√2/√3 = 1.633 s:
# at 1.7 s it grows; at 1.6 s it is as far off (2.3 steps a period) but does not grow.
case_verdict_growth_either_side() {
    expect_warning "rk4 at dt 1.7 s" "growth: |R(dt·λ)| = 1.32592 per step > 1 (stable for dt ≤ 1.633 s)" \
        "under-resolved: 2.13 steps per period of 3.628 s" -- spring --method rk4 --dt 1.7
    expect_without growth -- spring --method rk4 --dt 1.6
    # Verlet's amplification matrix: stable for ω·dt <= 2, dt <= 1.1547 s.
    expect_warning "verlet at dt 1.2 s" "growth: the amplification matrix's radius" "stable for dt ≤ 1.155 s" -- \
        spring --method verlet --dt 1.2
    expect_without growth -- spring --method verlet --dt 1.15
    # explicit Euler grows at every step on an undamped spring
    expect_warning "euler at dt 0.05 s" "growth: |R(dt·λ)| = 1.00374 per step > 1 (stable at no step" -- \
        spring --method euler --dt 0.05
}
# A decaying mode that flips sign: the cannon's λ = -25 /s; Euler's R(-25·dt) = 1 - 25·dt < 0 past dt 0.04 s.
case_verdict_sign_flip_either_side() {
    expect_warning "sign-flip: R(dt·λ) = -0.125 < 0 on λ = -25 1/s" -- cannon --method euler --dt 0.045
    expect_without sign-flip -- cannon --method euler --dt 0.035
    # symplectic Euler's velocity multiplier is the same 1 - 25·dt, an eigenvalue of its step matrix
    expect_warning "sign-flip: the step map has the eigenvalue -0.25 < 0" -- cannon --method symplectic-euler --dt 0.05
}
# Under-resolved: fewer than 10 steps per period (3.628 s) or decay time; the spring's backward Euler at
# 10 s takes two steps, a third of a period each.
case_verdict_under_resolved_either_side() {
    expect_warning "backward-euler at dt 10 s" "under-resolved: 0.363 steps per period of 3.628 s" \
        "few-steps: the run ended after 2 steps of 10 s" -- spring --method backward-euler --dt 10
    # at dt 0.3 s (12 steps a period) backward Euler's damping is what is far off, and resolution is no reason
    expect_warning "backward-euler at dt 0.3 s" "the linear theory names no cause" -- spring --method backward-euler --dt 0.3
    expect_without under-resolved -- spring --method backward-euler --dt 0.3
}
# Ended within a few steps: fewer than 5.
case_verdict_few_steps_either_side() {
    expect_warning "few-steps: the run ended after 4 steps of 5 s" -- spring --method rk4 --dt 5
    expect_without few-steps -- spring --method rk4 --dt 4
}
# The summary and a sweep's rows carry the verdict: error_of_scale_pct, and warning (empty when none).
case_verdict_in_summary_and_sweep() {
    run cannon --method symplectic-euler --dt 0.05 -q -o /dev/null --summary s.json
    assert_contains "$RUN/s.json" '"warning": "sign-flip+under-resolved+few-steps"'
    run cannon --method rk4 --dt 0.01 -q -o /dev/null --summary s.json
    assert_contains "$RUN/s.json" '"warning": ""'
    run sweep spring --methods euler,rk4 --dt 0.01,1 --no-timing
    assert_rc 0
    assert_empty "$OUT/stderr"
    py sweep_warnings "$OUT/stdout" "euler:0.01=growth,euler:1=growth+under-resolved,rk4:0.01=,rk4:1=under-resolved"
}
# The property: every built-in and library method on both scenes, over steps from 1e-4 s to past every
# stability limit, warns exactly where its error (recomputed by the check) exceeds 10 % of the scale.
case_verdict_property_every_method() {
    load_methods
    py verdict_property "$ODESIM" "$RUN" "$METHODS_CSV"
}
case_verdict_aim() {
    run aim --target 30,0 --method rk4 --dt 0.2 -o out.csv
    assert_rc 4
    assert_contains "$OUT/stderr" "odesim: unreachable: target at 30 m"
    assert_contains "$OUT/stderr" "odesim: warning: rk4 at dt 0.2 s is far from the exact solution"
    assert_contains "$OUT/stderr" "(the shot of the maximum range, elevation"
}
# The summary's theory keys: amplification per step, and the largest stable step (empty: unbounded).
case_warning_summary_keys() {
    run spring --method rk4 --dt 1.7 -q -o /dev/null --summary s.json
    assert_contains "$RUN/s.json" '"amplification_per_step": 1.32592'
    assert_contains "$RUN/s.json" '"stable_dt_max_s": 1.63299'
    run spring --method backward-euler --dt 1 -q -o /dev/null --summary s.json
    assert_contains "$RUN/s.json" '"amplification_per_step": 0.5,'
    assert_contains "$RUN/s.json" '"stable_dt_max_s": null'
}

harness_main "$@"
