#!/usr/bin/env bash
# Command-line tests of odesim: fire control: aim finds the elevation (or powder) that hits a target,
# the shots it finds do hit when fired with odesim cannon, an unreachable target is exit 4, and
# cannon --target/--hit-radius judge the hit.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (aim_test.sh --list | aim_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

AIM_HEADER="arc,azimuth_deg,elevation_deg,powder_kg,time_of_flight_s,impact_x_m,impact_z_m,miss_m,exact_elevation_deg,exact_powder_kg,error_of_scale_pct,warning"

# aim_then_fire TARGET ROWS AIM-ONLY-FLAGS -- SHARED-FLAGS...: each solution row fed back through
# odesim cannon (with the shared flags) lands within 1e-6 (relative to the target's distance) of the target.
aim_then_fire() {
    local target=$1 rows=$2
    shift 2
    local aim_only=()
    while [[ $# -gt 0 && "$1" != "--" ]]; do
        aim_only+=("$1")
        shift
    done
    shift
    run_to aim.csv aim --target "$target" "${aim_only[@]}" "$@"
    assert_rc 0
    check_table "$OUT/aim.csv" "$AIM_HEADER" "$rows"
    local az el kg
    while IFS=, read -r -u 3 _ az el kg _; do
        run cannon "$@" --azimuth "$az" --elevation "$el" --powder "$kg" --target "$target" -q -o out.csv --summary s.json
        assert_rc 0
        py aimed_shot_hits "$RUN/s.json" "$target"
        rm -f "$RUN/out.csv" "$RUN/s.json"
    done 3< <(tail -n +2 "$OUT/aim.csv")
}
case_aim_then_fire_drag() { aim_then_fire 0.4,0.2 2 --arc both --; }
case_aim_then_fire_light_drag() { aim_then_fire 20,-15 2 --arc both -- --drag 0.1 --method midpoint --dt 0.005; }
case_aim_then_fire_drag_free() { aim_then_fire 30,10 2 --arc both -- --drag 0; }
case_aim_then_fire_powder() { aim_then_fire 12,5 1 --solve powder --elevation 30 -- --drag 0.5; }

case_aim_drag_free_arcs_are_the_textbook_ones() {
    run aim --target 30,0 --drag 0 --arc both
    assert_rc 0
    py aim_drag_free_arcs "$OUT/stdout"
}

case_aim_unreachable() {
    run aim --target 100,0 --drag 0 -o out.csv
    assert_rc 4
    assert_empty "$OUT/stdout"
    assert_one_line "$OUT/stderr"
    assert_contains "$OUT/stderr" "unreachable: target at 100 m, maximum range 40.77"
    assert_contains "$OUT/stderr" "at elevation 45.0000 deg"
    assert_run_dir_empty
}

case_aim_target_at_the_gun() {
    run aim --target 0,0
    assert_rc 0
    check_table "$OUT/stdout" "$AIM_HEADER" 1
    assert_contains "$OUT/stdout" "vertical,0,90,"
}

# Every arc asked for is answered: a row, or a stderr line saying why there is none; none at all is exit 4.
# Euler at dt 0.05 s: its flattest shots travel a step before landing, so its simulated range is largest
# near 0°, and 0.5 m is reached only above that, on the high arc.
case_aim_every_arc_answered() {
    run aim --target 0.5,0 --method euler --dt 0.05
    assert_rc 4
    assert_empty "$OUT/stdout"
    assert_one_line "$OUT/stderr"
    assert_contains "$OUT/stderr" "odesim: unreachable: no low-arc solution for euler at dt 0.05 s"
    run aim --target 0.5,0 --method euler --dt 0.05 --arc both
    assert_rc 0
    check_table "$OUT/stdout" "$AIM_HEADER" 1
    assert_contains "$OUT/stdout" "high,"
    assert_contains "$OUT/stderr" "odesim: warning: no low-arc solution for euler at dt 0.05 s"
    # the high row's shot is far from its closed form, and says so, in its row and on stderr
    assert_contains "$OUT/stdout" ",sign-flip+under-resolved"
    assert_contains "$OUT/stderr" "(the high row's shot, elevation"
    # a step fine enough answers both arcs, silently
    run aim --target 0.5,0 --method rk4 --dt 0.001 --arc both
    assert_rc 0
    check_table "$OUT/stdout" "$AIM_HEADER" 2
    assert_empty "$OUT/stderr"
}
# The flags aim would accept and not use are refused, each with its reason; --help lists none of them.
case_aim_refuses_unused_flags() {
    local args
    for args in "--azimuth 45:--azimuth: aim computes the azimuth from --target" \
        "--hit-radius 2:--hit-radius: aim reports each solution's miss_m" \
        "--elevation 30:--elevation: an elevation solve finds the elevation" \
        "--solve powder --arc high:--arc: the arcs are an elevation solve's"; do
        # shellcheck disable=SC2086  # the flags are words
        run aim --target 0.5,0 ${args%%:*}
        assert_rc 2
        assert_empty "$OUT/stdout"
        assert_contains "$OUT/stderr" "odesim: error: ${args#*:}"
    done
    run aim --help
    assert_rc 0
    ! grep -qE -- "--(azimuth|hit-radius)" "$OUT/stdout" || fail "aim --help lists a flag aim refuses"
    # what a powder solve uses: the elevation it holds
    run aim --target 0.5,0 --solve powder --elevation 30
    assert_rc 0
    assert_contains "$OUT/stdout" "powder,0,30,"
}

case_cannon_hit_radius() {
    run cannon --target 0.5,0 --hit-radius 0.01 -q -o out.csv --summary s.json
    assert_rc 0
    py cannon_hit_radius "$RUN/s.json"
}

harness_main "$@"
