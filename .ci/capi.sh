#!/usr/bin/env bash
# CI step for the C API (issue 5). Called by .ci/run; also runs on its own
# from the repository root: bash .ci/capi.sh
#
#  1. the committed header equals a fresh cbindgen 0.29.4 run;
#  2. the header compiles as C99/C11 and as C++ (g++);
#  3. the static library (release, panic-handler) links three C programs
#     compiled with -std=c99 -Wall -Wextra -Wpedantic -Werror; all run;
#  4. the C example's path is bit-identical to the Rust API's (same seeds),
#     and so is its timed, sampled and costed trajectory;
#  5. the three C programs run clean under valgrind;
#  6. the link-time no-panic proof: with the `no-panic-proof` feature the
#     panic handler calls an undefined symbol, and the C programs (which call
#     every export) still link; a negative control forces the handler in and
#     must fail to link; the same proof on thumbv7em-none-eabihf with
#     arm-none-eabi-ld when available;
#  7. a debug static library links without --gc-sections;
#  8. opt-in (DQRRT_CI_MIRI=1): the status tests that run few iterations,
#     and the trajectory calls' status tests, under Miri (Stacked Borrows)
#     on s390x, a big-endian target where libm needs no inline assembly;
#     about 25 min, so off by default.
# Run time on this 2-core machine: about 1.5 min with the tools present
# (plus about 2 min once to install cbindgen).
set -euo pipefail
# shellcheck source=.ci/lib.sh
. "$(dirname "$0")/lib.sh" || exit 1
CBINDGEN_VERSION=0.29.4
OUT=target/capi
mkdir -p "$OUT"

part "tools"
{ have gcc && have g++; } || apt_install gcc g++ || die "gcc/g++ cannot be installed"
if ! have cbindgen || [ "$(cbindgen --version)" != "cbindgen $CBINDGEN_VERSION" ]; then
    cargo install cbindgen --version "$CBINDGEN_VERSION" --locked
fi
VALGRIND=1
need valgrind || VALGRIND=0

part "1. header is current (cbindgen $CBINDGEN_VERSION)"
cbindgen --quiet --config ffi/cbindgen.toml --crate dqrrt-ffi --output "$OUT/dqrrt.h" ffi
if ! cmp -s include/dqrrt.h "$OUT/dqrrt.h"; then
    diff -u include/dqrrt.h "$OUT/dqrrt.h" | head -40 || true
    echo "include/dqrrt.h is stale: regenerate with"
    echo "  cbindgen --config ffi/cbindgen.toml --crate dqrrt-ffi --output include/dqrrt.h ffi"
    exit 1
fi
echo "include/dqrrt.h: $(wc -l < include/dqrrt.h) lines, $(wc -c < include/dqrrt.h) bytes, matches"

part "2. header compiles as C and C++"
STRICT=(-Wall -Wextra -Wpedantic -Werror)
for std in c99 c11; do
    echo '#include "dqrrt.h"' | gcc -std=$std "${STRICT[@]}" -Iinclude -fsyntax-only -x c -
done
for std in c++11 c++17; do
    echo '#include "dqrrt.h"' | g++ -std=$std "${STRICT[@]}" -Iinclude -fsyntax-only -x c++ -
done
echo "C99, C11, C++11, C++17: ok"

build_c() { # $1 = static library, $2.. = extra flags
    local lib=$1; shift
    gcc -std=c99 "${STRICT[@]}" -O2 -g -Iinclude examples/c/plan.c "$lib" -lm "$@" -o "$OUT/plan"
    gcc -std=c99 "${STRICT[@]}" -O2 -g -Iinclude examples/c/every_export.c "$lib" -lm "$@" -o "$OUT/every_export"
    gcc -std=c99 "${STRICT[@]}" -O2 -g -Iinclude examples/c/trajectory.c "$lib" -lm "$@" -o "$OUT/trajectory"
}

part "3. static library (release, panic-handler) and the C programs"
cargo build -q -p dqrrt-ffi --release --features panic-handler
LIB=target/release/libdqrrt_ffi.a
echo "$LIB: $(wc -c < "$LIB") bytes"
build_c "$LIB" -Wl,--gc-sections
"$OUT/plan" | tee "$OUT/plan.txt"
"$OUT/every_export"
"$OUT/trajectory"

part "4. the C API's path equals the Rust API's"
cargo build -q -p dqrrt-ffi --release --example rust_path
for args in "--seed 1 --steering screw" "--seed 7 --steering decoupled"; do
    # shellcheck disable=SC2086
    "$OUT/plan" --bits $args > "$OUT/path_c.txt"
    # shellcheck disable=SC2086
    target/release/examples/rust_path $args > "$OUT/path_rust.txt"
    if ! cmp -s "$OUT/path_c.txt" "$OUT/path_rust.txt"; then
        diff "$OUT/path_c.txt" "$OUT/path_rust.txt" | head -20 || true
        echo "C and Rust paths differ ($args)"
        exit 1
    fi
    echo "$args: $(wc -l < "$OUT/path_c.txt") poses, bit-identical"
done
cargo build -q -p dqrrt-ffi --release --example rust_trajectory
for args in "--seed 1 --steering screw" "--seed 7 --steering decoupled --dt 0.25 --altitude-km 500"; do
    # shellcheck disable=SC2086
    "$OUT/trajectory" --bits $args > "$OUT/trajectory_c.txt"
    # shellcheck disable=SC2086
    target/release/examples/rust_trajectory $args > "$OUT/trajectory_rust.txt"
    if ! cmp -s "$OUT/trajectory_c.txt" "$OUT/trajectory_rust.txt"; then
        diff "$OUT/trajectory_c.txt" "$OUT/trajectory_rust.txt" | head -20 || true
        echo "C and Rust trajectories differ ($args)"
        exit 1
    fi
    echo "trajectory $args: $(wc -l < "$OUT/trajectory_c.txt") lines of timings, samples and costs, bit-identical"
done

part "5. valgrind"
if [ "$VALGRIND" = 1 ]; then
    valgrind --error-exitcode=99 --leak-check=full -q "$OUT/plan" > /dev/null
    valgrind --error-exitcode=99 --leak-check=full -q "$OUT/every_export" > /dev/null
    valgrind --error-exitcode=99 --leak-check=full -q "$OUT/trajectory" > /dev/null
    echo "plan, every_export and trajectory: no valgrind errors"
else
    skip "valgrind cannot be installed: the C programs did not run under valgrind"
fi

part "6. link-time no-panic proof"
# every function the header declares must be called by every_export.c
EXPORTS=$(grep -oE '^[a-z].*\bdqrrt_[a-z0-9_]+\(' include/dqrrt.h | grep -oE 'dqrrt_[a-z0-9_]+\($' | tr -d '(' | sort -u)
N=0
for f in $EXPORTS; do
    N=$((N + 1))
    grep -q "\b$f(" examples/c/every_export.c || { echo "examples/c/every_export.c does not call $f"; exit 1; }
done
echo "every_export.c calls all $N exported functions"
cargo build -q -p dqrrt-ffi --release --features no-panic-proof
build_c "$LIB" -Wl,--gc-sections
"$OUT/every_export" > /dev/null
"$OUT/trajectory" > /dev/null
echo "PROOF x86_64: release static library with an undefined panic handler links plan.c, every_export.c and trajectory.c"
# The negative control forces the panic handler in by name. The release
# profile's LTO internalises the handler (it is no longer a global symbol),
# so the control links the same code built without LTO; the proof above is
# on the shipped (LTO) build.
CARGO_PROFILE_RELEASE_LTO=false CARGO_TARGET_DIR=target/no-lto \
    cargo build -q -p dqrrt-ffi --release --features no-panic-proof
NLIB=target/no-lto/release/libdqrrt_ffi.a
build_c "$NLIB" -Wl,--gc-sections
HANDLER=$(nm "$NLIB" 2>/dev/null | awk '/ T .*rust_begin_unwind$/ && !s {s = $3} END {print s}')
[ -n "$HANDLER" ] || { echo "panic handler symbol not found"; exit 1; }
if gcc -std=c99 -O2 -Iinclude examples/c/every_export.c "$NLIB" -lm -Wl,--gc-sections \
        -Wl,--undefined="$HANDLER" -o "$OUT/negative" 2> "$OUT/negative.txt"; then
    echo "negative control linked: the proof cannot fail, so it proves nothing"
    exit 1
fi
grep -q "dqrrt_no_panic_proof__a_panic_path_is_reachable" "$OUT/negative.txt"
echo "negative control: forcing the handler in fails to link, as it must"
if have_target thumbv7em-none-eabihf && have arm-none-eabi-ld; then
    cargo build -q -p dqrrt-ffi --release --target thumbv7em-none-eabihf --features no-panic-proof
    TLIB=target/thumbv7em-none-eabihf/release/libdqrrt_ffi.a
    UNDEF=()
    for f in $EXPORTS; do UNDEF+=(-u "$f"); done
    arm-none-eabi-ld --gc-sections -e dqrrt_version "${UNDEF[@]}" "$TLIB" -o "$OUT/thumb_proof.elf"
    echo "PROOF thumbv7em-none-eabihf: all $N exports link with an undefined panic handler ($(arm-none-eabi-size "$OUT/thumb_proof.elf" | awk 'NR==2 {print $1}') bytes of .text)"
else
    skip "thumbv7em-none-eabihf or arm-none-eabi-ld missing: no-panic proof on the embedded target"
fi

part "7. debug static library links without --gc-sections"
cargo build -q -p dqrrt-ffi --features panic-handler
gcc -std=c99 "${STRICT[@]}" -Iinclude examples/c/every_export.c target/debug/libdqrrt_ffi.a -lm -o "$OUT/every_export_debug"
"$OUT/every_export_debug" > /dev/null
echo "debug build: linked and ran"

part "8. Miri over the FFI's unsafe code (opt-in)"
if [ "${DQRRT_CI_MIRI:-0}" = 1 ]; then
    rustup component add --toolchain nightly miri rust-src >/dev/null 2>&1 || true
    if cargo +nightly miri --version >/dev/null 2>&1; then
        cargo +nightly miri test -p dqrrt-ffi --target s390x-unknown-linux-gnu --test status -- \
            init_checks calls_before_init calls_before_start deinit_and_moved handles_of \
            run_with_misaligned every_bad_config failed_init keep_out_errors size_grows default_config
        # the trajectory calls' status tests, both precisions (the one that
        # reads source files cannot run under Miri's isolation)
        cargo +nightly miri test -p dqrrt-ffi --target s390x-unknown-linux-gnu --test trajectory_status -- _api::
        # the constraint calls: a READY planner rebuilt over the cone room, and
        # their pointer and state errors
        cargo +nightly miri test -p dqrrt-ffi --target s390x-unknown-linux-gnu --test parity_constraints -- _in_ready pointers_and_states
    else
        skip "miri cannot be installed: the FFI's unsafe code did not run under Miri"
    fi
else
    skip "Miri run of the FFI tests is opt-in (DQRRT_CI_MIRI=1, about 25 min)"
fi

part "done"
