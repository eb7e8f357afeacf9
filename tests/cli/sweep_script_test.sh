#!/usr/bin/env bash
# End-to-end test of scripts/sweep (CTest: cli.sweep_script):
#
#   sweep_script_test.sh ODESIM SWEEP      ODESIM the built binary, SWEEP the scripts/sweep to test
#
# Runs in a fresh temporary folder. Every sweep runs against a wrapper of ODESIM that logs each chunk it
# runs (the calls with --chunk), so the test sees which chunks a --resume ran. The hosts are this machine
# and a real OpenSSH server on 127.0.0.1, started on a free port with its own configuration, host key and
# authorized key in the temporary folder (Debian's openssh-server, installed here if missing), stopped at
# the end. Needs GNU parallel.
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

# The wrapper: logs the arguments of every chunk it runs, then runs odesim. Run through ssh (sshd sets
# SSH_CONNECTION), --version prints the contents of $T/remote-version when that file exists: a host that
# runs another odesim.
cat >"$T/odesim" <<EOF
#!/bin/sh
case " \$* " in *" --chunk "*) echo "\$*" >>"$T/calls" ;; esac
if [ "\$*" = --version ] && [ -n "\${SSH_CONNECTION:-}" ] && [ -f "$T/remote-version" ]; then cat "$T/remote-version"; exit 0; fi
exec "$ODESIM_BIN" "\$@"
EOF
chmod +x "$T/odesim"

# ---------------------------------------------------------------------------------------------------------
# The ssh server: its own configuration, host key and authorized key in $T/ssh, on a free port.

SSHD=/usr/sbin/sshd
if [ ! -x "$SSHD" ]; then
    [ "$(id -u)" = 0 ] || fail "openssh-server is not installed (sudo apt-get install -y openssh-server)"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq openssh-server >/dev/null 2>&1 ||
        fail "could not install openssh-server"
fi
mkdir -p "$T/ssh" && chmod 700 "$T/ssh"
[ "$(id -u)" != 0 ] || mkdir -p /run/sshd   # sshd's privilege separation directory
ssh-keygen -q -t ed25519 -N '' -f "$T/ssh/host_key" || fail "ssh-keygen (host key)"
ssh-keygen -q -t ed25519 -N '' -f "$T/ssh/id" || fail "ssh-keygen (user key)"
cp "$T/ssh/id.pub" "$T/ssh/authorized_keys"
PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
cat >"$T/ssh/sshd_config" <<EOF
Port $PORT
ListenAddress 127.0.0.1
HostKey $T/ssh/host_key
AuthorizedKeysFile $T/ssh/authorized_keys
PidFile $T/ssh/sshd.pid
StrictModes no
UsePAM no
PasswordAuthentication no
KbdInteractiveAuthentication no
PubkeyAuthentication yes
PermitRootLogin prohibit-password
LogLevel ERROR
EOF
"$SSHD" -f "$T/ssh/sshd_config" -D -e 2>"$T/ssh/log" &
SSHD_PID=$!
trap 'kill "$SSHD_PID" 2>/dev/null; wait "$SSHD_PID" 2>/dev/null; rm -rf "$T"' EXIT
export PARALLEL_SSH="ssh -F /dev/null -p $PORT -i $T/ssh/id -o BatchMode=yes -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o LogLevel=ERROR"
for _ in $(seq 50); do
    $PARALLEL_SSH 127.0.0.1 true 2>/dev/null && break
    kill -0 "$SSHD_PID" 2>/dev/null || fail "sshd exited: $(cat "$T/ssh/log")"
    sleep 0.1
done
$PARALLEL_SSH 127.0.0.1 true || fail "cannot log in to the test's sshd on port $PORT: $(cat "$T/ssh/log")"

# sweep ARGS...: scripts/sweep in $T with ODESIM set to the wrapper; stdout/stderr to files, exit code in RC.
sweep() {
    printf -v LAST_CMD '%q ' sweep "$@"
    : >"$T/calls"
    ODESIM="$T/odesim" "$SWEEP" "$@" >"$T/stdout" 2>"$T/stderr"
    RC=$?
}
calls() { wc -l <"$T/calls" | tr -d ' '; }

GRID=(spring --methods euler,rk4,verlet --dt 0.01,0.05 --mass 1:4:4 --damping 0,0.5 --duration 2 --no-timing)
"$ODESIM_BIN" sweep "${GRID[@]}" >in_process.csv || fail "odesim sweep of the grid failed"
[ "$(wc -l <in_process.csv)" = 49 ] || fail "the in-process grid has $(wc -l <in_process.csv) lines, expected 48 rows + header"

# ---------------------------------------------------------------------------------------------------------
# By chunk, on this machine: the in-process sweep's bytes, whatever the number of chunks (more chunks
# than rows, 50 for 48, leaves some empty).

for chunks in 1 7 50; do
    sweep --chunks "$chunks" -o grid.csv "${GRID[@]}"
    [ "$RC" = 0 ] || fail "sweep in $chunks chunks: exit $RC"
    [ ! -s "$T/stdout" ] && [ ! -s "$T/stderr" ] || fail "sweep in $chunks chunks wrote to stdout or stderr"
    [ "$(calls)" = "$chunks" ] || fail "sweep in $chunks chunks ran $(calls) odesim processes"
    cmp -s grid.csv in_process.csv || fail "sweep in $chunks chunks differs from the in-process sweep"
done

# ---------------------------------------------------------------------------------------------------------
# --resume: a chunk whose result is gone and a chunk missing from the job log (as if the sweep had been
# killed while it ran) run again, and nothing else; the resumed run goes through the ssh server too.

sweep --chunks 8 -o grid.csv "${GRID[@]}"
[ "$RC" = 0 ] || fail "sweep in 8 chunks: exit $RC"
state=grid.csv.sweep
[ -f "$state/out/6" ] && [ -f "$state/joblog" ] || fail "no state kept in $state (out/6, joblog)"
rm -f "$state/out/6" grid.csv
awk -F'\t' 'NR == 1 || $1 != 3' "$state/joblog" >joblog.new && mv joblog.new "$state/joblog"
sweep --resume --chunks 8 -S 1/:,1/127.0.0.1 -o grid.csv "${GRID[@]}"
[ "$RC" = 0 ] || fail "resume: exit $RC"
[ "$(calls)" = 2 ] || fail "resume ran $(calls) chunks, expected 2: $(cat "$T/calls")"
grep -q -- '--chunk 3/8' "$T/calls" && grep -q -- '--chunk 6/8' "$T/calls" || fail "resume ran the wrong chunks: $(cat "$T/calls")"
cmp -s grid.csv in_process.csv || fail "grid.csv after resume differs from the in-process sweep"

# ---------------------------------------------------------------------------------------------------------
# Across hosts: this machine and the ssh server, one chunk at a time each; both run chunks, and the CSV is
# the in-process sweep's.

sweep --chunks 6 -j 1 -S :,127.0.0.1 -o hosts.csv "${GRID[@]}"
[ "$RC" = 0 ] || fail "sweep over : and 127.0.0.1: exit $RC"
cmp -s hosts.csv in_process.csv || fail "the sweep over two hosts differs from the in-process sweep"
hosts=$(awk -F'\t' 'NR > 1 { print $2 }' hosts.csv.sweep/joblog | sort -u | paste -sd' ')
[ "$hosts" = "127.0.0.1 :" ] || fail "the chunks ran on '$hosts', expected both : and 127.0.0.1"

# A host that runs another odesim is refused before any chunk runs (exit 1, the CSV kept).
echo "odesim 0.0.1 (commit old)" >"$T/remote-version"
cp hosts.csv hosts.before
sweep --chunks 6 -S :,127.0.0.1 -o hosts.csv "${GRID[@]}"
rm -f "$T/remote-version"
[ "$RC" = 1 ] || fail "a host with another odesim: exit $RC, expected 1"
[ "$(calls)" = 0 ] || fail "a host with another odesim: $(calls) chunks ran"
grep -q '^sweep: error: --sshlogin: not every host runs ' "$T/stderr" && grep -qF "odesim 0.0.1" "$T/stderr" ||
    fail "a host with another odesim: no sweep error naming its version"
cmp -s hosts.csv hosts.before || fail "a refused sweep changed hosts.csv"

# A different grid is refused by --resume and leaves the CSV alone.
cp grid.csv grid.before
sweep --resume --chunks 8 -o grid.csv spring --methods euler,rk4 --dt 0.01 --no-timing
[ "$RC" = 2 ] || fail "resume with another grid: exit $RC, expected 2"
[ "$(calls)" = 0 ] || fail "resume with another grid ran $(calls) chunks"
grep -q '^sweep: error: --resume: ' "$T/stderr" || fail "resume with another grid: no sweep error"
cmp -s grid.csv grid.before || fail "resume with another grid changed grid.csv"

# ---------------------------------------------------------------------------------------------------------
# Invalid input: exit 2 and no output file, with odesim's message for what odesim refuses.

check_refused() {   # check_refused WHAT EXPECTED_STDERR_REGEX ARGS...
    local what=$1 pattern=$2
    shift 2
    sweep -o bad.csv "$@"
    [ "$RC" = 2 ] || fail "$what: exit $RC, expected 2"
    [ ! -e bad.csv ] || fail "$what: bad.csv was written"
    [ ! -e bad.csv.sweep ] || fail "$what: a refused sweep left its state folder"
    grep -Eq -- "$pattern" "$T/stderr" || fail "$what: stderr does not match '$pattern'"
}
check_refused "a bad --mass value" "^odesim: error: --mass: '1,x'" spring --methods euler,rk4 --dt 0.01 --mass 1,x
grep -q '^sweep: error: odesim refused the sweep (exit 2, above); bad.csv not written' "$T/stderr" ||
    fail "no sweep error after odesim's"
check_refused "an unknown flag" "^odesim: error: --bogus" spring --bogus 1
check_refused "-j 0" "^sweep: error: -j: '0'" -j 0 spring
check_refused "--chunks 0" "^sweep: error: --chunks: '0'" --chunks 0 spring
check_refused "--chunk" "^sweep: error: --chunk: set by the sweep" spring --chunk 1/2
check_refused "--jobs after the scene" "^sweep: error: --jobs: " spring --jobs 2
check_refused "no scene" "^sweep: error: no scene" -j 2
check_refused "an unknown scene" "^sweep: error: 'rocket': unknown scene" rocket
sweep spring --mass 1
[ "$RC" = 2 ] && grep -q '^sweep: error: -o OUT.csv is required' "$T/stderr" || fail "no -o: exit $RC"
[ "$(calls)" = 0 ] || fail "a sweep without -o ran chunks"

# ---------------------------------------------------------------------------------------------------------
# A diverging point is a result: its row stays, with status diverged, next to a stable method's.

sweep -o div.csv spring --methods euler,backward-euler --dt 3 --duration 1000 --no-timing
[ "$RC" = 0 ] || fail "diverging sweep: exit $RC"
"$ODESIM_BIN" sweep spring --methods euler,backward-euler --dt 3 --duration 1000 --no-timing >div_in_process.csv
cmp -s div.csv div_in_process.csv || fail "the diverging sweep differs from the in-process one"
grep -q ',euler,3,.*,diverged,' div.csv || fail "div.csv has no diverged euler row"

echo "PASS [sweep_script]"
