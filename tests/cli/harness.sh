# Harness of the command-line tests of odesim, sourced by every tests/cli/*_test.sh topic file (not run).
#
# A topic file defines its cases as functions case_<name>, each one CTest test, cli.<name>, and ends
# with `harness_main "$@"`, which gives it this command line:
#
#   FILE --list                     the case names, one a line (CMake reads them at configure time)
#   FILE ODESIM SCENARIOS CASE      run one case against the binary ODESIM
#
# Every case runs in its own fresh temporary folder: the binary's working directory is $RUN (which the
# error cases require to stay empty), inputs the case writes go to $IN, captured output to $OUT.
# Environment: PYTHON (default python3), ODESIM_VERSION_EXPECTED (default: only the version's shape is checked),
# ODESIM_SOURCE_DIR (when a git checkout: --version must name its commit).
# The checks of output files are Python functions in checks.py, next to this file (run through `py`).
set -u
shopt -s nullglob dotglob
export LC_ALL=C

# (Parameter expansion rather than dirname, mkdir rather than mktemp, ${1##*/} rather than basename: a
# program started costs about 5 ms here, and this runs for each of some 430 cases in each test pass.)
CLI_TEST_DIR=${BASH_SOURCE[0]%/*}
[[ "$CLI_TEST_DIR" != "${BASH_SOURCE[0]}" ]] || CLI_TEST_DIR=.
[[ "$CLI_TEST_DIR" == /* ]] || CLI_TEST_DIR=$PWD/$CLI_TEST_DIR # absolute: the cases change directory
CHECKS_PY=$CLI_TEST_DIR/checks.py

LAST_CMD=""
RC=""

fail() {
    {
        echo "FAIL [$CASE]: $*"
        if [[ -n "$LAST_CMD" ]]; then
            echo "  last command: $LAST_CMD"
            echo "  exit code:    $RC"
            echo "  --- stdout (first 20 lines) ---"
            head -n 20 "$OUT/stdout" 2>/dev/null | cat -v
            echo "  --- stderr (first 20 lines) ---"
            head -n 20 "$OUT/stderr" 2>/dev/null | cat -v
        fi
    } >&2
    exit 1
}

# run ARGS...: the binary in $RUN with ARGS; stdout/stderr to $OUT/stdout, $OUT/stderr, exit code in RC.
# (The helpers use shell builtins where they can: a case then costs little more than its odesim runs.)
run() {
    printf -v LAST_CMD '%q ' odesim "$@"
    cd "$RUN" || fail "cannot enter $RUN"
    "$ODESIM" "$@" >"$OUT/stdout" 2>"$OUT/stderr"
    RC=$?
    cd "$TMP" || fail "cannot enter $TMP"
}

# slurp FILE: the whole of FILE (up to a NUL byte) in SLURPED; SLURPED_NUL is 1 when FILE has a NUL byte
# (read stops there with success; it fails only at the end of the file).
slurp() {
    SLURPED=""
    SLURPED_NUL=0
    IFS= read -r -d '' SLURPED <"$1" && SLURPED_NUL=1
    return 0
}

# run_to NAME ARGS...: like run, then keep stdout as $OUT/NAME.
run_to() {
    local name=$1
    shift
    run "$@"
    cp "$OUT/stdout" "$OUT/$name"
}

# py CHECK ARGS...: the function CHECK of checks.py on ARGS; the case fails if a check in it does.
# (-I -S: no site import, no user environment; only the standard library is needed, and it starts twice as fast.)
py() {
    "$PY" -I -S "$CHECKS_PY" "$@" </dev/null || fail "python check $(printf '%q ' "$@")"
}

# py_json_value PATH KEY: prints the value of KEY in the summary PATH.json.
py_json_value() {
    "$PY" -I -S "$CHECKS_PY" json_value "$@" </dev/null || fail "no $2 in $1"
}

assert_rc() { [[ "$RC" == "$1" ]] || fail "exit code $RC, expected $1"; }
assert_empty() { [[ ! -s "$1" ]] || fail "$(basename "$1") is not empty"; }
assert_nonempty() { [[ -s "$1" ]] || fail "$(basename "$1") is empty"; }
assert_contains() {
    slurp "$1"
    [[ "$SLURPED" == *"$2"* ]] || fail "$(basename "$1") does not contain '$2'"
}
assert_not_contains_ci() {
    slurp "$1"
    local lower=${SLURPED,,} needle=${2,,}
    [[ "$lower" != *"$needle"* ]] || fail "$(basename "$1") contains '$2' (any case)"
}
assert_file() { [[ -f "$1" ]] || fail "no file $1"; }
assert_run_dir_empty() {
    local left=("$RUN"/*)
    [[ ${#left[@]} -eq 0 ]] || fail "the working directory is not empty after the run: ${left[*]#"$RUN"/}"
}
# assert_run_dir_holds NAME...: the working directory holds exactly these files.
assert_run_dir_holds() {
    local want got
    want=$(printf '%s\n' "$@" | sort)
    got=$(ls -A "$RUN" | sort)
    [[ "$want" == "$got" ]] || fail "the working directory holds [${got//$'\n'/ }], expected [${want//$'\n'/ }]"
}

# assert_one_line FILE: exactly one line, newline-terminated, with no control characters in it
# (no CR, no escape sequences: what the user sees is one line).
assert_one_line() {
    slurp "$1"
    local what newlines
    what="${1##*/} is not exactly one clean line"
    [[ "$SLURPED" == *$'\n' ]] || fail "$what: does not end with a newline"
    newlines=${SLURPED//[!$'\n']/}
    [[ ${#newlines} -eq 1 ]] || fail "$what: ${#newlines} lines"
    [[ "${SLURPED%$'\n'}" != *[[:cntrl:]]* ]] || fail "$what: control characters in it"
    [[ $SLURPED_NUL == 0 ]] || fail "$what: NUL bytes in it"
}

# expect_error CODE NEEDLE... -- ARGS...: the run exits CODE, writes nothing on stdout, exactly one
# "odesim: error: ..." line on stderr that contains every NEEDLE, and leaves the working directory empty
# (no -o/--summary file, no temporary).
expect_error() {
    local code=$1
    shift
    local needles=()
    while [[ $# -gt 0 && "$1" != "--" ]]; do
        needles+=("$1")
        shift
    done
    [[ $# -gt 0 ]] || fail "expect_error without --"
    shift
    run "$@"
    assert_rc "$code"
    assert_empty "$OUT/stdout"
    assert_one_line "$OUT/stderr"
    assert_contains "$OUT/stderr" "odesim: error: "
    local n
    for n in "${needles[@]}"; do
        assert_contains "$OUT/stderr" "$n"
    done
    assert_run_dir_empty
}
# expect_usage_error NEEDLE... -- ARGS...: expect_error with exit code 2 (usage or invalid input).
expect_usage_error() { expect_error 2 "$@"; }

# check_table FILE HEADER ROWS: the exact header and the number of data rows; no NaN or Inf anywhere.
check_table() { py table "$1" "$2" "$3"; }

# load_methods: `odesim methods` (a CSV with a header row, the method's name first) saved as $METHODS_CSV;
# METHODS the built-in methods' names in its order (what --methods all and the studies run), PARTITIONED
# those of them that are symplectic (the partitioned methods: no stability function R(z), which
# `stability --region` refuses). Cases take the methods
# from here rather than listing them, so that a new method needs no test edited.
load_methods() {
    run methods
    assert_rc 0
    METHODS_CSV=$OUT/methods.csv
    cp "$OUT/stdout" "$METHODS_CSV"
    METHODS=()
    PARTITIONED=()
    # The columns by name, from the header (name first; the quoted description, last, may hold commas).
    local header row cols i name symplectic source
    {
        IFS=, read -r -a header
        declare -A col=()
        for i in "${!header[@]}"; do col[${header[i]}]=$i; done
        [[ -n "${col[symplectic]:-}" && -n "${col[source]:-}" ]] || fail "odesim methods: no symplectic or source column"
        while IFS= read -r row; do
            IFS=, read -r -a cols <<<"$row"
            name=${cols[0]} symplectic=${cols[${col[symplectic]}]} source=${cols[${col[source]}]}
            [[ "$source" == built-in ]] || continue # the library's tableaus: not in --methods all
            METHODS+=("$name")
            [[ "$symplectic" != true ]] || PARTITIONED+=("$name")
        done
    } <"$METHODS_CSV"
    [[ ${#METHODS[@]} -gt 0 ]] || fail "odesim methods lists no method"
}

# The outputs of a scene run, for the error cases: none of them may be written.
# shellcheck disable=SC2034 # used by the topic files
OUTS=(-o out.csv --summary s.json)

# harness_main "$@": the command line of a topic file (see the top of this file).
harness_main() {
    if [[ "${1:-}" == "--list" ]]; then
        # Every case is written out, once: a name defined twice would run only its last definition.
        local defined listed
        defined=$(grep -o '^case_[A-Za-z0-9_]*()' "$0" | sed 's/^case_//; s/()$//' | sort)
        listed=$(declare -F | sed -n 's/^declare -f case_//p' | sort)
        if [[ "$defined" != "$listed" ]]; then
            echo "$0: the cases defined at the start of a line and those bash knows differ:" >&2
            diff <(echo "$defined") <(echo "$listed") >&2
            exit 1
        fi
        echo "$listed"
        exit 0
    fi
    [[ $# -eq 3 ]] || {
        echo "usage: $0 --list | $0 ODESIM SCENARIOS_DIR CASE" >&2
        exit 2
    }
    ODESIM=$1
    SCENARIOS=$2
    CASE=$3
    PY=${PYTHON:-python3}
    [[ -x "$ODESIM" ]] || { echo "FAIL: no executable $ODESIM" >&2; exit 1; }
    [[ -d "$SCENARIOS" ]] || { echo "FAIL: no folder $SCENARIOS" >&2; exit 1; }
    declare -F "case_$CASE" >/dev/null || { echo "FAIL: no case '$CASE' in $0" >&2; exit 1; }

    # A fresh folder of the case's own (mkdir fails rather than reuse one that exists).
    TMP=${TMPDIR:-/tmp}/odesim-cli.$$.$RANDOM$RANDOM
    RUN=$TMP/run
    IN=$TMP/in
    OUT=$TMP/out
    mkdir -m 700 "$TMP" "$RUN" "$IN" "$OUT" || exit 1
    trap 'rm -rf "$TMP"' EXIT

    # A case fails by calling fail; a nonzero status at its end means a check whose result went unused.
    "case_$CASE" || fail "case_$CASE ended with status $? (an unchecked command?)"
    echo "PASS [$CASE]"
}
