#!/usr/bin/env bash
# End-to-end test of scripts/sweep (CTest: cli.sweep_script):
#
#   sweep_script_test.sh ODESIM SWEEP      ODESIM the built binary, SWEEP the scripts/sweep to test
#
# Runs in a fresh temporary folder. Every sweep runs against a wrapper of ODESIM that logs each point it
# runs (the calls with --summary), so the test sees which points a --resume ran. Needs GNU parallel.
# shellcheck disable=SC2015,SC2054  # A && B || fail is meant; commas are the sweep's list syntax
set -u
export LC_ALL=C

LAST_CMD=""
RC=""
fail() {
    {
        echo "FAIL [sweep_script]: $*"
        if [ -n "$LAST_CMD" ]; then
            echo "  last command: $LAST_CMD"
            echo "  exit code:    $RC"
            echo "  --- stderr (first 20 lines) ---"
            head -n 20 "$T/stderr" 2>/dev/null | cat -v
        fi
    } >&2
    exit 1
}

[ $# -eq 2 ] || { echo "usage: $0 ODESIM SWEEP" >&2; exit 2; }
ODESIM_BIN=$1
SWEEP=$2
case $ODESIM_BIN in /*) ;; */*) ODESIM_BIN="$PWD/$ODESIM_BIN" ;; esac
case $SWEEP in /*) ;; *) SWEEP="$PWD/$SWEEP" ;; esac
T=""
[ -x "$ODESIM_BIN" ] || fail "ODESIM '$ODESIM_BIN' is not executable"
[ -x "$SWEEP" ] || fail "SWEEP '$SWEEP' is not executable"
command -v parallel >/dev/null 2>&1 || fail "GNU parallel is not installed (apt-get install -y parallel)"

T=$(mktemp -d "${TMPDIR:-/tmp}/sweep_script_test.XXXXXX") || fail "mktemp failed"
trap 'rm -rf "$T"' EXIT
cd "$T" || fail "cannot enter $T"

# The wrapper: logs the arguments of every point it runs (the calls with --summary), then runs odesim.
# On a host where the stand-in ssh sets ODESIM_STAND_IN_VERSION, --version prints that instead.
cat >"$T/odesim" <<EOF
#!/bin/sh
case " \$* " in *" --summary "*) echo "\$*" >>"$T/calls" ;; esac
if [ "\$*" = --version ] && [ -n "\${ODESIM_STAND_IN_VERSION:-}" ]; then echo "\$ODESIM_STAND_IN_VERSION"; exit 0; fi
exec "$ODESIM_BIN" "\$@"
EOF
chmod +x "$T/odesim"

# A stand-in for ssh (GNU parallel's PARALLEL_SSH): logs the host, then runs the remote command here, through a
# shell as ssh would; it lets the test drive --sshlogin without an ssh server. Like sshd it sets SHELL to the
# login shell (parallel's remote worker runs the command with $SHELL, and nothing at all without it), except
# on the host "mutehost"; on "oldhost" the odesim wrapper reports another version.
cat >"$T/ssh" <<EOF
#!/bin/bash
while [ \$# -gt 0 ]; do case \$1 in -[bcDEeFIiJLlmOopQRSWw]) shift 2 ;; -*) shift ;; *) break ;; esac; done
echo "\$1" >>"$T/hosts"
case \$1 in
    mutehost) unset SHELL ;;
    oldhost) export SHELL=/bin/sh ODESIM_STAND_IN_VERSION="odesim 0.0.1" ;;
    *) export SHELL=/bin/sh ;;
esac
shift
[ "\${1:-}" = -- ] && shift
exec bash -c "\$*"
EOF
chmod +x "$T/ssh"

# sweep ARGS...: scripts/sweep in $T with ODESIM set to the wrapper; stdout/stderr to files, exit code in RC.
sweep() {
    printf -v LAST_CMD '%q ' sweep "$@"
    : >"$T/calls"
    ODESIM="$T/odesim" "$SWEEP" "$@" >"$T/stdout" 2>"$T/stderr"
    RC=$?
}
calls() { wc -l <"$T/calls" | tr -d ' '; }

# col FILE NAME: the 1-based index of column NAME in FILE's header (empty when absent).
col() { head -n 1 "$1" | tr ',' '\n' | grep -nx -- "$2" | cut -d: -f1; }

# untimed FILE: FILE's rows (header too) with the timing column ns_per_step, which differs run to run, as -.
untimed() {
    awk -F, -v OFS=, -v c="$(col "$1" ns_per_step)" 'c == "" { exit 1 } { $c = "-"; print }' "$1" ||
        fail "$1 has no ns_per_step column"
}

GRID=(spring --method euler,rk4 --dt 0.01,0.005 --mass 1,2 --duration 2)

# ---------------------------------------------------------------------------------------------------------
# 2 methods x 2 dt x 2 masses (and one duration): 8 rows in grid order, the same rows as 8 direct runs give.

sweep -o grid.csv "${GRID[@]}"
[ "$RC" = 0 ] || fail "grid sweep: exit $RC"
[ ! -s "$T/stdout" ] || fail "grid sweep wrote to stdout"
[ ! -s "$T/stderr" ] || fail "grid sweep wrote to stderr (no bar, no citation notice expected off a terminal)"
[ -f grid.csv ] || fail "grid sweep wrote no grid.csv"
[ "$(wc -l <grid.csv)" = 9 ] || fail "grid.csv has $(wc -l <grid.csv) lines, expected 8 rows + header"
[ "$(calls)" = 8 ] || fail "grid sweep ran $(calls) points, expected 8"
for name in scene method dt_s status mass_kg duration_s ns_per_step; do
    [ -n "$(col grid.csv "$name")" ] || fail "grid.csv has no column $name: $(head -n 1 grid.csv)"
done
[ "$(head -n 1 grid.csv | tr ',' '\n' | grep -cx method)" = 1 ] && [ "$(head -n 1 grid.csv | tr ',' '\n' | grep -cx dt)" = 0 ] ||
    fail "method or dt repeated as a parameter column: $(head -n 1 grid.csv)"

expected=""
for method in euler rk4; do
    for dt in 0.01 0.005; do
        for mass in 1 2; do expected+="spring $method $dt completed $mass"$'\n'; done
    done
done
got=$(awk -F, -v a="$(col grid.csv scene)" -v b="$(col grid.csv method)" -v c="$(col grid.csv dt_s)" \
          -v d="$(col grid.csv status)" -v e="$(col grid.csv mass_kg)" \
          'NR > 1 { print $a, $b, $c, $d, $e }' grid.csv)
[ "$got"$'\n' = "$expected" ] || fail "grid.csv rows (scene method dt status mass) not in grid order:
$got"

# the same 8 points run directly; their summary rows (which carry the scene's parameters, mass_kg and
# duration_s among them) must be the sweep's rows
direct_header=""
: >direct.rows
for method in euler rk4; do
    for dt in 0.01 0.005; do
        for mass in 1 2; do
            "$ODESIM_BIN" spring --method "$method" --dt "$dt" --mass "$mass" --duration 2 \
                --summary direct.csv -q -o /dev/null || fail "direct odesim run $method $dt $mass failed"
            direct_header=$(head -n 1 direct.csv)
            sed -n 2p direct.csv >>direct.rows
        done
    done
done
# no flag column is added: the summary reports every flag swept (method, dt_s, mass_kg, duration_s)
{ echo "$direct_header"; cat direct.rows; } >direct_all.csv
[ "$(head -n 1 grid.csv)" = "$direct_header" ] ||
    fail "grid.csv header is not the summary's header:
  $(head -n 1 grid.csv)
  $direct_header"
diff <(untimed direct_all.csv | sort) <(untimed grid.csv | sort) >diff.out ||
    fail "grid.csv rows differ from the direct runs' (ns_per_step ignored):
$(cat diff.out)"
untimed grid.csv >grid.untimed

# ---------------------------------------------------------------------------------------------------------
# --resume: a point whose result is gone and a point missing from the job log (as if the sweep had been
# killed while it ran) run again, and nothing else; the CSV is whole again. The resumed run spreads over two
# "hosts" with --sshlogin (through the stand-in ssh), so its rows also show that the jobs work remotely.

state=grid.csv.sweep
[ -d "$state/out" ] && [ -f "$state/joblog" ] || fail "no state kept in $state (out/, joblog)"
[ -f "$state/out/6" ] || fail "no result for point 6 in $state/out"
rm -f "$state/out/6" grid.csv
awk -F'\t' 'NR == 1 || $9 !~ / 3 spring / ' "$state/joblog" >joblog.new || fail "awk on the joblog"
[ "$(wc -l <joblog.new)" = 8 ] || fail "could not find point 3 in $state/joblog"
mv joblog.new "$state/joblog"
: >"$T/hosts"
PARALLEL_SSH="$T/ssh" sweep --resume -S 1/hostA,1/hostB -o grid.csv "${GRID[@]}"
[ "$RC" = 0 ] || fail "resume: exit $RC"
grep -q hostA "$T/hosts" && grep -q hostB "$T/hosts" || fail "resume over --sshlogin did not call ssh for both hosts"
[ "$(tail -n 2 "$state/joblog" | cut -f2 | sort | paste -sd' ')" = "hostA hostB" ] ||
    fail "the resumed points did not run on hostA and hostB: $(cat "$state/joblog")"
# points 3 and 6 of the grid (first flag slowest): euler, dt 0.005, mass 1 and rk4, dt 0.01, mass 2
[ "$(calls)" = 2 ] || fail "resume ran $(calls) points, expected 2: $(cat "$T/calls")"
grep -q -- '--method=euler --dt=0.005 --mass=1 ' "$T/calls" && grep -q -- '--method=rk4 --dt=0.01 --mass=2 ' "$T/calls" ||
    fail "resume ran the wrong points: $(cat "$T/calls")"
[ -f grid.csv ] || fail "resume wrote no grid.csv"
diff grid.untimed <(untimed grid.csv) >diff.out || fail "grid.csv after resume (2 rows run remotely) differs:
$(cat diff.out)"

# a host that runs another odesim, or runs nothing, is refused before any point runs (exit 1, grid.csv kept)
cp grid.csv grid.before
for host_says in "oldhost"$'\t'"odesim 0.0.1" "mutehost"$'\t'"(printed no version"; do
    host=${host_says%%$'\t'*}
    PARALLEL_SSH="$T/ssh" sweep --resume -S "1/hostA,1/$host" -o grid.csv "${GRID[@]}"
    [ "$RC" = 1 ] || fail "a sweep with --sshlogin $host: exit $RC, expected 1"
    [ "$(calls)" = 0 ] || fail "a sweep with --sshlogin $host ran $(calls) points"
    grep -qF -- "$host_says" "$T/stderr" && ! grep -q '^hostA'$'\t' "$T/stderr" ||
        fail "a sweep with --sshlogin $host: stderr does not say '$host_says' (and nothing of hostA)"
    grep -q '^sweep: error: --sshlogin: not every host runs ' "$T/stderr" || fail "--sshlogin $host: no sweep error"
    cmp -s grid.csv grid.before || fail "a sweep with --sshlogin $host changed grid.csv"
done

# a different grid is refused and leaves the CSV alone
cp grid.csv grid.before
sweep --resume -o grid.csv spring --method euler,rk4 --dt 0.01,0.005 --mass 1,3 --duration 2
[ "$RC" = 2 ] || fail "resume with another grid: exit $RC, expected 2"
[ "$(calls)" = 0 ] || fail "resume with another grid ran $(calls) points"
grep -q '^sweep: error: --resume: ' "$T/stderr" || fail "resume with another grid: no sweep error"
cmp -s grid.csv grid.before || fail "resume with another grid changed grid.csv"

# ---------------------------------------------------------------------------------------------------------
# Invalid input: exit 2 and no output file; the script's own checks in one line, a value odesim refuses
# with odesim's message and a line naming the point.

check_refused() {   # check_refused WHAT EXPECTED_STDERR_REGEX ARGS...
    local what=$1 pattern=$2
    shift 2
    sweep -o bad.csv "$@"
    [ "$RC" = 2 ] || fail "$what: exit $RC, expected 2"
    [ ! -e bad.csv ] || fail "$what: bad.csv was written"
    grep -Eq -- "$pattern" "$T/stderr" || fail "$what: stderr does not match '$pattern'"
}
check_refused "a bad --mass value" "^odesim: error: --mass: 'x'" spring --method euler,rk4 --dt 0.01 --mass 1,x
grep -q '^sweep: error: point .* --mass x.* bad.csv not written' "$T/stderr" || fail "no sweep error naming the point"
[ ! -e bad.csv.sweep ] || fail "a refused grid left its state directory"
for bad in "--mass" "--bogus 1" "--mass 1,,2" "--mass 1,2,1" "--summary s.csv" "--every 2"; do
    # shellcheck disable=SC2086  # split on purpose
    check_refused "spring $bad" '^sweep: error: ' spring $bad
    [ "$(wc -l <"$T/stderr")" = 1 ] || fail "spring $bad: more than one line on stderr"
done
check_refused "-j 0" "^sweep: error: -j: '0'" -j 0 spring
check_refused "no scene" "^sweep: error: no scene" -j 2
check_refused "a flag before the scene" "^sweep: error: --mass: a scene flag before the scene" --mass 1 spring
check_refused "an unknown scene" "^sweep: error: 'rocket': unknown scene" rocket
sweep spring --mass 1
[ "$RC" = 2 ] && grep -q '^sweep: error: -o OUT.csv is required' "$T/stderr" || fail "no -o: exit $RC"
[ "$(calls)" = 0 ] || fail "a sweep without -o ran points"

# ---------------------------------------------------------------------------------------------------------
# A diverging point is a result: its row stays, with status diverged, next to a stable method's.

sweep -o div.csv spring --method euler,backward-euler --dt 3 --duration 1000
[ "$RC" = 0 ] || fail "diverging sweep: exit $RC"
[ "$(wc -l <div.csv)" = 3 ] || fail "div.csv has $(wc -l <div.csv) lines, expected 2 rows + header"
got=$(awk -F, -v b="$(col div.csv method)" -v d="$(col div.csv status)" 'NR > 1 { print $b, $d }' div.csv)
[ "$got" = $'euler diverged\nbackward-euler completed' ] || fail "div.csv method/status: $got"

echo "PASS [sweep_script]"
