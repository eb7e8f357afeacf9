#!/usr/bin/env bash
# Command-line tests of odesim: adaptive runs (--rtol with an embedded pair). Their summary keys and
# counts, rows at the accepted steps, the refusals of a method without b_hat and of the control's flags
# without --rtol, and a step below --dt-min. (harness.sh: the helpers and the command line.)
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

case_adaptive_spring_summary() {
    run spring --method dopri5 --rtol 1e-6 --damping 1 -o out.csv --summary s.json
    assert_rc 0
    py adaptive_summary "$RUN/out.csv" "$RUN/s.json" 7 1e-6 fsal
}
case_adaptive_cannon_lands() {
    run cannon --method tsitouras5 --rtol 1e-8 --atol 1e-10 --controller i -o out.csv --summary s.json
    assert_rc 0
    py adaptive_summary "$RUN/out.csv" "$RUN/s.json" 7 1e-8 fsal
}
case_adaptive_tighter_takes_more_steps() {
    run spring --method bogacki-shampine --rtol 1e-4 -q -o /dev/null --summary a.json
    assert_rc 0
    run spring --method bogacki-shampine --rtol 1e-7 -q -o /dev/null --summary b.json
    assert_rc 0
    py adaptive_tighter "$RUN/a.json" "$RUN/b.json"
}
case_adaptive_refuses_a_method_without_b_hat() {
    expect_usage_error "--rtol: 'rk4' has no embedded weights" "dopri5" -- cannon --method rk4 --rtol 1e-6 "${OUTS[@]}"
    # a fully implicit pair (two-stage Radau IIA with first-order weights beside): its stages are one system
    printf '[tableau]\nname = "radau-pair"\na = [["5/12", "-1/12"], ["3/4", "1/4"]]\nb = ["3/4", "1/4"]\nb_hat = ["1/2", "1/2"]\n' >"$IN/radau-pair.toml"
    expect_usage_error "--rtol: 'radau-pair (" "' is a fully implicit pair, which steps at a fixed dt only" "tr-bdf2" -- \
        spring --method "$IN/radau-pair.toml" --rtol 1e-6 "${OUTS[@]}"
}
# The diagonally implicit pair tr-bdf2 steps adaptive too, its stages solved one at a time: the summary's
# keys and counts on both scenes; on the heavy-drag cannon, L-stable, its steps pass every explicit pair's
# limit (dopri5's, measured by the same run's stable_dt_max_s) and stability limits nothing.
case_adaptive_diagonally_implicit_pair() {
    run spring --method tr-bdf2 --rtol 1e-6 --damping 1 -o out.csv --summary s.json
    assert_rc 0
    py adaptive_summary "$RUN/out.csv" "$RUN/s.json" 3 1e-6 no-fsal
    run cannon --method tr-bdf2 --rtol 1e-6 -o out.csv --summary s.json
    assert_rc 0
    py adaptive_summary "$RUN/out.csv" "$RUN/s.json" 3 1e-6 no-fsal
    run cannon --method dopri5 --rtol 1e-3 --drag 500 -q -o /dev/null --summary explicit.json
    assert_rc 0
    run cannon --method tr-bdf2 --rtol 1e-3 --drag 500 -o out.csv --summary s.json
    assert_rc 0
    py adaptive_past_explicit_limit "$RUN/s.json" "$RUN/explicit.json"
    run sweep spring --methods tr-bdf2,dopri5 --rtol 1e-5,1e-7 --no-timing
    assert_rc 0
    py adaptive_sweep "$OUT/stdout" "tr-bdf2:rtol=1e-05 tr-bdf2:rtol=1e-07 dopri5:rtol=1e-05 dopri5:rtol=1e-07"
}
case_adaptive_flags_need_rtol() {
    local flag
    for flag in "--atol 1e-6" "--controller i" "--dt-min 1e-3" "--dt-max 0.1"; do
        # shellcheck disable=SC2086 # the flag and its value
        expect_usage_error "${flag%% *} requires --rtol" -- spring --method dopri5 $flag "${OUTS[@]}"
    done
}
case_adaptive_step_below_dt_min() {
    run spring --method heun-euler --rtol 1e-10 --dt-min 1e-3 -o out.csv --summary s.json
    assert_rc 3
    assert_contains "$OUT/stderr" "odesim: diverged: the step fell below --dt-min 0.001 s"
}


# A sweep with both kinds of rows: the same columns, dt_s on fixed-step rows, rtol on adaptive ones.
case_adaptive_sweep_both_kinds() {
    run sweep spring --methods rk4,dopri5 --dt 0.1,0.01 --rtol 1e-4,1e-8 --no-timing
    assert_rc 0
    py adaptive_sweep "$OUT/stdout" "rk4:dt=0.1 rk4:dt=0.01 dopri5:dt=0.1 dopri5:dt=0.01 dopri5:rtol=0.0001 dopri5:rtol=1e-08"
}
# --methods all with tolerances only: every explicit pair of the library, at each tolerance.
case_adaptive_sweep_all_pairs() {
    run sweep cannon --tol-range 1e-8:1e-4:3 --no-timing
    assert_rc 0
    local expected="" m r
    for m in bogacki-shampine cash-karp dopri5 fehlberg45 heun-euler tsitouras5; do
        for r in 1e-08 1e-06 0.0001; do expected+="$m:rtol=$r "; done
    done
    py adaptive_sweep "$OUT/stdout" "$expected"
}
case_adaptive_sweep_refusals() {
    expect_usage_error "--methods: 'rk4' is not an explicit or diagonally implicit embedded pair" -- sweep spring --methods rk4,dopri5 --rtol 1e-6 -o out.csv
    expect_usage_error "--rtol: none of the methods is an explicit or diagonally implicit embedded pair" -- \
        sweep spring --methods euler,rk4 --dt 0.01 --rtol 1e-6 -o out.csv
    expect_usage_error "--atol, --controller" "with --rtol or --tol-range" -- sweep spring --atol 1e-6 -o out.csv
    expect_usage_error "--rtol: '0' has '0', which is not a tolerance in [1e-14, 1]" -- sweep spring --rtol 0 -o out.csv
}

# Tolerance proportionality (odesim order --tol-range): every explicit pair's max_abs error against rtol
# over 1e-10...1e-4, fitted over all seven tolerances, with a slope in [0.8, 1.2] recomputed from the
# sweep's rows at the same tolerances; each run's error within a factor 100 of rtol times the motion's
# scale. --atol 1e-14 so that rtol alone sets the step: at the tightest tolerance rtol·|y| is 5e-11 m on
# the cannon (scale 0.57 m) and 3e-10 m on the spring (3.3 m), far above it.
check_tolerance_proportionality() {
    local scene=$1 controller=$2
    shift 2
    load_methods
    run_to order.csv order "$scene" --tol-range 1e-10:1e-4:7 --atol 1e-14 --controller "$controller"
    assert_rc 0
    run_to sweep.csv sweep "$scene" --tol-range 1e-10:1e-4:7 --atol 1e-14 --controller "$controller" --no-timing
    assert_rc 0
    py tolerance_proportionality "$OUT/order.csv" "$OUT/sweep.csv" "$METHODS_CSV" 1e-10 1e-4 7 100 "$@"
}
# Left out of the slope's bound on the cannon (drag 50 kg/s on 2 kg: k = 25 1/s, a flight of 1.5 s) with
# the default PI controller, as measured: cash-karp's slope is 0.78 (its local slopes fall from 0.94 at
# 1e-10 to 0.57 at 1e-4: the loose runs err less than proportionally) and fehlberg45's 0.71 (it steps its
# fourth-order solution, so theory's slope is p/(p̂) = 4/5 = 0.8 at best). The other four: 0.88 (dopri5)
# to 1.00 (heun-euler). With the I controller the same two reach 0.85 and 0.83 (the next case): the PI
# controller's memory of the last error is what lowers the loose runs' errors.
case_adaptive_order_tolerance_proportional_cannon() {
    check_tolerance_proportionality cannon pi slope:cash-karp slope:fehlberg45
}
case_adaptive_order_tolerance_proportional_cannon_i() {
    check_tolerance_proportionality cannon i
}
# Left out of the factor's bound on the spring: fehlberg45, whose error grows against rtol as rtol
# shrinks (slope 0.81 < 1: 14 times rtol·scale at 1e-4, 180 at 1e-10; 490 with the I controller). Its
# slope, and every other pair's (1.00 to 1.07, the factor at most 21; with I 1.00 to 1.09, at most 47),
# hold.
case_adaptive_order_tolerance_proportional_spring() {
    check_tolerance_proportionality spring pi factor:fehlberg45
}

# Both kinds in one table: the fixed-step rows of every method named, then each pair's row against rtol.
case_adaptive_order_both_kinds() {
    run order spring --methods rk4,dopri5,bogacki-shampine --dt-range 0.001:0.1:8 --rtol 1e-5,1e-6,1e-7,1e-8
    assert_rc 0
    py order_both_kinds "$OUT/stdout" rk4,dopri5,bogacki-shampine dopri5,bogacki-shampine
}
# An --atol that sets the step at the tightest tolerances is said in the pair's note.
case_adaptive_order_atol_note() {
    run order spring --methods dopri5 --tol-range 1e-10:1e-6:5
    assert_rc 0
    assert_contains "$OUT/stdout" "--atol 1e-09 m is not below a tenth of rtol 1e-10 times the motion's scale"
    run order spring --methods dopri5 --tol-range 1e-10:1e-6:5 --atol 1e-13
    assert_rc 0
    assert_not_contains_ci "$OUT/stdout" "--atol"
}
case_adaptive_order_refusals() {
    expect_usage_error "--methods: 'rk4' is not an explicit or diagonally implicit embedded pair" -- order spring --methods rk4,dopri5 --rtol 1e-6 -o out.csv
    expect_usage_error "--rtol: none of the methods is an explicit or diagonally implicit embedded pair" -- \
        order spring --methods euler,rk4 --rtol 1e-6,1e-7,1e-8 -o out.csv
    expect_usage_error "--atol, --controller" "with --rtol or --tol-range" -- order spring --controller i -o out.csv
}

# Stability limits the step (analysis/verdict.hpp's AdaptiveSteps): on the cannon with heavy drag (500 kg/s
# on 2 kg: k = 250 1/s, dopri5 stable for dt <= 0.0132 s) at a loose tolerance the accepted steps settle at
# the limit, smoothly with the PI controller, oscillating about it with rejections with the I controller;
# the summary says so, and a run judged far (--warn-above 1e-9) gives that reason instead of its mean step's.
case_adaptive_stability_limited_heavy_drag() {
    run cannon --method dopri5 --rtol 1e-3 --drag 500 -o out.csv --summary s.json
    assert_rc 0
    py stability_limited "$RUN/out.csv" "$RUN/s.json" true smooth
    run cannon --method dopri5 --rtol 1e-3 --drag 500 --controller i -o out.csv --summary s.json
    assert_rc 0
    py stability_limited "$RUN/out.csv" "$RUN/s.json" true oscillates
    run cannon --method dopri5 --rtol 1e-3 --drag 500 --warn-above 1e-9 -o out.csv --summary s.json
    assert_rc 0
    [[ "$(py_json_value "$RUN/s.json" warning)" == "stability-limited" ]] || fail "warning: $(py_json_value "$RUN/s.json" warning)"
    assert_contains "$OUT/stderr" "--warn-above 1e-09 %); step limited by stability: the accepted steps average "
}
# At a tight tolerance on the same scene, and on the default cannon, accuracy sets the steps: most are far
# below the limit (the heavy-drag flight's tail still steps at it, a minority of its steps), and the reason
# of a far run is its mean step's, not stability.
case_adaptive_not_stability_limited_tight() {
    run cannon --method dopri5 --rtol 1e-10 --drag 500 -o out.csv --summary s.json
    assert_rc 0
    py stability_limited "$RUN/out.csv" "$RUN/s.json" false small
    run cannon --method dopri5 --rtol 1e-8 --warn-above 1e-9 -o out.csv --summary s.json
    assert_rc 0
    py stability_limited "$RUN/out.csv" "$RUN/s.json" false small
    [[ "$(py_json_value "$RUN/s.json" warning)" == "under-resolved" ]] || fail "warning: $(py_json_value "$RUN/s.json" warning)"
    assert_not_contains_ci "$OUT/stderr" "limited by stability"
}

# --output-dt: rows at fixed times, interpolated between the accepted steps; against the closed form
# within the run's own errors and the interpolation's remainder (checks.py computes both), at every
# decimal multiple of T and the run's end.
case_adaptive_output_dt_spring() {
    local rtol every
    for rtol in 1e-4 1e-7 1e-10; do
        run spring --method dopri5 --rtol "$rtol" --exact --no-timing -o accepted.csv --summary s.json
        assert_rc 0
        for every in 0.15 0.5; do # the end, 20 s, between multiples and at one
            run spring --method dopri5 --rtol "$rtol" --exact --no-timing --output-dt "$every" -o timed.csv --summary t.json
            assert_rc 0
            cmp -s "$RUN/s.json" "$RUN/t.json" || fail "--output-dt changed the run's summary, not only its rows"
            py output_dt_spring "$RUN/accepted.csv" "$RUN/timed.csv" "$RUN/t.json" "$every"
        done
    done
}
case_adaptive_output_dt_cannon_lands() {
    run cannon --method tsitouras5 --rtol 1e-8 --exact -o accepted.csv --no-timing -q
    assert_rc 0
    run cannon --method tsitouras5 --rtol 1e-8 --exact --output-dt 0.1 -o timed.csv --no-timing -q
    assert_rc 0
    py output_dt_cannon "$RUN/accepted.csv" "$RUN/timed.csv" 0.1
}
case_adaptive_output_dt_refusals() {
    expect_usage_error "--output-dt: 0.5 s interpolates rows between an adaptive run's accepted steps; allowed: with --rtol" -- \
        spring --method dopri5 --output-dt 0.5 "${OUTS[@]}"
    expect_usage_error "--output-dt: '0' is out of range; allowed: a finite number in (0," -- \
        spring --method dopri5 --rtol 1e-6 --output-dt 0 "${OUTS[@]}"
    expect_usage_error "--output-dt: '-0.1' is out of range" -- spring --method dopri5 --rtol 1e-6 --output-dt -0.1 "${OUTS[@]}"
    expect_usage_error "--output-dt: 0.001 s gives 2e+04 rows over the run's 20 s; allowed: at most --max-steps 1000 rows" -- \
        spring --method dopri5 --rtol 1e-6 --output-dt 1e-3 --max-steps 1000 "${OUTS[@]}"
}

harness_main "$@"
