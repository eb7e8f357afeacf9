#!/usr/bin/env bash
# Command-line tests of odesim: invalid numbers. Every numeric flag of every subcommand, tried with each
# kind of value that is invalid for it, and a few other spellings and steps that do not fit the run: exit 2,
# one "odesim: error: ..." line on stderr naming the flag and the value, nothing on stdout, no file written.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (bad_number_test.sh --list | bad_number_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# expect_bad_value FLAG VALUE -- ARGS...: `odesim ARGS... FLAG VALUE` is a usage error whose message names
# the flag ("FLAG:") and quotes the value ('VALUE').
expect_bad_value() {
    local flag=$1 value=$2
    [[ "${3:-}" == "--" ]] || fail "expect_bad_value FLAG VALUE -- ARGS..."
    shift 3
    expect_usage_error "$flag:" "'$value'" -- "$@" "$flag" "$value"
}

# ---------------------------------------------------------------------------------------------------------
# Every numeric flag of every subcommand, from its --help (the flag tables that declare them): each is tried
# with the kinds of value its interval refuses — abc, "", nan; for a number also inf, -inf, 1e999, one below
# its interval and one above it, and 0 where 0 is outside; for a whole number also 1.5, 1e3, 20 digits, 0
# and -1 where below its minimum, and one over its maximum (checks.py's bad_values). A flag added to a table
# is tried with no edit here.
bad_numbers() { py bad_numbers_walk "$ODESIM" "$RUN" "$*"; }
case_bad_numbers_cannon() { bad_numbers cannon; }
case_bad_numbers_spring() { bad_numbers spring; }
case_bad_numbers_sweep_cannon() { bad_numbers sweep cannon; }
case_bad_numbers_sweep_spring() { bad_numbers sweep spring; }
case_bad_numbers_order_cannon() { bad_numbers order cannon; }
case_bad_numbers_order_spring() { bad_numbers order spring; }
case_bad_numbers_timing_cannon() { bad_numbers timing cannon; }
case_bad_numbers_timing_spring() { bad_numbers timing spring; }
case_bad_numbers_stability_cannon() { bad_numbers stability cannon; }
case_bad_numbers_stability_spring() { bad_numbers stability spring; }
case_bad_numbers_drift_spring() { bad_numbers drift spring; }
case_bad_numbers_stability() { bad_numbers stability; }
case_bad_numbers_aim() { bad_numbers aim; }
# The bad-number walks cover the subcommands that the flag walks cover (help_test.sh checks those against
# odesim's own tree), methods aside: it takes no number.
case_bad_numbers_cover_every_subcommand() {
    local walked flagged
    walked=$(declare -F | awk '$3 ~ /^case_bad_numbers_/ && $3 != "case_bad_numbers_cover_every_subcommand" { sub("case_bad_numbers_", "", $3); print $3 }' | sort | tr '\n' ' ')
    flagged=$(grep -oE '^case_flags_used_[a-z_]+' "$CLI_TEST_DIR/help_test.sh" | sed 's/case_flags_used_//' | grep -vx methods | sort | tr '\n' ' ')
    [[ "$walked" == "$flagged" ]] || fail "bad-number walks for '$walked', flag walks for '$flagged'"
}

# ---------------------------------------------------------------------------------------------------------
# A few spellings the walks above miss.
case_bad_dt_nan_upper() { expect_usage_error --dt NaN -- cannon --dt NaN "${OUTS[@]}"; }
case_bad_dt_infinity() { expect_usage_error --dt Infinity -- spring --dt Infinity "${OUTS[@]}"; }
case_bad_dt_hex() { expect_usage_error --dt 0x1p-4 -- spring --dt 0x1p-4 "${OUTS[@]}"; }
case_bad_dt_trailing_unit() { expect_usage_error --dt 0.01s -- cannon --dt 0.01s "${OUTS[@]}"; }
case_bad_dt_space() { expect_usage_error --dt "' 0.01'" -- cannon --dt " 0.01" "${OUTS[@]}"; }
case_bad_elevation_91() { expect_usage_error --elevation 91 -- cannon --elevation 91 "${OUTS[@]}"; }
case_bad_mass_missing_value() { expect_usage_error --mass -- cannon "${OUTS[@]}" --mass; }
case_bad_mass_twice() { expect_usage_error --mass -- cannon --mass 1 --mass 2 "${OUTS[@]}"; }
case_bad_timing_min_time_ms_huge() { expect_usage_error --min-time-ms 1e6 -- timing cannon --min-time-ms 1e6 -o out.csv; }
case_bad_timing_steps_over_max_steps() { expect_usage_error --steps 1000 --max-steps -- timing cannon --steps 1000 --max-steps 10 -o out.csv; }
case_bad_timing_steps_huge() { expect_usage_error --steps 200000000 -- timing cannon --steps 200000000 -o out.csv; }

# ---------------------------------------------------------------------------------------------------------
# Steps against the run: longer than it, or more of them than --max-steps.
case_bad_spring_dt_longer_than_duration() { expect_usage_error --dt 30 "--duration 20" -- spring --dt 30 "${OUTS[@]}"; }
case_bad_cannon_dt_longer_than_flight() { expect_usage_error --dt 5 flight -- cannon --dt 5 "${OUTS[@]}"; }
case_bad_aim_dt_longer_than_flight() { expect_usage_error --dt 5 flight -- aim --target 100,0 --dt 5 -o out.csv; }
case_bad_max_steps_cannon() { expect_usage_error --max-steps 10 -- cannon --max-steps 10 "${OUTS[@]}"; }
case_bad_max_steps_spring() { expect_usage_error --max-steps 10 -- spring --max-steps 10 "${OUTS[@]}"; }
case_bad_max_steps_default() { expect_usage_error --max-steps 1000000000 -- spring --dt 1e-9 "${OUTS[@]}"; }
# (A sweep keeps such a step as a refused row: grid_test.sh.)
case_bad_max_steps_order() { expect_usage_error --max-steps 100 -- order cannon --dt 0.001,0.01 --max-steps 100 -o out.csv; }
case_bad_max_steps_aim() { expect_usage_error --max-steps 100 -- aim --target 100,0 --dt 0.001 --max-steps 100 -o out.csv; }

harness_main "$@"
