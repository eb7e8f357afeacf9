"""Checks of odesim's output for the command-line tests (tests/cli/*_test.sh), standard library only.

    python3 -I -S checks.py CHECK ARGS...

runs the function CHECK with the (string) arguments ARGS: exit 0 when every check holds, 1 with a
"python check failed: ..." line on stderr at the first that does not (2 for a call that names no check).
The shell cases call it through `py CHECK ARGS...` (tests/cli/harness.sh), which fails the case on a
nonzero exit. -I -S: no site import, no user environment; it starts twice as fast.

Modules beyond csv, json, math and sys are imported in the checks that need them, to keep start-up cheap.
"""
import csv
import json
import math
import sys

# ---------------------------------------------------------------------------------------------------------
# Helpers


def check(cond, what):
    if not cond:
        print("python check failed:", what, file=sys.stderr)
        sys.exit(1)


def read_csv_text(text):
    """(header, rows) of CSV text."""
    rows = list(csv.reader(text.splitlines()))
    return rows[0], rows[1:]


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
               "max_abs_error_m", "rms_error_m", "final_error_m", "predicted_max_abs_error_m", "predicted_final_error_m",
               "motion_scale_m", "error_of_scale_pct", "warning",
               "ns_per_step"]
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


def method_rows(methods_csv):
    """The built-in methods' rows of `odesim methods` (saved by load_methods in harness.sh), by name, in its
    order: what `--methods all` and the studies' default run."""
    header, rows = read_csv(methods_csv)
    check(header[:1] == ["name"] and "source" in header, f"{methods_csv}: header {header}")
    return {r[0]: dict(zip(header, r)) for r in rows if dict(zip(header, r))["source"] == "built-in"}


CHECKS = {}


def cli_check(fn):
    """Makes fn callable from the shell as `py NAME ARGS...`."""
    CHECKS[fn.__name__] = fn
    return fn


# ---------------------------------------------------------------------------------------------------------
# The methods table (help_test.sh)


@cli_check
def methods_csv(path, method_error):
    """`odesim methods` (path) against the methods `--method` allows (the stderr of a bad --method)."""
    header, rows = read_csv(path)
    check(header == ["name", "order", "stages", "implicit", "symplectic", "kind", "stage_order", "real_axis_limit",
                     "imag_axis_limit", "a_stable", "l_stable", "error_constant", "principal_error_norm",
                     "embedded_order", "embedded_real_axis_limit", "source",
                     "description"], f"header {header}")
    names = [r[0] for r in rows]
    with open(path, newline="") as f:
        lines = f.read().split("\n")
    check(lines[-1] == "" and len(lines) - 2 == len(rows) == len(names),
          f"{len(lines) - 2} lines after the header for {len(rows)} CSV rows: one line per method")
    check(names and len(set(names)) == len(names), f"method names {names}: none, or one twice")
    # The names and their order are those --method allows, as its error message lists them.
    with open(method_error) as f:
        err = f.read()
    tail = err.partition("allowed: ")[2].partition(" (see odesim ")[0]
    builtin, _, rest = tail.partition("; from the library: ")
    library, _, rest = rest.partition("; ")
    check(rest == "or a tableau file PATH.toml", f"--method does not say it takes a tableau file: {err!r}")
    check(builtin != "" and library != "", f"no 'allowed: BUILT-INS; from the library: ...' in {err!r}")
    allowed = builtin.split(", ") + library.split(", ")
    check(names == allowed, f"method rows {names}, --method allows {allowed}")
    check([r[header.index("source")] for r in rows] == ["built-in"] * len(builtin.split(", ")) + ["library"] * len(library.split(", ")),
          "the built-ins first, then the library")
    for r in rows:
        check(len(r) == len(header), f"row {r} has {len(r)} cells")
        check(r[15] in ("built-in", "library"), f"source of {r}")
        check(int(r[1]) >= 1 and int(r[2]) >= 1, f"order/stages of {r}")
        check(r[3] in ("true", "false") and r[4] in ("true", "false"), f"implicit/symplectic of {r}")
        check(r[5] in ("explicit", "diagonally-implicit", "implicit"), f"kind of {r}")
        check((r[5] == "explicit") == (r[3] == "false"), f"kind and implicit of {r} disagree")
        if r[4] == "true":  # partitioned: no tableau, no R(z), no error constants
            check(r[6:15] == [""] * 9, f"a partitioned method with tableau columns: {r}")
        else:
            check(1 <= int(r[6]) <= int(r[1]), f"stage order of {r}")
            check(r[9] in ("true", "false") and r[10] in ("true", "false"), f"A/L-stable of {r}")
            check((r[7] == "") == (r[9] == "true"), f"{r}: a bounded real-axis interval exactly when not A-stable")
            # the error constant is one of the order-(p+1) error coefficients: |c| <= their 2-norm
            check(0 < abs(float(r[11])) <= float(r[12]) * (1 + 1e-11), f"error constant and norm of {r}")
            # a pair's embedded order differs from its order by one; a method that is not a pair has none
            check(r[13] == "" or abs(int(r[13]) - int(r[1])) == 1, f"embedded order of {r}")
            check((r[13] == "") == (r[14] == "") or r[5] != "explicit", f"embedded columns of {r}")
        check(r[16] != "", f"no description in {r}")
    by = {r[0]: r for r in rows}
    # Known properties of particular methods.
    check(by["rk4"][1] == "4" and by["euler"][1] == "1", "orders of rk4 / euler")
    check(by["backward-euler"][3] == "true" and by["rk4"][3] == "false", "implicit flags")
    check(by["verlet"][4] == "true" and by["euler"][4] == "false", "symplectic flags")
    check(by["euler"][7] == "2" and by["rk4"][7] == "2.785293563" and by["rk4"][8] == "2.828427125",
          "the real- and imaginary-axis limits of euler and rk4")
    check(by["backward-euler"][9:11] == ["true", "true"] and by["trapezoid"][9:11] == ["true", "false"],
          "backward Euler L-stable, the trapezoid rule A-stable only")


@cli_check
def check_row(path, expected):
    """`odesim methods --check FILE` (path): its header, then exactly the row `expected`."""
    with open(path, newline="") as f:
        lines = f.read().split("\n")
    check(lines[0] == "name,stages,kind,order,stage_order,real_axis_limit,imag_axis_limit,a_stable,l_stable,"
                      "error_constant,principal_error_norm,embedded_order,embedded_real_axis_limit",
          f"header {lines[0]!r}")
    check(lines[1:] == [expected, ""], f"rows {lines[1:]!r}, expected [{expected!r}]")


# ---------------------------------------------------------------------------------------------------------
# Trajectories (trajectory_test.sh)


@cli_check
def cannon_csv(csv_path, summary_path):
    header, rows = read_csv(csv_path)
    s = load_json(summary_path)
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


@cli_check
def cannon_csv_exact(plain_path, exact_path):
    _, plain = read_csv(plain_path)
    _, exact = read_csv(exact_path)
    check(len(plain) == len(exact), "--exact changes the number of rows")
    for p, e in zip(plain, exact):
        check(len(e) == 11, f"row {e} has {len(e)} cells")
        check(e[:7] == p, "--exact changes the trajectory columns")
        err = float(e[10])
        check(err >= 0.0 and err < 1e-3, f"err_m {err} out of range for rk4")
        d = math.dist([float(v) for v in e[1:4]], [float(v) for v in e[7:10]])
        check(close(err, d, 1e-6) or d < 1e-12, f"err_m {err} is not |x - x_exact| = {d}")


@cli_check
def spring_csv(csv_path, summary_path):
    header, rows = read_csv(csv_path)
    s = load_json(summary_path)
    check(len(rows) == 2001, f"{len(rows)} data rows, expected 2001")
    check(s["steps"] == 2000 and len(rows) == s["steps"] + 1, "rows vs steps")
    check(all(len(r) == 3 for r in rows), "a row without 3 cells")
    check(rows[0][0] == "0" and rows[-1][0] == "20", f"first/last t_s {rows[0][0]} {rows[-1][0]}")
    check(rows[1000][0] == "10", f"t_s of row 1000 is {rows[1000][0]}")
    check(float(rows[0][1]) == 0.0 and float(rows[0][2]) == 0.0, "released at rest at y = 0")


@cli_check
def spring_csv_exact(plain_path, exact_path):
    _, plain = read_csv(plain_path)
    _, exact = read_csv(exact_path)
    check(len(plain) == len(exact) == 2001, "row counts")
    for p, e in zip(plain, exact):
        check(len(e) == 5 and e[:3] == p, f"row {e}")
        check(close(float(e[4]), abs(float(e[1]) - float(e[3])), 1e-6) or float(e[4]) < 1e-12, f"err_m of {e}")


@cli_check
def spring_dt_not_dividing(csv_path, summary_path):
    _, rows = read_csv(csv_path)
    s = load_json(summary_path)
    check(rows[-1][0] == "20", f"last t_s is {rows[-1][0]!r}, expected exactly 20")
    check(float(rows[-2][0]) < 20.0, "two rows at t = 20")
    check(s["steps"] == 667 and len(rows) == s["steps"] + 1, f"{len(rows)} rows for {s['steps']} steps")
    check(s["t_end_s"] == 20, f"t_end_s {s['t_end_s']}")


@cli_check
def spring_every(full_path, every_path):
    hf, full = read_csv(full_path)
    he, every = read_csv(every_path)
    check(hf == he, "--every changes the header")
    check(len(every) == 21, f"{len(every)} data rows, expected 21")
    check(every == full[::100], "--every 100 rows are not every 100th row of the full run")
    check(every[0][0] == "0" and every[-1][0] == "20", "first/last rows")


@cli_check
def spring_every_dt_not_dividing(full_path, every_path):
    _, full = read_csv(full_path)
    _, every = read_csv(every_path)
    # 667 steps: rows 0, 100, ..., 600 and the last one (step 667, t = 20).
    check(len(full) == 668, f"{len(full)} rows without --every")
    check(every == full[0:601:100] + [full[-1]], f"rows {[r[0] for r in every]}")
    check(every[-1][0] == "20", "last row t = 20 is missing")


@cli_check
def cannon_every(full_path, every_path):
    _, full = read_csv(full_path)
    _, every = read_csv(every_path)
    want = full[::7] if (len(full) - 1) % 7 == 0 else full[::7] + [full[-1]]
    check(every == want, f"{len(every)} rows, expected {len(want)}")
    check(float(every[-1][2]) == 0.0, "the impact row is missing")


# ---------------------------------------------------------------------------------------------------------
# Summaries (summary_test.sh)


@cli_check
def summary_json_cannon(path):
    s = load_json(path)
    check_keys(s, COMMON_KEYS + CANNON_KEYS, ["miss_m"] + SPRING_KEYS)
    check(s["scene"] == "cannon" and s["method"] == "rk4" and s["status"] == "landed", "scene/method/status")
    check(s["dt_s"] == 0.01 and isinstance(s["steps"], int) and s["steps"] > 0, "dt_s/steps")
    check(s["rhs_evals"] == 4 * s["steps"] + 2,
          f"rhs_evals {s['rhs_evals']} for {s['steps']} rk4 steps and the impact")
    check(s["muzzle_speed_mps"] == 20, f"muzzle_speed_mps {s['muzzle_speed_mps']}, expected 20")
    check(s["t_end_s"] == s["impact_t_s"], "t_end_s != impact_t_s")
    check(close(s["impact_t_s"], s["exact_impact_t_s"], 1e-6), "impact time far from the exact one")
    check(close(s["range_m"], math.hypot(s["impact_x_m"], s["impact_z_m"])), "range_m")
    check(s["apex_m"] > 0 and s["ns_per_step"] > 0, "apex_m / ns_per_step")


@cli_check
def summary_json_cannon_target(path):
    s = load_json(path)
    check_keys(s, COMMON_KEYS + CANNON_KEYS + ["miss_m"])
    want = math.hypot(s["impact_x_m"] - 3, s["impact_z_m"] - 4)
    check(close(s["miss_m"], want), f"miss_m {s['miss_m']}, expected {want}")


@cli_check
def summary_json_spring(path):
    s = load_json(path)
    check_keys(s, COMMON_KEYS + SPRING_KEYS, CANNON_KEYS + ["miss_m"])
    check(s["scene"] == "spring" and s["status"] == "completed" and s["steps"] == 2000, "scene/status/steps")
    check(s["t_end_s"] == 20, "t_end_s")
    check(close(s["period_s"], 2 * math.pi * math.sqrt(5 / 15)), f"period_s {s['period_s']}")
    check(0 <= s["energy_error_rel"] < 1e-6, f"energy_error_rel {s['energy_error_rel']}")


# Each scene's parameter columns, written here as the tests' own statement of them; a scene with none
# written here fails the check that uses them (a KeyError), rather than passing unchecked.
CANNON_PARAMETERS = ["mass_kg", "powder_kg", "force_per_kg_n", "contact_time_s", "azimuth_deg", "elevation_deg",
                     "drag_kg_per_s", "gravity_mps2"]
SPRING_PARAMETERS = ["mass_kg", "k_n_per_m", "damping_kg_per_s", "gravity_mps2", "y0_m", "v0_mps", "duration_s"]


@cli_check
def summary_parameters(json_path, csv_path, text_path, scene, *pairs):
    """A single run's summary says what ran: the scene's parameters, last, in all three forms, with the
    values given (pairs KEY=VALUE); the text block shows 6 significant digits, the files every digit."""
    names = {"cannon": CANNON_PARAMETERS, "spring": SPRING_PARAMETERS}[scene]
    s = load_json(json_path)
    check(list(s.keys())[-len(names):] == names, f"JSON keys end {list(s.keys())[-len(names):]}, expected {names}")
    header, rows = read_csv(csv_path)
    check(header[-len(names):] == names, f"CSV header ends {header[-len(names):]}")
    lines = open(text_path).read().splitlines()
    text = {l.split()[0]: l.split()[1] for l in lines[1:] if len(l.split()) == 2}
    for pair in pairs:
        key, value = pair.split("=")
        check(s[key] == float(value), f"JSON {key} {s[key]}, expected {value}")
        check(rows[0][header.index(key)] == value, f"CSV {key} {rows[0][header.index(key)]}, expected {value}")
        check(text.get(key) == value, f"text {key} {text.get(key)}, expected {value}")
    for key, value in s.items():
        if isinstance(value, float) and key in text:
            check(text[key] == format(value, ".6g"), f"text {key} {text[key]} is not {value} to 6 digits")
    check(any(isinstance(v, float) and len(repr(v)) > 12 for v in s.values()),
          "no value in the JSON with more than 6 digits: the precision test tests nothing")


@cli_check
def summary_untimed(a_path, b_path):
    """--no-timing: ns_per_step is null, and two identical runs give identical files."""
    check(open(a_path, "rb").read() == open(b_path, "rb").read(), "two --no-timing summaries differ")
    s = load_json(a_path)
    check("ns_per_step" in s and s["ns_per_step"] is None, f"ns_per_step {s.get('ns_per_step')!r}")


@cli_check
def summary_csv_matches_json(json_path, csv_path):
    s = load_json(json_path)
    text = open(csv_path).read()
    check(text.endswith("\n") and text.count("\n") == 2, f"{text.count(chr(10))} lines, expected 2")
    header, rows = read_csv(csv_path)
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


# ---------------------------------------------------------------------------------------------------------
# Output: pipes and signals (output_test.sh)


@cli_check
def closed_pipe_ends_quietly(odesim, mode):
    """The reader of odesim's stdout goes away after one line; mode: default or ignored (SIGPIPE)."""
    import signal
    import subprocess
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


def _interrupt_once_writing(p, run, sig, name, settle_s):
    """Sends sig to the process p once its temporary output file appears in run (and settle_s later);
    checks that it dies by that signal."""
    import os
    import time
    deadline = time.time() + 10
    while not any(".tmp." in f for f in os.listdir(run)):
        check(time.time() < deadline, "no temporary file appeared")
        check(p.poll() is None, "the process ended before it could be interrupted")
        time.sleep(0.01)
    time.sleep(settle_s)
    p.send_signal(sig)
    rc = p.wait(timeout=20)
    check(rc == -sig, f"exit status {rc}, expected death by SIG{name}")


@cli_check
def interrupted_run_keeps_old_output(odesim, run, name):
    """A run in the folder run, writing over out.csv and s.json, killed by SIG<name> mid-run."""
    import os
    import signal
    import subprocess
    import time
    sig = getattr(signal, "SIG" + name)
    # About 10^8 steps: long enough to be interrupted mid-run.
    p = subprocess.Popen([odesim, "spring", "--dt", "1e-7", "--duration", "10", "--every", "1000", "-q",
                          "-o", "out.csv", "--summary", "s.json"], cwd=run)
    _interrupt_once_writing(p, run, sig, name, settle_s=0.05)
    check(sorted(os.listdir(run)) == ["out.csv", "s.json"], f"left behind: {sorted(os.listdir(run))}")
    check(open(os.path.join(run, "out.csv")).read() == "old\n", "out.csv was changed")
    check(open(os.path.join(run, "s.json")).read() == "{}\n", "s.json was changed")


@cli_check
def interrupted_sweep_leaves_no_file(odesim, run, name):
    """A threaded sweep grid writing grid.csv, killed by SIG<name> mid-run: neither grid.csv nor its
    temporary is left in the folder run."""
    import os
    import signal
    import subprocess
    import time
    sig = getattr(signal, "SIG" + name)
    # 10^6 flights: seconds of work on every core, so that it is interrupted mid-run.
    p = subprocess.Popen([odesim, "sweep", "cannon", "--drag", "0:100:100", "--elevation", "1:89:100",
                          "--powder", "1:4:100", "--method", "rk4", "--no-timing", "-o", "grid.csv"], cwd=run)
    _interrupt_once_writing(p, run, sig, name, settle_s=0.2)
    check(os.listdir(run) == [], f"left behind: {sorted(os.listdir(run))}")


# ---------------------------------------------------------------------------------------------------------
# Scenarios and config files (config_test.sh)


@cli_check
def scenario_run(csv_path, summary_path, scene):
    _, rows = read_csv(csv_path)
    s = load_json(summary_path)
    check(s["scene"] == scene, "scene")
    check(s["status"] == ("landed" if scene == "cannon" else "completed"), f"status {s['status']}")
    check(len(rows) == s["steps"] + 1, "rows vs steps")


@cli_check
def scenario_values_cannon_light_drag(path):
    s = load_json(path)
    # powder 4 kg * 10000 N/kg * 0.002 s / 2 kg; azimuth 30 deg: z/x = tan 30.
    check(s["muzzle_speed_mps"] == 40, f"muzzle_speed_mps {s['muzzle_speed_mps']}")
    check(close(s["exact_impact_z_m"] / s["exact_impact_x_m"], math.tan(math.radians(30)), 1e-9), "azimuth")


@cli_check
def scenario_values_spring_10kg(path):
    s = load_json(path)
    check(close(s["period_s"], 2 * math.pi * math.sqrt(10 / 20)), f"period_s {s['period_s']}")


@cli_check
def config_override(path):
    """cannon-drag-free.toml with --mass 4 on the command line."""
    s = load_json(path)
    check(s["muzzle_speed_mps"] == 10, f"muzzle_speed_mps {s['muzzle_speed_mps']}, expected 10 (--mass 4 wins)")
    # The rest of the scenario still applies: drag 0, 45 degrees, v0 = 10: range v0^2/g.
    check(close(s["exact_impact_x_m"], 100 / 9.81, 1e-9), f"exact_impact_x_m {s['exact_impact_x_m']}")


# ---------------------------------------------------------------------------------------------------------
# Divergence (divergence_test.sh)


@cli_check
def diverged_run(csv_path, summary_path):
    _, rows = read_csv(csv_path)
    s = load_json(summary_path)
    check(s["status"] == "diverged", f"status {s['status']}")
    check_keys(s, COMMON_KEYS + SPRING_KEYS)
    vals = [abs(float(v)) for r in rows for v in r]
    check(all(math.isfinite(v) for v in vals), "non-finite value in the trajectory")
    check(max(vals) < 1e100, "a row past the divergence limit")
    check(max(vals) > 1e90, f"largest |value| {max(vals)}: the run did not really blow up")
    check(len(rows) >= 2, "no trajectory before the divergence")
    check(float(rows[-1][0]) < 2000, "the run reached its end")


@cli_check
def json_value(path, key):
    """Prints the summary's value of KEY (for the shell)."""
    print(load_json(path)[key])


@cli_check
def sweep_warnings(csv_path, expected):
    """The sweep's warning column, row by row: EXPECTED is METHOD:DT=WARNING,... in the rows' order."""
    header, rows = read_csv(csv_path)
    col = {k: i for i, k in enumerate(header)}
    check("warning" in col and "error_of_scale_pct" in col, f"header {header}")
    got = [f"{r[col['method']]}:{r[col['dt_s']]}={r[col['warning']]}" for r in rows]
    check(got == expected.split(","), f"warnings {got}, expected {expected.split(',')}")
    for r in rows:
        pct = float(r[col["error_of_scale_pct"]])
        check((pct > 10) == (r[col["warning"]] != ""), f"row {r}: error_of_scale_pct {pct} against its warning")


@cli_check
def sweep_hits(csv_path, expected):
    """The sweep's rows with a target: HIT_RADIUS=HIT,... in order, each with miss_m and the radius."""
    header, rows = read_csv(csv_path)
    col = {k: i for i, k in enumerate(header)}
    check(all(k in col for k in ("miss_m", "hit", "hit_radius_m")), f"header {header}")
    got = [f"{r[col['hit_radius_m']]}={r[col['hit']]}" for r in rows]
    check(got == expected.split(","), f"rows {got}, expected {expected.split(',')}")
    for r in rows:
        check((float(r[col["miss_m"]]) <= float(r[col["hit_radius_m"]])) == (r[col["hit"]] == "true"), f"row {r}")


@cli_check
def wiring_pendulum_run(csv_path, json_path):
    """The test scene that is not affine, run by rk4 (wiring_test.sh): its own trajectory columns, its
    closed form compared (an error of rk4's size at dt 0.01), no linear theory (its keys empty), and its
    table's parameters last."""
    header, rows = read_csv(csv_path)
    check(header == ["t_s", "theta_rad", "omega_radps"], f"header {header}")
    check(len(rows) == 1001 and float(rows[-1][0]) == 10.0, f"{len(rows)} rows, last t {rows[-1][0]}")
    s = load_json(json_path)
    check(s["scene"] == "pendulum" and s["method"] == "rk4" and s["status"] == "completed", "scene/method/status")
    check(0 < s["max_abs_error_m"] < 1e-8, f"max_abs_error_m {s['max_abs_error_m']}")
    check(s["amplification_per_step"] is None and s["stable_dt_max_s"] is None, "linear-theory keys not empty")
    names = ["omega0_per_s", "theta0_rad", "duration_s"]
    check(list(s.keys())[-3:] == names, f"keys end {list(s.keys())[-3:]}")


@cli_check
def wiring_convergence(pendulum_cli, odesim, run):
    """Each explicit method `odesim methods` lists runs the test pendulum through pendulum_cli (or is one it
    refuses, outside the list its refusal names) and converges at its declared order: log2 of the errors
    at dt and dt/2 within 0.35 of it, dt where truncation, not round-off, sets the error."""
    import json
    import subprocess
    listing = subprocess.run([odesim, "methods"], stdout=subprocess.PIPE, text=True, check=True).stdout
    header, rows = read_csv_text(listing)
    col = {k: i for i, k in enumerate(header)}

    def error(method, dt):
        p = subprocess.run([pendulum_cli, "pendulum", "--method", method, "--dt", repr(dt), "--no-timing", "-q",
                            "-o", "/dev/null", "--summary", "-"], cwd=run, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
        return p.returncode, (json.loads(p.stdout)["max_abs_error_m"] if p.returncode == 0 else p.stderr)

    ran = 0
    for r in rows:
        name, order = r[0], int(r[col["order"]])
        if r[col["implicit"]] == "true":
            continue
        dt = 0.05 if order >= 5 else 0.02 if order >= 3 else 0.005 if order == 2 else 0.001
        rc, coarse = error(name, dt)
        if rc == 2:
            allowed = coarse.partition("allowed: ")[2]
            check("not affine" in coarse and f"{name}," not in allowed, f"{name} refused: {coarse}")
            continue
        check(rc == 0, f"{name} at dt {dt}: exit {rc}")
        rc, fine = error(name, dt / 2)
        measured = math.log2(coarse / fine)
        check(abs(measured - order) <= 0.35, f"{name}: order {measured:.3f} from {coarse}, {fine}, declared {order}")
        ran += 1
    check(ran >= 10, f"only {ran} explicit methods ran the pendulum")
    print(f"ok: {ran} explicit methods converge on the pendulum at their order")


@cli_check
def help_lists_flags(help_path, *flags):
    """Each flag in the --help text, as odesim's formatter writes a scene's number: its unit as the value's
    name, then its meaning, its default and its interval (wiring_test.sh)."""
    entries = {long: (name, text) for _, long, name, text in help_entries(open(help_path).read())}
    for flag in flags:
        check(flag in entries, f"{flag} is not in the help")
        name, text = entries[flag]
        check(name != "" and name.upper() == name, f"{flag}: value name {name!r}")
        check("[default: " in text and "; in " in text, f"{flag}: no default and interval in {text!r}")


@cli_check
def adaptive_summary(csv_path, json_path, stages, rtol, fsal):
    """An adaptive run's summary (adaptive_test.sh): dt_s empty, its own keys, a row per accepted step, the
    evaluations of its steps tried (the starting step's two, f at the start, stages − 1 for each step tried,
    since a rejected step keeps its first stage, and one more after each accepted step but the last unless
    the pair is first-same-as-last; two for the impact), its steps' range, an error of the tolerance's
    size."""
    s = load_json(json_path)
    check(s["dt_s"] is None and s["rtol"] == float(rtol), f"dt_s {s['dt_s']}, rtol {s['rtol']}")
    acc, rej = s["accepted_steps"], s["rejected_steps"]
    check(s["steps"] == acc > 10, f"steps {s['steps']}, accepted {acc}")
    first_stages = 1 if fsal == "fsal" else acc
    check(s["rhs_evals"] == 2 + first_stages + (acc + rej) * (int(stages) - 1) + (2 if s["status"] == "landed" else 0),
          f"rhs_evals {s['rhs_evals']} for {acc} accepted and {rej} rejected steps of {stages} stages ({fsal})")
    check(0 < s["dt_min_s"] <= s["dt_mean_s"] <= s["dt_max_s"], f"steps {s['dt_min_s']} {s['dt_mean_s']} {s['dt_max_s']}")
    header, rows = read_csv(csv_path)
    check(len(rows) == acc + 1, f"{len(rows)} rows for {acc} accepted steps")
    check(close(float(rows[-1][0]), s["t_end_s"], 1e-12), f"last row at {rows[-1][0]}, t_end {s['t_end_s']}")
    check(s["status"] in ("completed", "landed") and s["warning"] == "", f"status {s['status']}, {s['warning']}")
    check(s["max_abs_error_m"] < 1e3 * float(rtol) * s["motion_scale_m"], f"max_abs_error_m {s['max_abs_error_m']}")


@cli_check
def adaptive_sweep(csv_path, expected):
    """The sweep's rows are exactly `expected` (METHOD:dt=X or METHOD:rtol=X, in order): a fixed-step row has
    dt_s and no rtol, an adaptive one rtol and no dt_s, and every row its error and cost."""
    header, rows = read_csv(csv_path)
    col = {k: i for i, k in enumerate(header)}
    got = []
    for r in rows:
        dt, rtol = r[col["dt_s"]], r[col["rtol"]]
        check((dt == "") != (rtol == ""), f"row {r[:4]}: exactly one of dt_s and rtol")
        got.append(f"{r[col['method']]}:" + (f"dt={dt}" if dt else f"rtol={rtol}"))
        check(r[col["status"]] in ("completed", "landed") and r[col["max_abs_error_m"]] != "", f"row {r[:8]}")
        check(int(r[col["rhs_evals"]]) > 0, f"row {r[:8]}: no evaluations")
    check(got == expected.split(), f"rows {got}, expected {expected.split()}")


@cli_check
def adaptive_past_explicit_limit(implicit_path, explicit_path):
    """An L-stable pair on a stiff scene: no stable limit, nothing limited by stability, and steps past the
    explicit pair's limit (explicit_path's stable_dt_max_s), on average."""
    a, b = load_json(implicit_path), load_json(explicit_path)
    check(a["stable_dt_max_s"] is None and a["dt_mean_of_stable_pct"] is None and a["stability_limited"] is False,
          f"{a['stable_dt_max_s']} {a['dt_mean_of_stable_pct']} {a['stability_limited']}")
    check(a["dt_mean_s"] > b["stable_dt_max_s"], f"mean step {a['dt_mean_s']}, explicit limit {b['stable_dt_max_s']}")


@cli_check
def adaptive_tighter(loose_path, tight_path):
    """A tighter rtol: more accepted steps, a smaller mean step, a smaller error."""
    a, b = load_json(loose_path), load_json(tight_path)
    check(b["accepted_steps"] > a["accepted_steps"] and b["dt_mean_s"] < a["dt_mean_s"], "steps")
    check(b["max_abs_error_m"] < a["max_abs_error_m"], f"errors {a['max_abs_error_m']} {b['max_abs_error_m']}")


def explicit_pairs(methods_csv):
    """The explicit embedded pairs of `odesim methods` (an embedded_order, not implicit), in its order."""
    header, rows = read_csv(methods_csv)
    rows = [dict(zip(header, r)) for r in rows]
    return [r["name"] for r in rows if r["embedded_order"] != "" and r["implicit"] == "false"]


def _slope(xs, ys):
    """The least-squares slope of log y against log x."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


@cli_check
def tolerance_proportionality(order_path, sweep_path, methods_csv, rtol_lo, rtol_hi, points, factor, *excluded):
    """`odesim order --tol-range` (order_path) against the sweep's rows at the same tolerances (sweep_path):
    a max_abs row per explicit pair of `odesim methods`, fitted over the whole range (every point), its
    tolerance_slope the least-squares slope of the sweep's max_abs_error_m against rtol, within [0.8, 1.2];
    every run's error within `factor` of rtol times the motion's scale, and error_per_tol_max the largest
    of those ratios. `excluded`: slope:METHOD or factor:METHOD, a bound not held (the case says why)."""
    pairs = explicit_pairs(methods_csv)
    check(len(pairs) >= 6, f"explicit pairs {pairs}")
    h, rows = read_csv(order_path)
    col = {k: i for i, k in enumerate(h)}
    check(h[-4:] == ["rtol_lo", "rtol_hi", "tolerance_slope", "error_per_tol_max"], f"header {h}")
    fits = {r[col["method"]]: r for r in rows if r[col["norm"]] == "max_abs"}
    check(list(fits) == pairs, f"max_abs rows of {list(fits)}, explicit pairs {pairs}")
    sh, srows = read_csv(sweep_path)
    sc = {k: i for i, k in enumerate(sh)}
    for m in pairs:
        r = fits[m]
        runs = [x for x in srows if x[sc["method"]] == m]
        check(len(runs) == int(points) and all(x[sc["status"]] in ("completed", "landed") for x in runs), f"{m}: runs")
        rtol = [float(x[sc["rtol"]]) for x in runs]
        err = [float(x[sc["max_abs_error_m"]]) for x in runs]
        scale = float(runs[0][sc["motion_scale_m"]])
        check(r[col["estimated_order"]] == "" and r[col["dt_lo_s"]] == "", f"{m}: a tolerance row has no order")
        check(int(r[col["points"]]) == int(points) and close(float(r[col["rtol_lo"]]), float(rtol_lo))
              and close(float(r[col["rtol_hi"]]), float(rtol_hi)), f"{m}: fitted over {r[col['points']]} points, "
              f"{r[col['rtol_lo']]} to {r[col['rtol_hi']]}")
        slope = float(r[col["tolerance_slope"]])
        check(close(slope, _slope(rtol, err), 1e-9), f"{m}: slope {slope}, the sweep's {_slope(rtol, err)}")
        if f"slope:{m}" not in excluded:
            check(0.8 <= slope <= 1.2, f"{m}: error against rtol with slope {slope}, not within [0.8, 1.2]")
        ratios = [e / (t * scale) for e, t in zip(err, rtol)]
        check(close(float(r[col["error_per_tol_max"]]), max(ratios), 1e-9), f"{m}: error_per_tol_max")
        if f"factor:{m}" not in excluded:
            check(max(ratios) <= float(factor), f"{m}: error up to {max(ratios):.3g} times rtol times the scale")


@cli_check
def order_both_kinds(path, fixed, pairs):
    """`odesim order` with --dt and --rtol: the fixed-step rows of the methods `fixed` (comma-separated), each
    with an estimated order and its tolerance columns empty; then (after its own) the tolerance row of each of
    `pairs`, with a slope and no order; one header."""
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    got = [(r[col["method"]], r[col["tolerance_slope"]] != "") for r in rows if r[col["norm"]] == "max_abs"]
    expected = []
    for m in fixed.split(","):
        expected.append((m, False))
        if m in pairs.split(","):
            expected.append((m, True))
    check(got == expected, f"rows {got}, expected {expected}")
    for r in rows:
        tol = [r[col[k]] for k in ("rtol_lo", "rtol_hi", "tolerance_slope", "error_per_tol_max")]
        if r[col["norm"]] == "max_abs" and r[col["tolerance_slope"]] != "":
            check(r[col["estimated_order"]] == "" and all(tol) and r[col["r2"]] != "", f"tolerance row {r}")
        else:
            check(not any(tol), f"fixed-step row {r}: tolerance columns")


def _accepted_steps(csv_path):
    """The accepted steps of a trajectory written at every accepted step, with the time each starts at."""
    header, rows = read_csv(csv_path)
    t = [float(r[0]) for r in rows]
    return [(a, b - a) for a, b in zip(t, t[1:])]


@cli_check
def stability_limited(csv_path, json_path, expected, settles):
    """An adaptive run's stability_limited (json_path) is `expected` (true|false), and its
    dt_mean_of_stable_pct is 100·dt_mean_s/stable_dt_max_s, as documented: dt_mean ≥ 50 % of the limit and
    dt_max_s past it. From the trajectory (csv_path, every accepted step), independently: with `settles`
    smooth, the steps of the flight's second half (but the last, which lands) lie within 1 % of the limit;
    with oscillates, about it, some above and some below, within 20 %, with steps rejected; with small,
    the median step is below half the limit."""
    s = load_json(json_path)
    limit, mean = s["stable_dt_max_s"], s["dt_mean_s"]
    check(close(s["dt_mean_of_stable_pct"], 100 * mean / limit, 1e-12), f"dt_mean_of_stable_pct {s['dt_mean_of_stable_pct']}")
    check(s["stability_limited"] == (mean >= 0.5 * limit and s["dt_max_s"] > limit), "the documented criterion")
    check(s["stability_limited"] == (expected == "true"), f"stability_limited {s['stability_limited']}, "
          f"dt_mean {mean} s, dt_max {s['dt_max_s']} s, stable {limit} s")
    steps = _accepted_steps(csv_path)
    check(len(steps) == s["accepted_steps"], f"{len(steps)} steps in the trajectory")
    late = [h / limit for t, h in steps[:-1] if t >= s["t_end_s"] / 2]
    if settles == "smooth":
        check(late and all(abs(r - 1) <= 0.01 for r in late), f"late steps / limit {min(late)} to {max(late)}")
    elif settles == "oscillates":
        check(late and all(abs(r - 1) <= 0.2 for r in late) and min(late) < 1 < max(late)
              and s["rejected_steps"] > 0, f"late steps / limit {min(late)} to {max(late)}, rejected {s['rejected_steps']}")
    else:
        ratios = sorted(h / limit for _, h in steps)
        check(ratios[len(ratios) // 2] < 0.5, f"median step / limit {ratios[len(ratios) // 2]}")


def _quintic_basis(s):
    """The quintic Hermite basis at s: H0 … H5 (core/hermite.hpp), for p0, h·d0, h²·c0, p1, h·d1, h²·c1."""
    return (1 - 10 * s**3 + 15 * s**4 - 6 * s**5, s - 6 * s**3 + 8 * s**4 - 3 * s**5,
            (s**2 - 3 * s**3 + 3 * s**4 - s**5) / 2, 10 * s**3 - 15 * s**4 + 6 * s**5,
            -4 * s**3 + 7 * s**4 - 3 * s**5, (s**3 - 2 * s**4 + s**5) / 2)


@cli_check
def output_dt_spring(accepted_path, timed_path, json_path, output_dt):
    """--output-dt on the default spring (5 kg, 15 N/m, from rest at y = 0: y(t) = -(m·g/k)(1 - cos ωt), ω² =
    k/m, computed here): the timed rows (timed_path) are at exactly the decimal multiples of T, and the last at
    the run's end; each row's position and velocity lie within what the run's own errors at the accepted
    steps that bracket it (accepted_path, the same run's rows at its accepted steps) and the interpolation's
    remainder allow. The rows are quintic Hermite interpolants, y from y, v, a and v from v, a, a' at both
    ends, where the errors of a = -ω²·(y - y_eq) and a' = -ω²·v are -ω²·e_y and -ω²·e_v:
    |error| ≤ Σ |H_i|·|h^j·e_i| + h⁶/46080·max|y⁽⁶⁾|, with |y⁽⁶⁾| ≤ ω⁶·A and |v⁽⁶⁾| ≤ ω⁷·A, A = m·g/k; and
    within 100 × rtol × A (item 1's modest factor)."""
    from decimal import Decimal
    m, k, g = 5.0, 15.0, 9.81
    w, amp = math.sqrt(k / m), m * g / k
    exact_y = lambda t: -amp * (1 - math.cos(w * t))
    exact_v = lambda t: -amp * w * math.sin(w * t)
    s = load_json(json_path)
    _, acc = read_csv(accepted_path)
    acc = [[float(x) for x in r] for r in acc]
    check(len(acc) == s["accepted_steps"] + 1, "the accepted rows")
    _, rows = read_csv(timed_path)
    rows = [[float(x) for x in r] for r in rows]
    step = Decimal(output_dt)
    n = len(rows) - 1  # the rows before the last: every multiple below the end
    check([r[0] for r in rows[:-1]] == [float(step * i) for i in range(n)], f"row times, not i·{output_dt}")
    check(rows[-1][0] == s["t_end_s"] == acc[-1][0] and rows[-1][1:3] == acc[-1][1:3], "the last row: the run's end")
    check(float(step * (n - 1)) < s["t_end_s"] <= float(step * n), "no multiple of T left out before the end")
    worst = 0.0
    j = 0
    for t, y, v, y_exact, err in rows:
        check(abs(y_exact - exact_y(t)) <= 1e-12 * amp and close(err, abs(y - y_exact), 1e-12), f"exact columns at {t}")
        while acc[j + 1][0] < t:
            j += 1
        (t0, y0, v0, *_), (t1, y1, v1, *_) = acc[j], acc[j + 1]
        h, sv = t1 - t0, (t - t0) / (t1 - t0)
        b = [abs(x) for x in _quintic_basis(sv)]
        ey0, ey1 = y0 - exact_y(t0), y1 - exact_y(t1)
        ev0, ev1 = v0 - exact_v(t0), v1 - exact_v(t1)
        w2 = w * w
        slack = 1e-14 * amp  # the rows' own rounding
        bound_y = (b[0] * abs(ey0) + b[1] * h * abs(ev0) + b[2] * h * h * w2 * abs(ey0) + b[3] * abs(ey1)
                   + b[4] * h * abs(ev1) + b[5] * h * h * w2 * abs(ey1) + h**6 / 46080 * w**6 * amp)
        bound_v = (b[0] * abs(ev0) + b[1] * h * w2 * abs(ey0) + b[2] * h * h * w2 * abs(ev0) + b[3] * abs(ev1)
                   + b[4] * h * w2 * abs(ey1) + b[5] * h * h * w2 * abs(ev1) + h**6 / 46080 * w**7 * amp)
        check(abs(y - exact_y(t)) <= bound_y + slack, f"y at {t}: error {abs(y - exact_y(t))}, bound {bound_y}")
        check(abs(v - exact_v(t)) <= bound_v + slack * w, f"v at {t}: error {abs(v - exact_v(t))}, bound {bound_v}")
        worst = max(worst, abs(y - exact_y(t)))
    check(worst <= 100 * s["rtol"] * amp, f"rows' error up to {worst} m at rtol {s['rtol']}")


@cli_check
def output_dt_cannon(accepted_path, timed_path, output_dt):
    """--output-dt on a flight: rows at the decimal multiples of T before the impact, then the impact row of
    the same run at its accepted steps, byte for byte."""
    from decimal import Decimal
    acc = open(accepted_path).read().splitlines()
    timed = open(timed_path).read().splitlines()
    check(timed[0] == acc[0] and timed[-1] == acc[-1], "header and the impact row as at the accepted steps")
    t = [float(r.split(",")[0]) for r in timed[1:-1]]
    check(t == [float(Decimal(output_dt) * n) for n in range(len(t))], f"row times {t}")
    t_impact = float(timed[-1].split(",")[0])
    check(t[-1] < t_impact <= float(Decimal(output_dt) * len(t)), f"the rows end at {t[-1]}, the impact at {t_impact}")


# ---------------------------------------------------------------------------------------------------------
# Every flag used or refused (help_test.sh): for every subcommand, every flag its --help lists changes what
# the command writes (stdout, stderr, files, exit code; timing figures masked), or is refused with exit 2.

WALK_BASE = {
    "cannon": [], "spring": [],
    "sweep cannon": ["--methods", "euler,rk4", "--dt", "0.01"],
    "sweep spring": ["--methods", "euler,rk4", "--dt", "0.01"],
    "order cannon": ["--methods", "euler,rk4"], "order spring": ["--methods", "euler,rk4"],
    "timing cannon": ["--methods", "euler", "--dt", "0.01", "--steps", "20", "--min-time-ms", "1"],
    "timing spring": ["--methods", "euler", "--dt", "0.01", "--steps", "20", "--min-time-ms", "1"],
    "stability cannon": ["--methods", "euler,rk4"], "stability spring": ["--methods", "euler,rk4"],
    "drift spring": ["--methods", "euler,rk4", "--periods", "10"],
    "stability": ["--region", "rk4", "--re", "-1:0:3", "--im", "0:1:3"],
    "aim": ["--target", "0.3,0"],
    "methods": [],
}
# The values a flag is tried with (the first that differs from the base's), where --help's type does not
# say enough.
WALK_VALUES = {
    "--method": ["euler", "rk4"], "--methods": ["euler", "rk4"], "--dt": ["0.02", "0.03"],
    "--dt-range": ["0.01:0.02:2"], "--every": ["5"], "--summary": ["s.json"], "-o": ["out.csv"],
    "--max-steps": ["3"], "--warn-above": ["1e-9", "1e6"], "--target": ["0.3,0.1"], "--hit-radius": ["0.01"],
    "--chunk": ["1/2"], "--solve": ["powder"], "--arc": ["both"], "--region": ["euler"], "--map": ["euler"],
    "--re": ["-2:0:3"], "--im": ["0:2:3"], "--steps": ["30"], "--check": ["TABLEAU"], "--min-time-ms": ["300"],
    "--azimuth": ["30"], "--y0": ["1"], "--v0": ["1"], "--damping": ["1"], "--periods": ["20"],
    "--series": ["series.csv"],
}
# A flag that means something only beside another, or that excludes one the base has: (add, remove).
WALK_CONTEXT = {
    "--hit-radius": (["--target", "0.3,0"], []), "--dt-range": ([], ["--dt"]), "--method": ([], ["--methods"]),
    "--methods": ([], ["--method"]), "--map": ([], ["--region"]),
    "--steps@stability": (["--map", "euler"], ["--region"]),
}
# Used, but by design they change nothing a single small run writes; each is checked where it acts.
WALK_EXEMPT = {
    "--jobs": "the rows are the same on every number of threads, by design (cli.grid_* compare them)",
    "-q@sweep": "silences a big grid's announcement and progress (cli.big_sweep_announces_itself)",
}
WALK_MASKED = ("ns_per_step", "ns_per_sim_s", "repeats", "min_us", "median_us", "max_us")


def _walk_mask(text):
    import re
    lines = text.split("\n")
    out = []
    header = None
    for line in lines:
        m = re.match(r"^(\s*(?:%s)\s+)[0-9][0-9.e+-]*\s*$" % "|".join(WALK_MASKED), line)
        if m:
            out.append(m.group(1) + "<t>")
            continue
        line = re.sub(r'("(?:%s)": )[0-9][0-9.e+-]*' % "|".join(WALK_MASKED), r"\1<t>", line)
        cells = line.split(",")
        if any(c in WALK_MASKED for c in cells):
            header = cells
        elif header is not None and len(cells) == len(header) and "\"" not in line:
            cells = ["<t>" if h in WALK_MASKED and re.fullmatch(r"[0-9][0-9.e+-]*", c) else c for h, c in zip(header, cells)]
        out.append(",".join(cells))
    return "\n".join(out)


def _walk_run(odesim, args, workdir):
    import os
    import shutil
    import subprocess
    import tempfile
    import time
    d = tempfile.mkdtemp(dir=workdir)
    start = time.time()
    p = subprocess.run([odesim] + args, cwd=d, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=60)
    seconds = time.time() - start
    files = {}
    for name in sorted(os.listdir(d)):
        with open(os.path.join(d, name), encoding="utf-8", errors="replace") as f:
            files[name] = _walk_mask(f.read())
    shutil.rmtree(d)
    return (p.returncode, _walk_mask(p.stdout), _walk_mask(p.stderr), files), seconds, p.stderr


def help_entries(help_text):
    """[(short, long, value name, explanation)] of each flag an --help lists, its wrapped lines joined:
    `  --mass KG               projectile mass [default: 2; in [1e-06, 1000000]]`."""
    import re
    entries = []
    for line in help_text.split("\n"):
        m = re.match(r"^  (?:(-\w),)?(--[a-z0-9-]+)(?: (\S+))?(?:\s{2,}(\S.*))?$", line)
        if m:
            entries.append([m.group(1), m.group(2), m.group(3) or "", m.group(4) or ""])
        elif entries and re.match(r"^ {20,}\S", line):
            entries[-1][3] = (entries[-1][3] + " " + line.strip()).strip()
        elif not line.startswith("  "):
            entries.append(None)  # a section ends: no continuation past it
    return [tuple(e) for e in entries if e is not None]


def _walk_flags(help_text):
    return [(short, long, (value + " " + text) if value else "") for short, long, value, text in help_entries(help_text)
            if long not in ("--help", "--version")]


def _walk_values(long, short, typ, base, tableau):
    """The values to try the flag with, in order (None: a switch)."""
    names = [long] + ([short] if short else [])
    if any(n in WALK_VALUES for n in names):
        values = WALK_VALUES.get(long) or WALK_VALUES.get(short)
        current = next((base[i + 1] for i, a in enumerate(base[:-1]) if a in names), None)
        return [tableau if v == "TABLEAU" else v for v in values if v != current]
    return [_walk_value(long, short, typ, base, tableau)]


def _walk_value(long, short, typ, base, tableau):
    import re
    names = [long] + ([short] if short else [])
    if any(n in WALK_VALUES for n in names):
        values = WALK_VALUES.get(long) or WALK_VALUES.get(short)
        values = [tableau if v == "TABLEAU" else v for v in values]
        current = next((base[i + 1] for i, a in enumerate(base[:-1]) if a in names), None)
        return next((v for v in values if v != current), values[0])
    if not typ:
        return None  # a switch
    m = re.search(r"\{([^}]*)\}.*\[default: ([^;\]]+)", typ)
    if m:
        return next(c for c in m.group(1).split(",") if c != m.group(2))
    m = re.search(r"\[default: ([^;\]]+)", typ)
    if m:
        try:
            d = float(m.group(1).split(",")[0])
            return repr(d * 1.5 if d != 0 else 1.0)
        except ValueError:
            pass
    return "1"


@cli_check
def flags_used_or_refused(odesim, run, path):
    """Every flag of `odesim PATH --help` changes the output or is refused (exit 2, naming it)."""
    import os
    words = path.split()
    h = __import__("subprocess").run([odesim] + words + ["--help"], stdout=__import__("subprocess").PIPE,
                                     text=True, check=True).stdout
    flags = _walk_flags(h)
    check(flags, f"no flags in odesim {path} --help")
    base = WALK_BASE[path]
    tableau = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                           "src", "methods", "tableaus", "rk38.toml")
    checked = []
    for short, long, typ in flags:
        key = f"{long}@{words[0]}" if f"{long}@{words[0]}" in WALK_CONTEXT else long
        if short and f"{short}@{words[0]}" in WALK_EXEMPT or long in WALK_EXEMPT:
            continue
        add, remove = WALK_CONTEXT.get(key, ([], []))
        before = []
        skip = False
        for a in base:
            if skip:
                skip = False
                continue
            if a in remove or a in (long, short):
                skip = not a.startswith("-") or True
                # drop the flag and its value (every flag the base holds takes one)
                continue
            before.append(a)
        before = words + before + add
        first, _, _ = _walk_run(odesim, before, run)
        again, base_seconds, _ = _walk_run(odesim, before, run)
        check(first == again, f"odesim {' '.join(before)} is not deterministic once timings are masked")
        used = False
        for value in _walk_values(long, short, typ, base, tableau):
            after = before + [long] + ([value] if value is not None else [])
            changed, seconds, err = _walk_run(odesim, after, run)
            if long == "--min-time-ms":  # what it changes is how long the masked timings run
                check(seconds > base_seconds + 0.2,
                      f"--min-time-ms {value}: {seconds:.2f} s against {base_seconds:.2f} s")
                used = True
                break
            if changed[0] == 2:
                check(long in err or (short and short in err),
                      f"odesim {' '.join(after)}: refused without naming {long}: {err.strip()}")
                used = True
                break
            if changed != first:
                used = True
                break
        check(used, f"odesim {' '.join(after)}: {long} accepted and changes nothing "
                    f"(against odesim {' '.join(before)})")
        checked.append(long)
    print(f"ok: odesim {path}: {len(checked)} flags, each used or refused")


# ---------------------------------------------------------------------------------------------------------
# Bad numbers (bad_number_test.sh), derived from --help: every numeric flag of a subcommand, with each kind
# of value that its interval refuses, is a usage error naming the flag and quoting the value.

def bad_values(value_name, text):
    """The values the flag's --help bracket refuses: [(kind, value)]; [] for a flag that is not a number."""
    import re
    m = re.search(r"\[default: [^;\]]*; (each )?(in ([\[(])(\S+), (\S+)([\])])|>= (\S+))[];]", text)
    if not m:
        return []
    whole = value_name == "N" or (m.group(7) is not None and "." not in m.group(7) and value_name == "N")
    if m.group(2).startswith("in"):
        lo, hi = float(m.group(4)), float(m.group(5))
        lo_open, hi_open = m.group(3) == "(", m.group(6) == ")"
    else:
        lo, hi, lo_open, hi_open = float(m.group(7)), math.inf, False, True
    values = [("text", "abc"), ("empty", ""), ("nan", "nan")]
    if whole:
        values += [("frac", "1.5"), ("exp", "1e3"), ("huge", "99999999999999999999")]
        if lo >= 1:
            values += [("zero", "0"), ("neg", "-1")]
        if hi < 1e15:
            values.append(("above", str(int(hi) + 1)))
        return values
    values += [("inf", "inf"), ("ninf", "-inf"), ("overflow", "1e999")]
    below = "0" if lo_open and lo == 0 else "-1" if lo >= 0 else repr(2 * lo)
    values.append(("below", below))
    if lo > 0:
        values.append(("zero", "0"))
    values.append(("above", "1e300" if hi >= 1e6 else repr(hi * 10 if hi > 0 else hi + 1)))
    return values


@cli_check
def bad_numbers_walk(odesim, run, path):
    """Every numeric flag of `odesim PATH --help`, with each kind of value its interval refuses: exit 2, one
    'odesim: error:' line on stderr naming the flag and quoting the value, nothing on stdout, no file."""
    import os
    import shutil
    import subprocess
    import tempfile
    words = path.split()
    h = subprocess.run([odesim] + words + ["--help"], stdout=subprocess.PIPE, text=True, check=True).stdout
    base = [a for a in WALK_BASE.get(path, [])]  # a scene's run needs none
    tried = 0
    for short, long, value_name, text in help_entries(h):
        for kind, value in bad_values(value_name, text):
            d = tempfile.mkdtemp(dir=run)
            # the base without the flag under test (and its value)
            kept = [a for i, a in enumerate(base) if a != long and not (i > 0 and base[i - 1] == long)]
            args = [odesim] + words + kept + [long, value]
            p = subprocess.run(args, cwd=d, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
            left = os.listdir(d)
            shutil.rmtree(d)
            shown = " ".join(args[1:])
            check(p.returncode == 2, f"odesim {shown} ({kind}): exit {p.returncode}: {p.stderr.strip()}")
            check(p.stdout == "" and not left, f"odesim {shown}: wrote stdout or files {left}")
            lines = p.stderr.strip().split("\n")
            check(len(lines) == 1 and lines[0].startswith("odesim: error: "), f"odesim {shown}: stderr {p.stderr!r}")
            check(f"{long}:" in lines[0] and f"'{value}'" in lines[0],
                  f"odesim {shown}: the message does not name {long} and '{value}': {lines[0]}")
            tried += 1
    check(tried > 0 or path == "methods", f"odesim {path}: no numeric flag found in --help")
    print(f"ok: odesim {path}: {tried} bad numbers refused")


# The verdict's property (verdict_test.sh): over every built-in and library method, both scenes and a dt
# grid past every method's stability limit, a run warns exactly where its error, recomputed here from the
# summary's own error keys and the scene's scale computed here, exceeds 10 % of that scale.
def cannon_default_scale():
    """The default shot's larger of exact range and apex (m): 20 m/s at 45°, k = 50/2 = 25 /s, g 9.81; the
    closed form y(t) = (vy0 + g/k)(1 - e^(-kt))/k - g·t/k, its root by bisection, x(T) = vx0(1 - e^(-kT))/k."""
    k, g, v = 25.0, 9.81, 20.0
    vx0 = vy0 = v * math.sqrt(0.5)
    y = lambda t: (vy0 + g / k) * (-math.expm1(-k * t)) / k - g * t / k
    lo, hi = 1e-3, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if y(mid) > 0 else (lo, mid)
    rng = vx0 * (-math.expm1(-k * lo)) / k
    apex = y(math.log1p(k * vy0 / g) / k)
    return max(rng, apex)


def scene_names(odesim):
    """The scenes of odesim, as its sweep lists them (its subcommands)."""
    import subprocess
    h = subprocess.run([odesim, "sweep", "--help"], stdout=subprocess.PIPE, text=True, check=True).stdout
    section = h.split("\nSubcommands:\n", 1)[1].split("\n\n", 1)[0]
    return [line.split()[0] for line in section.splitlines() if line.startswith("  ") and line.strip()]


VERDICT_STEPS = [1e-4, 1e-3, 0.003, 0.01, 0.03, 0.06, 0.1, 0.3, 1.0, 1.7, 3.0]


@cli_check
def verdict_property(odesim, run, methods_csv):
    import subprocess
    header, rows = read_csv(methods_csv)
    methods = [r[0] for r in rows]
    check(len(methods) >= 20, f"only {len(methods)} methods")
    scales = {"cannon": cannon_default_scale(), "spring": 5 * 9.81 / 15}
    scenes = scene_names(odesim)
    check(sorted(scenes) == sorted(scales), f"odesim's scenes {scenes}, this check's {sorted(scales)}")
    counted = {"far": 0, "close": 0}
    for scene in scenes:
        for dt in VERDICT_STEPS:
            if scene == "cannon" and dt > 1.0:
                continue  # longer than the 1.48 s flight: refused
            p = subprocess.run([odesim, "sweep", scene, "--methods", ",".join(methods), "--dt", repr(dt),
                                "--no-timing", "--max-steps", "100000000"], cwd=run, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
            check(p.returncode == 0, f"sweep {scene} --dt {dt}: exit {p.returncode}: {p.stderr}")
            reader = csv.reader(p.stdout.splitlines())
            head = next(reader)
            col = {k: i for i, k in enumerate(head)}
            for r in reader:
                if r[col["status"]] == "refused":
                    continue
                errors = [float(r[col["max_abs_error_m"]])] if r[col["max_abs_error_m"]] else [math.inf]
                if scene == "cannon" and r[col["impact_error_m"]]:
                    errors.append(float(r[col["impact_error_m"]]))
                scale = scales[scene]
                check(close(scale, float(r[col["motion_scale_m"]]), 1e-9),
                      f"{scene}: motion_scale_m {r[col['motion_scale_m']]}, expected {scale}")
                far = r[col["status"]] == "diverged" or max(errors) > 0.1 * scale
                warned = r[col["warning"]] != ""
                check(far == warned, f"{scene} {r[col['method']]} dt {dt}: error {max(errors)} m of scale "
                                     f"{scale} m, status {r[col['status']]}, warning '{r[col['warning']]}'")
                counted["far" if far else "close"] += 1
    check(counted["far"] > 50 and counted["close"] > 50, f"runs judged: {counted}")
    print(f"ok: {counted['far']} runs far from the exact solution warned, {counted['close']} close ones did not")


# ---------------------------------------------------------------------------------------------------------
# Long runs (long_run_test.sh)


@cli_check
def memory_independent_of_steps(odesim, run):
    import os
    import subprocess

    def peak_kb(duration):
        p = subprocess.Popen([odesim, "spring", "--dt", "1e-5", "--duration", duration, "-q", "-o", "/dev/null"],
                             cwd=run)
        _, status, usage = os.wait4(p.pid, 0)
        check(os.waitstatus_to_exitcode(status) == 0, f"exit status {status}")
        return usage.ru_maxrss

    small, large = peak_kb("0.01"), peak_kb("10")
    check(large - small < 1024, f"peak RSS {small} kB at 1e3 steps, {large} kB at 1e6 steps")


@cli_check
def progress_on_terminal_only(odesim, run):
    import os
    import pty
    import select
    import signal
    import subprocess
    import time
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
        time.sleep(1.5)  # the line would show after 1 s (show_after_s)
        p.send_signal(signal.SIGTERM)
        p.wait()
    check(os.path.getsize(os.path.join(run, "err.txt")) == 0, "progress written to a file")


@cli_check
def big_sweep_announces_itself(odesim, run):
    """A sweep of more than 10^6 rows says first, on stderr, how many rows and what they will cost; on a
    terminal its progress follows; with -q, neither. Each run is interrupted once there is something to see
    (SIGTERM: no partial CSV is left)."""
    import os
    import pty
    import re
    import select
    import signal
    import subprocess
    import time
    # 2,000 x 1,000 points x 1 method x 1 step = 2e6 rows
    args = [odesim, "sweep", "cannon", "--drag", "0:100:2000", "--elevation", "1:89:1000", "--method", "rk4",
            "--dt", "0.01", "--no-timing", "--jobs", "1", "-o", "big.csv"]

    def read_until(fd, p, done, seconds):
        seen, deadline = b"", time.time() + seconds
        while not done(seen) and time.time() < deadline and p.poll() is None:
            if select.select([fd], [], [], 0.2)[0]:
                try:
                    seen += os.read(fd, 4096)
                except OSError:  # a terminal whose other end has closed
                    break
        return seen

    r, w = os.pipe()
    p = subprocess.Popen(args, cwd=run, stderr=w)
    os.close(w)
    seen = read_until(r, p, lambda b: b"\n" in b, 30)
    time.sleep(1.5)  # past the second after which a terminal would get the progress line: this is no terminal
    check(p.poll() is None, f"the sweep ended early, exit status {p.returncode}: {seen!r}")
    seen += read_until(r, p, lambda b: False, 0.3)
    check(seen.count(b"\n") == 1 and b"\r" not in seen, f"more than the announcement on a pipe: {seen!r}")
    p.send_signal(signal.SIGTERM)
    p.wait()
    os.close(r)
    line = seen.decode().split("\n")[0]
    check(re.fullmatch(r"odesim: sweep: 2000000 rows, about \S+ s( \(\S+ (h|days)\))? on 1 thread and \S+ [MGT]B of "
                       r"CSV, estimated from 16 of its rows \(-q: no word of it\)", line), f"announcement: {line!r}")
    size = float(line.split(" and ")[1].split()[0])
    unit = line.split(" and ")[1].split()[1]
    total = size * {"MB": 1e6, "GB": 1e9, "TB": 1e12}[unit]
    check(1e8 < total < 1e9, f"2e6 rows of about 250 bytes estimated as {size} {unit}")
    check(not os.path.exists(os.path.join(run, "big.csv")), "an interrupted sweep left big.csv")
    # on a terminal, the progress line follows
    master, slave = pty.openpty()
    p = subprocess.Popen(args, cwd=run, stderr=slave)
    os.close(slave)
    seen = read_until(master, p, lambda b: b"s left)\x1b[K" in b, 30)
    p.send_signal(signal.SIGTERM)
    p.wait()
    check(re.search(rb"\rodesim: \d+ % \(row \d+ of 2000000, \d+ s elapsed, about \d+ s left\)\x1b\[K", seen),
          f"no progress line on the terminal: {seen[-300:]!r}")
    # -q: nothing, on a terminal either
    master, slave = pty.openpty()
    p = subprocess.Popen(args + ["-q"], cwd=run, stderr=slave)
    os.close(slave)
    seen = read_until(master, p, lambda b: len(b) > 0, 2.0)
    p.send_signal(signal.SIGTERM)
    p.wait()
    check(seen == b"", f"-q: {seen[:200]!r}")


@cli_check
def column_empty(path, column):
    """Every cell of the column is empty, and there is at least one row."""
    h, rows = read_csv(path)
    check(column in h and rows, f"no column {column} in {h}, or no rows")
    check(all(r[h.index(column)] == "" for r in rows), f"{column} has values")


@cli_check
def column_values_where(path, column, expected):
    """The rows whose COLUMN is not empty are exactly EXPECTED: METHOD=PREFIX,... ('' for none)."""
    h, rows = read_csv(path)
    check(column in h and rows, f"no column {column} in {h}, or no rows")
    got = {r[h.index("method")]: r[h.index(column)] for r in rows if r[h.index(column)]}
    want = dict(e.split("=", 1) for e in expected.split(",")) if expected else {}
    check(set(got) == set(want) and all(got[m].startswith(want[m]) for m in want), f"{column}: {got}, expected {want}")


@cli_check
def column_values(path, column, values):
    """The column's cells, top to bottom, are exactly `values` (comma-separated)."""
    h, rows = read_csv(path)
    check(column in h, f"no column {column} in {h}")
    got = [r[h.index(column)] for r in rows]
    check(got == values.split(","), f"{column}: {got}, expected {values}")


# ---------------------------------------------------------------------------------------------------------
# Study tables (studies_test.sh, aim_test.sh)


@cli_check
def table(path, header, n):
    """The exact header and n data rows; no NaN or Inf anywhere."""
    n = int(n)
    h, rows = read_csv(path)
    check(",".join(h) == header, f"header {','.join(h)!r}, expected {header!r}")
    check(len(rows) == n, f"{len(rows)} rows, expected {n}")
    for r in rows:
        check(len(r) == len(h), f"row {r} has {len(r)} cells")
        for cell in r:
            check(cell.lower() not in ("nan", "-nan", "inf", "-inf"), f"non-finite cell in {r}")


@cli_check
def sweep_cannon_columns(path):
    # the seed's case: drag 0 in the parameter columns, every run landed, ns_per_sim_s = ns_per_step·steps/t_end
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    for r in rows:
        check(r[col["drag_kg_per_s"]] == "0", "drag column")
        check(r[col["status"]] == "landed", "status")
        check(float(r[col["ns_per_step"]]) > 0, "ns_per_step")
        check(float(r[col["ns_per_sim_s"]]) > float(r[col["ns_per_step"]]),
              "ns per simulated second exceeds ns per step for dt < 1 s")


@cli_check
def grid_rows_are_single_runs(odesim, scene, path, *flags):
    """Every row of a sweep grid is the single run it stands for: `odesim SCENE` with the row's value of
    each FLAG (the grid's flags), its method and step gives the same steps, status and errors, digit for
    digit (both untimed)."""
    import subprocess
    import tempfile
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    columns = {"--drag": "drag_kg_per_s", "--elevation": "elevation_deg", "--powder": "powder_kg",
               "--mass": "mass_kg", "--k": "k_n_per_m", "--damping": "damping_kg_per_s"}
    check(len(rows) > 0, "no rows")
    keys = ["steps", "rhs_evals", "status", "mean_rel_error_pct", "max_abs_error_m", "rms_error_m",
            "final_error_m"]
    with tempfile.TemporaryDirectory() as tmp:
        for r in rows:
            args = [odesim, scene, "--method", r[col["method"]], "--dt", r[col["dt_s"]], "--no-timing",
                    "-q", "-o", "/dev/null", "--summary", tmp + "/s.csv"]
            for f in flags:
                args += [f, r[col[columns[f]]]]
            subprocess.run(args, check=True)
            sh, srows = read_csv(tmp + "/s.csv")
            scol = {k: i for i, k in enumerate(sh)}
            for k in keys:
                check(srows[0][scol[k]] == r[col[k]],
                      f"{k}: grid row {r[col[k]]!r}, single run {srows[0][scol[k]]!r} ({' '.join(args[1:])})")


@cli_check
def grid_refused_rows(path, note):
    """The rows whose status is refused carry a note containing NOTE and no results; the others none."""
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    refused = [r for r in rows if r[col["status"]] == "refused"]
    check(len(refused) > 0, "no refused row")
    for r in rows:
        if r[col["status"]] == "refused":
            check(note in r[col["note"]], f"note {r[col['note']]!r} lacks {note!r}")
            check(r[col["steps"]] == "" and r[col["max_abs_error_m"]] == "", f"refused row with results {r}")
        else:
            check(r[col["note"]] == "", f"note on a row that ran: {r}")


@cli_check
def sweep_spring_range(path, methods_csv):
    """sweep spring --methods all --dt-range 0.001:0.1:5: every method of `odesim methods` at 5 steps."""
    names = list(method_rows(methods_csv))
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    dts = sorted({float(r[col["dt_s"]]) for r in rows})
    check(len(dts) == 5 and close(dts[0], 0.001) and close(dts[-1], 0.1), f"dt values {dts}")
    ratios = [dts[i + 1] / dts[i] for i in range(4)]
    check(all(close(q, ratios[0], 1e-9) for q in ratios), f"not log-spaced: {ratios}")
    swept = {r[col["method"]] for r in rows}
    check(len(swept) == len(names), f"{len(swept)} methods swept, odesim methods lists {len(names)}")
    check(swept == set(names), f"methods swept {sorted(swept)}, odesim methods lists {names}")


@cli_check
def order_study(path, methods_csv):
    """The order study recovers every method's declared order (max_abs norm)."""
    names = list(method_rows(methods_csv))
    h, rows = read_csv(path)
    check(",".join(h[:17]) == "scene,method,norm,declared_order,estimated_order,dt_lo_s,dt_hi_s,r2,points,"
          "predicted_max_abs_error_m,predicted_final_error_m,fitted_error_coefficient,theory_error_coefficient,"
          "floor_dt_s,floor_error_m,note,warning" and h[17] == "mass_kg", f"header {h}: then the scene's parameters")
    col = {k: i for i, k in enumerate(h)}
    import re
    for r in rows:
        w = r[col["warning"]]
        check(w == "" or re.fullmatch(r"[a-z+-]+ at \d+ of 12 steps \(dt >= \S+ s\)", w), f"warning '{w}'")
    traj = [r for r in rows if r[col["norm"]] == "max_abs"]
    check(len(traj) == len(names), f"{len(traj)} max_abs rows for the {len(names)} methods of odesim methods")
    check([r[col["method"]] for r in traj] == names, f"max_abs rows of {[r[col['method']] for r in traj]}")
    for r in traj:
        est, dec = float(r[col["estimated_order"]]), int(r[col["declared_order"]])
        check(abs(est - dec) <= 0.15, f"{r[col['method']]}: estimated {est}, declared {dec}")
        check(float(r[col["dt_lo_s"]]) < float(r[col["dt_hi_s"]]), "range")
        check(float(r[col["r2"]]) > 0.99, "r2")
        check(float(r[col["predicted_max_abs_error_m"]]) > 0, f"{r[col['method']]}: no predicted error at dt_lo_s")
    for r in rows:
        # a refusal has no estimate and says why
        check((r[col["estimated_order"]] == "") == (r[col["note"]] != ""), f"estimate and note: {r}")


@cli_check
def order_floors(plain, kahan):
    """Two order studies of one method over the same steps, plainly and --compensated: the same truncation
    (the estimated order to 0.01), and round-off taking over at a step at least 4 x smaller with
    compensation, at a lower error."""
    rows = []
    for path in (plain, kahan):
        h, r = read_csv(path)
        check(len(r) == 1, f"{path}: {len(r)} rows")
        rows.append(dict(zip(h, r[0])))
    p, k = rows
    check(abs(float(p["estimated_order"]) - float(k["estimated_order"])) <= 0.01,
          f"orders {p['estimated_order']} plain, {k['estimated_order']} compensated")
    check(p["floor_dt_s"] != "" and k["floor_dt_s"] != "", f"no floor: {p['floor_dt_s']!r}, {k['floor_dt_s']!r}")
    check(float(k["floor_dt_s"]) * 4 <= float(p["floor_dt_s"]),
          f"floor at dt {p['floor_dt_s']} s plain, {k['floor_dt_s']} s compensated")
    check(float(k["floor_error_m"]) < float(p["floor_error_m"]),
          f"floor error {p['floor_error_m']} m plain, {k['floor_error_m']} m compensated")


@cli_check
def drift_rows(path):
    """`odesim drift spring` (path): measured against theory, 5 % where theory's figure is resolvable."""
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    for r in rows:
        name = r[col["method"]]
        for measured, theory in (("energy_drift_per_period", "theory_energy_drift_per_period"),
                                 ("phase_error_per_period_rad", "theory_phase_error_per_period_rad"),
                                 ("energy_oscillation", "theory_energy_oscillation")):
            m, t = float(r[col[measured]]), float(r[col[theory]])
            if abs(t) > 1e-9:
                check(abs(m - t) <= 0.05 * abs(t), f"{name}: {measured} {m}, theory {t}")
        if name in ("verlet", "symplectic-euler"):
            check(r[col["status"]] == "completed" and abs(float(r[col["energy_drift_per_period"]])) < 1e-7,
                  f"{name}: the energy drifts: {r}")
            check(float(r[col["energy_oscillation"]]) > 0, f"{name}: no energy band: {r}")


@cli_check
def drift_series(path):
    """--series of `odesim drift spring --periods 2000`: per method the distinct periods round(10^(j/10)),
    all 31 up to 1995 for a method that neither diverges nor decays (a diverged or decayed run's stop early)."""
    h, rows = read_csv(path)
    check(h == ["scene", "method", "dt_s", "period", "t_s", "energy_error_rel", "phase_error_rad"], f"header {h}")
    schedule = sorted({round(10 ** (j / 10)) for j in range(34)})
    by = {}
    for r in rows:
        by.setdefault(r[1], []).append(int(r[3]))
    for name, periods in by.items():
        check(periods == schedule[:len(periods)], f"{name}: periods {periods}")
    for name in ("rk4", "verlet", "symplectic-euler", "trapezoid"):
        check(len(by.get(name, [])) == len(schedule), f"{name}: {len(by.get(name, []))} samples of {len(schedule)}")


@cli_check
def compensated_floor(plain, kahan):
    """Two summaries of the same 10^7-step run: with --compensated, the final error at least 10 x lower."""
    p, k = load_json(plain), load_json(kahan)
    check(p["steps"] == k["steps"] == 10_000_000, f"steps {p['steps']}, {k['steps']}")
    check(k["final_error_m"] * 10 <= p["final_error_m"],
          f"final error {p['final_error_m']} m plain, {k['final_error_m']} m compensated")


@cli_check
def timing_columns(path):
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    for r in rows:
        check(r[col["steps"]] == "500", "500 steps")
        lo, mid, hi = (float(r[col[k]]) for k in ("min_us", "median_us", "max_us"))
        check(0 < lo <= mid <= hi, f"min <= median <= max: {r}")
        check(int(r[col["repeats"]]) >= 10, "repeats")
    check({r[col["rhs_evals_per_step"]] for r in rows if r[col["method"]] == "rk4"} == {"4"}, "rk4 stages")


def _imaginary_axis(region_path):
    """[(y, |R(iy)|)] by increasing y from a `stability --region` table, its rows with re = 0."""
    _, rows = read_csv(region_path)
    return sorted((float(r[2]), float(r[3])) for r in rows if float(r[1]) == 0.0)


@cli_check
def stability_spring(path, methods_csv, regions_dir):
    """stability spring on spring-5kg.toml (undamped: eigenvalues ±iω, ω = sqrt(15/5)).

    The expected theory of each method is derived, not listed: a partitioned (symplectic) method is stable
    up to a finite step; a method with a stability function R(z) is judged by |R(iy)| along the imaginary
    axis, read from `stability --region` tables in regions_dir: <method>.csv for 0 <= y <= 4 and
    <method>-far.csv for 0 <= y <= 1e8 (the bisection's reach, 10^8 characteristic times). Growth at every
    y > 0 is "none", no growth anywhere is "unconditional", growth past some y is "finite".
    """
    import os
    methods = method_rows(methods_csv)
    h, rows = read_csv(path)
    col = {k: i for i, k in enumerate(h)}
    by = {r[col["method"]]: r for r in rows}
    check(list(by) == list(methods), f"methods {list(by)}, odesim methods lists {list(methods)}")
    w = math.sqrt(15 / 5)
    tol = 1e-10  # the round-off the theory allows on marginal eigenvalues (|R| = 1 on the axis)
    for m, props in methods.items():
        near = os.path.join(regions_dir, m + ".csv")
        far = os.path.join(regions_dir, m + "-far.csv")
        if props["symplectic"] == "true":
            check(not os.path.exists(near), f"{m}: stability --region accepted a symplectic method")
            kind = "finite"
        else:
            check(os.path.exists(near), f"{m}: stability --region refused a method that is not symplectic")
            axis = _imaginary_axis(near)
            check(axis[0] == (0.0, 1.0) and len(axis) == 401 and close(axis[-1][0], 4.0),
                  f"{m}: imaginary axis of {near} from {axis[0]} to {axis[-1]}, {len(axis)} points")
            grows = [a > 1.0 + tol for y, a in axis if y > 0.0]
            far_grows = [a > 1.0 + tol for y, a in _imaginary_axis(far) if y > 0.0]
            check(len(far_grows) > 1000, f"{m}: {len(far_grows)} points in {far}")
            if all(grows):
                kind = "none"
            elif not any(grows) and not any(far_grows):
                kind = "unconditional"
            else:
                kind = "finite"
                if any(grows):  # the limit lies within the near grid: between its last stable point and
                    k = grows.index(True)  # the first unstable one (axis[0] is y = 0, grows[0] is axis[1])
                    lo, hi = axis[k][0], axis[k + 1][0]
                    y_max = float(by[m][col["theory_dt_max_s"]]) * w
                    check(lo <= y_max <= hi, f"{m}: theory_dt_max_s * omega = {y_max}, |R(iy)| > 1 from {hi}")
        check(by[m][col["theory"]] == kind, f"{m}: theory {by[m][col['theory']]}, expected {kind}")
        check((by[m][col["theory_dt_max_s"]] != "") == (kind == "finite"), f"{m}: theory_dt_max_s only when finite")
        check(by[m][col["criterion"]] != "" and float(by[m][col["horizon_s"]]) > 0, f"{m}: criterion and horizon")
    check(close(float(by["rk4"][col["theory_dt_max_s"]]), 2 * math.sqrt(2) / w, 1e-9), "rk4: 2*sqrt(2)/omega")
    finite = [m for m in methods if by[m][col["theory"]] == "finite"]
    for m in finite:
        t, s = float(by[m][col["theory_dt_max_s"]]), float(by[m][col["measured_dt_max_s"]])
        check(t * (1 - 1e-3) <= s <= t * 1.02, f"{m}: measured {s} vs theory {t}")


@cli_check
def stability_region_rk4(path):
    h, rows = read_csv(path)
    at = {(float(r[1]), float(r[2])): float(r[3]) for r in rows}
    check(at[(0.0, 0.0)] == 1.0, "|R(0)| = 1")
    check(close(at[(-1.0, 0.0)], 0.375, 1e-12), "|R(-1)| = 1 - 1 + 1/2 - 1/6 + 1/24")


# ---------------------------------------------------------------------------------------------------------
# Fire control (aim_test.sh)


@cli_check
def aimed_shot_hits(summary_path, target):
    """The summary of a shot fired with a solution of aim lands within 1e-6 of the target's distance."""
    data = load_json(summary_path)
    x, z = (float(v) for v in target.split(","))
    r = math.hypot(x, z)
    check(data["miss_m"] <= 1e-6 * r, f"miss {data['miss_m']} m at range {r} m")
    check(data["hit"] is True, "hit")


@cli_check
def aim_drag_free_arcs(path):
    """aim --target 30,0 --drag 0 --arc both at the default 20 m/s."""
    h, rows = read_csv(path)
    low, high = (float(r[2]) for r in rows)
    v = 20.0
    theory = 0.5 * math.degrees(math.asin(9.81 * 30 / v ** 2))
    check(abs(low - theory) < 1e-6 and abs(high - (90 - theory)) < 1e-6, f"arcs {low}, {high}; theory {theory}")
    check(abs(float(rows[0][8]) - theory) < 1e-9, "exact_elevation_deg is the closed form's")


@cli_check
def cannon_hit_radius(path):
    d = load_json(path)
    check(d["hit"] is False and d["miss_m"] > 0.01, "a 0.066 m miss is outside a 0.01 m radius")


# ---------------------------------------------------------------------------------------------------------


# ---------------------------------------------------------------------------------------------------------
# The README's flag tables against --help


_SUPERSCRIPT = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


def _readme_number(text):
    """A number as the README writes it: 10⁻⁶, −360, 0.002, 10⁹."""
    text = text.strip().replace("−", "-")
    if text.lstrip("-").startswith("10") and any(c in text for c in "⁰¹²³⁴⁵⁶⁷⁸⁹"):
        sign = -1.0 if text.startswith("-") else 1.0
        return sign * 10.0 ** int(text.lstrip("-")[2:].translate(_SUPERSCRIPT))
    return float(text)


@cli_check
def readme_flags(readme, section, help_path):
    """The README's table under `### SECTION` lists exactly the scene flags of `odesim SCENE --help`
    (those not in the run flags' table), each with --help's default and interval."""
    import re
    text = open(readme, encoding="utf-8").read()

    def table(heading):
        start = text.index(f"\n### {heading}\n")
        rows = []
        for line in text[start:].split("\n")[2:]:
            if line.startswith("### ") or line.startswith("## "):
                break
            m = re.match(r"\| `(-[^` ]+)[^`]*` \|", line)
            if m and not line.startswith("| flag"):
                rows.append((m.group(1).split(",")[0], [c.strip() for c in line.strip("|").split("|")]))
        return rows

    run_flags = {f.lstrip("-").split()[0] for f, _ in table("Flags of both scenes")}
    rows = dict(table(section))
    check(rows, f"no flag table under ### {section}")
    helps = {long: text for short, long, _, text in help_entries(open(help_path, encoding="utf-8").read())
             if not (short and short.lstrip("-") in run_flags)}
    scene_flags = {f for f in helps if f.lstrip("-") not in run_flags | {"help", "version", "o", "output"}}
    check(set(rows) == scene_flags,
          f"README ### {section} lists {sorted(rows)}; --help has {sorted(scene_flags)}")
    for flag, cells in rows.items():
        shown = helps[flag]
        m = re.search(r"\[default: (\S+); in ([\[(])(\S+), (\S+)\][];]", shown)
        if cells[2] == "none":
            continue  # a point flag: no default, no interval to compare
        check(m, f"{flag}: no '[default: D; in [LO, HI]' in --help's '{shown}'")
        default = cells[2]
        check(float(default) == float(m.group(1)), f"{flag}: README default {default}, --help {m.group(1)}")
        interval = re.search(r"in ([\[(])([^,\]]+), ([^\]]+)\]", cells[3])
        check(interval, f"{flag}: the README gives no interval in '{cells[3]}'")
        check(interval.group(1) == m.group(2), f"{flag}: README interval opens with {interval.group(1)}")
        for readme_end, help_end in ((interval.group(2), m.group(3)), (interval.group(3), m.group(4))):
            check(math.isclose(_readme_number(readme_end), float(help_end), rel_tol=1e-12),
                  f"{flag}: README bound {readme_end}, --help {help_end}")


def main(argv):
    if not argv or argv[0] not in CHECKS:
        print(f"usage: checks.py CHECK ARGS...; CHECK one of: {', '.join(sorted(CHECKS))}", file=sys.stderr)
        return 2
    CHECKS[argv[0]](*argv[1:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
