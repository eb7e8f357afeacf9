#!/usr/bin/env bash
# Command-line tests of odesim: --config scenario files. Every file of scenarios/ runs, its values apply,
# flags on the command line override them wherever --config stands, and broken or mismatched config files
# are usage errors (cases bad_config_*). Each case_<name> is one CTest test, cli.<name>; harness.sh has the
# helpers and the command line (config_test.sh --list | config_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# ---------------------------------------------------------------------------------------------------------
# Scenarios

case_scenarios_all_run() {
    local f name sub count=0
    for f in "$SCENARIOS"/*.toml; do
        [[ -e "$f" ]] || continue
        name=$(basename "$f")
        case "$name" in
        cannon-*) sub=cannon ;;
        spring-*) sub=spring ;;
        *) fail "scenario $name is neither cannon-*.toml nor spring-*.toml" ;;
        esac
        rm -f "$RUN/s.json"
        run "$sub" --config "$f" -q --summary s.json
        assert_rc 0
        assert_empty "$OUT/stderr"
        py scenario_run "$OUT/stdout" "$RUN/s.json" "$sub"
        count=$((count + 1))
    done
    [[ $count -ge 6 ]] || fail "only $count scenarios found in $SCENARIOS"
}

case_scenario_values_applied() {
    run cannon --config "$SCENARIOS/cannon-light-drag.toml" -q --summary s.json
    assert_rc 0
    py scenario_values_cannon_light_drag "$RUN/s.json"
    run spring --config "$SCENARIOS/spring-10kg.toml" -q --summary s.json
    assert_rc 0
    py scenario_values_spring_10kg "$RUN/s.json"
}

# --config NAME: a bare name reads NAME.toml from the scenarios next to the binary (the build tree's copy of
# scenarios/; installed, PREFIX/share/odesim/scenarios, which tests/install checks), exactly as the path.
case_scenario_by_name() {
    local f name sub
    for f in "$SCENARIOS"/*.toml; do
        name=${f##*/}
        name=${name%.toml}
        sub=${name%%-*}
        run_to by-path.csv "$sub" --config "$f" -q
        assert_rc 0
        run_to by-name.csv "$sub" --config "$name" -q
        assert_rc 0
        assert_empty "$OUT/stderr"
        cmp -s "$OUT/by-path.csv" "$OUT/by-name.csv" || fail "--config $name and --config $f differ"
    done
}
case_bad_config_unknown_name() {
    expect_usage_error --config "no scenario named 'cannon-nope'" cannon-default cannon-drag-free spring-5kg \
        -- cannon --config cannon-nope "${OUTS[@]}"
}

# check_override ARGS...: cannon-drag-free.toml with --mass 4, wherever the two stand in ARGS.
check_override() {
    run "$@" -q --summary s.json
    assert_rc 0
    py config_override "$RUN/s.json"
}
case_config_override_after() { check_override cannon --config "$SCENARIOS/cannon-drag-free.toml" --mass 4; }
case_config_override_before_flag() { check_override cannon --mass 4 --config "$SCENARIOS/cannon-drag-free.toml"; }
case_config_override_before_subcommand() { check_override --config "$SCENARIOS/cannon-drag-free.toml" cannon --mass 4; }

# ---------------------------------------------------------------------------------------------------------
# Config errors: exit 2, one line on stderr naming the file (and the key or flag), no stdout, no files.

case_bad_config_missing_file() {
    expect_usage_error --config nofile.toml -- cannon --config "$IN/nofile.toml" "${OUTS[@]}"
}

case_bad_config_unknown_key() {
    printf '[cannon]\nmass = 2\nfoo = 3\n' >"$IN/unknown.toml"
    expect_usage_error --config foo unknown.toml -- cannon --config "$IN/unknown.toml" "${OUTS[@]}"
}

# A flag that means nothing without another is refused from a file too; given with it, it runs.
case_bad_config_hit_radius_without_target() {
    printf '[cannon]\nhit-radius = 2\n' >"$IN/radius.toml"
    expect_usage_error "radius.toml' sets --hit-radius without --target" -- cannon --config "$IN/radius.toml" "${OUTS[@]}"
    run cannon --config "$IN/radius.toml" --target 0.5,0 -q --summary s.json -o out.csv
    assert_rc 0
}

case_bad_config_unknown_key_spring() {
    printf '[spring]\nmass = 5\nstiffness = 3\n' >"$IN/unknown.toml"
    expect_usage_error --config stiffness unknown.toml -- spring --config "$IN/unknown.toml" "${OUTS[@]}"
}

case_bad_config_bad_value() {
    printf '[cannon]\nmass = -1\n' >"$IN/negative.toml"
    expect_usage_error --mass -1 -- cannon --config "$IN/negative.toml" "${OUTS[@]}"
}

case_bad_config_binary() {
    # NUL bytes and 0xff: not text at all.
    printf '\x00\x00\x00\x00\xff\xfe\x00\x01' >"$IN/garbage.bin"
    expect_usage_error --config garbage.bin -- cannon --config "$IN/garbage.bin" "${OUTS[@]}"
}

case_bad_config_garbage_control_chars() {
    # Text-like garbage carrying a carriage return and an ANSI escape: the error must stay one clean line.
    printf 'ab\rcd\x01\x1b[31mRED\n\x7fELF\x02\x01\x01\n' >"$IN/garbage.dat"
    expect_usage_error --config garbage.dat -- cannon --config "$IN/garbage.dat" "${OUTS[@]}"
}

case_bad_config_empty() {
    : >"$IN/empty.toml"
    expect_usage_error --config empty.toml "no [cannon] section" -- cannon --config "$IN/empty.toml" "${OUTS[@]}"
}
case_bad_config_comments_only() {
    printf '# mass = 2\n\n' >"$IN/comments.toml"
    expect_usage_error --config comments.toml "no [spring] section" -- sweep spring --config "$IN/comments.toml" -o out.csv
}
case_bad_config_unclosed_section() {
    printf '[cannon\nmass = 2\n' >"$IN/unclosed.toml"
    expect_usage_error --config unclosed.toml -- cannon --config "$IN/unclosed.toml" "${OUTS[@]}"
}
case_bad_config_directory() {
    expect_usage_error --config "cannot be read" -- cannon --config "$IN" "${OUTS[@]}"
}
case_bad_config_value_not_number() {
    printf '[spring]\nk = "stiff"\n' >"$IN/text.toml"
    expect_usage_error --config --k stiff -- spring --config "$IN/text.toml" "${OUTS[@]}"
}
case_bad_config_value_nan() {
    printf '[cannon]\ndrag = nan\n' >"$IN/nan.toml"
    expect_usage_error --config --drag nan -- aim --target 10,0 --config "$IN/nan.toml" -o out.csv
}

case_bad_config_wrong_scene() {
    expect_usage_error --config cannon-default.toml -- spring --config "$SCENARIOS/cannon-default.toml" "${OUTS[@]}"
}

case_bad_config_wrong_scene_before_subcommand() {
    expect_usage_error --config spring-5kg.toml -- --config "$SCENARIOS/spring-5kg.toml" cannon "${OUTS[@]}"
}

harness_main "$@"
