#!/usr/bin/env python3
"""The README's examples are tests: every ```console block of README.md is run and its output compared.

A console block is a shell session: lines starting with "$ " are commands (a trailing backslash continues
one on the next line), the lines after a command up to the next one are what it prints, stdout and stderr
together. Each block runs in a fresh temporary folder holding a copy of scenarios/, with `odesim` first
on PATH (the binary under test; ODESIM is set to it for scripts/sweep) and scripts/ and src/ of this
checkout reachable as scripts/ and src/ (the tableau library is src/methods/tableaus/); the commands of a
block share that folder, so a file one writes, the next reads.
A command must exit 0, unless what it is shown to print is an odesim error. Compared line by line with
trailing spaces ignored; a timing figure (the value on an ns_per_step or ns_per_sim_s line) is not compared.

    python3 tests/readme/readme_test.py BUILD/odesim [README.md]

Standard library only; runs under `python3 -I -S`.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.dirname(os.path.dirname(HERE))
TIMING_LINE = re.compile(r"^(\s*(?:ns_per_step|ns_per_sim_s)\s+)\S+\s*$")


def blocks(readme):
    """(line number, [(command, [expected lines])]) for every console block."""
    out, block, start = [], None, 0
    with open(readme, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        if block is None:
            if line.strip() == "```console":
                block, start = [], i + 1
        elif line.strip() == "```":
            out.append((start, block))
            block = None
        elif line.startswith("$ "):
            command = line[2:]
            while command.endswith("\\") and i + 1 < len(lines):
                i += 1
                command = command[:-1] + "\n" + lines[i]
            block.append((command, []))
        else:
            if not block:
                sys.exit(f"readme: {readme}:{i + 1}: output before any command in a console block")
            block[-1][1].append(line)
        i += 1
    if block is not None:
        sys.exit(f"readme: {readme}:{start}: console block not closed")
    return out


def normal(lines):
    lines = [TIMING_LINE.sub(r"\1<timing>", l.rstrip()) for l in lines]
    while lines and lines[-1] == "":
        lines.pop()
    return lines


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    binary = os.path.abspath(argv[1])
    readme = argv[2] if len(argv) == 3 else os.path.join(PROJECT, "README.md")
    found = blocks(readme)
    if not found:
        sys.exit(f"readme: no console block in {readme}")
    bindir = tempfile.mkdtemp(prefix="odesim-readme-bin-")
    os.symlink(binary, os.path.join(bindir, "odesim"))
    env = dict(os.environ, LC_ALL="C", ODESIM=binary, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))
    failures, commands = [], 0
    try:
        for start, block in found:
            work = tempfile.mkdtemp(prefix="odesim-readme-")
            try:
                shutil.copytree(os.path.join(PROJECT, "scenarios"), os.path.join(work, "scenarios"))
                os.symlink(os.path.join(PROJECT, "scripts"), os.path.join(work, "scripts"))
                os.symlink(os.path.join(PROJECT, "src"), os.path.join(work, "src"))
                for command, expected in block:
                    commands += 1
                    proc = subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=work, env=env,
                                          stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                          stderr=subprocess.STDOUT, timeout=300)
                    got = normal(proc.stdout.decode("utf-8", "replace").split("\n"))
                    want = normal(expected)
                    error_shown = any("odesim: error:" in l for l in want)
                    if got != want or (proc.returncode != 0 and not error_shown):
                        diff = "\n".join(
                            ["    expected:"] + ["    | " + l for l in want] + ["    got (exit %d):" % proc.returncode] +
                            ["    | " + l for l in got])
                        failures.append(f"README.md:{start}: $ {command}\n{diff}")
            finally:
                shutil.rmtree(work, ignore_errors=True)
    finally:
        shutil.rmtree(bindir, ignore_errors=True)
    if failures:
        print("readme: %d of %d example commands differ from what the README shows:\n%s"
              % (len(failures), commands, "\n".join(failures)), file=sys.stderr)
        return 1
    print("readme: %d example commands in %d blocks print what the README shows" % (commands, len(found)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
