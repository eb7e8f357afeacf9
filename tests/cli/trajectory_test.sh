#!/usr/bin/env bash
# Command-line tests of odesim: the trajectory CSV of cannon and spring (rows, header, --exact, --every,
# a --dt that does not divide the run). Each case_<name> is one CTest test, cli.<name>; harness.sh has
# the helpers and the command line (trajectory_test.sh --list | trajectory_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

CANNON_HEADER="t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps"
SPRING_HEADER="t_s,y_m,v_mps"

case_cannon_csv() {
    run cannon -q --summary s.json
    assert_rc 0
    assert_empty "$OUT/stderr"
    [[ "$(head -n 1 "$OUT/stdout")" == "$CANNON_HEADER" ]] || fail "cannon header"
    py cannon_csv "$OUT/stdout" "$RUN/s.json"
}

case_cannon_csv_exact() {
    run_to plain.csv cannon -q
    run_to exact.csv cannon -q --exact
    assert_rc 0
    [[ "$(head -n 1 "$OUT/exact.csv")" == "$CANNON_HEADER,x_exact_m,y_exact_m,z_exact_m,err_m" ]] ||
        fail "cannon --exact header"
    py cannon_csv_exact "$OUT/plain.csv" "$OUT/exact.csv"
}

case_spring_csv() {
    run spring -q --summary s.json
    assert_rc 0
    assert_empty "$OUT/stderr"
    [[ "$(head -n 1 "$OUT/stdout")" == "$SPRING_HEADER" ]] || fail "spring header"
    py spring_csv "$OUT/stdout" "$RUN/s.json"
}

case_spring_csv_exact() {
    run_to plain.csv spring -q
    run_to exact.csv spring -q --exact
    assert_rc 0
    [[ "$(head -n 1 "$OUT/exact.csv")" == "$SPRING_HEADER,y_exact_m,err_m" ]] || fail "spring --exact header"
    py spring_csv_exact "$OUT/plain.csv" "$OUT/exact.csv"
}

case_spring_dt_not_dividing() {
    run spring -q --dt 0.03 --summary s.json
    assert_rc 0
    py spring_dt_not_dividing "$OUT/stdout" "$RUN/s.json"
}

case_spring_every() {
    run_to full.csv spring -q
    run_to every.csv spring -q --every 100
    assert_rc 0
    py spring_every "$OUT/full.csv" "$OUT/every.csv"
}

case_spring_every_dt_not_dividing() {
    run_to full.csv spring -q --dt 0.03
    run_to every.csv spring -q --dt 0.03 --every 100
    assert_rc 0
    py spring_every_dt_not_dividing "$OUT/full.csv" "$OUT/every.csv"
}

case_cannon_every() {
    run_to full.csv cannon -q
    run_to every.csv cannon -q --every 7
    assert_rc 0
    py cannon_every "$OUT/full.csv" "$OUT/every.csv"
}

harness_main "$@"
