#!/usr/bin/env python3
"""What a whole run costs beyond its steps, as scripts/bench reports it (figures, not a test).

Usage: single_run.py ODESIM

A single run: `odesim cannon --method M --drag 50 --dt 1e-7 --every 1000000 -q --no-timing -o /dev/null`
(14,816,041 steps, its comparison with the closed form at every step, 15 rows) for RK4 and explicit Euler,
the fastest wall time of 5, over its steps, against the `ns_per_step` of its loop alone (the summary's,
the fastest of 5 runs with timing): the difference is what the comparison, the event and the output add
to a step. Target: at most 3 ns. (At the issue's dt of 1e-6 the run's start-up alone would be about
3 ns a step.)

The grid: `odesim sweep cannon --drag 0:100:50 --elevation 1:89:50 --powder 1:4:40 --method rk4 --dt 0.01
--no-timing --jobs 2 -o /dev/null` (10^5 flights of about 174 steps, each compared, predicted and
summarised), the fastest wall time of 3. Target: at most 0.25 s.

The runs of the two sides alternate, so that the machine's drift falls on both. Python 3 standard
library only.
"""

import json
import os
import subprocess
import sys
import time

RUN = ["cannon", "--drag", "50", "--dt", "1e-7", "--every", "1000000", "-q", "-o", os.devnull]
GRID = ["sweep", "cannon", "--drag", "0:100:50", "--elevation", "1:89:50", "--powder", "1:4:40", "--method",
        "rk4", "--dt", "0.01", "--no-timing", "--jobs", "2", "-o", os.devnull]


def wall_s(argv):
    """Runs argv (its output discarded) and returns its wall time in seconds."""
    start = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start


def summary(argv):
    """Runs argv with its summary as JSON on stdout, and returns it."""
    result = subprocess.run(argv + ["--summary", "-"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                            text=True, check=True)
    return json.loads(result.stdout)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    odesim = os.path.abspath(sys.argv[1])
    print("A single run beyond its steps: odesim %s (the fastest wall time of 5, over its steps), against"
          % " ".join(["cannon --method M"] + RUN[1:-1] + ["/dev/null", "--no-timing"]))
    print("its ns_per_step (the fastest of 5 timed runs); target: at most 3 ns a step more")
    for method in ("rk4", "euler"):
        run = [odesim, RUN[0], "--method", method] + RUN[1:]
        walls, ns = [], []
        for _ in range(5):
            walls.append(wall_s(run + ["--no-timing"]))
            ns.append(summary(run)["ns_per_step"])
        steps = summary(run + ["--no-timing"])["steps"]
        per_step = min(walls) * 1e9 / steps
        extra = per_step - min(ns)
        print("  %-6s %.2f ns a step over %d steps, ns_per_step %.2f: %+.2f ns; target <= 3: %s"
              % (method, per_step, steps, min(ns), extra, "met" if extra <= 3.0 else "MISSED"))
    best = min(wall_s([odesim] + GRID) for _ in range(3))
    print("The grid: odesim %s" % " ".join(GRID[:-1] + ["/dev/null"]))
    print("  10^5 flights in %.2f s (the fastest of 3, %d cores); target <= 0.25 s: %s"
          % (best, os.cpu_count() or 1, "met" if best <= 0.25 else "MISSED"))


if __name__ == "__main__":
    main()
