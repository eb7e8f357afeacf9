#!/usr/bin/env bash
# Command-line tests of odesim: Butcher tableau files, `odesim methods --check FILE` (its row for a file
# of the library and for a user's file, and the one-line refusals of bad files).
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (tableau_test.sh --list | tableau_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

LIBRARY=$CLI_TEST_DIR/../../src/methods/tableaus

# A library file: Gauss–Legendre's three stages, implicit, order 6 and stage order 3, A- but not L-stable.
case_tableau_check_library_file() {
    run methods --check "$LIBRARY/gauss-legendre-6.toml"
    assert_rc 0
    assert_empty "$OUT/stderr"
    py check_row "$OUT/stdout" "gauss-legendre-6,3,implicit,6,3,,,true,false,,"
    assert_run_dir_empty
}

# A pair: Bogacki–Shampine 3(2), its embedded order from the same order conditions, and its embedded
# method's real-axis limit (R̂(z) = 1 + z + z²/2 + 3z³/16 + z⁴/48, stable to 3.152).
case_tableau_check_pair_file() {
    run methods --check "$LIBRARY/bogacki-shampine.toml"
    assert_rc 0
    py check_row "$OUT/stdout" "bogacki-shampine,4,explicit,3,1,2.512745327,1.732050808,false,false,2,3.152346612"
}

# Embedded weights of the wrong length, or the same as b: refused with the file and the key.
case_tableau_bad_b_hat() {
    printf '[tableau]\nname = "p"\na = [[0, 0], [1, 0]]\nb = [0.5, 0.5]\nb_hat = [1]\n' >"$IN/p.toml"
    expect_usage_error "$IN/p.toml: tableau.b_hat: 1 coefficients; allowed: 2" -- methods --check "$IN/p.toml"
    printf '[tableau]\nname = "p"\na = [[0, 0], [1, 0]]\nb = [0.5, 0.5]\nb_hat = [0.5, 0.5]\n' >"$IN/p.toml"
    expect_usage_error "$IN/p.toml: tableau.b_hat: the same weights as b" -- methods --check "$IN/p.toml"
}

# The issue's example, written by a user: strings of arithmetic, c given, order declared.
case_tableau_check_user_file() {
    cat >"$IN/mine.toml" <<'TOML'
[tableau]
name = "ralston"
summary = "Ralston's second-order method"
a = [["0", "0"], ["2/3", "0"]]
b = ["1/4", "3/4"]
c = ["0", "2/3"]   # optional; when absent, the row sums of a
order = 2
TOML
    run methods --check "$IN/mine.toml"
    assert_rc 0
    py check_row "$OUT/stdout" "ralston,2,explicit,2,1,2,0,false,false,,"
}

# A declared order the conditions refute: both numbers, the file and the key.
case_tableau_refuted_order() {
    printf '[tableau]\nname = "r"\na = [[0, 0], ["2/3", 0]]\nb = ["1/4", "3/4"]\norder = 3\n' >"$IN/r.toml"
    expect_usage_error "$IN/r.toml: tableau.order: 3 declared, but the order conditions give 2" \
        -- methods --check "$IN/r.toml"
}

case_tableau_bad_coefficient() {
    printf '[tableau]\nname = "x"\na = [["sin(1)"]]\nb = [1]\n' >"$IN/x.toml"
    expect_usage_error "$IN/x.toml: tableau.a[1][1]: 'sin(1)'" "allowed: a number, or arithmetic" \
        -- methods --check "$IN/x.toml"
}

case_tableau_not_toml() {
    printf '[tableau\n' >"$IN/x.toml"
    expect_usage_error "$IN/x.toml: line 1, column" "not TOML" -- methods --check "$IN/x.toml"
}

case_tableau_missing_file() {
    expect_usage_error "$IN/none.toml: cannot be read" -- methods --check "$IN/none.toml"
}

# A tableau file wherever a method is named: a run, a sweep's list, the order study, the region of R(z),
# aim. Its rows carry the tableau's name and the file's path, "name (path)".
case_tableau_method_runs() {
    run cannon --method "$LIBRARY/rk38.toml" --summary "$IN/s.json" -q -o "$IN/t.csv"
    assert_rc 0
    assert_contains "$IN/s.json" "\"method\": \"rk38 ($LIBRARY/rk38.toml)\""
    assert_contains "$IN/s.json" '"status": "landed"'
    run sweep spring --methods "rk4,$LIBRARY/gauss-legendre-4.toml" --dt 0.1 --no-timing
    assert_rc 0
    assert_contains "$OUT/stdout" $'\nspring,gauss-legendre-4 ('"$LIBRARY/gauss-legendre-4.toml"'),0.1,200,400,completed,'
    run order spring --methods "$LIBRARY/radau-iia-5.toml,$LIBRARY/kutta3.toml"
    assert_rc 0
    assert_contains "$OUT/stdout" "radau-iia-5"
    assert_contains "$OUT/stdout" "kutta3"
    run stability --region "$LIBRARY/sdirk2.toml" --re -1:0:2 --im 0:1:2
    assert_rc 0
    assert_contains "$OUT/stdout" $'\nsdirk2 ('"$LIBRARY/sdirk2.toml"'),-1,0,'
    run aim --target 0.5,0 --method "$LIBRARY/ssprk3.toml"
    assert_rc 0
}

# Through --method, a bad file is refused as by --check, the flag named first.
case_tableau_method_bad_file() {
    printf '[tableau]\nname = "r"\na = [[0, 0], ["2/3", 0]]\nb = ["1/4", "3/4"]\norder = 3\n' >"$IN/r.toml"
    expect_usage_error "--method: $IN/r.toml: tableau.order: 3 declared, but the order conditions give 2" \
        -- spring --method "$IN/r.toml"
    expect_usage_error "--methods: $IN/none.toml: cannot be read" -- sweep cannon --methods "rk4,$IN/none.toml"
}

# A coefficient that is not finite names its expression; a c that is not A's row sums is refused.
case_tableau_infinite_coefficient_and_inconsistent_c() {
    printf '[tableau]\nname = "x"\na = [[0, 0], ["1/0", 0]]\nb = ["1/2", "1/2"]\n' >"$IN/z.toml"
    expect_usage_error "$IN/z.toml: tableau.a[2][1]: '1/0' is inf; allowed: a finite number" -- methods --check "$IN/z.toml"
    printf '[tableau]\nname = "x"\na = [[0, 0], [1, 0]]\nb = ["1/2", "1/2"]\nc = [0, "1/2"]\n' >"$IN/c.toml"
    expect_usage_error "$IN/c.toml: tableau.c[2]: 0.5 is not the sum of row 2 of a, 1; allowed: c = the row sums of a" \
        -- methods --check "$IN/c.toml"
    # c given as the row sums, in other words: accepted
    printf '[tableau]\nname = "x"\na = [[0, 0], ["2/3", 0]]\nb = ["1/4", "3/4"]\nc = [0, "1 - 1/3"]\n' >"$IN/ok.toml"
    run methods --check "$IN/ok.toml"
    assert_rc 0
}

# A file may not take a built-in or library method's name, unless it is that method (the library's own
# file): its rows would pass for that method's. Two mentions of one method name both sources.
case_tableau_name_clash() {
    printf '[tableau]\nname = "rk4"\na = [[0]]\nb = [1]\n' >"$IN/fake.toml"
    expect_usage_error "--method: $IN/fake.toml: tableau.name: 'rk4' is the name of the built-in method rk4, whose coefficients differ; allowed: a name of its own" \
        -- cannon --method "$IN/fake.toml"
    printf '[tableau]\nname = "ralston4"\na = [[0, 0], [1, 0]]\nb = ["1/2", "1/2"]\n' >"$IN/fake2.toml"
    expect_usage_error "--methods: $IN/fake2.toml: tableau.name: 'ralston4' is the name of the library tableau ralston4" \
        -- sweep cannon --methods "rk4,$IN/fake2.toml"
    # symplectic Euler has no tableau: no file is it
    printf '[tableau]\nname = "symplectic-euler"\na = [[0]]\nb = [1]\n' >"$IN/fake3.toml"
    expect_usage_error "tableau.name: 'symplectic-euler' is the name of the built-in method symplectic-euler" \
        -- spring --method "$IN/fake3.toml"
    # the same coefficients as the built-in: the same method, read from a file
    printf '[tableau]\nname = "euler"\na = [[0]]\nb = [1]\n' >"$IN/euler.toml"
    run cannon --method "$IN/euler.toml" --summary "$IN/s.json" -q -o /dev/null
    assert_rc 0
    assert_contains "$IN/s.json" "\"method\": \"euler ($IN/euler.toml)\""
    expect_usage_error "--methods: 'rk4,euler,rk4' names 'rk4' twice: items 1 and 3 are both the built-in method rk4" \
        -- sweep cannon --methods rk4,euler,rk4
    expect_usage_error "names '$IN/euler.toml' twice: items 1 and 2 are both the tableau file $IN/euler.toml" \
        -- sweep cannon --methods "$IN/euler.toml,$IN/euler.toml"
}

harness_main "$@"
