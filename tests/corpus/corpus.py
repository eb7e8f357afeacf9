#!/usr/bin/env python3
"""Behaviour corpus of the odesim executable: byte-for-byte regression test of the whole CLI.

What it is
    invocations.txt lists ~200 command lines (every subcommand, scene, method and output option, and
    the refusals of bad input). For each one this script records the exit code, stderr, stdout and
    every file the run leaves behind into expected.txt; the CTest test corpus.behaviour re-runs them
    with the binary under test and compares. Only run-to-run timing figures are masked before
    comparing (ns_per_step, ns_per_sim_s, and the timing study's repeats, min_us, median_us, max_us):
    by key in the stderr summary block ("  ns_per_step  29.25"), by key in JSON, by header name in CSV.
    Everything else must match exactly.

Usage
    python3 tests/corpus/corpus.py check  BUILD/odesim   # compare; exit 1 listing every mismatch
    python3 tests/corpus/corpus.py compare OLD/odesim NEW/odesim [--within 1e-13]
        # after an intended numerical change: runs every case with both binaries; their outputs must have
        # the same text and every number within WITHIN of max(|old|, |new|, S): S is 100 for a percentage,
        # 1 for a relative error, the case's motion scale for the rest (its largest motion_scale_m, 1 where it
        # has none); the order study's fits (estimated order, r², fitted coefficient) are reported, not judged
    python3 tests/corpus/corpus.py record BUILD/odesim   # (re)write tests/corpus/expected.txt; runs the
                                                         # corpus twice and refuses if they differ
    options: -k TEXT (only the cases whose command line contains TEXT), -j N (parallel runs),
             --expected FILE (another manifest: record writes it, check reads it).

After an INTENDED behaviour change, re-record from the top of the source tree and review the diff:
    python3 tests/corpus/corpus.py record build/odesim
    git diff tests/corpus/expected.txt

invocations.txt syntax
    One case per line: `[files: NAME ...] odesim ARG ...`, split with shlex (so quote as in a shell);
    `#` starts a comment. The optional [files: ...] prefix copies those files from tests/corpus/fixtures/
    into the case's folder first. Every case runs in a fresh empty temporary folder that also holds a
    copy of the project's scenarios/ (so `--config scenarios/spring-5kg.toml` works and no output
    depends on the checkout path), with LC_ALL=C and stdin from /dev/null. Every file or folder created,
    changed or deleted there by the run is part of its recorded behaviour.

expected.txt storage
    Per case: rc, stderr in full, and stdout and each written file in full when at most 2048 bytes
    after masking, otherwise as sha256, byte and line counts, the first 3 lines and the last line.
    Content lines are stored prefixed with '|'.

Python 3 standard library only; runs under `python3 -I -S`.
"""

import concurrent.futures
import difflib
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.dirname(os.path.dirname(HERE))
SCENARIOS = os.path.join(PROJECT, "scenarios")
FIXTURES = os.path.join(HERE, "fixtures")
INVOCATIONS = os.path.join(HERE, "invocations.txt")
EXPECTED = os.path.join(HERE, "expected.txt")

FULL_LIMIT = 2048          # bytes after masking; larger outputs are stored as a digest
CASE_TIMEOUT_S = 120       # per invocation; generous for sanitizer builds
MASK = "<masked>"
MASKED_NAMES = ("ns_per_step", "ns_per_sim_s", "repeats", "min_us", "median_us", "max_us")
NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
NAMES_RE = "|".join(MASKED_NAMES)
TEXT_LINE_RE = re.compile(r"^(\s+(?:%s)\s+)%s$" % (NAMES_RE, NUMBER), re.M)     # stderr summary block
COMMIT_RE = re.compile(r"^(odesim \S+ \(commit )[^)\n]+\)$", re.M)                 # --version: the build's commit
JSON_KEY_RE = re.compile(r'("(?:%s)"\s*:\s*)%s' % (NAMES_RE, NUMBER))            # JSON summaries
NUMBER_RE = re.compile(NUMBER)
PREFIX_RE = re.compile(r"^\[(\w+):([^\]]*)\]\s*")


# ---------------------------------------------------------------------------------------------------
# invocations


class Case:
    def __init__(self, lineno, files, argv):
        self.lineno = lineno
        self.files = files
        self.argv = argv                   # argv[0] == "odesim"
        key = shlex.join(argv)
        if files:
            key = "[files: %s] %s" % (" ".join(files), key)
        self.key = key


def load_invocations(path=INVOCATIONS):
    cases, seen, errors = [], {}, []
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            files = []
            while True:
                m = PREFIX_RE.match(line)
                if not m:
                    break
                if m.group(1) != "files":
                    errors.append("%s:%d: unknown prefix [%s: ...]" % (path, lineno, m.group(1)))
                files += m.group(2).split()
                line = line[m.end():]
            try:
                argv = shlex.split(line, comments=True)
            except ValueError as e:
                errors.append("%s:%d: %s" % (path, lineno, e))
                continue
            if not argv or argv[0] != "odesim":
                errors.append("%s:%d: a case must start with 'odesim'" % (path, lineno))
                continue
            for name in files:
                if not os.path.isfile(os.path.join(FIXTURES, name)):
                    errors.append("%s:%d: no fixture file %s" % (path, lineno, name))
            case = Case(lineno, files, argv)
            if case.key in seen:
                errors.append("%s:%d: duplicate of line %d" % (path, lineno, seen[case.key]))
            seen[case.key] = lineno
            cases.append(case)
    if errors:
        sys.exit("corpus: bad invocation list:\n  " + "\n  ".join(errors))
    return cases


# ---------------------------------------------------------------------------------------------------
# running


def snapshot(root):
    files = {}
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames.sort()
        for name in dirnames:                  # a folder as "name/", so that an empty new one shows
            files[os.path.relpath(os.path.join(dirpath, name), root).replace(os.sep, "/") + "/"] = None
        for name in filenames:
            full = os.path.join(dirpath, name)
            rel = os.path.relpath(full, root).replace(os.sep, "/")
            try:
                with open(full, "rb") as f:
                    files[rel] = f.read()
            except OSError as e:               # e.g. a dangling symlink or an unreadable file
                files[rel] = ("<unreadable: %s>" % e.strerror).encode()
    return files


def run_case(binary, case):
    """Runs one case; returns (outputs, seconds). outputs: ordered list of (name, bytes)."""
    work = tempfile.mkdtemp(prefix="odesim-corpus-")
    try:
        shutil.copytree(SCENARIOS, os.path.join(work, "scenarios"))
        for name in case.files:
            shutil.copyfile(os.path.join(FIXTURES, name), os.path.join(work, name))
        before = snapshot(work)
        env = dict(os.environ)
        env["LC_ALL"] = "C"
        start = time.monotonic()
        try:
            proc = subprocess.run([binary] + case.argv[1:], cwd=work, env=env,
                                  stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, timeout=CASE_TIMEOUT_S)
            rc, out, err = proc.returncode, proc.stdout, proc.stderr
        except subprocess.TimeoutExpired as e:
            rc, out, err = "timeout after %d s" % CASE_TIMEOUT_S, e.stdout or b"", e.stderr or b""
        seconds = time.monotonic() - start
        after = snapshot(work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    outputs = [("rc", str(rc).encode()), ("stderr", err), ("stdout", out)]
    for rel in sorted(set(before) | set(after)):
        if rel not in after:
            outputs.append(("deleted " + rel, b""))
        elif rel in before and before[rel] == after[rel]:
            continue
        elif after[rel] is None:
            outputs.append(("folder " + rel, b""))
        else:
            outputs.append(("file " + rel, after[rel]))
    return outputs, seconds


def run_all(binary, cases, jobs):
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(lambda c: run_case(binary, c), cases))


# ---------------------------------------------------------------------------------------------------
# masking and rendering


def split_csv_fields(line):
    """Splits one CSV line at the commas outside double quotes, keeping each field's raw text."""
    fields, start, quoted = [], 0, False
    for i, ch in enumerate(line):
        if ch == '"':
            quoted = not quoted
        elif ch == "," and not quoted:
            fields.append(line[start:i])
            start = i + 1
    fields.append(line[start:])
    return fields


def mask(text):
    text = TEXT_LINE_RE.sub(lambda m: m.group(1) + MASK, text)
    text = COMMIT_RE.sub(lambda m: m.group(1) + MASK + ")", text)
    text = JSON_KEY_RE.sub(lambda m: m.group(1) + '"' + MASK + '"', text)
    lines = text.split("\n")
    header = split_csv_fields(lines[0])
    columns = [i for i, name in enumerate(header) if name in MASKED_NAMES]
    if len(header) > 1 and columns:
        for n in range(1, len(lines)):
            fields = split_csv_fields(lines[n])
            for i in columns:
                if i < len(fields) and NUMBER_RE.fullmatch(fields[i]):
                    fields[i] = MASK
            lines[n] = ",".join(fields)
        text = "\n".join(lines)
    return text


def render(name, data):
    """One output as (header, content lines) in the manifest's form."""
    if name == "rc":
        return "rc " + data.decode(), []
    if name.startswith(("deleted ", "folder ")):
        return name, []
    text = mask(data.decode("utf-8", "surrogateescape"))
    size = len(text.encode("utf-8", "surrogateescape"))
    lines = text.split("\n")
    eol = lines[-1] == ""
    if eol:
        lines.pop()
    desc = "%d lines, %d bytes%s" % (len(lines), size, "" if eol or not lines else ", no final newline")
    if size <= FULL_LIMIT or name == "stderr":
        return "%s: full, %s" % (name, desc), lines
    digest = hashlib.sha256(text.encode("utf-8", "surrogateescape")).hexdigest()
    shown = lines[:3] + (["..."] + lines[-1:] if len(lines) > 3 else [])
    return "%s: sha256 %s, %s; first 3 and last lines:" % (name, digest, desc), shown


def render_case(outputs):
    return [render(name, data) for name, data in outputs]


def entry_name(header):
    return header.split(":")[0] if not header.startswith("rc ") else "rc"


def write_manifest(path, cases, rendered):
    with open(path, "w", encoding="utf-8", errors="surrogateescape", newline="\n") as f:
        f.write("# odesim behaviour corpus, written by `python3 tests/corpus/corpus.py record BINARY`.\n"
                "# Do not edit by hand. One block per line of invocations.txt: '=== command', then the\n"
                "# exit code and every output; content lines start with '|'. Timing figures are %s.\n"
                % MASK)
        for case, entries in zip(cases, rendered):
            f.write("\n=== %s\n" % case.key)
            for header, lines in entries:
                f.write(header + "\n")
                for line in lines:
                    f.write("|" + line + "\n")


def read_manifest(path):
    cases = {}
    entries = None
    with open(path, encoding="utf-8", errors="surrogateescape", newline="\n") as f:
        for line in f.read().split("\n"):
            if line.startswith("=== "):
                entries = cases.setdefault(line[4:], [])
            elif entries is None or line == "":
                continue                      # the banner, and the blank lines between cases
            elif line.startswith("|"):
                entries[-1][1].append(line[1:])
            else:
                entries.append((line, []))
    return cases


# ---------------------------------------------------------------------------------------------------
# modes


def select(cases, pattern):
    return [c for c in cases if pattern in c.key] if pattern else cases


def record(binary, args):
    if args.k:
        sys.exit("corpus: record writes the whole corpus; -k is for check only")
    cases = load_invocations()
    start = time.monotonic()
    results = run_all(binary, cases, args.j)
    total = time.monotonic() - start
    rendered = [render_case(outputs) for outputs, _ in results]
    # A second run must give the same masked outputs: anything else would make check flaky.
    again = [render_case(outputs) for outputs, _ in run_all(binary, cases, args.j)]
    unstable = [c for c, a, b in zip(cases, rendered, again) if a != b]
    if unstable:
        for case, a, b in zip(cases, rendered, again):
            lines = []
            if describe_difference(a, b, lines, ("run1", "run2")):
                print("NONDETERMINISTIC %s\n%s" % (case.key, "\n".join(lines)))
        sys.exit("corpus: %d cases gave different outputs on two runs; nothing recorded (mask the "
                 "varying figure in corpus.py or change the case)" % len(unstable))
    write_manifest(args.expected, cases, rendered)
    slow = sorted(((s, c.key) for c, (_, s) in zip(cases, results)), reverse=True)[:5]
    print("corpus: recorded %d cases into %s, identical on two runs; one run %.2f s (wall, -j %d)"
          % (len(cases), os.path.relpath(args.expected), total, args.j))
    print("slowest:\n" + "\n".join("  %.3f s  %s" % item for item in slow))
    return 0


def describe_difference(expected, actual, out, labels=("expected", "actual")):
    """Appends to out the lines explaining how two rendered cases differ; False when equal."""
    exp, act = dict((entry_name(h), (h, l)) for h, l in expected), dict((entry_name(h), (h, l)) for h, l in actual)
    differs = False
    for name in list(exp) + [n for n in act if n not in exp]:
        e, a = exp.get(name), act.get(name)
        if e == a:
            continue
        differs = True
        if e is None:
            out.append("  %s: in %s only%s" % (name, labels[1], "" if a[0] == name else " (%s)" % a[0]))
        elif a is None:
            out.append("  %s: in %s only%s" % (name, labels[0], "" if e[0] == name else " (%s)" % e[0]))
        elif name == "rc":
            out.append("  exit code: %s %s, %s %s" % (labels[0], e[0][3:], labels[1], a[0][3:]))
        elif ": full," in e[0] and ": full," in a[0]:
            out.append("  %s differs (%s: %s; %s: %s):"
                       % (name, labels[0], e[0].split(": ", 1)[1], labels[1], a[0].split(": ", 1)[1]))
            diff = list(difflib.unified_diff(e[1], a[1], labels[0] + "/" + name, labels[1] + "/" + name,
                                             lineterm=""))
            out.extend("    " + d for d in diff[:80])
            if len(diff) > 80:
                out.append("    ... %d more diff lines" % (len(diff) - 80))
            if not diff:
                out.append("    (only the final newline differs)")
        else:
            out.append("  %s differs:" % name)
            out.append("    %-9s " % (labels[0] + ":") + e[0])
            out.extend("      |" + line for line in e[1])
            out.append("    %-9s " % (labels[1] + ":") + a[0])
            out.extend("      |" + line for line in a[1])
    return differs


def check(binary, args):
    cases = select(load_invocations(), args.k)
    if not os.path.isfile(args.expected):
        sys.exit("corpus: no %s; record it first: python3 tests/corpus/corpus.py record BINARY" % args.expected)
    expected = read_manifest(args.expected)
    start = time.monotonic()
    results = run_all(binary, cases, args.j)
    total = time.monotonic() - start
    failures, report, keep = [], [], None
    for case, (outputs, _) in zip(cases, results):
        actual = render_case(outputs)
        lines = []
        if case.key not in expected:
            lines.append("  not in %s: re-record (python3 tests/corpus/corpus.py record build/odesim)"
                         % os.path.basename(args.expected))
        elif not describe_difference(expected[case.key], actual, lines):
            continue
        failures.append(case)
        if keep is None:
            keep = tempfile.mkdtemp(prefix="odesim-corpus-actual-")
        folder = os.path.join(keep, "case-%03d" % len(failures))
        os.makedirs(folder)
        for name, data in outputs:
            with open(os.path.join(folder, name.replace("/", "_").replace(" ", "_")), "wb") as f:
                f.write(data)
        report.append("FAIL %s  (invocations.txt:%d; actual outputs, unmasked: %s)"
                      % (case.key, case.lineno, folder))
        report.extend(lines)
    stale = [] if args.k else sorted(set(expected) - set(c.key for c in cases))
    for key in stale:
        report.append("STALE recorded case no longer in invocations.txt: %s" % key)
    if report:
        print("\n".join(report))
    print("corpus: %d cases, %d mismatching%s, %.2f s (wall, -j %d) with %s"
          % (len(cases), len(failures), ", %d stale" % len(stale) if stale else "", total, args.j, binary))
    if failures or stale:
        print("corpus: FAILED. Mismatching cases:\n" + "\n".join("  " + c.key for c in failures)
              + ("\nAfter an intended change: python3 tests/corpus/corpus.py record build/odesim"))
        return 1
    return 0


SCALE_RE = re.compile(r'motion_scale_m"?\s*[:\s]\s*(%s)' % NUMBER)
TOKEN_RE = re.compile(r"(%s)" % NUMBER)


def motion_scale(outputs):
    """The case's motion scale: the largest motion_scale_m in its text outputs (summary text, JSON) or in
    a CSV column of that name; 1 when it has none."""
    scales = []
    for _, data in outputs:
        text = data.decode("utf-8", "replace")
        scales += [abs(float(m.group(1))) for m in SCALE_RE.finditer(text)]
        lines = text.splitlines()
        if lines and "motion_scale_m" in split_csv_fields(lines[0]):
            col = split_csv_fields(lines[0]).index("motion_scale_m")
            for line in lines[1:]:
                fields = split_csv_fields(line)
                try:
                    scales.append(abs(float(fields[col])))
                except (IndexError, ValueError):
                    pass
    return max(scales) if scales else 1.0


KEYED_RE = re.compile(r'"?([A-Za-z_]\w*)"?\s*[:\s]\s*$')
DERIVED = ("estimated_order", "r2", "fitted_error_coefficient", "slope")


def named_numbers(text):
    """(name, token) for every number in text: a CSV field's column name under a header line, a summary's or
    JSON's key before it; '' when it has none."""
    lines = text.splitlines()
    header = split_csv_fields(lines[0]) if lines and "," in lines[0] and not NUMBER_RE.match(lines[0]) else None
    for line in lines:
        if header and "," in line and line != lines[0]:
            for name, field in zip(header, split_csv_fields(line)):
                for token in TOKEN_RE.findall(field):
                    yield name, token
            continue
        pos = 0
        for m in TOKEN_RE.finditer(line):
            key = KEYED_RE.search(line[pos:m.start()])
            yield (key.group(1) if key else ""), m.group(1)
            pos = m.end()


def value_scale(name, motion):
    """What a number is measured against: percentages 100, relative errors 1, others their motion scale."""
    if name.endswith("_pct"):
        return 100.0
    if name.endswith("_rel") or name.endswith("relative_error"):
        return 1.0
    return motion


def numeric_difference(old, new, motion):
    """{name: largest |a − b|/max(|a|, |b|, scale)} over the numbers that differ, or None when the texts around
    the numbers differ (or their count)."""
    a, b = TOKEN_RE.split(old), TOKEN_RE.split(new)
    if len(a) != len(b) or a[0::2] != b[0::2]:
        return None
    worst = {}
    for (name, x), (_, y) in zip(named_numbers(old), named_numbers(new)):
        if x != y:
            fx, fy = float(x), float(y)
            d = abs(fx - fy) / max(abs(fx), abs(fy), value_scale(name, motion))
            worst[name] = max(worst.get(name, 0.0), d)
    return worst


def compare(old, new, args):
    cases = select(load_invocations(), args.k)
    results = zip(cases, run_all(old, cases, args.j), run_all(new, cases, args.j))
    failed, changed, worst_all, derived_all = 0, 0, 0.0, 0.0
    for case, (a, _), (b, _) in results:
        motion = motion_scale(a)
        if [n for n, _ in a] != [n for n, _ in b]:
            print("FAIL %s: outputs %s against %s" % (case.key, [n for n, _ in a], [n for n, _ in b]))
            failed += 1
            continue
        worst, bad_text = {}, None
        for (name, x), (_, y) in zip(a, b):
            if x != y:
                d = numeric_difference(mask(x.decode("utf-8", "replace")), mask(y.decode("utf-8", "replace")),
                                       motion)
                if d is None:
                    bad_text = name
                    break
                for key, value in d.items():
                    worst[key] = max(worst.get(key, 0.0), value)
        if bad_text:
            print("FAIL %s: %s differs in its text, not only its numbers" % (case.key, bad_text))
            failed += 1
            continue
        if not worst:
            continue
        changed += 1
        measured = max([v for k, v in worst.items() if k not in DERIVED] or [0.0])
        derived = max([v for k, v in worst.items() if k in DERIVED] or [0.0])
        worst_all, derived_all = max(worst_all, measured), max(derived_all, derived)
        verdict = "ok" if measured <= args.within else "FAIL"
        failed += verdict == "FAIL"
        print("%-4s %.1e (%s)%s: %s" % (verdict, measured, ", ".join(sorted(k for k in worst if k not in DERIVED)),
                                        "; fits %.1e (%s)" % (derived, ", ".join(sorted(k for k in worst if k in DERIVED)))
                                        if derived else "", case.key))
    print("corpus compare: %d cases, %d with numbers changed; largest difference %.1e of the value or its scale "
          "(allowed %.0e), of the order study's fits %.1e (reported); %d failed"
          % (len(cases), changed, worst_all, args.within, derived_all, failed))
    return 1 if failed else 0


def main(argv):
    import argparse
    parser = argparse.ArgumentParser(description="odesim behaviour corpus (see the top of this file)")
    parser.add_argument("mode", choices=("record", "check", "compare"))
    parser.add_argument("binary", help="the odesim executable (compare: the old one)")
    parser.add_argument("new", nargs="?", help="compare: the new odesim executable")
    parser.add_argument("--within", type=float, default=1e-13, help="compare: allowed relative difference")
    parser.add_argument("-k", metavar="TEXT", help="only cases whose command line contains TEXT (check)")
    parser.add_argument("-j", type=int, default=min(4, os.cpu_count() or 1), help="parallel runs")
    parser.add_argument("--expected", default=EXPECTED, help="manifest file (default: %(default)s)")
    args = parser.parse_args(argv)
    binary = args.binary if os.sep in args.binary else (shutil.which(args.binary) or args.binary)
    binary = os.path.abspath(binary)
    if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
        sys.exit("corpus: %s is not an executable file" % binary)
    args.j = max(1, args.j)
    if args.mode == "compare":
        if not args.new:
            sys.exit("corpus: compare needs OLD and NEW executables")
        return compare(binary, os.path.abspath(args.new), args)
    return record(binary, args) if args.mode == "record" else check(binary, args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
