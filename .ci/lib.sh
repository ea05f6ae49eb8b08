# Shared helpers of the CI scripts. Sourced, never run, by .ci/run and by
# every .ci/*.sh step script as their first command:
#
#     . "$(dirname "$0")/lib.sh"
#
# so that a step script works the same when .ci/run calls it and when it is
# run on its own from anywhere (bash .ci/capi.sh). Sourcing it:
#   - moves to the repository root (CI_ROOT),
#   - puts ~/.cargo/bin on PATH and turns cargo's colours off,
#   - names the script (CI_NAME: "run", "capi", ...) and starts its clock.
# It sets no shell options: each script keeps its own `set` line
# (.ci/embedded.sh deliberately runs without -e and counts its failures).
# shellcheck shell=bash

cd "$(dirname "${BASH_SOURCE[0]}")/.." || { echo "FAIL: cannot cd to the repository root"; exit 1; }
# shellcheck disable=SC2034 # used by the scripts that source this file
CI_ROOT=$PWD
CI_NAME=$(basename "$0" .sh)
CI_T0=$(date +%s)
export CARGO_TERM_COLOR=never
export PATH="$HOME/.cargo/bin:$PATH"

# seconds since this script started
ci_elapsed() { echo $(( $(date +%s) - CI_T0 )); }

# a top-level step banner of .ci/run: "=== [812s] format"
step() { echo; echo "=== [$(ci_elapsed)s] $*"; }
# a part of one step script's work: "--- capi [12s]: 1. header is current"
part() { echo "--- $CI_NAME [$(ci_elapsed)s]: $*"; }
# a loud line for work that did not run because its tools cannot be had;
# also appended to $CI_SKIP_LOG when a script sets it
skip() {
    echo "SKIP: $*"
    if [ -n "${CI_SKIP_LOG:-}" ]; then echo "$*" >>"$CI_SKIP_LOG"; fi
}
# stop the script with a clear message
die() { echo "FAIL: $*"; exit 1; }
have() { command -v "$1" >/dev/null 2>&1; }

# apt_install [APT-GET OPTION...] PACKAGE...
# Installs the Debian packages that are missing (quietly; `apt-get update`
# once per CI run, shared with the step scripts through APT_UPDATED). Leading
# arguments that start with "-" go to apt-get install as they are; a package
# may be pinned (name=version). Returns non-zero if any cannot be had.
apt_install() {
    local opts=() missing=()
    while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do opts+=("$1"); shift; done
    local p
    for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
    [ ${#missing[@]} -eq 0 ] && return 0
    have apt-get || return 1
    if [ -z "${APT_UPDATED:-}" ]; then
        apt-get update -qq >/dev/null 2>&1 || true
        export APT_UPDATED=1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${opts[@]}" "${missing[@]}" >/dev/null 2>&1
}

# need COMMAND [PACKAGE [APT-GET OPTION...]]: true if COMMAND is there, after
# installing PACKAGE (default: COMMAND) when it is not
need() {
    local cmd=$1 pkg=${2:-$1}
    shift $(( $# < 2 ? $# : 2 ))
    have "$cmd" && return 0
    apt_install "$@" "$pkg" || true
    have "$cmd"
}

# the host's target triple (x86_64-unknown-linux-gnu, ...)
host_triple() { rustc -vV | sed -n 's/^host: //p'; }
# true if a nightly toolchain is installed
have_nightly() { rustup toolchain list 2>/dev/null | grep -q '^nightly'; }
# true if the rustup target is installed for the default toolchain
have_target() { rustup target list --installed 2>/dev/null | grep -qx "$1"; }
