#!/usr/bin/env bash
# Command-line tests of odesim: invalid input other than numbers: unknown or misspelt names (methods,
# flags, subcommands, summary paths), malformed lists and ranges, missing arguments: exit 2, one
# "odesim: error: ..." line on stderr naming the flag and the value, nothing on stdout, no file written.
# (Invalid numbers are in bad_number_test.sh, invalid config files in config_test.sh.)
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (bad_input_test.sh --list | bad_input_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# ---------------------------------------------------------------------------------------------------------
# Names: methods, flags, subcommands, summary paths.
case_bad_method_unknown() { expect_usage_error --method foo -- cannon --method foo "${OUTS[@]}"; }
case_bad_method_empty() { expect_usage_error --method "''" -- spring --method "" "${OUTS[@]}"; }
case_bad_method_case() { expect_usage_error --method RK4 -- spring --method RK4 "${OUTS[@]}"; }
case_bad_aim_method_unknown() { expect_usage_error --method foo -- aim --target 100,0 --method foo -o out.csv; }
# --compensated needs a tableau whose increments it sums: the partitioned methods are refused, named.
case_bad_compensated_partitioned() { expect_usage_error "--compensated: --method verlet is partitioned" -- spring --method verlet --compensated "${OUTS[@]}"; }
case_bad_compensated_partitioned_study() { expect_usage_error "--compensated: --methods symplectic-euler, verlet are partitioned" -- order spring --compensated -o out.csv; }
# ... and the adaptive steps sum their increments plainly: --compensated with --rtol is refused.
case_bad_compensated_adaptive() { expect_usage_error "--compensated: the adaptive steps of --rtol" -- spring --method dopri5 --rtol 1e-6 --compensated "${OUTS[@]}"; }
case_bad_compensated_adaptive_sweep() { expect_usage_error "--compensated: the adaptive steps of --rtol" -- sweep spring --methods dopri5 --rtol 1e-6 --compensated -o out.csv; }
case_bad_flag_unknown() { expect_usage_error --bogus -- cannon --bogus "${OUTS[@]}"; }
case_bad_flag_unknown_study() { expect_usage_error --bogus -- sweep spring --bogus -o out.csv; }
case_bad_flag_of_other_scene() { expect_usage_error --k -- cannon --k 3 "${OUTS[@]}"; }
case_bad_flag_single_dash() { expect_usage_error -mass -- cannon -mass 2 "${OUTS[@]}"; }
case_bad_subcommand_unknown() { expect_usage_error bogus "allowed: cannon, spring, sweep, order, timing, stability, drift, aim, methods" -- bogus "${OUTS[@]}"; }
# Bare odesim: the error line, then every subcommand with its description, a line each, and its help's hint.
case_bad_subcommand_missing() {
    run
    assert_rc 2
    assert_empty "$OUT/stdout"
    [[ $(head -n 1 "$OUT/stderr") == "odesim: error: a subcommand is required; allowed:" ]] ||
        fail "first line: $(head -n 1 "$OUT/stderr")"
    local sub
    for sub in cannon spring sweep order timing stability drift aim methods; do
        grep -qE "^  $sub +[a-z]" "$OUT/stderr" || fail "no line for $sub: $(cat "$OUT/stderr")"
    done
    [[ $(tail -n 1 "$OUT/stderr") == "(see odesim --help)" ]] || fail "last line: $(tail -n 1 "$OUT/stderr")"
    assert_run_dir_empty
}
case_bad_subcommand_scene_unknown() { expect_usage_error moon -- sweep moon -o out.csv; }
# Mistakes of form: odesim's own words (the nearest name when one is close), the command's own help.
case_bad_flag_misspelt() { expect_usage_error "--metod: not a flag of odesim cannon" "did you mean --method?" "(see odesim cannon --help)" -- cannon --metod rk4 "${OUTS[@]}"; }
case_bad_flag_misspelt_study() { expect_usage_error "--mehtods: not a flag of odesim sweep spring" "did you mean --methods?" "(see odesim sweep spring --help)" -- sweep spring --mehtods rk4 -o out.csv; }
case_bad_flag_dash_missing() { expect_usage_error "-mass: not a flag" "did you mean --mass?" -- cannon -mass 2 "${OUTS[@]}"; }
case_bad_subcommand_misspelt() { expect_usage_error "'canon': not a subcommand of odesim" "did you mean cannon?" "(see odesim --help)" -- canon "${OUTS[@]}"; }
case_bad_scene_misspelt() { expect_usage_error "'sprign': not a subcommand of odesim order" "did you mean spring?" "(see odesim order --help)" -- order sprign -o out.csv; }
case_bad_flag_twice() { expect_usage_error "--dt: given twice (--dt 0.01, then --dt=0.02)" "(see odesim cannon --help)" -- cannon --dt 0.01 --dt=0.02 "${OUTS[@]}"; }
case_bad_switch_twice() { expect_usage_error "-q: given twice" -- spring -q -q "${OUTS[@]}"; }
case_bad_flag_no_value_at_end() { expect_usage_error "--drag: no value; allowed: a finite number in [0, 1000000]" "(see odesim cannon --help)" -- cannon "${OUTS[@]}" --drag; }
case_bad_flag_no_value_before_flag() { expect_usage_error "--drag: no value" -- cannon --drag --dt 0.1 "${OUTS[@]}"; }
case_bad_short_flag_no_value() { expect_usage_error "-o: no value" -- cannon --summary s.json -qo; }
case_bad_extra_argument() { expect_usage_error "'extra': not an argument odesim cannon takes" "(see odesim cannon --help)" -- cannon extra "${OUTS[@]}"; }
case_bad_argument_after_dashes() { expect_usage_error "'x': odesim spring takes no argument after --" -- spring "${OUTS[@]}" -- x; }
case_bad_region_grid_without_region() { expect_usage_error "--re requires --region or --map" "(see odesim stability --help)" -- stability --re -1:1:5 -o out.csv; }
case_bad_hit_radius_without_target() { expect_usage_error "--hit-radius requires --target" "(see odesim cannon --help)" -- cannon --hit-radius 2 "${OUTS[@]}"; }
case_bad_method_and_methods() { expect_usage_error "--methods excludes --method" -- sweep cannon --method rk4 --methods euler -o out.csv; }
case_bad_method_list_for_method() { expect_usage_error "--method: 'rk4,euler' is a list (--methods takes a list)" -- order spring --method rk4,euler -o out.csv; }
case_bad_summary_extension() { expect_usage_error --summary x.txt -- cannon -o out.csv --summary x.txt; }
case_bad_summary_empty() { expect_usage_error --summary "''" -- cannon -o out.csv --summary ""; }
case_bad_solve_unknown() { expect_usage_error --solve -- aim --target 1,1 --solve azimuth -o out.csv; }
case_bad_arc_unknown() { expect_usage_error --arc -- aim --target 1,1 --arc middle -o out.csv; }
case_bad_aim_target_missing() { expect_usage_error --target -- aim -o out.csv; }

# ---------------------------------------------------------------------------------------------------------
# Lists and ranges: --target, --methods, --dt, --dt-range, --re/--im.
case_bad_target_one_number() { expect_usage_error --target "'1'" -- cannon --target 1 "${OUTS[@]}"; }
case_bad_target_three_numbers() { expect_usage_error --target 1,2,3 -- cannon --target 1,2,3 "${OUTS[@]}"; }
case_bad_target_not_numbers() { expect_usage_error --target a,b -- cannon --target a,b "${OUTS[@]}"; }
case_bad_target_empty() { expect_usage_error --target "''" -- cannon --target "" "${OUTS[@]}"; }
case_bad_target_empty_item() { expect_usage_error --target "',5'" -- aim --target ,5 -o out.csv; }
case_bad_target_nan() { expect_usage_error --target nan,1 -- aim --target nan,1 -o out.csv; }
case_bad_target_inf() { expect_usage_error --target 1,-inf -- aim --target 1,-inf -o out.csv; }
case_bad_target_huge() { expect_usage_error --target 1e300,0 -- aim --target 1e300,0 -o out.csv; }
case_bad_methods_duplicated() { expect_usage_error --methods rk4,rk4 twice -- sweep cannon --methods rk4,rk4 -o out.csv; }
case_bad_methods_unknown() { expect_usage_error --methods rk5 -- order spring --methods euler,rk5 -o out.csv; }
case_bad_methods_empty() { expect_usage_error --methods "''" -- sweep spring --methods "" -o out.csv; }
case_bad_methods_empty_item() { expect_usage_error --methods euler,,rk4 -- timing spring --methods euler,,rk4 -o out.csv; }
case_bad_methods_trailing_comma() { expect_usage_error --methods rk4, -- stability spring --methods rk4, -o out.csv; }
case_bad_dt_list_empty() { expect_usage_error --dt "''" -- sweep cannon --dt "" -o out.csv; }
case_bad_dt_list_empty_item() { expect_usage_error --dt 0.1,,0.2 -- sweep cannon --dt 0.1,,0.2 -o out.csv; }
case_bad_dt_list_duplicated() { expect_usage_error --dt twice -- timing spring --dt 0.1,0.1 -o out.csv; }
case_bad_dt_list_duplicated_apart() { expect_usage_error --dt "lists '0.1' twice" -- sweep spring --dt 0.1,0.05,0.1 -o out.csv; }
case_bad_dt_list_negative() { expect_usage_error --dt -0.1 -- sweep spring --dt 0.1,-0.1 -o out.csv; }
case_bad_dt_list_nan() { expect_usage_error --dt nan -- order cannon --dt 0.001,nan -o out.csv; }
case_bad_dt_list_huge() { expect_usage_error --dt 1e300 -- sweep spring --dt 0.1,1e300 -o out.csv; }
case_bad_dt_list_semicolons() { expect_usage_error --dt "0.1;0.2" -- sweep cannon --dt "0.1;0.2" -o out.csv; }
# (A sweep keeps such a step as a refused row: grid_test.sh.)
case_bad_dt_list_longer_than_duration() { expect_usage_error --dt 30 -- order spring --dt 0.1,30 -o out.csv; }
case_bad_dt_range_reversed() { expect_usage_error --dt-range 0.1:0.01:5 "LO < HI" -- sweep cannon --dt-range 0.1:0.01:5 -o out.csv; }
case_bad_dt_range_two_fields() { expect_usage_error --dt-range 0.01:0.1 -- order cannon --dt-range 0.01:0.1 -o out.csv; }
case_bad_dt_range_empty() { expect_usage_error --dt-range "''" -- order cannon --dt-range "" -o out.csv; }
case_bad_dt_range_zero_lo() { expect_usage_error --dt-range 0:0.1:4 -- sweep spring --dt-range 0:0.1:4 -o out.csv; }
case_bad_dt_range_one_point() { expect_usage_error --dt-range 0.01:0.1:1 -- sweep spring --dt-range 0.01:0.1:1 -o out.csv; }
case_bad_dt_range_too_many() { expect_usage_error --dt-range 0.001:0.1:100000 -- sweep spring --dt-range 0.001:0.1:100000 -o out.csv; }
case_bad_dt_range_fraction_n() { expect_usage_error --dt-range 0.001:0.1:2.5 -- sweep spring --dt-range 0.001:0.1:2.5 -o out.csv; }
case_bad_dt_range_nan() { expect_usage_error --dt-range nan:0.1:3 -- order spring --dt-range nan:0.1:3 -o out.csv; }
case_bad_dt_range_huge_hi() { expect_usage_error --dt-range 0.1:1e300:3 -- order spring --dt-range 0.1:1e300:3 -o out.csv; }
case_bad_dt_and_dt_range() { expect_usage_error --dt -- sweep spring --dt 0.1 --dt-range 0.01:0.1:3 -o out.csv; }
# Every partitioned method (the symplectic ones of `odesim methods`) has no stability function R(z).
case_bad_region_partitioned() {
    load_methods
    [[ ${#PARTITIONED[@]} -gt 0 ]] || fail "odesim methods lists no symplectic (partitioned) method"
    local m
    for m in "${PARTITIONED[@]}"; do
        expect_usage_error --region "$m" -- stability --region "$m" -o out.csv
    done
}
case_bad_region_unknown() { expect_usage_error --region foo -- stability --region foo -o out.csv; }
case_bad_region_grid_reversed() { expect_usage_error --re 1:-1:5 -- stability --region rk4 --re 1:-1:5 -o out.csv; }
case_bad_region_grid_too_fine() { expect_usage_error --im -1:1:5000 -- stability --region rk4 --im -1:1:5000 -o out.csv; }
case_bad_region_grid_inf() { expect_usage_error --re -inf:1:5 -- stability --region rk4 --re -inf:1:5 -o out.csv; }
case_bad_stability_nothing() { expect_usage_error stability -- stability; }
case_bad_study_without_scene() { expect_usage_error -- sweep --methods all; }

harness_main "$@"
