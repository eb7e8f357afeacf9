#!/usr/bin/env bash
# Command-line tests of odesim: the run summary of cannon and spring, --summary FILE.json and FILE.csv
# (keys, values, the CSV matching the JSON). Each case_<name> is one CTest test, cli.<name>; harness.sh
# has the helpers and the command line (summary_test.sh --list | summary_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

case_summary_json_cannon() {
    run cannon -q --summary s.json
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_file "$RUN/s.json"
    py summary_json_cannon "$RUN/s.json"
}

case_summary_json_cannon_target() {
    run cannon -q --target 3,4 --summary s.json
    assert_rc 0
    py summary_json_cannon_target "$RUN/s.json"
}

case_summary_json_spring() {
    run spring -q --summary s.json
    assert_rc 0
    py summary_json_spring "$RUN/s.json"
}

# check_summary_csv ARGS...: the run's --summary s.csv holds the same keys and values as its s.json.
check_summary_csv() {
    run "$@" -q --summary s.json
    assert_rc 0
    run "$@" -q --summary s.csv
    assert_rc 0
    py summary_csv_matches_json "$RUN/s.json" "$RUN/s.csv"
}
case_summary_csv_cannon() { check_summary_csv cannon --target 1,2; }
case_summary_csv_spring() { check_summary_csv spring; }

# A single run's summary says what ran: the scene's parameters in the stderr block, the JSON and the CSV.
check_parameters() {
    local scene=$1
    shift
    local flags=() pairs=()
    while [[ $# -gt 0 ]]; do
        flags+=("$1" "$2")
        pairs+=("$3")
        shift 3
    done
    run "$scene" "${flags[@]}" -o /dev/null --summary s.json
    assert_rc 0
    cp "$OUT/stderr" "$OUT/text"
    run "$scene" "${flags[@]}" -q -o /dev/null --summary s.csv
    assert_rc 0
    py summary_parameters "$RUN/s.json" "$RUN/s.csv" "$OUT/text" "$scene" "${pairs[@]}"
}
case_summary_parameters_cannon() {
    check_parameters cannon --elevation 30 elevation_deg=30 --drag 0.5 drag_kg_per_s=0.5 --mass 3 mass_kg=3
}
case_summary_parameters_spring() {
    check_parameters spring --k 20 k_n_per_m=20 --mass 10 mass_kg=10 --damping 0.25 damping_kg_per_s=0.25
}

# --summary -: the JSON on stdout (for jq) when the trajectory goes to a file; refused when both would.
case_summary_to_stdout() {
    run spring -q -o out.csv --summary -
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_file "$RUN/out.csv"
    py summary_json_spring "$OUT/stdout"
    rm "$RUN/out.csv"
    expect_usage_error "--summary: '-' is stdout, where the trajectory goes too" "(see odesim cannon --help)" -- cannon --summary -
}

# --no-timing: ns_per_step empty, nothing timed, identical runs identical summaries; in sweeps too.
case_summary_no_timing() {
    run cannon -q --no-timing -o /dev/null --summary a.json
    assert_rc 0
    run cannon -q --no-timing -o /dev/null --summary b.json
    assert_rc 0
    py summary_untimed "$RUN/a.json" "$RUN/b.json"
    run sweep spring --no-timing -o a.csv
    assert_rc 0
    run sweep spring --no-timing -o b.csv
    assert_rc 0
    cmp -s "$RUN/a.csv" "$RUN/b.csv" || fail "two --no-timing sweeps differ"
    py column_empty "$RUN/a.csv" ns_per_step
    py column_empty "$RUN/a.csv" ns_per_sim_s
    run timing cannon --no-timing --method rk4 -o t1.csv
    assert_rc 0
    run timing cannon --no-timing --method rk4 -o t2.csv
    assert_rc 0
    cmp -s "$RUN/t1.csv" "$RUN/t2.csv" || fail "two --no-timing timing studies differ"
    local column
    for column in repeats min_us median_us max_us ns_per_step; do
        py column_empty "$RUN/t1.csv" "$column"
    done
    # a study that times nothing refuses it, as it refuses every flag it would not use
    run order spring --no-timing --method rk4 -o order.csv
    assert_rc 2
    assert_contains "$OUT/stderr" "odesim: error: --no-timing: not a flag of odesim order spring"
    [[ ! -e "$RUN/order.csv" ]] || fail "a refused study wrote order.csv"
}

harness_main "$@"
