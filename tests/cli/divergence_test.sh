#!/usr/bin/env bash
# Command-line tests of odesim: a run that diverges: exit 3, the instability warning and one line saying
# so on stderr, no NaN or Inf in the trajectory or the summary, and the trajectory kept up to the
# divergence limit. And the warning where a run's step is beyond what its method holds on its scene: on
# each side of the threshold, on both scenes and for aim.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (divergence_test.sh --list | divergence_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

case_diverged_spring_euler() {
    run spring --method euler --dt 1.9 --duration 2000 --k 15 --mass 5 -q --summary s.json
    assert_rc 3
    [[ $(wc -l <"$OUT/stderr") == 2 ]] || fail "stderr: not the warning and the divergence"
    [[ $(head -n 1 "$OUT/stderr") == "odesim: warning: euler at dt 1.9 s is unstable on this scene"* ]] ||
        fail "the first line is not the warning"
    assert_contains "$OUT/stderr" "diverged"
    assert_not_contains_ci "$OUT/stdout" nan
    assert_not_contains_ci "$OUT/stdout" inf
    assert_file "$RUN/s.json"
    assert_not_contains_ci "$RUN/s.json" nan
    assert_not_contains_ci "$RUN/s.json" inf
    py diverged_run "$OUT/stdout" "$RUN/s.json"
}

# ---------------------------------------------------------------------------------------------------------
# The instability warning: amplification_per_step^steps > 2 warns, on stderr, whatever -q says; the exit
# code is the run's.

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

# The cannon (drag 50 kg/s on 2 kg: λ = -25 /s): RK4 holds dt <= 2.785/25 = 0.111 s.
case_warning_cannon_rk4_either_side() {
    expect_no_warning cannon --method rk4 --dt 0.1
    expect_warning "rk4 at dt 0.2 s" "|R(dt·λ)| = 13.71 per step" "stable for dt ≤ 0.111 s" -- cannon --method rk4 --dt 0.2
}
# The 5 kg spring of k 15 (λ = ±i·√3 /s): RK4 holds dt <= 2√2/√3 = 1.633 s.
case_warning_spring_rk4_either_side() {
    expect_no_warning spring --method rk4 --dt 1.6
    expect_warning "rk4 at dt 1.7 s" "stable for dt ≤ 1.63 s" "12 steps" -- spring --method rk4 --dt 1.7
}
# Verlet's amplification matrix: stable for ω·dt <= 2.
case_warning_spring_verlet_either_side() {
    expect_no_warning spring --method verlet --dt 1.15
    expect_warning "verlet at dt 1.2 s" "spectral radius" "stable for dt ≤ 1.15 s" -- spring --method verlet --dt 1.2
}
# Explicit Euler grows at every step on an undamped spring: a warning only when the growth over the run
# exceeds 2 (1.00015^2000 = 1.35 at dt 0.01 s; 1.0037^400 = 4.46 at dt 0.05 s).
case_warning_euler_only_when_the_growth_matters() {
    expect_no_warning spring --method euler --dt 0.01
    expect_warning "euler at dt 0.05 s" "stable at no step" "4.46-fold" -- spring --method euler --dt 0.05
}
case_warning_aim() {
    run aim --target 30,0 --method rk4 --dt 0.2 -o out.csv
    assert_contains "$OUT/stderr" "odesim: warning: rk4 at dt 0.2 s is unstable on this scene"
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
