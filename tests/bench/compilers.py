#!/usr/bin/env python3
"""odesim built by clang and by g++, method by method, as scripts/bench reports them (figures, not a test).

Usage: compilers.py CLANG_ODESIM GXX_ODESIM [RUNS]

For every built-in method and two of the library's tableaus (rk38, whose loop every explicit tableau
shares, and dopri5), on both scenes: the CLI summary's ns_per_step of `odesim SCENE --method M --dt DT
--quiet -o /dev/null --summary -` (the CLI's own loop, its event and divergence check included), for each
binary the fastest of RUNS (default 5) runs, the two binaries alternating, so that the machine's drift
falls on both. The cannon at dt 1e-5 s (its default 148,161-step flight), the spring at 1e-4 s over its
20 s; then dopri5 adaptive at --rtol 1e-6 on both (ns per accepted step: the adaptive loop). Prints each
pair and the ratio g++/clang, against the target of within 10 % either way.

Python 3 standard library only.
"""

import json
import subprocess
import sys

SCENES = [("cannon", ["--dt", "1e-5"]), ("spring", ["--dt", "1e-4"])]


def methods(odesim):
    """The built-in methods' names (odesim methods), then rk38 and dopri5."""
    out = subprocess.run([odesim, "methods"], check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    header = lines[0].split(",")
    name, source = header.index("name"), header.index("source")
    built_in = [line.split(",")[name] for line in lines[1:] if line.split(",")[source] == "built-in"]
    return built_in + ["rk38", "dopri5"]


def ns_per_step(odesim, scene, args, method):
    """The summary's ns_per_step of one run, or None when the run failed or had no figure."""
    run = subprocess.run([odesim, scene, *args, "--method", method, "--quiet", "-o", "/dev/null", "--summary", "-"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        return None
    return json.loads(run.stdout).get("ns_per_step")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    clang, gxx = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) == 4 else 5
    print(f"\nodesim built by clang ({clang}) and by g++ ({gxx}): ns per step, fastest of {runs} alternating "
          "runs each;\ntarget: within 10 % of each other on every method")
    worst = 1.0
    for scene, fixed_args in SCENES:
        cases = [(m, m, fixed_args) for m in methods(clang)] + [("dopri5 rtol 1e-6", "dopri5", ["--rtol", "1e-6"])]
        for label, method, args in cases:
            best = {clang: None, gxx: None}
            for _ in range(runs):
                for odesim in (clang, gxx):
                    ns = ns_per_step(odesim, scene, args, method)
                    if ns is not None and (best[odesim] is None or ns < best[odesim]):
                        best[odesim] = ns
            if best[clang] is None or best[gxx] is None:
                print(f"  {scene:<7} {label:<17} failed")
                continue
            ratio = best[gxx] / best[clang]
            worst = max(worst, ratio, 1.0 / ratio)
            print(f"  {scene:<7} {label:<17} clang {best[clang]:6.2f}  g++ {best[gxx]:6.2f}  g++/clang {ratio:.3f}"
                  f"{'' if abs(ratio - 1.0) <= 0.10 else '  (outside 10 %)'}")
    print(f"  largest ratio either way {worst:.3f}: {'met' if worst <= 1.10 else 'missed'}")


if __name__ == "__main__":
    main()
