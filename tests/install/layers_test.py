#!/usr/bin/env python3
"""The layers of src/ and what each may include (CTest: install.layers).

    python3 tests/install/layers_test.py [SOURCE]

Dependencies point one way. Below the command line: core; io (files, tables, the tableau file's format)
and methods and scenes on core; analysis (and methods read from tableau files, checked against their
order conditions) on all of them. The command line, src/cli/, in layers of its own: base (its errors and command types), flags
(CLI11's adapters: the kinds of flag, their validators, the words of a command line, method names),
scenes (the scene list and each scene's wiring, its run loops and their theory), commands (one file per
subcommand, and what the studies share), and at the top src/cli/ itself (the application, the table of
subcommands, scenario files, the version). Each #include "X/..." of a file must name its own layer or one
that layer may use; a file that breaks this fails with its path, line and include. Standard library only.
"""
import os
import re
import sys

BELOW = {"core": set(), "io": {"core"}, "methods": {"core"}, "scenes": {"core"},
         "analysis": {"core", "methods", "scenes"}}
DOMAIN = {"core", "methods", "scenes", "analysis", "io"}
CLI = {"cli/base": set(), "cli/flags": {"cli/base"}, "cli/scenes": {"cli/base", "cli/flags"},
       "cli/commands": {"cli/base", "cli/flags", "cli/scenes"},
       "cli": {"cli/base", "cli/flags", "cli/scenes", "cli/commands"}}


def layer_of(rel):
    """The layer of a path under src/ ("cli/scenes/cannon_setup.hpp" -> "cli/scenes"); main.cpp is the
    program's entry, above everything: the top layer, cli."""
    parts = rel.split("/")
    if rel == "main.cpp":
        return "cli"
    if parts[0] == "cli":
        return "cli/" + parts[1] if len(parts) > 2 else "cli"
    return parts[0]


def allowed(layer):
    if layer in BELOW:
        return BELOW[layer] | {layer}
    return DOMAIN | CLI[layer] | {layer}


def main(argv):
    source = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    src = os.path.join(source, "src")
    failures, files = [], 0
    for root, _, names in os.walk(src):
        for name in sorted(names):
            if not name.endswith((".hpp", ".cpp")):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, src)
            layer = layer_of(rel)
            if layer not in BELOW and layer not in CLI:
                failures.append(f"src/{rel}: in no layer ({layer}); the layers are {sorted(BELOW) + sorted(CLI)}")
                continue
            files += 1
            for number, line in enumerate(open(path, encoding="utf-8"), 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m:
                    continue
                target = layer_of(m.group(1))
                if target not in allowed(layer):
                    failures.append(f"src/{rel}:{number}: includes {m.group(1)}, of layer {target}; "
                                    f"{layer} may include {', '.join(sorted(allowed(layer)))}")
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    if failures:
        return 1
    print(f"ok: {files} files of src/, each including only its own layer and those below it")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
