# Shared set-up for scripts/run, scripts/test, scripts/fuzz, scripts/bench and scripts/coverage (sourced,
# not run): install missing Debian packages, configure a build folder once, rebuild incrementally.

odesim_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
odesim_build="$odesim_root/build"                   # Release, clang: what users run
odesim_build_sanitized="$odesim_root/build-sanitize" # clang, ASan + UBSan, and the libFuzzer target
odesim_build_coverage="$odesim_root/build-coverage"  # g++ --coverage, for gcovr
odesim_build_gxx="$odesim_root/build-gxx"            # Release, g++ (CMake's default compiler here): .ci/run
# The libraries (headers and CMake packages) the build links or includes: Eigen, CLI11, fmt, GoogleTest,
# Boost's headers (odeint, for the benchmark), Google Benchmark, toml++ and muParser (tableau files), and
# clang's sanitizer and libFuzzer runtime; and python3's whole standard library (the table's python3 is
# python3-minimal's, a part of it), which the tests' Python scripts import.
odesim_libraries=(libeigen3-dev libcli11-dev libfmt-dev libgtest-dev libboost-dev libbenchmark-dev
                  libtomlplusplus-dev libmuparser-dev libclang-rt-dev python3)

# odesim_table_packages [SCRIPT]: the packages of scripts/programs.txt, the table of the programs that the
# scripts and tests call: those every build and test needs (no SCRIPT), or those that only SCRIPT needs
# (rows ending "by SCRIPT"), each once, in the table's order.
odesim_table_packages() {
    local program package by script rest seen=" "
    while read -r program package by script rest; do
        case $program in '' | '#'*) continue ;; esac
        [ "$by" = by ] || script=
        [ "$script" = "${1:-}" ] || continue
        case $seen in *" $package "*) continue ;; esac
        seen+="$package "
        echo "$package"
    done <"$odesim_root/scripts/programs.txt"
}

# What scripts/run and scripts/test install: the libraries, and the packages of every program the table lists
# (compilers, CMake, python3, GNU parallel, gnuplot, help2man, man-db, cpack's file and dpkg-shlibdeps, ...).
mapfile -t odesim_packages < <(odesim_table_packages)
odesim_packages+=("${odesim_libraries[@]}")

odesim_install_missing() {
    local missing=()
    local p
    for p in "${odesim_packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "odesim: missing packages; install them with:" >&2
        echo "  sudo apt-get install -y ${missing[*]}" >&2
        exit 1
    fi
    echo "odesim: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >&2
    apt-get install -y -qq "${missing[@]}" >&2
}

# odesim_configure_and_build DIR CXX CMAKE-ARGS...: configure DIR with the C++ compiler CXX and those
# arguments once (afresh whenever they or ODESIM_WERROR change), then rebuild it: every default target, or
# only the targets named in odesim_targets (words), with odesim_jobs compiles at a time (default: nproc).
odesim_configure_and_build() {
    local dir=$1 cxx=$2
    shift 2
    local werror=${ODESIM_WERROR:-OFF}
    local configured="$cxx -DODESIM_WERROR=$werror $*"
    if [ ! -f "$dir/CMakeCache.txt" ] || [ "$(cat "$dir/odesim-configured" 2>/dev/null)" != "$configured" ]; then
        cmake --fresh -S "$odesim_root" -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DODESIM_WERROR="$werror" "$@" >&2 || return
        echo "$configured" >"$dir/odesim-configured"
    fi
    local targets=() t
    for t in ${odesim_targets:-}; do targets+=(--target "$t"); done
    cmake --build "$dir" --parallel "${odesim_jobs:-$(nproc)}" "${targets[@]}" -- --no-print-directory >&2
}

# odesim_build [quiet] [TARGET...]: configure build/ once and rebuild it (only TARGETs when given: scripts/run
# needs the executable alone, scripts/bench the benchmark, which the default build leaves out); with
# "quiet", the build log is shown only if the build fails.
odesim_build() {
    if [ "${1:-}" = quiet ]; then
        shift
        mkdir -p "$odesim_build"
        odesim_build "$@" >"$odesim_build/build.log" 2>&1 || { cat "$odesim_build/build.log" >&2; return 1; }
        return 0
    fi
    odesim_targets="$*" odesim_configure_and_build "$odesim_build" clang++ -DCMAKE_BUILD_TYPE=Release
}

# build-gxx/ [TARGET...]: the targets (default: the executable alone), Release, built by g++, the compiler a
# plain `cmake -B b` picks on Debian: .ci/run builds odesim and the benchmark there with warnings as errors
# and runs the behaviour corpus against that odesim.
odesim_build_gxx() {
    odesim_targets="${*:-odesim}" odesim_configure_and_build "$odesim_build_gxx" g++ -DCMAKE_BUILD_TYPE=Release
}

# build-sanitize/: everything under AddressSanitizer and UndefinedBehaviorSanitizer, built with clang so
# that the libFuzzer target can be built with it. -O2 compiles no slower than -O1 here and runs the
# studies about 20 % faster; line tables alone give the reports their file:line at less cost than -g.
odesim_build_sanitized() {
    odesim_configure_and_build "$odesim_build_sanitized" clang++ -DODESIM_FUZZ=ON \
        -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O2 -gline-tables-only"
}

# Any sanitizer report aborts the process: the test (or the fuzzer) that triggered it fails.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
