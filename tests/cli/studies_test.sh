#!/usr/bin/env bash
# Command-line tests of odesim: the studies: sweep (error and cost per method and step), order (the
# convergence order recovered), timing, and stability (largest stable step; |R(z)| on a grid). The methods
# a study covers are taken from `odesim methods`, not listed here.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (studies_test.sh --list | studies_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

SWEEP_COMMON="scene,method,dt_s,steps,rhs_evals,status,mean_rel_error_pct,max_abs_error_m,rms_error_m,final_error_m,predicted_max_abs_error_m,predicted_final_error_m,motion_scale_m,error_of_scale_pct,warning,ns_per_step,ns_per_sim_s"

# ---------------------------------------------------------------------------------------------------------
# sweep

case_sweep_cannon_columns() {
    run sweep cannon --config "$SCENARIOS/cannon-drag-free.toml" --methods euler,midpoint,rk4 --dt 0.01,0.05,0.1
    assert_rc 0
    check_table "$OUT/stdout" "$SWEEP_COMMON,impact_error_m,mass_kg,powder_kg,force_per_kg_n,contact_time_s,azimuth_deg,elevation_deg,drag_kg_per_s,gravity_mps2,rtol,note" 9
    py sweep_cannon_columns "$OUT/stdout"
}

# --methods all: every method of `odesim methods`, each at the 5 steps of the range.
case_sweep_spring_range() {
    load_methods
    run sweep spring --methods all --dt-range 0.001:0.1:5
    assert_rc 0
    check_table "$OUT/stdout" "$SWEEP_COMMON,energy_error_rel,mass_kg,k_n_per_m,damping_kg_per_s,gravity_mps2,y0_m,v0_mps,duration_s,rtol,note" $((5 * ${#METHODS[@]}))
    py sweep_spring_range "$OUT/stdout" "$METHODS_CSV"
}

# One spelling with the runs: --method NAME (a list of one) and -q; steps in the order given.
case_sweep_method_quiet_steps_in_order() {
    run sweep spring --method rk4 -q --dt 0.1,0.01,0.05
    assert_rc 0
    assert_empty "$OUT/stderr"
    check_table "$OUT/stdout" "$SWEEP_COMMON,energy_error_rel,mass_kg,k_n_per_m,damping_kg_per_s,gravity_mps2,y0_m,v0_mps,duration_s,rtol,note" 3
    py column_values "$OUT/stdout" method rk4,rk4,rk4
    py column_values "$OUT/stdout" dt_s 0.1,0.01,0.05
}

# ---------------------------------------------------------------------------------------------------------
# order

# check_order SCENE: the order study (all methods by default) recovers every method's declared order
# (max_abs norm) on the default scene.
check_order() {
    load_methods
    run order "$1"
    assert_rc 0
    py order_study "$OUT/stdout" "$METHODS_CSV"
}
case_order_cannon() { check_order cannon; }
case_order_spring() { check_order spring; }

case_order_refuses_exact_methods() {
    # drag-free, RK4 is exact: only round-off is left, and the study says so instead of fitting it
    run order cannon --drag 0 --methods rk4
    assert_rc 0
    assert_contains "$OUT/stdout" "rk4,max_abs,4,,,,,0,,,,0,"
    assert_contains "$OUT/stdout" ",no asymptotic range"
}

# RK4 on the spring down to dt 1e-5 s (2·10⁶ steps): plainly, the error stops falling where the round-off
# of the steps' sum meets the truncation; --compensated moves that floor to smaller steps and errors.
case_order_round_off_floor() {
    local flags=(order spring --methods rk4 --dt-range 1e-5:0.1:17)
    run "${flags[@]}" -o plain.csv
    assert_rc 0
    run "${flags[@]}" --compensated -o kahan.csv
    assert_rc 0
    py order_floors "$RUN/plain.csv" "$RUN/kahan.csv"
}

# ---------------------------------------------------------------------------------------------------------
# drift

DRIFT_HEADER="scene,method,dt_s,periods,steps,status,energy_drift_per_period,theory_energy_drift_per_period,energy_oscillation,theory_energy_oscillation,energy_error_max_rel,phase_error_per_period_rad,theory_phase_error_per_period_rad,mass_kg,k_n_per_m,damping_kg_per_s,gravity_mps2,y0_m,v0_mps,duration_s"

# Every built-in method's row; the measured drift and phase within 5 % of theory where theory's are
# resolvable, the symplectic methods' energy bounded (no drift, their band's half-range as theory says).
case_drift_columns() {
    load_methods
    run drift spring --periods 2000 --series series.csv
    assert_rc 0
    check_table "$OUT/stdout" "$DRIFT_HEADER" "${#METHODS[@]}"
    py drift_rows "$OUT/stdout"
    py drift_series "$RUN/series.csv"
}

case_drift_refusals() {
    expect_usage_error "--periods" "'0'" -- drift spring --periods 0
    expect_usage_error "--damping: 2 kg/s; allowed: 0" -- drift spring --damping 2
    expect_usage_error "--duration: 5 s" -- drift spring --duration 5
    expect_usage_error "--duration: 20 s" -- drift spring --duration 20 # the default: given, still refused
    expect_usage_error "'cannon': not a subcommand of odesim drift; allowed: spring" -- drift cannon
    expect_usage_error "--periods: 100000 periods" "at most --max-steps 1000" -- drift spring --periods 100000 --max-steps 1000
}

# ---------------------------------------------------------------------------------------------------------
# timing

case_timing_columns() {
    run timing spring --methods euler,rk4 --steps 500 --dt 0.02,0.05,0.5 --min-time-ms 1
    assert_rc 0
    check_table "$OUT/stdout" "scene,method,dt_s,steps,rhs_evals_per_step,repeats,min_us,median_us,max_us,ns_per_step,status,error_of_scale_pct,warning,mass_kg,k_n_per_m,damping_kg_per_s,gravity_mps2,y0_m,v0_mps,duration_s" 6
    py timing_columns "$OUT/stdout"
}

# ---------------------------------------------------------------------------------------------------------
# stability

# The spring of spring-5kg.toml is undamped: its eigenvalues are ±iω, and each method's theory follows
# from |R(iy)| on the imaginary axis, which `stability --region` prints for the methods it accepts (those
# with a stability function R(z)); the symplectic (partitioned) methods it refuses, and they are stable
# up to a finite step. checks.py's stability_spring has the rules.
case_stability_spring() {
    load_methods
    run_to stability.csv stability spring --config "$SCENARIOS/spring-5kg.toml"
    assert_rc 0
    check_table "$OUT/stability.csv" "scene,method,theory,theory_dt_max_s,measured_dt_max_s,criterion,horizon_s,note,warning,mass_kg,k_n_per_m,damping_kg_per_s,gravity_mps2,y0_m,v0_mps,duration_s" "${#METHODS[@]}"
    mkdir "$OUT/regions" || fail "cannot create $OUT/regions"
    local m
    for m in "${METHODS[@]}"; do
        run stability --region "$m" --re -1:0:2 --im 0:4:401 -o "$OUT/regions/$m.csv"
        if [[ "$RC" != 0 ]]; then
            assert_rc 2
            assert_contains "$OUT/stderr" "no stability function R(z)"
            continue
        fi
        run stability --region "$m" --re -1:0:2 --im 0:1e8:2000 -o "$OUT/regions/$m-far.csv"
        assert_rc 0
    done
    py stability_spring "$OUT/stability.csv" "$METHODS_CSV" "$OUT/regions"
}

case_stability_region() {
    run stability --region rk4 --re -3:1:5 --im -3:3:7
    assert_rc 0
    check_table "$OUT/stdout" "method,re,im,abs_r" 35
    py stability_region_rk4 "$OUT/stdout"
}

# stability --map: the header, one row per z (Im slowest), no theory for a partitioned method; Verlet is
# bounded on the imaginary axis below 2 and not above it; RK4's rows carry |R(z)|.
case_stability_map_verlet_and_rk4() {
    run stability --map verlet --re -1:0:3 --im 0:3:4 --steps 200
    assert_rc 0
    check_table "$OUT/stdout" "method,re,im,bounded,growth_per_step,theory_abs_r" 12
    py column_values "$OUT/stdout" im 0,0,0,1,1,1,2,2,2,3,3,3
    py column_empty "$OUT/stdout" theory_abs_r
    [[ $(awk -F, '$2 == 0 && ($3 == 1 || $3 == 3) { print $4 }' "$OUT/stdout" | paste -sd,) == "true,false" ]] ||
        fail "verlet on the imaginary axis: bounded at Im z = 1, unbounded at 3"
    run stability --map rk4 --re -3:0:4 --im 0:2:3 --steps 200
    assert_rc 0
    check_table "$OUT/stdout" "method,re,im,bounded,growth_per_step,theory_abs_r" 12
    [[ $(awk -F, 'NR > 1 && $6 == "" { n++ } END { print n + 0 }' "$OUT/stdout") == 0 ]] || fail "rk4 rows without |R(z)|"
}

# No study accepts a flag it would not use. The sweep uses --target: miss, hit and radius columns, so that a
# --hit-radius list gives rows that differ; the studies of errors and limits refuse it (also from a scenario
# file) and do not list it; those that time nothing refuse --no-timing, and all but the sweep -q.
case_studies_use_or_refuse_their_flags() {
    run sweep cannon --target 0.5,0 --hit-radius 0.05,1 --method rk4 --dt 0.01 --no-timing
    assert_rc 0
    py sweep_hits "$OUT/stdout" "0.05=false,1=true"
    local study
    for study in order stability timing; do
        run "$study" cannon --target 0.5,0
        assert_rc 2
        assert_contains "$OUT/stderr" "odesim: error: --target: the $study study reports errors, not a miss"
        printf '[cannon]\ntarget = "1,2"\n' >"$RUN/aimed.toml"
        run "$study" cannon --config aimed.toml
        assert_rc 2
        assert_contains "$OUT/stderr" "odesim: error: --target: the $study study reports errors, not a miss"
        rm "$RUN/aimed.toml"
        run "$study" cannon --help
        ! grep -qE -- "--(target|hit-radius)" "$OUT/stdout" || fail "$study cannon --help lists --target"
    done
    for study in order stability; do
        for flag in --no-timing -q; do
            run "$study" spring "$flag"
            assert_rc 2
            assert_contains "$OUT/stderr" "odesim: error: $flag: not a flag of odesim $study spring"
        done
    done
    run timing spring -q
    assert_rc 2
}

# The stability study's warning: a measured limit that theory does not predict. Every built-in and library
# method agrees with its theory within 5 % on both scenes, but dopri5 on the undamped spring, whose growth
# just past theory's limit is too slow for the criterion to see.
case_stability_warning_where_measured_and_theory_differ() {
    load_methods
    local all
    all=$(tail -n +2 "$METHODS_CSV" | cut -d, -f1 | paste -sd,)
    run stability cannon --methods "$all"
    assert_rc 0
    py column_values_where "$OUT/stdout" warning ""
    run stability spring --methods "$all"
    assert_rc 0
    # Just past their imaginary-axis limits, dopri5's and Tsitouras's |R(iy)| exceed 1 by 2.6e-4 a step:
    # too little for 20,000 steps to show, which the study says.
    py column_values_where "$OUT/stdout" warning \
        "dopri5=measured 1.19 x theory: weakly unstable there,tsitouras5=measured 2.28 x theory: weakly unstable there"
}

harness_main "$@"
