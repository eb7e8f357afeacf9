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

harness_main "$@"
