#!/usr/bin/env bash
# Command-line tests of odesim: where the output goes and what happens to it: -o/--output files,
# --quiet, I/O errors, a closed pipe, an interrupted run, and runs being deterministic byte for byte.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (output_test.sh --list | output_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# ---------------------------------------------------------------------------------------------------------
# Output file, quiet

# check_output_file ARGS...: -o out.csv holds what stdout would, and replaces an existing file.
check_output_file() {
    run_to stdout.csv "$@" -q
    assert_rc 0
    run "$@" -q -o out.csv
    assert_rc 0
    assert_empty "$OUT/stdout"
    assert_empty "$OUT/stderr"
    assert_run_dir_holds out.csv
    cmp -s "$OUT/stdout.csv" "$RUN/out.csv" || fail "-o out.csv differs from the stdout run"
    # --output is the same flag, and an existing file is replaced.
    echo "stale" >"$RUN/out.csv"
    run "$@" -q --output out.csv
    assert_rc 0
    assert_run_dir_holds out.csv
    cmp -s "$OUT/stdout.csv" "$RUN/out.csv" || fail "--output out.csv over an existing file differs"
}
case_output_file_cannon() { check_output_file cannon --exact; }
case_output_file_spring() { check_output_file spring; }

case_output_file_with_summary() {
    run spring -q -o out.csv --summary s.json
    assert_rc 0
    assert_empty "$OUT/stdout"
    assert_run_dir_holds out.csv s.json
}

case_quiet_and_not_quiet() {
    local sub
    for sub in cannon spring; do
        run "$sub" --quiet -o out.csv
        assert_rc 0
        assert_empty "$OUT/stderr"
        run "$sub" -q
        assert_rc 0
        assert_empty "$OUT/stderr"
        # Without --quiet the summary goes to stderr (so the check above means something).
        run "$sub"
        assert_rc 0
        assert_contains "$OUT/stderr" "steps"
        assert_contains "$OUT/stderr" "rms_error_m"
        assert_nonempty "$OUT/stdout"
    done
}

# ---------------------------------------------------------------------------------------------------------
# I/O errors, pipes, signals

case_io_error_output() {
    expect_error 1 "$IN/missing-dir/out.csv" -- cannon -q -o "$IN/missing-dir/out.csv"
}

# A summary that cannot be written fails the run: the trajectory file must not appear either.
case_io_error_summary_keeps_no_trajectory() {
    expect_error 1 "$IN/missing-dir/s.json" -- cannon -q -o out.csv --summary "$IN/missing-dir/s.json"
}

# A device is written in place, and a write error on it is exit 1 with a message. (The device must stay a
# device: an implementation that renamed a temporary over it would replace /dev/full with a file.)
case_io_error_dev_full() {
    [[ -c /dev/full ]] || fail "/dev/full is not a character device on this machine"
    expect_error 1 "cannot write" "/dev/full" "No space left" -- cannon -q -o /dev/full
    [[ -c /dev/full ]] || fail "the run replaced /dev/full with a regular file"
    expect_error 1 "/dev/full" -- sweep spring --methods euler -o /dev/full
    [[ -c /dev/full ]] || fail "the study replaced /dev/full with a regular file"
}

# A reader that goes away ends the run quietly: killed by SIGPIPE at its next write (no message, no
# crash), whether or not the caller ignored SIGPIPE. The full output would be about 200 MB.
case_closed_pipe_ends_quietly() {
    local mode
    for mode in default ignored; do
        py closed_pipe_ends_quietly "$ODESIM" "$mode"
    done
}

# An interrupted run (SIGTERM, SIGINT, SIGHUP) leaves the existing output files untouched and no
# temporary behind.
case_interrupted_run_keeps_old_output() {
    local sig
    for sig in TERM INT HUP; do
        printf 'old\n' >"$RUN/out.csv"
        printf '{}\n' >"$RUN/s.json"
        py interrupted_run_keeps_old_output "$ODESIM" "$RUN" "$sig"
    done
}

# ---------------------------------------------------------------------------------------------------------
# Determinism

# The one rule for a run that ends but fails: a diverged run (exit 3) writes its rows up to the divergence
# and its summary over existing files, as evidence; a refused run (exit 2) touches neither.
case_diverged_run_replaces_old_output_refused_keeps_it() {
    echo keep >"$RUN/keep.csv"
    echo keep >"$RUN/keep.json"
    run spring --method euler --dt 1 --duration 1000 -q -o keep.csv --summary keep.json
    assert_rc 3
    [[ $(head -n 1 "$RUN/keep.csv") == "t_s,y_m,v_mps" ]] || fail "keep.csv does not hold the diverged run's rows"
    [[ $(wc -l <"$RUN/keep.csv") -gt 100 ]] || fail "keep.csv: $(wc -l <"$RUN/keep.csv") lines"
    assert_contains "$RUN/keep.json" '"status": "diverged"'
    echo keep >"$RUN/keep.csv"
    echo keep >"$RUN/keep.json"
    run spring --method euler --dt -1 -q -o keep.csv --summary keep.json
    assert_rc 2
    [[ $(cat "$RUN/keep.csv") == keep && $(cat "$RUN/keep.json") == keep ]] || fail "a refused run touched its files"
}

case_deterministic() {
    local scene_file scene file
    for scene_file in "cannon cannon-light-drag.toml" "spring spring-damped.toml"; do
        read -r scene file <<<"$scene_file"
        run_to a.csv "$scene" --config "$SCENARIOS/$file" -q --exact
        assert_rc 0
        run_to b.csv "$scene" --config "$SCENARIOS/$file" -q --exact
        assert_rc 0
        assert_nonempty "$OUT/a.csv"
        cmp -s "$OUT/a.csv" "$OUT/b.csv" || fail "two runs of $file differ"
    done
    # The studies without timing columns, and the file outputs, byte for byte too.
    local i f
    for i in 1 2; do
        run order cannon --config "$SCENARIOS/cannon-light-drag.toml" -o "order$i.csv"
        assert_rc 0
        run stability spring --config "$SCENARIOS/spring-damped.toml" -o "stability$i.csv"
        assert_rc 0
        run aim --target 40,-10 --arc both --config "$SCENARIOS/cannon-light-drag.toml" -o "aim$i.csv"
        assert_rc 0
    done
    for f in order stability aim; do
        assert_nonempty "$RUN/${f}1.csv"
        cmp -s "$RUN/${f}1.csv" "$RUN/${f}2.csv" || fail "two $f studies differ"
    done
}

harness_main "$@"
