#!/usr/bin/env bash
# install_test.sh BUILD ODESIM SOURCE VERSION: odesim as a user installs it, from the build folder BUILD
# (whose binary is ODESIM, built from SOURCE at VERSION):
#   1. `cmake --install BUILD --prefix P` installs the binary, its tableau reader program, the man page, the
#      completion, the scenarios and the plot scripts, and nothing else;
#   2. P/bin/odesim, run from another folder, reads a scenario by name (--config cannon-drag-free) exactly as
#      the build's binary reads the file, and refuses an unknown name, listing the installed ones; it runs
#      a library tableau (whose coefficients are arithmetic) with the installed reader, not the build's;
#   3. `man -l` renders the page, which documents every subcommand (the tree `odesim --help` gives) and
#      each one's flags;
#   4. the completion, sourced in bash, completes subcommands, flags and method names;
#   5. `cpack -G DEB` makes odesim_VERSION_amd64.deb with the same files under /usr, Depends on the shared
#      libraries the binary and its reader link (the binary, static, links none), and Suggests gnuplot and
#      GNU parallel.
set -euo pipefail
build=$1 odesim=$2 source=$3 version=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# 1. The files installed.
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
expected_files() { # expected_files ROOT: the files an install under ROOT must hold, sorted
    {
        echo "$1/bin/odesim"
        echo "$1/lib/odesim/odesim-tableau"
        echo "$1/share/man/man1/odesim.1"
        echo "$1/share/bash-completion/completions/odesim"
        for f in "$source"/scenarios/*.toml; do echo "$1/share/odesim/scenarios/${f##*/}"; done
        for f in "$source"/scripts/plots/*.gp; do echo "$1/share/odesim/plots/${f##*/}"; done
    } | sort
}
diff <(expected_files "$prefix") <(find "$prefix" -type f | sort) >&2 || fail "cmake --install: the files differ (< expected, > installed)"

# 2. The installed binary, from another folder, with a scenario by name.
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
"$prefix/bin/odesim" cannon --config cannon-drag-free -q -o by-name.csv || fail "installed odesim: --config cannon-drag-free failed"
"$odesim" cannon --config "$source/scenarios/cannon-drag-free.toml" -q -o by-path.csv
cmp -s by-name.csv by-path.csv || fail "--config cannon-drag-free (installed) and --config scenarios/cannon-drag-free.toml differ"
"$prefix/bin/odesim" spring --config spring-damped -q -o spring.csv || fail "installed odesim: --config spring-damped failed"
rc=0
"$prefix/bin/odesim" cannon --config no-such-scenario -q 2>err.txt >out.txt || rc=$?
[ "$rc" = 2 ] || fail "--config no-such-scenario: exit code $rc, expected 2"
[ ! -s out.txt ] || fail "--config no-such-scenario wrote to stdout"
for f in "$source"/scenarios/*.toml; do
    name=${f##*/}
    grep -qF "${name%.toml}" err.txt || fail "the refusal of an unknown scenario does not list ${name%.toml}: $(cat err.txt)"
done
[ "$(ls -A)" = "by-name.csv
by-path.csv
err.txt
out.txt
spring.csv" ] || fail "the runs left files behind: $(ls -A)"
# A library tableau: the installed reader reads it, as the build's odesim does; with the installed reader
# moved away the installed binary finds none (not the build tree's), so it was that one it ran.
"$prefix/bin/odesim" cannon --method dopri5 -q -o "$tmp/dopri5-installed.csv" || fail "installed odesim: --method dopri5 failed"
"$odesim" cannon --method dopri5 -q -o "$tmp/dopri5-build.csv"
cmp -s "$tmp/dopri5-installed.csv" "$tmp/dopri5-build.csv" || fail "--method dopri5: the installed and built odesim differ"
mv "$prefix/lib/odesim/odesim-tableau" "$tmp/reader-aside"
rc=0
"$prefix/bin/odesim" cannon --method dopri5 -q -o "$tmp/dopri5-without.csv" 2>/dev/null || rc=$?
mv "$tmp/reader-aside" "$prefix/lib/odesim/odesim-tableau"
[ "$rc" = 1 ] || fail "installed odesim with its reader moved away, --method dopri5: exit code $rc, expected 1"
# Without its reader (the binary alone, elsewhere): a built-in method runs; a library tableau stops with one
# line naming the reader, exit 1, and no output file.
mkdir -p "$tmp/lone/bin"
cp "$prefix/bin/odesim" "$tmp/lone/bin/"
"$tmp/lone/bin/odesim" cannon -q -o "$tmp/lone/rk4.csv" || fail "odesim without its reader: the default run failed"
rc=0
"$tmp/lone/bin/odesim" cannon --method dopri5 -q -o "$tmp/lone/dopri5.csv" 2>"$tmp/lone/err" || rc=$?
[ "$rc" = 1 ] || fail "odesim without its reader, --method dopri5: exit code $rc, expected 1"
[ "$(wc -l <"$tmp/lone/err")" = 1 ] && grep -qF "cannot run odesim-tableau" "$tmp/lone/err" ||
    fail "odesim without its reader, --method dopri5: '$(cat "$tmp/lone/err")'"
[ ! -e "$tmp/lone/dopri5.csv" ] || fail "odesim without its reader left dopri5.csv"
grep -qF "(commit " <("$prefix/bin/odesim" --version) || fail "installed odesim --version does not name its commit"

# 3. The man page: every subcommand, each with its flags.
page=$(MANWIDTH=160 man -l "$prefix/share/man/man1/odesim.1" 2>"$tmp/man.err") || fail "man -l failed: $(cat "$tmp/man.err")"
subcommands() { "$odesim" "$@" --help | awk '/^Subcommands:$/ { s = 1; next } /^$/ { s = 0 } s && /^  [^ ]/ { print $1 }'; }
checked=0
check_documented() { # check_documented WORD...: odesim WORD... and every flag of its --help are in the page
    local sub flag
    for sub in $(subcommands "$@"); do
        grep -qxE "   odesim $* ?$sub" <<<"$page" || grep -qxE "   odesim ${*:+$* }$sub" <<<"$page" ||
            fail "the man page has no section for 'odesim ${*:+$* }$sub'"
        for flag in $("$odesim" "$@" "$sub" --help | grep -oE '^  (-[a-z],)?--[a-z-]+' | sed 's/.*--/--/'); do
            grep -qF -- "$flag" <<<"$page" || fail "the man page does not mention $flag of odesim ${*:+$* }$sub"
        done
        checked=$((checked + 1))
        check_documented "$@" "$sub"
    done
}
check_documented
[ "$checked" -ge 8 ] || fail "only $checked subcommands found in odesim --help"
grep -q "^EXIT STATUS" <<<"$page" || fail "the man page has no EXIT STATUS section"
# A manual, not only the help: a DESCRIPTION of its own (not NAME again), the README's recipes as EXAMPLES,
# the scenario and tableau file formats under FILES, the columns and summary keys under OUTPUT; every
# section the README's text, which scripts/manpage.py takes from it.
man_section() { awk -v s="$1" '$0 == s { on = 1; next } /^[A-Z][A-Z ]+$/ { on = 0 } on' <<<"$page"; }
description=$(man_section DESCRIPTION) examples=$(man_section EXAMPLES) files=$(man_section FILES) output=$(man_section OUTPUT)
for s in description examples files output; do
    [ -n "${!s}" ] || fail "the man page has no ${s^^} section"
done
grep -qF "compares ODE integrators honestly" <<<"$description" || fail "DESCRIPTION: $(head -3 <<<"$description")"
! grep -qF "odesim: ODE integrators compared" <<<"$description" || fail "DESCRIPTION repeats NAME"
grep -qF "odesim sweep spring --methods euler,midpoint,rk4" <<<"$examples" || fail "EXAMPLES lacks the first recipe"
grep -qF "[tableau]" <<<"$files" && grep -qF "[cannon] or [spring]" <<<"$files" ||
    fail "FILES lacks the scenario or the tableau file format"
for key in error_of_scale_pct warning impact_error_m sign-flip; do
    grep -qF "$key" <<<"$output" || fail "OUTPUT does not describe $key"
done

# 4. The completion, asked as bash asks it (COMP_WORDS, COMP_CWORD), with the installed odesim first on PATH.
complete_words() { # complete_words WORD...: the completions of the last word, one a line, sorted
    PATH="$prefix/bin:$PATH" bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _odesim
                                      printf "%s\n" "${COMPREPLY[@]}"' \
        complete "$prefix/share/bash-completion/completions/odesim" "$@" | sort
}
[ "$(complete_words odesim sw)" = sweep ] || fail "odesim sw<TAB>: '$(complete_words odesim sw)', expected sweep"
[ "$(complete_words odesim cannon --me)" = --method ] ||
    fail "odesim cannon --me<TAB>: '$(complete_words odesim cannon --me)', expected --method"
expected=$("$odesim" methods | tail -n +2 | cut -d, -f1 | grep '^r' | sort)
[ -n "$expected" ] || fail "odesim methods lists no method starting with r"
[ "$(complete_words odesim cannon --method r)" = "$expected" ] ||
    fail "odesim cannon --method r<TAB>: '$(complete_words odesim cannon --method r)', expected '$expected'"
[ "$(complete_words odesim sweep cannon --methods rk4,eu)" = rk4,euler ] ||
    fail "odesim sweep cannon --methods rk4,eu<TAB>: '$(complete_words odesim sweep cannon --methods rk4,eu)'"
[ "$(complete_words odesim spring --config spring-d)" = spring-damped ] ||
    fail "odesim spring --config spring-d<TAB>: '$(complete_words odesim spring --config spring-d)'"
[ "$(complete_words odesim sweep c)" = cannon ] || fail "odesim sweep c<TAB>: '$(complete_words odesim sweep c)'"
# --map and --region take methods (--region those with an R(z): not the partitioned ones)
[ "$(complete_words odesim stability --map r)" = "$expected" ] ||
    fail "odesim stability --map r<TAB>: '$(complete_words odesim stability --map r)', expected '$expected'"
region=$(complete_words odesim stability --region '')
grep -qx rk4 <<<"$region" && ! grep -qxE 'symplectic-euler|verlet' <<<"$region" ||
    fail "odesim stability --region <TAB>: '$region'"
# a choice flag's values
[ "$(complete_words odesim aim --arc '' | tr '\n' ' ')" = "both high low " ] ||
    fail "odesim aim --arc <TAB>: '$(complete_words odesim aim --arc '')'"
[ "$(complete_words odesim aim --solve p)" = powder ] || fail "odesim aim --solve p<TAB>: '$(complete_words odesim aim --solve p)'"
# a tableau file beside the names that match
printf '[tableau]\nname = "r3"\na = [[0]]\nb = [1]\n' >ralston3.toml
[ "$(complete_words odesim cannon --method ral | tr '\n' ' ')" = "ralston ralston3.toml ralston4 " ] ||
    fail "odesim cannon --method ral<TAB>: '$(complete_words odesim cannon --method ral)'"
rm ralston3.toml
# --methods: all first, and no method twice in a list
complete_words odesim sweep cannon --methods '' | grep -qx all || fail "odesim sweep cannon --methods <TAB> lacks all"
listed=$(complete_words odesim sweep cannon --methods rk4,)
grep -qx rk4,euler <<<"$listed" && ! grep -qx rk4,rk4 <<<"$listed" && ! grep -qx rk4,all <<<"$listed" ||
    fail "odesim sweep cannon --methods rk4,<TAB>: '$listed'"
# --config: the scenarios of the scene typed
for scene in cannon spring; do
    for words in "$scene" "sweep $scene"; do
        # shellcheck disable=SC2086  # the words are words
        got=$(complete_words odesim $words --config '')
        [ -n "$got" ] && ! grep -qv "^$scene-" <<<"$got" || fail "odesim $words --config <TAB>: '$got'"
    done
done

# 5. The Debian package.
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/deb" >"$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB failed"; }
deb=$tmp/deb/odesim_${version}_amd64.deb
[ -f "$deb" ] || fail "cpack made $(ls "$tmp/deb"), not odesim_${version}_amd64.deb"
diff <(expected_files ./usr) <(dpkg-deb -c "$deb" | awk '$1 !~ /^d/ { print $6 }' | sort) >&2 ||
    fail "the package's files differ (< expected, > in the .deb)"
[ "$(dpkg-deb -f "$deb" Package)" = odesim ] || fail "Package: $(dpkg-deb -f "$deb" Package)"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "Version: $(dpkg-deb -f "$deb" Version)"
[ "$(dpkg-deb -f "$deb" Architecture)" = amd64 ] || fail "Architecture: $(dpkg-deb -f "$deb" Architecture)"
[ "$(dpkg-deb -f "$deb" Suggests)" = "gnuplot, parallel" ] || fail "Suggests: $(dpkg-deb -f "$deb" Suggests)"
depends=$(dpkg-deb -f "$deb" Depends)
for elf in "$odesim" "$build/odesim-tableau"; do
    for needed in $(readelf -d "$elf" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
        # (ldd writes "NAME => PATH (ADDRESS)", or "PATH (ADDRESS)" for the dynamic loader itself)
        lib=$(ldd "$elf" | awk -v n="$needed" '$1 == n { print $3 } $2 != "=>" && $1 ~ ("/" n "$") { print $1 }')
        package=$(dpkg -S "$lib" 2>/dev/null || dpkg -S "$(readlink -f "$lib")" 2>/dev/null) ||
            fail "no package holds $lib (NEEDED $needed of $elf)"
        package=${package%%:*}
        tr ',' '\n' <<<"$depends" | sed 's/^ *//; s/ .*//' | grep -qxF "$package" ||
            fail "Depends '$depends' lacks $package (for $needed of $elf)"
    done
done
echo "ok: installed files, scenario by name, man page ($checked subcommands), completion, $(basename "$deb")"
