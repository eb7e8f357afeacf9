#!/usr/bin/env bash
# Command-line tests of odesim: each case_<name> function below is one CTest test, cli.<name>.
#
#   cli_test.sh --list                     the case names, one a line (CMake reads them at configure time)
#   cli_test.sh ODESIM SCENARIOS CASE      run one case against the binary ODESIM
#
# Every case runs in its own fresh temporary folder: the binary's working directory is $RUN (which the
# error cases require to stay empty), inputs the case writes go to $IN, captured output to $OUT.
# Environment: PYTHON (default python3), ODESIM_VERSION_EXPECTED (default: only the version's shape is checked).
set -u
shopt -s nullglob dotglob
export LC_ALL=C

# ---------------------------------------------------------------------------------------------------------
# Harness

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

# slurp FILE: the whole of FILE (up to a NUL byte) in SLURPED.
slurp() {
    SLURPED=""
    IFS= read -r -d '' SLURPED <"$1"
}

# run_to NAME ARGS...: like run, then keep stdout as $OUT/NAME.
run_to() {
    local name=$1
    shift
    run "$@"
    cp "$OUT/stdout" "$OUT/$name"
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
    [[ "$want" == "$got" ]] || fail "the working directory holds [$(echo $got)], expected [$(echo $want)]"
}

# assert_one_line FILE: exactly one line, newline-terminated, with no control characters in it
# (no CR, no escape sequences: what the user sees is one line).
assert_one_line() {
    slurp "$1"
    local what newlines
    what="$(basename "$1") is not exactly one clean line"
    [[ "$SLURPED" == *$'\n' ]] || fail "$what: does not end with a newline"
    newlines=${SLURPED//[!$'\n']/}
    [[ ${#newlines} -eq 1 ]] || fail "$what: ${#newlines} lines"
    [[ "${SLURPED%$'\n'}" != *[[:cntrl:]]* ]] || fail "$what: control characters in it"
    [[ $(wc -c <"$1") -eq ${#SLURPED} ]] || fail "$what: NUL bytes in it"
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
expect_usage_error() { expect_error 2 "$@"; }

# py ARGS...: a Python snippet from stdin, with sys.argv = ["-c", ARGS...] and the helpers of PYLIB.
# (-I -S: no site import, no user environment; only the standard library is needed, and it starts twice as fast.)
PYLIB='
import csv, json, math, sys

def check(cond, what):
    if not cond:
        print("python check failed:", what, file=sys.stderr)
        sys.exit(1)

def read_csv(path):
    """(header, rows) with rows as lists of strings."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    check(rows, f"{path} is empty")
    return rows[0], rows[1:]

def _no_constant(name):
    raise ValueError(f"non-finite JSON constant {name}")

def load_json(path):
    with open(path) as f:
        data = json.load(f, parse_constant=_no_constant)
    check(isinstance(data, dict), "the summary is not a JSON object")
    return data

COMMON_KEYS = ["scene", "method", "dt_s", "steps", "rhs_evals", "status", "t_end_s", "mean_rel_error_pct",
               "max_abs_error_m", "rms_error_m", "final_error_m", "ns_per_step"]
CANNON_KEYS = ["muzzle_speed_mps", "impact_t_s", "impact_x_m", "impact_z_m", "impact_speed_mps", "range_m",
               "apex_m", "exact_impact_t_s", "exact_impact_x_m", "exact_impact_z_m", "impact_error_m"]
SPRING_KEYS = ["energy_error_rel", "period_s"]

def check_keys(data, required, forbidden=()):
    missing = [k for k in required if k not in data]
    check(not missing, f"missing summary keys {missing}")
    present = [k for k in forbidden if k in data]
    check(not present, f"unexpected summary keys {present}")

def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)
'
py() {
    "$PY" -I -S -c "$PYLIB
$(cat)" "$@"
}

CANNON_HEADER="t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps"
SPRING_HEADER="t_s,y_m,v_mps"

# ---------------------------------------------------------------------------------------------------------
# Help and version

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

case_help_methods() {
    run methods --help
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_contains "$OUT/stdout" "methods"
    assert_contains "$OUT/stdout" "--help"
    assert_contains "$OUT/stdout" "--version"
}

check_version() {
    run "$@" --version
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_one_line "$OUT/stdout"
    local line
    line=$(cat "$OUT/stdout")
    [[ "$line" =~ ^odesim\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "version line '$line' is not 'odesim X.Y.Z'"
    if [[ -n "${ODESIM_VERSION_EXPECTED:-}" ]]; then
        [[ "$line" == "odesim $ODESIM_VERSION_EXPECTED" ]] || fail "version '$line', expected 'odesim $ODESIM_VERSION_EXPECTED'"
    fi
}
case_version_top() { check_version; }
case_version_cannon() { check_version cannon; }
case_version_spring() { check_version spring; }
case_version_methods() { check_version methods; }

# ---------------------------------------------------------------------------------------------------------
# methods

case_methods_csv() {
    run methods
    assert_rc 0
    assert_empty "$OUT/stderr"
    py "$OUT/stdout" <<'EOF' || fail "odesim methods CSV"
header, rows = read_csv(sys.argv[1])
check(header == ["name", "order", "stages", "implicit", "symplectic", "description"], f"header {header}")
names = [r[0] for r in rows]
check(names == ["euler", "symplectic-euler", "midpoint", "heun", "rk4", "verlet", "backward-euler", "trapezoid"],
      f"method rows {names}")
for r in rows:
    check(len(r) == 6, f"row {r} has {len(r)} cells")
    check(int(r[1]) >= 1 and int(r[2]) >= 1, f"order/stages of {r}")
    check(r[3] in ("true", "false") and r[4] in ("true", "false"), f"implicit/symplectic of {r}")
    check(r[5] != "", f"no description in {r}")
by = {r[0]: r for r in rows}
check(by["rk4"][1] == "4" and by["euler"][1] == "1", "orders of rk4 / euler")
check(by["backward-euler"][3] == "true" and by["rk4"][3] == "false", "implicit flags")
check(by["verlet"][4] == "true" and by["euler"][4] == "false", "symplectic flags")
EOF
    # The first line is exactly the header (no BOM, no spaces).
    [[ "$(head -n 1 "$OUT/stdout")" == "name,order,stages,implicit,symplectic,description" ]] ||
        fail "first line is not the exact header"
}

# ---------------------------------------------------------------------------------------------------------
# Trajectories

case_cannon_csv() {
    run cannon -q --summary s.json
    assert_rc 0
    assert_empty "$OUT/stderr"
    [[ "$(head -n 1 "$OUT/stdout")" == "$CANNON_HEADER" ]] || fail "cannon header"
    py "$OUT/stdout" "$RUN/s.json" <<'EOF' || fail "cannon trajectory"
header, rows = read_csv(sys.argv[1])
s = load_json(sys.argv[2])
check(len(rows) == s["steps"] + 1, f"{len(rows)} data rows for {s['steps']} steps")
check(all(len(r) == 7 for r in rows), "a row without 7 cells")
first, last = rows[0], rows[-1]
check(float(first[0]) == 0.0 and all(float(v) == 0.0 for v in first[1:4]), f"first row {first}")
check(float(last[2]) == 0.0, f"last row y_m {last[2]} is not 0")
check(all(float(r[2]) > 0.0 for r in rows[1:-1]), "the ball is below ground before its last row")
check(float(last[0]) == s["impact_t_s"] == s["t_end_s"], "last t_s is not the impact time")
check(float(last[1]) == s["impact_x_m"], "last x_m is not impact_x_m")
ts = [float(r[0]) for r in rows]
check(all(a < b for a, b in zip(ts, ts[1:])), "t_s does not increase")
EOF
}

case_cannon_csv_exact() {
    run_to plain.csv cannon -q
    run_to exact.csv cannon -q --exact
    assert_rc 0
    [[ "$(head -n 1 "$OUT/exact.csv")" == "$CANNON_HEADER,x_exact_m,y_exact_m,z_exact_m,err_m" ]] ||
        fail "cannon --exact header"
    py "$OUT/plain.csv" "$OUT/exact.csv" <<'EOF' || fail "cannon --exact rows"
_, plain = read_csv(sys.argv[1])
_, exact = read_csv(sys.argv[2])
check(len(plain) == len(exact), "--exact changes the number of rows")
for p, e in zip(plain, exact):
    check(len(e) == 11, f"row {e} has {len(e)} cells")
    check(e[:7] == p, "--exact changes the trajectory columns")
    err = float(e[10])
    check(err >= 0.0 and err < 1e-3, f"err_m {err} out of range for rk4")
    d = math.dist([float(v) for v in e[1:4]], [float(v) for v in e[7:10]])
    check(close(err, d, 1e-6) or d < 1e-12, f"err_m {err} is not |x - x_exact| = {d}")
EOF
}

case_spring_csv() {
    run spring -q --summary s.json
    assert_rc 0
    assert_empty "$OUT/stderr"
    [[ "$(head -n 1 "$OUT/stdout")" == "$SPRING_HEADER" ]] || fail "spring header"
    py "$OUT/stdout" "$RUN/s.json" <<'EOF' || fail "spring trajectory"
header, rows = read_csv(sys.argv[1])
s = load_json(sys.argv[2])
check(len(rows) == 2001, f"{len(rows)} data rows, expected 2001")
check(s["steps"] == 2000 and len(rows) == s["steps"] + 1, "rows vs steps")
check(all(len(r) == 3 for r in rows), "a row without 3 cells")
check(rows[0][0] == "0" and rows[-1][0] == "20", f"first/last t_s {rows[0][0]} {rows[-1][0]}")
check(rows[1000][0] == "10", f"t_s of row 1000 is {rows[1000][0]}")
check(float(rows[0][1]) == 0.0 and float(rows[0][2]) == 0.0, "released at rest at y = 0")
EOF
}

case_spring_csv_exact() {
    run_to plain.csv spring -q
    run_to exact.csv spring -q --exact
    assert_rc 0
    [[ "$(head -n 1 "$OUT/exact.csv")" == "$SPRING_HEADER,y_exact_m,err_m" ]] || fail "spring --exact header"
    py "$OUT/plain.csv" "$OUT/exact.csv" <<'EOF' || fail "spring --exact rows"
_, plain = read_csv(sys.argv[1])
_, exact = read_csv(sys.argv[2])
check(len(plain) == len(exact) == 2001, "row counts")
for p, e in zip(plain, exact):
    check(len(e) == 5 and e[:3] == p, f"row {e}")
    check(close(float(e[4]), abs(float(e[1]) - float(e[3])), 1e-6) or float(e[4]) < 1e-12, f"err_m of {e}")
EOF
}

case_spring_dt_not_dividing() {
    run spring -q --dt 0.03 --summary s.json
    assert_rc 0
    py "$OUT/stdout" "$RUN/s.json" <<'EOF' || fail "spring --dt 0.03"
_, rows = read_csv(sys.argv[1])
s = load_json(sys.argv[2])
check(rows[-1][0] == "20", f"last t_s is {rows[-1][0]!r}, expected exactly 20")
check(float(rows[-2][0]) < 20.0, "two rows at t = 20")
check(s["steps"] == 667 and len(rows) == s["steps"] + 1, f"{len(rows)} rows for {s['steps']} steps")
check(s["t_end_s"] == 20, f"t_end_s {s['t_end_s']}")
EOF
}

case_spring_every() {
    run_to full.csv spring -q
    run_to every.csv spring -q --every 100
    assert_rc 0
    py "$OUT/full.csv" "$OUT/every.csv" <<'EOF' || fail "spring --every 100"
hf, full = read_csv(sys.argv[1])
he, every = read_csv(sys.argv[2])
check(hf == he, "--every changes the header")
check(len(every) == 21, f"{len(every)} data rows, expected 21")
check(every == full[::100], "--every 100 rows are not every 100th row of the full run")
check(every[0][0] == "0" and every[-1][0] == "20", "first/last rows")
EOF
}

case_spring_every_dt_not_dividing() {
    run_to full.csv spring -q --dt 0.03
    run_to every.csv spring -q --dt 0.03 --every 100
    assert_rc 0
    py "$OUT/full.csv" "$OUT/every.csv" <<'EOF' || fail "spring --dt 0.03 --every 100"
_, full = read_csv(sys.argv[1])
_, every = read_csv(sys.argv[2])
# 667 steps: rows 0, 100, ..., 600 and the last one (step 667, t = 20).
check(len(full) == 668, f"{len(full)} rows without --every")
check(every == full[0:601:100] + [full[-1]], f"rows {[r[0] for r in every]}")
check(every[-1][0] == "20", "last row t = 20 is missing")
EOF
}

case_cannon_every() {
    run_to full.csv cannon -q
    run_to every.csv cannon -q --every 7
    assert_rc 0
    py "$OUT/full.csv" "$OUT/every.csv" <<'EOF' || fail "cannon --every 7"
_, full = read_csv(sys.argv[1])
_, every = read_csv(sys.argv[2])
want = full[::7] if (len(full) - 1) % 7 == 0 else full[::7] + [full[-1]]
check(every == want, f"{len(every)} rows, expected {len(want)}")
check(float(every[-1][2]) == 0.0, "the impact row is missing")
EOF
}

# ---------------------------------------------------------------------------------------------------------
# Summaries

case_summary_json_cannon() {
    run cannon -q --summary s.json
    assert_rc 0
    assert_empty "$OUT/stderr"
    assert_file "$RUN/s.json"
    py "$RUN/s.json" <<'EOF' || fail "cannon summary JSON"
s = load_json(sys.argv[1])
check_keys(s, COMMON_KEYS + CANNON_KEYS, ["miss_m"] + SPRING_KEYS)
check(s["scene"] == "cannon" and s["method"] == "rk4" and s["status"] == "landed", "scene/method/status")
check(s["dt_s"] == 0.01 and isinstance(s["steps"], int) and s["steps"] > 0, "dt_s/steps")
check(s["rhs_evals"] == 4 * s["steps"] + 2, f"rhs_evals {s['rhs_evals']} for {s['steps']} rk4 steps and the impact")
check(s["muzzle_speed_mps"] == 20, f"muzzle_speed_mps {s['muzzle_speed_mps']}, expected 20")
check(s["t_end_s"] == s["impact_t_s"], "t_end_s != impact_t_s")
check(close(s["impact_t_s"], s["exact_impact_t_s"], 1e-6), "impact time far from the exact one")
check(close(s["range_m"], math.hypot(s["impact_x_m"], s["impact_z_m"])), "range_m")
check(s["apex_m"] > 0 and s["ns_per_step"] > 0, "apex_m / ns_per_step")
EOF
}

case_summary_json_cannon_target() {
    run cannon -q --target 3,4 --summary s.json
    assert_rc 0
    py "$RUN/s.json" <<'EOF' || fail "cannon summary with --target"
s = load_json(sys.argv[1])
check_keys(s, COMMON_KEYS + CANNON_KEYS + ["miss_m"])
want = math.hypot(s["impact_x_m"] - 3, s["impact_z_m"] - 4)
check(close(s["miss_m"], want), f"miss_m {s['miss_m']}, expected {want}")
EOF
}

case_summary_json_spring() {
    run spring -q --summary s.json
    assert_rc 0
    py "$RUN/s.json" <<'EOF' || fail "spring summary JSON"
s = load_json(sys.argv[1])
check_keys(s, COMMON_KEYS + SPRING_KEYS, CANNON_KEYS + ["miss_m"])
check(s["scene"] == "spring" and s["status"] == "completed" and s["steps"] == 2000, "scene/status/steps")
check(s["t_end_s"] == 20, "t_end_s")
check(close(s["period_s"], 2 * math.pi * math.sqrt(5 / 15)), f"period_s {s['period_s']}")
check(0 <= s["energy_error_rel"] < 1e-6, f"energy_error_rel {s['energy_error_rel']}")
EOF
}

check_summary_csv() {
    run "$@" -q --summary s.json
    assert_rc 0
    run "$@" -q --summary s.csv
    assert_rc 0
    py "$RUN/s.json" "$RUN/s.csv" <<'EOF' || fail "summary CSV of $*"
s = load_json(sys.argv[1])
text = open(sys.argv[2]).read()
check(text.endswith("\n") and text.count("\n") == 2, f"{text.count(chr(10))} lines, expected 2")
header, rows = read_csv(sys.argv[2])
check(header == list(s.keys()), f"CSV header {header} != JSON keys {list(s.keys())}")
check(len(rows) == 1 and len(rows[0]) == len(header), "value row")
row = dict(zip(header, rows[0]))
for k, v in s.items():
    if k == "ns_per_step":
        continue  # a timing, differs between runs
    if v is None:
        check(row[k] == "", f"{k}: {row[k]!r} for a missing value")
    elif isinstance(v, str):
        check(row[k] == v, f"{k}: {row[k]!r} != {v!r}")
    elif isinstance(v, bool):
        check(row[k] == ("true" if v else "false"), f"{k}: {row[k]!r} != {v!r}")
    else:
        check(float(row[k]) == v, f"{k}: {row[k]} != {v}")
EOF
}
case_summary_csv_cannon() { check_summary_csv cannon --target 1,2; }
case_summary_csv_spring() { check_summary_csv spring; }

# ---------------------------------------------------------------------------------------------------------
# Output file, quiet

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
        py "$ODESIM" "$mode" <<'EOF' || fail "closed pipe ($mode SIGPIPE)"
import signal, subprocess
odesim, mode = sys.argv[1], sys.argv[2]
pre = (lambda: signal.signal(signal.SIGPIPE, signal.SIG_IGN)) if mode == "ignored" else None
p = subprocess.Popen([odesim, "cannon", "--dt", "1e-6"], stdout=subprocess.PIPE,
                     stderr=subprocess.PIPE, preexec_fn=pre)
first = p.stdout.readline()
p.stdout.close()
err = p.stderr.read()
rc = p.wait(timeout=20)
check(first.startswith(b"t_s,"), f"first line {first!r}")
check(rc == -signal.SIGPIPE, f"exit status {rc}, expected death by SIGPIPE")
check(err == b"", f"stderr {err!r}")
EOF
    done
}

# An interrupted run (SIGTERM, SIGINT, SIGHUP) leaves the existing output files untouched and no
# temporary behind.
case_interrupted_run_keeps_old_output() {
    local sig
    for sig in TERM INT HUP; do
        printf 'old\n' >"$RUN/out.csv"
        printf '{}\n' >"$RUN/s.json"
        py "$ODESIM" "$RUN" "$sig" <<'EOF' || fail "SIG$sig"
import os, signal, subprocess, time
odesim, run, name = sys.argv[1], sys.argv[2], sys.argv[3]
sig = getattr(signal, "SIG" + name)
# About 10^8 steps: long enough to be interrupted mid-run.
p = subprocess.Popen([odesim, "spring", "--dt", "1e-7", "--duration", "10", "--every", "1000", "-q",
                      "-o", "out.csv", "--summary", "s.json"], cwd=run)
deadline = time.time() + 10
while not any(".tmp." in f for f in os.listdir(run)):
    check(time.time() < deadline, "no temporary file appeared")
    check(p.poll() is None, "the run ended before it could be interrupted")
    time.sleep(0.01)
time.sleep(0.05)
p.send_signal(sig)
rc = p.wait(timeout=20)
check(rc == -sig, f"exit status {rc}, expected death by SIG{name}")
check(sorted(os.listdir(run)) == ["out.csv", "s.json"], f"left behind: {sorted(os.listdir(run))}")
check(open(os.path.join(run, "out.csv")).read() == "old\n", "out.csv was changed")
check(open(os.path.join(run, "s.json")).read() == "{}\n", "s.json was changed")
EOF
    done
}

# ---------------------------------------------------------------------------------------------------------
# Invalid input: exit 2, one line on stderr naming the flag and the value, no stdout, no files.

OUTS=(-o out.csv --summary s.json)

# corpus NAME NEEDLE... -- ARGS...: defines the case bad_NAME, a usage error: exit 2, nothing on stdout,
# one line on stderr containing every NEEDLE, no file written.
corpus() {
    local name=$1 quoted
    shift
    printf -v quoted '%q ' "$@"
    eval "case_bad_${name}() { expect_usage_error $quoted; }"
}

# The bad values each numeric flag is tried with. Real flags take the kinds that are invalid for them
# (a flag that allows 0 is not tried with 0); whole-number flags have their own set.
declare -A BAD_REAL=([text]=abc [empty]="" [nan]=nan [inf]=inf [ninf]=-inf [neg]=-1 [zero]=0 [huge]=1e300
                     [nhuge]=-1e300 [overflow]=1e999)
declare -A BAD_WHOLE=([text]=abc [empty]="" [neg]=-1 [zero]=0 [huge]=99999999999999999999 [frac]=1.5
                      [exp]=1e3 [nan]=nan)
POSITIVE="text empty nan inf ninf neg zero huge overflow" # (lo, hi] or [lo, hi] with lo > 0
NONNEG="text empty nan inf ninf neg huge overflow"        # [0, hi]
SIGNED="text empty nan inf ninf huge nhuge overflow"      # [-hi, hi]
WHOLE="text empty neg zero huge frac exp nan"             # whole numbers >= 1

# numeric ID KINDS TABLE FLAG -- ARGS...: the cases bad_ID_<kind>: ARGS then FLAG with each bad value;
# the message names the flag and quotes the value.
numeric() {
    local id=$1 kinds=$2 table=$3 flag=$4
    shift 5
    local kind value
    for kind in $kinds; do
        eval "value=\${$table[$kind]}"
        corpus "${id}_$kind" "$flag:" "'$value'" -- "$@" "$flag" "$value"
    done
}

# Every numeric flag of the scenes (the studies and aim share these validators).
numeric cannon_mass "$POSITIVE" BAD_REAL --mass -- cannon "${OUTS[@]}"
numeric cannon_powder "$POSITIVE" BAD_REAL --powder -- cannon "${OUTS[@]}"
numeric cannon_force_per_kg "$POSITIVE" BAD_REAL --force-per-kg -- cannon "${OUTS[@]}"
numeric cannon_contact_time "$POSITIVE" BAD_REAL --contact-time -- cannon "${OUTS[@]}"
numeric cannon_azimuth "$SIGNED" BAD_REAL --azimuth -- cannon "${OUTS[@]}"
numeric cannon_elevation "$POSITIVE" BAD_REAL --elevation -- cannon "${OUTS[@]}"
numeric cannon_drag "$NONNEG" BAD_REAL --drag -- cannon "${OUTS[@]}"
numeric cannon_gravity "$POSITIVE" BAD_REAL --gravity -- cannon "${OUTS[@]}"
numeric cannon_hit_radius "$NONNEG" BAD_REAL --hit-radius -- cannon --target 100,0 "${OUTS[@]}"
numeric cannon_dt "$POSITIVE" BAD_REAL --dt -- cannon "${OUTS[@]}"
numeric cannon_every "$WHOLE" BAD_WHOLE --every -- cannon "${OUTS[@]}"
numeric cannon_max_steps "$WHOLE" BAD_WHOLE --max-steps -- cannon "${OUTS[@]}"
numeric spring_mass "$POSITIVE" BAD_REAL --mass -- spring "${OUTS[@]}"
numeric spring_k "$POSITIVE" BAD_REAL --k -- spring "${OUTS[@]}"
numeric spring_damping "$NONNEG" BAD_REAL --damping -- spring "${OUTS[@]}"
numeric spring_gravity "$NONNEG" BAD_REAL --gravity -- spring "${OUTS[@]}"
numeric spring_y0 "$SIGNED" BAD_REAL --y0 -- spring "${OUTS[@]}"
numeric spring_v0 "$SIGNED" BAD_REAL --v0 -- spring "${OUTS[@]}"
numeric spring_duration "$POSITIVE" BAD_REAL --duration -- spring "${OUTS[@]}"
numeric spring_dt "$POSITIVE" BAD_REAL --dt -- spring "${OUTS[@]}"
numeric spring_every "$WHOLE" BAD_WHOLE --every -- spring "${OUTS[@]}"
numeric spring_max_steps "$WHOLE" BAD_WHOLE --max-steps -- spring "${OUTS[@]}"
# The numeric flags of the other subcommands.
numeric aim_dt "$POSITIVE" BAD_REAL --dt -- aim --target 100,0 -o out.csv
numeric aim_max_steps "$WHOLE" BAD_WHOLE --max-steps -- aim --target 100,0 -o out.csv
numeric aim_mass "$POSITIVE" BAD_REAL --mass -- aim --target 100,0 -o out.csv
numeric sweep_max_steps "$WHOLE" BAD_WHOLE --max-steps -- sweep cannon -o out.csv
numeric sweep_spring_k "$POSITIVE" BAD_REAL --k -- sweep spring -o out.csv
numeric order_max_steps "$WHOLE" BAD_WHOLE --max-steps -- order spring -o out.csv
numeric timing_steps "$WHOLE" BAD_WHOLE --steps -- timing cannon -o out.csv
numeric timing_min_time_ms "$POSITIVE" BAD_REAL --min-time-ms -- timing spring -o out.csv
numeric stability_drag "$NONNEG" BAD_REAL --drag -- stability cannon -o out.csv

# A few spellings the tables miss.
corpus dt_nan_upper --dt NaN -- cannon --dt NaN "${OUTS[@]}"
corpus dt_infinity --dt Infinity -- spring --dt Infinity "${OUTS[@]}"
corpus dt_hex --dt 0x1p-4 -- spring --dt 0x1p-4 "${OUTS[@]}"
corpus dt_trailing_unit --dt 0.01s -- cannon --dt 0.01s "${OUTS[@]}"
corpus dt_space --dt "' 0.01'" -- cannon --dt " 0.01" "${OUTS[@]}"
corpus elevation_91 --elevation 91 -- cannon --elevation 91 "${OUTS[@]}"
corpus mass_missing_value --mass -- cannon "${OUTS[@]}" --mass
corpus mass_twice --mass -- cannon --mass 1 --mass 2 "${OUTS[@]}"
corpus timing_min_time_ms_huge --min-time-ms 1e6 -- timing cannon --min-time-ms 1e6 -o out.csv
corpus timing_steps_over_max_steps --steps 1000 --max-steps -- timing cannon --steps 1000 --max-steps 10 -o out.csv
corpus timing_steps_huge --steps 200000000 -- timing cannon --steps 200000000 -o out.csv

# Steps against the run: longer than it, or more of them than --max-steps.
corpus spring_dt_longer_than_duration --dt 30 "--duration 20" -- spring --dt 30 "${OUTS[@]}"
corpus cannon_dt_longer_than_flight --dt 5 flight -- cannon --dt 5 "${OUTS[@]}"
corpus aim_dt_longer_than_flight --dt 5 flight -- aim --target 100,0 --dt 5 -o out.csv
corpus max_steps_cannon --max-steps 10 -- cannon --max-steps 10 "${OUTS[@]}"
corpus max_steps_spring --max-steps 10 -- spring --max-steps 10 "${OUTS[@]}"
corpus max_steps_default --max-steps 1000000000 -- spring --dt 1e-9 "${OUTS[@]}"
corpus max_steps_sweep --max-steps 100 -- sweep cannon --dt 0.001,0.01 --max-steps 100 -o out.csv
corpus max_steps_aim --max-steps 100 -- aim --target 100,0 --dt 0.001 --max-steps 100 -o out.csv

# Names: methods, flags, subcommands, summary paths.
corpus method_unknown --method foo -- cannon --method foo "${OUTS[@]}"
corpus method_empty --method "''" -- spring --method "" "${OUTS[@]}"
corpus method_case --method RK4 -- spring --method RK4 "${OUTS[@]}"
corpus aim_method_unknown --method foo -- aim --target 100,0 --method foo -o out.csv
corpus flag_unknown --bogus -- cannon --bogus "${OUTS[@]}"
corpus flag_unknown_study --bogus -- sweep spring --bogus -o out.csv
corpus flag_of_other_scene --k -- cannon --k 3 "${OUTS[@]}"
corpus flag_single_dash -mass -- cannon -mass 2 "${OUTS[@]}"
corpus subcommand_unknown bogus "allowed: cannon, spring, sweep, order, timing, stability, aim, methods" -- bogus "${OUTS[@]}"
corpus subcommand_missing subcommand --
corpus subcommand_scene_unknown moon -- sweep moon -o out.csv
corpus summary_extension --summary x.txt -- cannon -o out.csv --summary x.txt
corpus summary_empty --summary "''" -- cannon -o out.csv --summary ""
corpus solve_unknown --solve -- aim --target 1,1 --solve azimuth -o out.csv
corpus arc_unknown --arc -- aim --target 1,1 --arc middle -o out.csv
corpus aim_target_missing --target -- aim -o out.csv

# Lists and ranges: --target, --methods, --dt, --dt-range, --re/--im.
corpus target_one_number --target "'1'" -- cannon --target 1 "${OUTS[@]}"
corpus target_three_numbers --target 1,2,3 -- cannon --target 1,2,3 "${OUTS[@]}"
corpus target_not_numbers --target a,b -- cannon --target a,b "${OUTS[@]}"
corpus target_empty --target "''" -- cannon --target "" "${OUTS[@]}"
corpus target_empty_item --target "',5'" -- aim --target ,5 -o out.csv
corpus target_nan --target nan,1 -- aim --target nan,1 -o out.csv
corpus target_inf --target 1,-inf -- aim --target 1,-inf -o out.csv
corpus target_huge --target 1e300,0 -- aim --target 1e300,0 -o out.csv
corpus methods_duplicated --methods rk4,rk4 twice -- sweep cannon --methods rk4,rk4 -o out.csv
corpus methods_unknown --methods rk5 -- order spring --methods euler,rk5 -o out.csv
corpus methods_empty --methods "''" -- sweep spring --methods "" -o out.csv
corpus methods_empty_item --methods euler,,rk4 -- timing spring --methods euler,,rk4 -o out.csv
corpus methods_trailing_comma --methods rk4, -- stability spring --methods rk4, -o out.csv
corpus dt_list_empty --dt "''" -- sweep cannon --dt "" -o out.csv
corpus dt_list_empty_item --dt 0.1,,0.2 -- sweep cannon --dt 0.1,,0.2 -o out.csv
corpus dt_list_duplicated --dt twice -- timing spring --dt 0.1,0.1 -o out.csv
corpus dt_list_out_of_order --dt "after a longer step" -- sweep spring --dt 0.1,0.01 -o out.csv
corpus dt_list_negative --dt -0.1 -- sweep spring --dt 0.1,-0.1 -o out.csv
corpus dt_list_nan --dt nan -- order cannon --dt 0.001,nan -o out.csv
corpus dt_list_huge --dt 1e300 -- sweep spring --dt 0.1,1e300 -o out.csv
corpus dt_list_semicolons --dt "0.1;0.2" -- sweep cannon --dt "0.1;0.2" -o out.csv
corpus dt_list_longer_than_duration --dt 30 -- sweep spring --dt 0.1,30 -o out.csv
corpus dt_range_reversed --dt-range 0.1:0.01:5 "LO < HI" -- sweep cannon --dt-range 0.1:0.01:5 -o out.csv
corpus dt_range_two_fields --dt-range 0.01:0.1 -- order cannon --dt-range 0.01:0.1 -o out.csv
corpus dt_range_empty --dt-range "''" -- order cannon --dt-range "" -o out.csv
corpus dt_range_zero_lo --dt-range 0:0.1:4 -- sweep spring --dt-range 0:0.1:4 -o out.csv
corpus dt_range_one_point --dt-range 0.01:0.1:1 -- sweep spring --dt-range 0.01:0.1:1 -o out.csv
corpus dt_range_too_many --dt-range 0.001:0.1:100000 -- sweep spring --dt-range 0.001:0.1:100000 -o out.csv
corpus dt_range_fraction_n --dt-range 0.001:0.1:2.5 -- sweep spring --dt-range 0.001:0.1:2.5 -o out.csv
corpus dt_range_nan --dt-range nan:0.1:3 -- order spring --dt-range nan:0.1:3 -o out.csv
corpus dt_range_huge_hi --dt-range 0.1:1e300:3 -- order spring --dt-range 0.1:1e300:3 -o out.csv
corpus dt_and_dt_range --dt -- sweep spring --dt 0.1 --dt-range 0.01:0.1:3 -o out.csv
corpus region_partitioned --region verlet -- stability --region verlet -o out.csv
corpus region_unknown --region foo -- stability --region foo -o out.csv
corpus region_grid_reversed --re 1:-1:5 -- stability --region rk4 --re 1:-1:5 -o out.csv
corpus region_grid_too_fine --im -1:1:5000 -- stability --region rk4 --im -1:1:5000 -o out.csv
corpus region_grid_inf --re -inf:1:5 -- stability --region rk4 --re -inf:1:5 -o out.csv
corpus stability_nothing stability -- stability
corpus study_without_scene -- sweep --methods all

# Config errors.
case_bad_config_missing_file() {
    expect_usage_error --config nofile.toml -- cannon --config "$IN/nofile.toml" "${OUTS[@]}"
}

case_bad_config_unknown_key() {
    printf '[cannon]\nmass = 2\nfoo = 3\n' >"$IN/unknown.toml"
    expect_usage_error --config foo unknown.toml -- cannon --config "$IN/unknown.toml" "${OUTS[@]}"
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
        py "$OUT/stdout" "$RUN/s.json" "$sub" <<'EOF' || fail "scenario $name"
_, rows = read_csv(sys.argv[1])
s = load_json(sys.argv[2])
check(s["scene"] == sys.argv[3], "scene")
check(s["status"] == ("landed" if sys.argv[3] == "cannon" else "completed"), f"status {s['status']}")
check(len(rows) == s["steps"] + 1, "rows vs steps")
EOF
        count=$((count + 1))
    done
    [[ $count -ge 6 ]] || fail "only $count scenarios found in $SCENARIOS"
}

case_scenario_values_applied() {
    run cannon --config "$SCENARIOS/cannon-light-drag.toml" -q --summary s.json
    assert_rc 0
    py "$RUN/s.json" <<'EOF' || fail "cannon-light-drag values"
s = load_json(sys.argv[1])
# powder 4 kg * 10000 N/kg * 0.002 s / 2 kg; azimuth 30 deg: z/x = tan 30.
check(s["muzzle_speed_mps"] == 40, f"muzzle_speed_mps {s['muzzle_speed_mps']}")
check(close(s["exact_impact_z_m"] / s["exact_impact_x_m"], math.tan(math.radians(30)), 1e-9), "azimuth")
EOF
    run spring --config "$SCENARIOS/spring-10kg.toml" -q --summary s.json
    assert_rc 0
    py "$RUN/s.json" <<'EOF' || fail "spring-10kg values"
s = load_json(sys.argv[1])
check(close(s["period_s"], 2 * math.pi * math.sqrt(10 / 20)), f"period_s {s['period_s']}")
EOF
}

check_override() {
    run "$@" -q --summary s.json
    assert_rc 0
    py "$RUN/s.json" <<'EOF' || fail "config override: $*"
s = load_json(sys.argv[1])
check(s["muzzle_speed_mps"] == 10, f"muzzle_speed_mps {s['muzzle_speed_mps']}, expected 10 (--mass 4 wins)")
# The rest of the scenario still applies: drag 0, 45 degrees, v0 = 10: range v0^2/g.
check(close(s["exact_impact_x_m"], 100 / 9.81, 1e-9), f"exact_impact_x_m {s['exact_impact_x_m']}")
EOF
}
case_config_override_after() { check_override cannon --config "$SCENARIOS/cannon-drag-free.toml" --mass 4; }
case_config_override_before_flag() { check_override cannon --mass 4 --config "$SCENARIOS/cannon-drag-free.toml"; }
case_config_override_before_subcommand() { check_override --config "$SCENARIOS/cannon-drag-free.toml" cannon --mass 4; }

# ---------------------------------------------------------------------------------------------------------
# Divergence

case_diverged_spring_euler() {
    run spring --method euler --dt 1.9 --duration 2000 --k 15 --mass 5 -q --summary s.json
    assert_rc 3
    assert_one_line "$OUT/stderr"
    assert_contains "$OUT/stderr" "diverged"
    assert_not_contains_ci "$OUT/stdout" nan
    assert_not_contains_ci "$OUT/stdout" inf
    assert_file "$RUN/s.json"
    assert_not_contains_ci "$RUN/s.json" nan
    assert_not_contains_ci "$RUN/s.json" inf
    py "$OUT/stdout" "$RUN/s.json" <<'EOF' || fail "diverged run"
_, rows = read_csv(sys.argv[1])
s = load_json(sys.argv[2])
check(s["status"] == "diverged", f"status {s['status']}")
check_keys(s, COMMON_KEYS + SPRING_KEYS)
vals = [abs(float(v)) for r in rows for v in r]
check(all(math.isfinite(v) for v in vals), "non-finite value in the trajectory")
check(max(vals) < 1e100, "a row past the divergence limit")
check(max(vals) > 1e90, f"largest |value| {max(vals)}: the run did not really blow up")
check(len(rows) >= 2, "no trajectory before the divergence")
check(float(rows[-1][0]) < 2000, "the run reached its end")
EOF
}

# ---------------------------------------------------------------------------------------------------------
# Long runs: constant memory, and a progress line on a terminal only

# Peak memory does not grow with the run: 10^3 and 10^6 steps, every row written (to /dev/null, which is
# written in place), peak within 1 MB of each other; a byte kept per step or per row would show as
# megabytes. (The README's 10^8-step figure is measured with /usr/bin/time.)
case_memory_independent_of_steps() {
    py "$ODESIM" "$RUN" <<'EOF' || fail "memory"
import os, subprocess
odesim, run = sys.argv[1], sys.argv[2]
def peak_kb(duration):
    p = subprocess.Popen([odesim, "spring", "--dt", "1e-5", "--duration", duration, "-q", "-o", "/dev/null"],
                         cwd=run)
    _, status, usage = os.wait4(p.pid, 0)
    check(os.waitstatus_to_exitcode(status) == 0, f"exit status {status}")
    return usage.ru_maxrss
small, large = peak_kb("0.01"), peak_kb("10")
check(large - small < 1024, f"peak RSS {small} kB at 1e3 steps, {large} kB at 1e6 steps")
EOF
}

# A run longer than a second shows its progress on stderr when stderr is a terminal (rewritten in place;
# tests/io/progress_test.cpp checks the erasing), and with stderr a file, nothing. The runs are far longer
# than needed and are interrupted once there is something to see, so the case stays short even under the
# sanitizers.
case_progress_on_terminal_only() {
    py "$ODESIM" "$RUN" <<'EOF' || fail "progress line"
import os, pty, select, signal, subprocess, time
odesim, run = sys.argv[1], sys.argv[2]
args = [odesim, "spring", "--dt", "1e-7", "--duration", "90", "-q", "--every", "1000000", "-o", "out.csv"]
master, slave = pty.openpty()
p = subprocess.Popen(args, cwd=run, stderr=slave)
os.close(slave)
seen, deadline = b"", time.time() + 20
while b"\x1b[K" not in seen and time.time() < deadline and p.poll() is None:
    if select.select([master], [], [], 0.5)[0]:
        seen += os.read(master, 4096)
check(p.poll() is None, f"the run ended early, exit status {p.returncode}")
p.send_signal(signal.SIGTERM)
p.wait()
check(seen.startswith(b"\rodesim: ") and b" % (t = " in seen and b"\n" not in seen,
      f"no progress line on the terminal: {seen[:200]!r}")
with open(os.path.join(run, "err.txt"), "wb") as err:
    p = subprocess.Popen(args, cwd=run, stderr=err)
    time.sleep(3)
    p.send_signal(signal.SIGTERM)
    p.wait()
check(os.path.getsize(os.path.join(run, "err.txt")) == 0, "progress written to a file")
EOF
}

# ---------------------------------------------------------------------------------------------------------
# Determinism

case_deterministic() {
    local spec
    for spec in "cannon cannon-light-drag.toml" "spring spring-damped.toml"; do
        set -- $spec
        run_to a.csv "$1" --config "$SCENARIOS/$2" -q --exact
        assert_rc 0
        run_to b.csv "$1" --config "$SCENARIOS/$2" -q --exact
        assert_rc 0
        assert_nonempty "$OUT/a.csv"
        cmp -s "$OUT/a.csv" "$OUT/b.csv" || fail "two runs of $2 differ"
    done
    # The studies without timing columns, and the file outputs, byte for byte too.
    local i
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

# ---------------------------------------------------------------------------------------------------------
# Studies: sweep, order, timing, stability

SWEEP_COMMON="scene,method,dt_s,steps,rhs_evals,status,mean_rel_error_pct,max_abs_error_m,rms_error_m,final_error_m,ns_per_step,ns_per_sim_s"

# check_table FILE HEADER ROWS: the exact header and the number of data rows; no NaN or Inf anywhere.
check_table() {
    py "$1" "$2" "$3" <<'PY'
path, header, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
h, rows = read_csv(path)
check(",".join(h) == header, f"header {','.join(h)!r}, expected {header!r}")
check(len(rows) == n, f"{len(rows)} rows, expected {n}")
for r in rows:
    check(len(r) == len(h), f"row {r} has {len(r)} cells")
    for cell in r:
        check(cell.lower() not in ("nan", "-nan", "inf", "-inf"), f"non-finite cell in {r}")
PY
}

case_sweep_cannon_columns() {
    run sweep cannon --config "$SCENARIOS/cannon-drag-free.toml" --methods euler,midpoint,rk4 --dt 0.01,0.05,0.1
    assert_rc 0
    check_table "$OUT/stdout" "$SWEEP_COMMON,impact_error_m,mass_kg,powder_kg,force_per_kg_n,contact_time_s,azimuth_deg,elevation_deg,drag_kg_per_s,gravity_mps2" 9
    # the seed's case: drag 0 in the parameter columns, every run landed, ns_per_sim_s = ns_per_step·steps/t_end
    py "$OUT/stdout" <<'PY'
h, rows = read_csv(sys.argv[1])
col = {k: i for i, k in enumerate(h)}
for r in rows:
    check(r[col["drag_kg_per_s"]] == "0", "drag column")
    check(r[col["status"]] == "landed", "status")
    check(float(r[col["ns_per_step"]]) > 0, "ns_per_step")
    check(float(r[col["ns_per_sim_s"]]) > float(r[col["ns_per_step"]]), "ns per simulated second exceeds ns per step for dt < 1 s")
PY
}

case_sweep_spring_range() {
    run sweep spring --methods all --dt-range 0.001:0.1:5
    assert_rc 0
    check_table "$OUT/stdout" "$SWEEP_COMMON,energy_error_rel,mass_kg,k_n_per_m,damping_kg_per_s,gravity_mps2,y0_m,v0_mps,duration_s" 40
    py "$OUT/stdout" <<'PY'
h, rows = read_csv(sys.argv[1])
col = {k: i for i, k in enumerate(h)}
dts = sorted({float(r[col["dt_s"]]) for r in rows})
check(len(dts) == 5 and close(dts[0], 0.001) and close(dts[-1], 0.1), f"dt values {dts}")
ratios = [dts[i + 1] / dts[i] for i in range(4)]
check(all(close(q, ratios[0], 1e-9) for q in ratios), f"not log-spaced: {ratios}")
check(len({r[col["method"]] for r in rows}) == 8, "all eight methods")
PY
}

# The order study recovers every method's declared order (max_abs norm) on both default scenes.
check_order() {
    run order "$1"
    assert_rc 0
    py "$OUT/stdout" "$1" <<'PY'
h, rows = read_csv(sys.argv[1])
check(",".join(h) == "scene,method,norm,declared_order,estimated_order,dt_lo_s,dt_hi_s,r2,points,note", f"header {h}")
col = {k: i for i, k in enumerate(h)}
traj = [r for r in rows if r[col["norm"]] == "max_abs"]
check(len(traj) == 8, f"{len(traj)} max_abs rows")
for r in traj:
    est, dec = float(r[col["estimated_order"]]), int(r[col["declared_order"]])
    check(abs(est - dec) <= 0.15, f"{r[col['method']]}: estimated {est}, declared {dec}")
    check(float(r[col["dt_lo_s"]]) < float(r[col["dt_hi_s"]]), "range")
    check(float(r[col["r2"]]) > 0.99, "r2")
for r in rows:
    # a refusal has no estimate and says why
    check((r[col["estimated_order"]] == "") == (r[col["note"]] != ""), f"estimate and note: {r}")
PY
}
case_order_cannon() { check_order cannon; }
case_order_spring() { check_order spring; }

case_order_refuses_exact_methods() {
    # drag-free, RK4 is exact: only round-off is left, and the study says so instead of fitting it
    run order cannon --drag 0 --methods rk4
    assert_rc 0
    assert_contains "$OUT/stdout" "rk4,max_abs,4,,,,,0,no asymptotic range"
}

case_timing_columns() {
    run timing spring --methods euler,rk4 --steps 500 --dt 0.02,0.05,0.5 --min-time-ms 1
    assert_rc 0
    check_table "$OUT/stdout" "scene,method,dt_s,steps,rhs_evals_per_step,repeats,min_us,median_us,max_us,ns_per_step,status" 6
    py "$OUT/stdout" <<'PY'
h, rows = read_csv(sys.argv[1])
col = {k: i for i, k in enumerate(h)}
for r in rows:
    check(r[col["steps"]] == "500", "500 steps")
    lo, mid, hi = (float(r[col[k]]) for k in ("min_us", "median_us", "max_us"))
    check(0 < lo <= mid <= hi, f"min <= median <= max: {r}")
    check(int(r[col["repeats"]]) >= 10, "repeats")
check({r[col["rhs_evals_per_step"]] for r in rows if r[col["method"]] == "rk4"} == {"4"}, "rk4 stages")
PY
}

case_stability_spring() {
    run stability spring --config "$SCENARIOS/spring-5kg.toml"
    assert_rc 0
    check_table "$OUT/stdout" "scene,method,theory,theory_dt_max_s,measured_dt_max_s,criterion,horizon_s,note" 8
    py "$OUT/stdout" <<'PY'
h, rows = read_csv(sys.argv[1])
col = {k: i for i, k in enumerate(h)}
by = {r[col["method"]]: r for r in rows}
want = {"euler": "none", "midpoint": "none", "heun": "none", "rk4": "finite", "symplectic-euler": "finite",
        "verlet": "finite", "backward-euler": "unconditional", "trapezoid": "unconditional"}
for m, kind in want.items():
    check(by[m][col["theory"]] == kind, f"{m}: theory {by[m][col['theory']]}, expected {kind}")
    check((by[m][col["theory_dt_max_s"]] != "") == (kind == "finite"), f"{m}: theory_dt_max_s only when finite")
    check(by[m][col["criterion"]] != "" and float(by[m][col["horizon_s"]]) > 0, f"{m}: criterion and horizon")
w = math.sqrt(15 / 5)
check(close(float(by["rk4"][col["theory_dt_max_s"]]), 2 * math.sqrt(2) / w, 1e-9), "rk4: 2*sqrt(2)/omega")
for m in ("rk4", "symplectic-euler", "verlet"):
    t, s = float(by[m][col["theory_dt_max_s"]]), float(by[m][col["measured_dt_max_s"]])
    check(t * (1 - 1e-3) <= s <= t * 1.02, f"{m}: measured {s} vs theory {t}")
PY
}

case_stability_region() {
    run stability --region rk4 --re -3:1:5 --im -3:3:7
    assert_rc 0
    check_table "$OUT/stdout" "method,re,im,abs_r" 35
    py "$OUT/stdout" <<'PY'
h, rows = read_csv(sys.argv[1])
at = {(float(r[1]), float(r[2])): float(r[3]) for r in rows}
check(at[(0.0, 0.0)] == 1.0, "|R(0)| = 1")
check(close(at[(-1.0, 0.0)], 0.375, 1e-12), "|R(-1)| = 1 - 1 + 1/2 - 1/6 + 1/24")
PY
}

# ---------------------------------------------------------------------------------------------------------
# Fire control: aim, then fire what it found

AIM_HEADER="arc,azimuth_deg,elevation_deg,powder_kg,time_of_flight_s,impact_x_m,impact_z_m,miss_m,exact_elevation_deg,exact_powder_kg"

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
    local line az el kg
    while IFS=, read -r _ az el kg _; do
        run cannon "$@" --azimuth "$az" --elevation "$el" --powder "$kg" --target "$target" -q -o out.csv --summary s.json
        assert_rc 0
        py "$RUN/s.json" "$target" <<'PY'
data = load_json(sys.argv[1])
x, z = (float(v) for v in sys.argv[2].split(","))
r = math.hypot(x, z)
check(data["miss_m"] <= 1e-6 * r, f"miss {data['miss_m']} m at range {r} m")
check(data["hit"] is True, "hit")
PY
        rm -f "$RUN/out.csv" "$RUN/s.json"
    done < <(tail -n +2 "$OUT/aim.csv")
}
case_aim_then_fire_drag() { aim_then_fire 0.4,0.2 2 --arc both --; }
case_aim_then_fire_light_drag() { aim_then_fire 20,-15 2 --arc both -- --drag 0.1 --method midpoint --dt 0.005; }
case_aim_then_fire_drag_free() { aim_then_fire 30,10 2 --arc both -- --drag 0; }
case_aim_then_fire_powder() { aim_then_fire 12,5 1 --solve powder --elevation 30 -- --drag 0.5; }

case_aim_drag_free_arcs_are_the_textbook_ones() {
    run aim --target 30,0 --drag 0 --arc both
    assert_rc 0
    py "$OUT/stdout" <<'PY'
h, rows = read_csv(sys.argv[1])
low, high = (float(r[2]) for r in rows)
v = 20.0
theory = 0.5 * math.degrees(math.asin(9.81 * 30 / v ** 2))
check(abs(low - theory) < 1e-6 and abs(high - (90 - theory)) < 1e-6, f"arcs {low}, {high}; theory {theory}")
check(abs(float(rows[0][8]) - theory) < 1e-9, "exact_elevation_deg is the closed form's")
PY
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

case_cannon_hit_radius() {
    run cannon --target 0.5,0 --hit-radius 0.01 -q -o out.csv --summary s.json
    assert_rc 0
    py "$RUN/s.json" <<'PY'
d = load_json(sys.argv[1])
check(d["hit"] is False and d["miss_m"] > 0.01, "a 0.066 m miss is outside a 0.01 m radius")
PY
}


# ---------------------------------------------------------------------------------------------------------
# Main

if [[ "${1:-}" == "--list" ]]; then
    declare -F | sed -n 's/^declare -f case_//p'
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
declare -F "case_$CASE" >/dev/null || { echo "FAIL: no case '$CASE'" >&2; exit 1; }

TMP=$(mktemp -d "${TMPDIR:-/tmp}/odesim-cli.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
RUN=$TMP/run
IN=$TMP/in
OUT=$TMP/out
mkdir "$RUN" "$IN" "$OUT"

"case_$CASE"
echo "PASS [$CASE]"
