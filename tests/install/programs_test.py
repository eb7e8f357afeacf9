#!/usr/bin/env python3
"""Every external program that scripts/ and tests/ call is in scripts/programs.txt, and is installed.

    python3 tests/install/programs_test.py [SOURCE]        (CTest: install.programs)

scripts/programs.txt is the one table of the programs odesim's scripts and tests call, each with the Debian
package that provides it; scripts/setup.sh installs those packages. This test checks, on this machine:

  1. each program in the table is on the PATH, and `dpkg -S` of its path (or of a link on the way to the
     file it runs) names the table's package, which is one of setup.sh's odesim_packages;
  2. each program that a script calls is in the table, unless a package marked Essential provides it
     (coreutils, grep, sed, bash, ...: on every Debian system, a minbase chroot included). A call is a
     word in a command position of a shell script (scripts/*, tests/**/*.sh, the README's console blocks,
     which tests/readme runs), a program a CMakeLists.txt finds with find_program or runs with COMMAND, or
     the first item of a Python subprocess call;
  3. what those programs call in turn, which no grep of ours can see (cpack's Debian generator runs
     `file` and dpkg-shlibdeps, man renders with groff), is in the table too: CALLS_ALSO below.

A program missing from the table fails with its name and the file and line that call it. Standard library
only.
"""
import os
import re
import subprocess
import sys

# Programs that a listed program runs itself, so that no grep of our files finds them.
CALLS_ALSO = {
    "cpack": ["file", "dpkg-shlibdeps", "objdump"],  # CPackDeb.cmake, for CPACK_DEBIAN_PACKAGE_SHLIBDEPS
    "dpkg-shlibdeps": ["objdump"],
    "man": ["groff", "nroff"],  # man -l renders the page with groff
    "help2man": ["perl"],
    "parallel": ["ssh"],
    "cmake": ["make"],  # cmake --build, with the Unix Makefiles generator  # scripts/sweep --sshlogin: GNU parallel runs the remote chunks through ssh
}

SHELL_BUILTINS = set("""
    alias bg bind break builtin caller case cd command compgen complete compopt continue declare dirs disown
    do done echo elif else enable esac eval exec exit export false fc fg fi for function getopts hash help
    history if in jobs kill let local logout mapfile popd printf pushd pwd read readarray readonly return
    select set shift shopt source suspend test then time times trap true type typeset ulimit umask unalias
    unset until wait while
""".split())

WORD = re.compile(r"^[A-Za-z][A-Za-z0-9_.+-]*$")
# Where a new command starts on a shell line: after | || && ; ( $( ` { ! and the keywords below.
SPLIT = re.compile(r"\|\||&&|[|;&(`{!]|\$\(|\b(?:then|do|else|elif|if|while|until|exec|time|xargs|env|nice|sudo)\b")


def table(source):
    """{program: (package, line number, SCRIPT or None)} from scripts/programs.txt ("by SCRIPT": only that
    script needs it, and installs it)."""
    rows = {}
    path = os.path.join(source, "scripts", "programs.txt")
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            fields = line.split("#", 1)[0].split()
            if not fields:
                continue
            if len(fields) < 2:
                sys.exit(f"programs: {path}:{number}: expected PROGRAM PACKAGE [CALLED-BY...]")
            by = fields[3] if len(fields) >= 4 and fields[2] == "by" else None
            rows[fields[0]] = (fields[1], number, by)
    return rows


def setup_packages(source):
    setup = os.path.join(source, "scripts", "setup.sh")
    out = subprocess.run(["bash", "-c", 'source "$1"; printf "%s\\n" "${odesim_packages[@]}"', "setup", setup],
                         check=True, stdout=subprocess.PIPE, text=True).stdout
    return set(out.split())


def dpkg_files(cache={}):
    """{path: {package}} of every file dpkg has installed, as `dpkg -S` looks them up (its .list files)."""
    if not cache:
        info = "/var/lib/dpkg/info"
        for name in os.listdir(info):
            if name.endswith(".list"):
                package = name[:-len(".list")].split(":")[0]
                with open(os.path.join(info, name), encoding="utf-8", errors="replace") as f:
                    for line in f:
                        cache.setdefault(line.rstrip("\n"), set()).add(package)
    return cache


def owners(path):
    """The packages that own PATH or a link on the way from it to the file it runs (usrmerge aware: dpkg
    may know /usr/bin/x as /bin/x)."""
    found, seen, files = set(), set(), dpkg_files()
    while path and path not in seen:
        seen.add(path)
        candidates = [path]
        for a, b in (("/usr/bin/", "/bin/"), ("/usr/sbin/", "/sbin/"), ("/bin/", "/usr/bin/"), ("/sbin/", "/usr/sbin/")):
            if path.startswith(a):
                candidates.append(b + path[len(a):])
        for candidate in candidates:
            found.update(files.get(candidate, ()))
        if not os.path.islink(path):
            break
        path = os.path.normpath(os.path.join(os.path.dirname(path), os.readlink(path)))
    return found


def on_path(program):
    """Every file named PROGRAM in a folder of the PATH, first one first."""
    paths = []
    for folder in os.environ.get("PATH", "").split(os.pathsep):
        path = os.path.join(folder or ".", program)
        if os.path.isfile(path) and os.access(path, os.X_OK) and path not in paths:
            paths.append(path)
    return paths


def package_fields(cache={}):
    """{package: (installed, essential)} from one dpkg-query."""
    if not cache:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Package}\t${Status}\t${Essential}\n"],
                             stdout=subprocess.PIPE, text=True, check=True).stdout
        for line in out.splitlines():
            package, status, is_essential = (line.split("\t") + ["", ""])[:3]
            cache[package] = (status == "install ok installed", is_essential == "yes")
    return cache


def installed(package):
    return package_fields().get(package, (False, False))[0]


def essential(package):
    return package_fields().get(package, (False, False))[1]


def strip_comment(line):
    # A # at the start or after a space starts a comment ($#, ${#x} and "a#b" do not).
    return re.split(r"(?:^|\s)#", line, maxsplit=1)[0]


HEREDOC = re.compile(r"<<-?\s*[\"']?(\w+)[\"']?")
ABSOLUTE = re.compile(r"(?<![\w.$/-])/(?:usr/)?s?bin/([A-Za-z][\w.+-]*)")


def shell_calls(text):
    """(line number, word) for every word in a command position of a shell text, and every program named
    by its absolute path (SSHD=/usr/sbin/sshd). A here-document's body is text, not commands."""
    ending = None
    for number, line in enumerate(text.split("\n"), 1):
        code = strip_comment(line)
        if ending is not None:  # a here-document's body: a script it writes may name /usr/bin/time
            if line.strip() == ending:
                ending = None
            for m in ABSOLUTE.finditer(code):
                yield number, m.group(1)
            continue
        heredoc = HEREDOC.search(code)
        if heredoc:
            ending = heredoc.group(1)
        for m in ABSOLUTE.finditer(code):
            if m.group(1) != "env":
                yield number, m.group(1)
        for segment in SPLIT.split(code):
            words = segment.split()
            while words and (re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", words[0]) or words[0] in ("!", "-n", "-v")):
                words.pop(0)  # VAR=value prefixes
            if words and WORD.match(words[0]):
                yield number, words[0]


def readme_commands(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    inside = False
    for number, line in enumerate(lines, 1):
        if line.strip() == "```console":
            inside = True
        elif line.strip() == "```":
            inside = False
        elif inside and line.startswith("$ "):
            yield number, line[2:]


def calls(source):
    """{word: [(file, line)]} of every call found in the project's scripts and tests."""
    found = {}

    def add(path, number, word):
        found.setdefault(word, []).append((os.path.relpath(path, source), number))

    for folder in ("scripts", "tests", ".ci", "src"):
        for root, dirs, files in os.walk(os.path.join(source, folder)):
            dirs[:] = [d for d in dirs if d not in ("corpus", "regressions", "fixtures")]
            for name in files:
                path = os.path.join(root, name)
                try:
                    text = open(path, encoding="utf-8").read()
                except (UnicodeDecodeError, OSError):
                    continue
                first = text.split("\n", 1)[0]
                if name.endswith((".sh", ".bash")) or (first.startswith("#!") and re.search(r"\b(ba)?sh\b", first)):
                    for number, word in shell_calls(text):
                        add(path, number, word)
                elif name.endswith(".py") or (first.startswith("#!") and "python" in first):
                    for m in re.finditer(r"subprocess\.\w+\(\s*\[\s*[\"']([^\"']+)[\"']|shutil\.which\(\s*[\"']([^\"']+)", text):
                        add(path, text.count("\n", 0, m.start()) + 1, m.group(1) or m.group(2))
                elif name == "CMakeLists.txt" or name.endswith(".cmake"):
                    text = "\n".join(strip_comment(line) for line in text.split("\n"))
                    for m in re.finditer(r"find_program\(\s*\w+\s+(?:NAMES\s+)?([A-Za-z][\w.+-]*)|COMMAND\s+([A-Za-z][\w.+-]*)", text):
                        add(path, text.count("\n", 0, m.start()) + 1, m.group(1) or m.group(2))
    top = os.path.join(source, "CMakeLists.txt")
    text = "\n".join(strip_comment(line) for line in open(top, encoding="utf-8").read().split("\n"))
    for m in re.finditer(r"find_program\(\s*\w+\s+(?:NAMES\s+)?([A-Za-z][\w.+-]*)|COMMAND\s+([A-Za-z][\w.+-]*)", text):
        add(top, text.count("\n", 0, m.start()) + 1, m.group(1) or m.group(2))
    readme = os.path.join(source, "README.md")
    for number, command in readme_commands(readme):
        for _, word in shell_calls(command):
            add(readme, number, word)
    return found


def main(argv):
    source = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    rows = table(source)
    packages = setup_packages(source)
    failures = []
    # 1. The table: each program installed, from its package, which setup.sh installs.
    skipped = []
    for program, (package, number, by) in sorted(rows.items()):
        where = f"scripts/programs.txt:{number}"
        if by is None and package not in packages:
            failures.append(f"{where}: {program}'s package {package} is not in setup.sh's odesim_packages")
        if by is not None:
            script = os.path.join(source, by)
            if not os.path.isfile(script) or f"odesim_table_packages {by}" not in open(script, encoding="utf-8").read():
                failures.append(f"{where}: {program} is only for {by}, which does not install "
                                f"`odesim_table_packages {by}`")
            if not installed(package):
                skipped.append(program)
                continue  # that script installs it when it runs
        paths = on_path(program)
        if not paths:
            failures.append(f"{where}: {program} is not on the PATH (package {package})")
            continue
        # Another copy may come first on the PATH (a python3 of pyenv's): the package's must be there too.
        found = set().union(*(owners(path) for path in paths))
        if package not in found:
            failures.append(f"{where}: {program} is {', '.join(paths)}, which dpkg -S gives to "
                            f"{', '.join(sorted(found)) or 'no package'}, not {package}")
    # 2. The scripts' calls, and 3. what those call in turn.
    found = calls(source)
    for program in list(found):
        for also in CALLS_ALSO.get(program, []):
            found.setdefault(also, []).append((f"{program} (it runs {also})", 0))
    checked = 0
    for word, places in sorted(found.items()):
        if word in rows or word in SHELL_BUILTINS or word.startswith("odesim"):
            continue
        paths = [p for p in on_path(word) if not p.startswith(source)]
        if not paths:
            continue  # not a program here (a function, a variable's text, a project file)
        path = paths[0]
        package_set = set().union(*(owners(p) for p in paths))
        if package_set and all(essential(p) for p in package_set):
            continue
        checked += 1
        file, number = places[0]
        where = f"{file}:{number}" if number else file
        failures.append(f"{where}: calls {word} ({path}, package {', '.join(sorted(package_set)) or 'none'}), "
                        f"which scripts/programs.txt does not list")
    for failure in failures:
        print("FAIL: " + failure, file=sys.stderr)
    if failures:
        return 1
    print(f"ok: {len(rows) - len(skipped)} programs of scripts/programs.txt installed, each from its package"
          f"{' (not installed, for one script each: ' + ', '.join(skipped) + ')' if skipped else ''}; "
          f"{len(found)} words in command positions of scripts/ and tests/, none unlisted")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
