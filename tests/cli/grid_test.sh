#!/usr/bin/env bash
# Command-line tests of odesim: sweep grids in one process. Every scene flag of `odesim sweep` takes a
# value, a list or a range; the rows are the product (the first flag given varies slowest, then methods,
# then steps), each the single run it stands for; --jobs does not change a byte (untimed); a combination a
# single run would refuse keeps its row (status refused, a note); a bad value anywhere is refused first.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (grid_test.sh --list | grid_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

case_grid_rows_are_single_runs_cannon() {
    run sweep cannon --drag 0,50 --elevation 20:70:3 --methods euler,rk4,backward-euler --dt 0.01,0.05 --no-timing
    assert_rc 0
    py table "$OUT/stdout" "$(head -n 1 "$OUT/stdout")" 36
    py grid_rows_are_single_runs "$ODESIM" cannon "$OUT/stdout" --drag --elevation
}

case_grid_rows_are_single_runs_spring() {
    run sweep spring --k 10,20 --mass 1:100:3:log --damping 0,3 --method verlet --dt 0.02 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" mass_kg 1,1,10,10,100,100,1,1,10,10,100,100
    py grid_rows_are_single_runs "$ODESIM" spring "$OUT/stdout" --k --mass --damping
}

# The first flag given varies slowest, then the next; then methods, then steps.
case_grid_order_follows_the_command_line() {
    run sweep cannon --elevation 30,60 --drag 0,50 --method rk4 --dt 0.01 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" elevation_deg 30,30,60,60
    py column_values "$OUT/stdout" drag_kg_per_s 0,50,0,50
    run sweep cannon --drag 0,50 --elevation 30,60 --methods euler,rk4 --dt 0.01,0.02 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" drag_kg_per_s 0,0,0,0,0,0,0,0,50,50,50,50,50,50,50,50
    py column_values "$OUT/stdout" elevation_deg 30,30,30,30,60,60,60,60,30,30,30,30,60,60,60,60
    py column_values "$OUT/stdout" method euler,euler,rk4,rk4,euler,euler,rk4,rk4,euler,euler,rk4,rk4,euler,euler,rk4,rk4
    py column_values "$OUT/stdout" dt_s 0.01,0.02,0.01,0.02,0.01,0.02,0.01,0.02,0.01,0.02,0.01,0.02,0.01,0.02,0.01,0.02
}

case_grid_ranges() {
    run sweep cannon --drag 0:100:5 --method rk4 --dt 0.01 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" drag_kg_per_s 0,25,50,75,100
    run sweep cannon --powder 0.1:1000:5:log --method rk4 --dt 0.01 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" powder_kg 0.1,1,10,100,1000
}

# --jobs 1 and --jobs 2 (and the default, every core) write the same bytes, untimed, in grid order.
case_grid_jobs_same_bytes() {
    local args=(sweep spring --k 5:50:10 --damping 0:4:5 --methods all --dt 0.01,0.05 --no-timing)
    run_to one.csv "${args[@]}" --jobs 1
    assert_rc 0
    run_to two.csv "${args[@]}" --jobs 2
    assert_rc 0
    run_to all.csv "${args[@]}"
    assert_rc 0
    cmp -s "$OUT/one.csv" "$OUT/two.csv" || fail "--jobs 1 and --jobs 2 differ"
    cmp -s "$OUT/one.csv" "$OUT/all.csv" || fail "--jobs 1 and the default differ"
    [[ $(wc -l <"$OUT/one.csv") -gt 800 ]] || fail "the grid is too small to mix the rows' order"
}

# --chunk K/N: the N parts, concatenated with the headers but the first dropped, are the whole sweep;
# a part with no rows (more parts than rows) is empty.
case_grid_chunks_concatenate_to_the_sweep() {
    local args=(sweep cannon --drag 0,50 --elevation 20:70:3 --methods euler,rk4 --dt 0.01,0.05 --no-timing)
    run_to all.csv "${args[@]}"
    assert_rc 0
    : >"$OUT/parts.csv"
    local k
    for k in 1 2 3 4 5; do
        run_to part.csv "${args[@]}" --chunk "$k/5"
        assert_rc 0
        if [[ $k == 1 ]]; then cat "$OUT/part.csv" >>"$OUT/parts.csv"; else tail -n +2 "$OUT/part.csv" >>"$OUT/parts.csv"; fi
    done
    cmp -s "$OUT/all.csv" "$OUT/parts.csv" || fail "the five chunks differ from the whole sweep"
    run sweep spring --method rk4 --dt 0.01 --chunk 1/3
    assert_rc 0
    assert_empty "$OUT/stdout"
    run sweep spring --method rk4 --dt 0.01 --chunk 3/3
    assert_rc 0
    [[ $(wc -l <"$OUT/stdout") == 2 ]] || fail "the last of 3 chunks of 1 row is not the header and the row"
}
case_bad_grid_chunk() {
    expect_usage_error --chunk "'4/3'" -- sweep spring --chunk 4/3 -o out.csv
}

# A step longer than a point's flight, or more steps than --max-steps: that row is refused, the grid runs on.
case_grid_refused_rows_keep_their_place() {
    run sweep cannon --elevation 1,45 --method rk4 --dt 0.01,0.5 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" status landed,refused,landed,landed
    py grid_refused_rows "$OUT/stdout" "is longer than the"
    run sweep spring --duration 1,100 --method rk4 --dt 0.001 --max-steps 50000 --no-timing
    assert_rc 0
    py column_values "$OUT/stdout" status completed,refused
    py grid_refused_rows "$OUT/stdout" "--max-steps"
}

# SIGINT or SIGTERM while the threads run: no grid.csv, no temporary left.
case_grid_interrupted_leaves_no_file() {
    local sig
    for sig in INT TERM; do
        py interrupted_sweep_leaves_no_file "$ODESIM" "$RUN" "$sig"
    done
}

# A value that is bad on its own, anywhere in a list or a range, is refused before any point runs.
case_bad_grid_value_in_list() {
    expect_usage_error --drag "'-1'" "out of range" -- sweep cannon --drag 0,50,-1 -o out.csv
}
case_bad_grid_range_beyond_bounds() {
    expect_usage_error --elevation "reaches beyond" -- sweep cannon --elevation 0:90:10 -o out.csv
}
case_bad_grid_range_log_from_zero() {
    expect_usage_error --drag "0 < LO" -- sweep cannon --drag 0:100:5:log -o out.csv
}
case_bad_grid_value_twice() {
    expect_usage_error --k "twice" -- sweep spring --k 10,20,10 -o out.csv
}
case_bad_grid_too_many_rows() {
    expect_usage_error "the grid has" "rows; allowed: at most 1e+12" -- sweep cannon --mass 1:2:2000 --powder 1:2:2000 \
        --drag 0:1:2000 --elevation 1:80:2000 -o out.csv
}
case_bad_grid_jobs() {
    expect_usage_error --jobs "'0'" -- sweep spring --jobs 0 -o out.csv
}

harness_main "$@"
