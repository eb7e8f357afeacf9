#!/usr/bin/env bash
# Command-line tests of odesim: --help and --version of every subcommand, and the `odesim methods` table.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (help_test.sh --list | help_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# ---------------------------------------------------------------------------------------------------------
# Help

case_help_top() {
    run --help
    assert_rc 0
    assert_empty "$OUT/stderr"
    local s
    for s in cannon spring methods --config --version --help "Exit codes"; do
        assert_contains "$OUT/stdout" "$s"
    done
}

case_help_cannon() {
    run cannon --help
    assert_rc 0
    assert_empty "$OUT/stderr"
    local s
    for s in --mass --powder --force-per-kg --contact-time --azimuth --elevation --drag --gravity --target \
        --method --dt --output --exact --every --summary --quiet --max-steps --version; do
        assert_contains "$OUT/stdout" "$s"
    done
}

case_help_spring() {
    run spring --help
    assert_rc 0
    assert_empty "$OUT/stderr"
    local s
    for s in --mass --k --damping --gravity --y0 --v0 --duration \
        --method --dt --output --exact --every --summary --quiet --max-steps --version; do
        assert_contains "$OUT/stdout" "$s"
    done
    ! grep -qF -- "--elevation" "$OUT/stdout" || fail "spring --help lists the cannon's --elevation"
}

# The format a person reads: each flag's value name and meaning, then its default and what is allowed;
# wrapped to 80 columns when stdout is not a terminal; an interval is never broken across lines.
case_help_format() {
    local path
    for path in "" cannon spring "sweep cannon" "order spring" "timing cannon" "stability" "stability cannon" aim methods; do
        # shellcheck disable=SC2086  # the words are words
        run $path --help
        assert_rc 0
        local long
        long=$(awk 'length($0) > 80' "$OUT/stdout")
        [[ -z "$long" ]] || fail "odesim $path --help: lines over 80 columns: $long"
    done
    run cannon --help
    grep -qxF "  --mass KG               projectile mass [default: 2; in [1e-06, 1000000]]" "$OUT/stdout" ||
        fail "the --mass line: $(grep -- --mass "$OUT/stdout")"
    grep -qxF "  --elevation DEG         above the ground plane [default: 45; in (0, 90]]" "$OUT/stdout" ||
        fail "the --elevation line: $(grep -- --elevation "$OUT/stdout")"
    grep -qE "^ +in \[1e-09, 1\]\]$" "$OUT/stdout" || fail "--contact-time's interval is broken across lines"
    grep -qxF "  --exact                 append the closed-form positions and the error to each" "$OUT/stdout" ||
        fail "a switch takes no value name"
    run aim --help
    grep -qF -- "--arc {low,high,both}   which solutions of an elevation solve [default: low]" "$OUT/stdout" ||
        fail "the --arc line: $(grep -- --arc "$OUT/stdout")"
}

case_help_methods() {
    run methods --help
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_contains "$OUT/stdout" "methods"
    assert_contains "$OUT/stdout" "--help"
    assert_contains "$OUT/stdout" "--version"
}

# ---------------------------------------------------------------------------------------------------------
# Version

# check_version [SUBCOMMAND]: `odesim [SUBCOMMAND] --version` prints one line, odesim X.Y.Z (commit C): the
# project's version and, when the sources are a git checkout, the commit they are at.
check_version() {
    run "$@" --version
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_one_line "$OUT/stdout"
    local line commit
    line=$(cat "$OUT/stdout")
    [[ "$line" =~ ^odesim\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ [^\ ]+\)$ ]] ||
        fail "version line '$line' is not 'odesim X.Y.Z (commit C)'"
    if [[ -n "${ODESIM_VERSION_EXPECTED:-}" ]]; then
        [[ "$line" == "odesim $ODESIM_VERSION_EXPECTED "* ]] || fail "version '$line', expected 'odesim $ODESIM_VERSION_EXPECTED'"
    fi
    if [[ -n "${ODESIM_SOURCE_DIR:-}" ]] && commit=$(git -C "$ODESIM_SOURCE_DIR" describe --always --dirty --abbrev=12 2>/dev/null); then
        [[ "$line" == *"(commit $commit)" ]] || fail "version '$line', expected the sources' commit $commit"
    fi
}
case_version_top() { check_version; }
case_version_cannon() { check_version cannon; }
case_version_spring() { check_version spring; }
case_version_methods() { check_version methods; }

# ---------------------------------------------------------------------------------------------------------
# methods

# The table's shape, one line per method, and its names are exactly (in order) those --method allows.
case_methods_csv() {
    run spring --method bogus -o out.csv
    assert_rc 2
    cp "$OUT/stderr" "$OUT/method-error.txt"
    run methods
    assert_rc 0
    assert_empty "$OUT/stderr"
    py methods_csv "$OUT/stdout" "$OUT/method-error.txt"
    # The first line is exactly the header (no BOM, no spaces).
    [[ "$(head -n 1 "$OUT/stdout")" == "name,order,stages,implicit,symplectic,kind,stage_order,real_axis_limit,imag_axis_limit,a_stable,l_stable,embedded_order,embedded_real_axis_limit,source,description" ]] ||
        fail "first line is not the exact header"
}

# ---------------------------------------------------------------------------------------------------------
# The README's flag tables say what --help says: the same scene flags, defaults and intervals.

case_readme_flags_cannon() {
    run cannon --help
    assert_rc 0
    py readme_flags "$SCENARIOS/../README.md" "Cannon flags" "$OUT/stdout"
}

case_readme_flags_spring() {
    run spring --help
    assert_rc 0
    py readme_flags "$SCENARIOS/../README.md" "Spring flags" "$OUT/stdout"
}

# No flag is accepted and ignored: every flag each subcommand's --help lists changes what it writes (stdout,
# stderr, its files, its exit code; timing figures masked, the base run checked deterministic) or is refused
# with exit 2 naming it. checks.py's flags_used_or_refused has each path's base run and the values tried;
# --jobs and sweep's -q are checked where they act (the grid and big-sweep cases).
flags_walk() { py flags_used_or_refused "$ODESIM" "$RUN" "$*"; }
case_flags_used_cannon() { flags_walk cannon; }
case_flags_used_spring() { flags_walk spring; }
case_flags_used_sweep_cannon() { flags_walk sweep cannon; }
case_flags_used_sweep_spring() { flags_walk sweep spring; }
case_flags_used_order_cannon() { flags_walk order cannon; }
case_flags_used_order_spring() { flags_walk order spring; }
case_flags_used_timing_cannon() { flags_walk timing cannon; }
case_flags_used_timing_spring() { flags_walk timing spring; }
case_flags_used_stability_cannon() { flags_walk stability cannon; }
case_flags_used_stability_spring() { flags_walk stability spring; }
case_flags_used_stability() { flags_walk stability; }
case_flags_used_aim() { flags_walk aim; }
case_flags_used_methods() { flags_walk methods; }
# Every subcommand's walk is above: a new one must be added (and given a base run in checks.py).
case_flags_walk_covers_every_subcommand() {
    local listed
    listed=$(declare -F | awk '$3 ~ /^case_flags_used_/ { sub("case_flags_used_", "", $3); print $3 }' | sort | tr '\n' ' ')
    local tree=() top sub
    for top in $("$ODESIM" --help | awk '/^Subcommands:$/ { s = 1; next } /^$/ { s = 0 } s && /^  [^ ]/ { print $1 }'); do
        # a command with flags of its own besides --help and --version
        if "$ODESIM" "$top" --help | grep -E '^  (-[a-z],)?--[a-z]' | grep -qvE -- '--(help|version)'; then
            tree+=("$top")
        fi
        for sub in $("$ODESIM" "$top" --help | awk '/^Subcommands:$/ { s = 1; next } /^$/ { s = 0 } s && /^  [^ ]/ { print $1 }'); do
            tree+=("${top}_$sub")
        done
    done
    local expected
    expected=$(printf '%s\n' "${tree[@]}" | sort | tr '\n' ' ')
    [[ "$listed" == "$expected" ]] || fail "flag walks for '$listed', subcommands '$expected'"
}

harness_main "$@"
