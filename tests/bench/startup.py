#!/usr/bin/env python3
"""odesim's start-up and memory, as scripts/bench reports them (figures, not a test).

Usage: startup.py ODESIM [RUNS]

Start-up: the default run `odesim cannon --quiet -o /dev/null` (the cannon's default flight at the default
step, nothing written) started RUNS times (default 200) with posix_spawn and waited for, each timed; its
median and fastest wall time, and the same for /bin/true (the cost of starting any process from here,
which hyperfine would subtract). The runs alternate, so that the machine's drift falls on both.

Memory: the peak resident set of a 10^8-step run, `odesim spring --method euler --dt 2e-7 --quiet
--no-timing -o /dev/null` (20 s of the spring), as GNU time reports it (%M). (The rusage of a child
spawned from here would count this Python process's own pages, which the child holds until its exec.)

Python 3 standard library only.
"""

import os
import statistics
import subprocess
import sys
import time

DEFAULT_RUN = ["cannon", "--quiet", "-o", "/dev/null"]
LONG_RUN = ["spring", "--method", "euler", "--dt", "2e-7", "--quiet", "--no-timing", "-o", "/dev/null"]


def spawn_wait(argv):
    """Runs argv (stdout and stderr to /dev/null); returns its wall time in seconds."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    actions = [(os.POSIX_SPAWN_DUP2, devnull, 1), (os.POSIX_SPAWN_DUP2, devnull, 2)]
    start = time.perf_counter()
    pid = os.posix_spawn(argv[0], argv, os.environ, file_actions=actions)
    _, status = os.waitpid(pid, 0)
    wall = time.perf_counter() - start
    os.close(devnull)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("startup.py: %s failed" % " ".join(argv))
    return wall


def peak_rss_kib(argv):
    """The peak resident set of argv, in KiB, from GNU time (the program, not the shell word)."""
    result = subprocess.run(["time", "-f", "%M"] + argv, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, check=False)
    if result.returncode != 0:
        sys.exit("startup.py: %s failed" % " ".join(argv))
    return int(result.stderr.split()[-1])


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    odesim = os.path.abspath(sys.argv[1])
    runs = int(sys.argv[2]) if len(sys.argv) == 3 else 200
    ours, true = [], []
    for _ in range(runs):
        ours.append(spawn_wait([odesim] + DEFAULT_RUN))
        true.append(spawn_wait(["/bin/true"]))
    rss_kib = peak_rss_kib([odesim] + LONG_RUN)
    ms = lambda seconds: seconds * 1e3
    print("\nStart-up: odesim %s, %d runs alternating with /bin/true:" % (" ".join(DEFAULT_RUN), runs))
    print("  odesim     median %.2f ms, fastest %.2f ms" % (ms(statistics.median(ours)), ms(min(ours))))
    print("  /bin/true  median %.2f ms, fastest %.2f ms (starting any process)"
          % (ms(statistics.median(true)), ms(min(true))))
    median_ms = ms(statistics.median(ours))
    print("  target <= 2.5 ms (odesim's median): %s" % ("met" if median_ms <= 2.5 else "MISSED"))
    rss_mb = rss_kib / 1024.0
    print("Memory: odesim %s (10^8 steps): peak RSS %.1f MB; target <= 4 MB: %s"
          % (" ".join(LONG_RUN), rss_mb, "met" if rss_mb <= 4.0 else "MISSED"))


if __name__ == "__main__":
    main()
