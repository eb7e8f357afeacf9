# Shared set-up for scripts/run and scripts/test (sourced, not run):
# install missing Debian packages, configure build/ once, rebuild incrementally.

odesim_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
odesim_build="$odesim_root/build"
odesim_packages=(g++ cmake make libeigen3-dev libcli11-dev libfmt-dev libgtest-dev libboost-dev python3)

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

# Configure once and rebuild; with "quiet", the build log is shown only if the build fails.
odesim_build_all() {
    local werror=${ODESIM_WERROR:-OFF}
    if [ "${1:-}" = quiet ]; then
        mkdir -p "$odesim_build"
        odesim_build_all >"$odesim_build/build.log" 2>&1 || { cat "$odesim_build/build.log" >&2; return 1; }
        return 0
    fi
    if [ ! -f "$odesim_build/CMakeCache.txt" ]; then
        cmake -S "$odesim_root" -B "$odesim_build" -DCMAKE_BUILD_TYPE=Release \
            -DODESIM_WERROR="$werror" >&2
    elif ! grep -q "^ODESIM_WERROR:BOOL=$werror\$" "$odesim_build/CMakeCache.txt"; then
        cmake "$odesim_build" -DODESIM_WERROR="$werror" >&2
    fi
    cmake --build "$odesim_build" --parallel "$(nproc)" -- --no-print-directory >&2
}
