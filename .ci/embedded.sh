#!/usr/bin/env bash
# Bare-metal builds and emulated runs of the default scenario, the body
# scenario and the docking scenario (docs/embedded.md).
#
#   bash .ci/embedded.sh            # check
#   bash .ci/embedded.sh --bless    # also rewrite .ci/expected/embedded-*.txt
#
# Steps (each prints a loud `SKIP:` line when its tools cannot be had):
#  1. tools: apt packages (qemu-system-arm, qemu-system-sparc,
#     binutils-arm-none-eabi, binutils-sparc64-linux-gnu, gcc, python3), the
#     stable thumbv7em-none-eabihf target, nightly with rust-src; all
#     idempotent (nothing is installed that is already there);
#  2. host: the kernel's tests, then the host's dqrrt-hash lines (f32, f64),
#     dqrrt-hash-body lines (the body scenario, f32, f64) and
#     dqrrt-hash-docking lines (the docking scenario, f32, f64);
#  3. Cortex-M4F (stable): firmware with and without the library's `defmt`
#     feature, size probes at opt-level 3 and "s"; runs on QEMU mps2-an386
#     (M4, with the instruction counter) and mps2-an500 (M7);
#  4. big-endian Cortex-R5F and LEON3 (nightly -Zbuild-std, built with
#     -Z emit-stack-sizes, which only adds a non-loaded section): f32 and f64
#     runs with the instruction counter; worst-case stack from the call graph;
#  5. Cortex-M4F stack: a nightly -Z emit-stack-sizes build, bound and
#     painted high-water mark;
#  6. every target's hash line must equal the host's for the same precision,
#     and so must its body-scenario line (dqrrt-hash-body) and its
#     docking-scenario line (dqrrt-hash-docking); a target that ran but lacks
#     a line fails; its square root must equal libm's on a million inputs
#     per precision;
#     the size, instruction and stack figures must equal the committed ones
#     (on the recorded toolchains growth over 1 % fails and any other
#     difference is a loud WARN; on other toolchains within 5 %).
# Exits non-zero on any real failure. About 10 minutes on 2 cores from clean
# (most of it compiling), 1 to 2 minutes of emulation.

set -uo pipefail
# shellcheck source=.ci/lib.sh
. "$(dirname "$0")/lib.sh" || exit 1
ROOT=$CI_ROOT
EMB=$ROOT/embedded
OUT=$EMB/target/ci
EXPECTED=$ROOT/.ci/expected
BLESS=0
[ "${1:-}" = "--bless" ] && BLESS=1
mkdir -p "$OUT"
rm -f "$OUT"/*.txt "$OUT"/*.log
FAILED=0
# every SKIP line is also kept here: the figures' comparison reads it
CI_SKIP_LOG=$OUT/skipped.txt

# this script's stages, after a blank line: "--- embedded [12s]: tools"
stage() { echo; part "$@"; }
fail() { echo "FAIL: $*"; FAILED=1; }
fig() { echo "$2 $3" >>"$OUT/$1.txt"; }   # fig FILE KEY VALUE

# ---------------------------------------------------------------------------
stage "tools"
apt_need() { # apt_need PACKAGE COMMAND
    have "$2" && return 0
    apt_install --no-install-recommends "$1" || true
    # This machine image ships a newer qemu-utils (a backport) that the
    # distribution's qemu-system-* packages conflict with; if that is what
    # stopped the install, take qemu-utils at the distribution's version.
    if ! have "$2" && have apt-get && [ "${1#qemu-system-}" != "$1" ]; then
        local v
        v=$(apt-cache policy qemu-system-arm 2>/dev/null | awk '/Candidate:/{print $2}')
        if [ -n "$v" ] && [ "$v" != "(none)" ]; then
            echo "note: installing $1 with qemu-utils=$v (the image's newer qemu-utils blocks it)"
            apt_install --no-install-recommends --allow-downgrades "$1" "qemu-utils=$v" || true
        fi
    fi
    have "$2"
}
HAVE_ARM_QEMU=0; HAVE_SPARC_QEMU=0; HAVE_ARM_BINUTILS=0; HAVE_SPARC_BINUTILS=0; HAVE_GCC=0; HAVE_PY=0
apt_need qemu-system-arm qemu-system-arm && HAVE_ARM_QEMU=1 || skip "qemu-system-arm not available: no Cortex-M/R runs"
apt_need qemu-system-sparc qemu-system-sparc && HAVE_SPARC_QEMU=1 || skip "qemu-system-sparc not available: no LEON3 run"
apt_need binutils-arm-none-eabi arm-none-eabi-objcopy && HAVE_ARM_BINUTILS=1 || skip "binutils-arm-none-eabi not available"
apt_need binutils-sparc64-linux-gnu sparc64-linux-gnu-ld && HAVE_SPARC_BINUTILS=1 || skip "binutils-sparc64-linux-gnu not available: no LEON3 build"
apt_need gcc gcc && HAVE_GCC=1 || skip "gcc not available: no instruction counts"
apt_need python3 python3 && HAVE_PY=1 || skip "python3 not available: no stack bounds"

HAVE_THUMB=0
if have_target thumbv7em-none-eabihf || rustup target add thumbv7em-none-eabihf >/dev/null 2>&1; then
    HAVE_THUMB=1
else
    skip "rustup target thumbv7em-none-eabihf could not be added: no Cortex-M builds"
fi
HAVE_NIGHTLY=0
if have_nightly || rustup toolchain install nightly --profile minimal >/dev/null 2>&1; then
    if rustup component list --toolchain nightly --installed 2>/dev/null | grep -q '^rust-src' \
        || rustup component add rust-src --toolchain nightly >/dev/null 2>&1; then
        HAVE_NIGHTLY=1
    fi
fi
[ $HAVE_NIGHTLY = 1 ] || skip "nightly with rust-src not available: no LEON3, R5F or stack-size builds"

PLUGIN=""
if [ $HAVE_GCC = 1 ]; then
    if gcc -shared -fPIC -O2 -Wall -Wextra -Werror -o "$OUT/libinsnwin.so" "$ROOT/tools/qemu-insn/insnwin.c"; then
        PLUGIN=$OUT/libinsnwin.so
    else
        fail "building the insnwin plugin"
    fi
fi
fig size toolchain.stable "$(rustc +stable -V 2>/dev/null)"
[ $HAVE_NIGHTLY = 1 ] && fig size toolchain.nightly "$(rustc +nightly -V 2>/dev/null)"

# symbol address (Thumb bit cleared) for the plugin: sym NM ELF NAME
sym() { printf '0x%x' $(( 0x$("$1" "$2" | awk -v n="$3" '$3==n{print $1; exit}') & ~1 )); }

# qemu_run NAME PLUGIN(0/1) NM ELF QEMU ARGS... -> $OUT/NAME.out (stdout), NAME.log (stderr)
qemu_run() {
    local name=$1 use_plugin=$2 nm=$3 elf=$4; shift 4
    local extra=()
    if [ "$use_plugin" = 1 ] && [ -n "$PLUGIN" ]; then
        extra=(-plugin "$PLUGIN,start=$(sym "$nm" "$elf" bench_start),stop=$(sym "$nm" "$elf" bench_stop)" -d plugin)
    fi
    local t=$(date +%s)
    timeout 900 "$@" "${extra[@]}" </dev/null >"$OUT/$name.out" 2>"$OUT/$name.log"
    local rc=$?
    echo "   $name: exit $rc, $(( $(date +%s) - t )) s"
    sed 's/^/   | /' "$OUT/$name.out"
    grep '^insnwin: window' "$OUT/$name.log" | sed 's/^/   | /'
    [ $rc = 0 ] || { fail "$name exited with status $rc"; tail -5 "$OUT/$name.log"; }
    return $rc
}

# window K of a run's plugin log
window() { awk -v k="$2" '$1=="insnwin:" && $2=="window" && $3==k {print $5}' "$OUT/$1.log"; }
# record the instruction figures of a run: insns NAME TARGET PREC WINDOW [KIND]
# (KIND: `run`, the default scenario, `body`, the body scenario, or
# `docking`, the docking scenario)
insns() {
    [ -n "$PLUGIN" ] || return 0
    local cal run
    cal=$(window "$1" 0); run=$(window "$1" "$4")
    if [ -z "$cal" ] || [ -z "$run" ]; then fail "$1: no instruction window $4"; return; fi
    fig insns "insns.$2.$3.${5:-run}" $(( run - cal ))
}
# painted NAME PREC [TAG]: the painted stack figure of a run's dqrrt-stack line
# (TAG dqrrt-stack-body for the body scenario's, dqrrt-stack-docking for the
# docking scenario's)
painted() { awk -v p="$2" -v t="${3:-dqrrt-stack}" '$1==t && $2==p {sub("painted=","",$3); print $3}' "$OUT/$1.out"; }

# ---------------------------------------------------------------------------
stage "host: format, lints, kernel tests and the host's hash lines"
cd "$EMB"
cargo fmt --all --check || fail "cargo fmt (embedded crates)"
cargo clippy -q -p dqrrt-kernel -p dqrrt-host --all-targets -- -D warnings || fail "clippy (kernel, host)"
if cargo test -q -p dqrrt-kernel >"$OUT/kernel-test.log" 2>&1; then
    grep -E '^test result' "$OUT/kernel-test.log" | head -1
else
    fail "kernel tests"; tail -30 "$OUT/kernel-test.log"
fi
if cargo build -q --release -p dqrrt-host && ./target/release/dqrrt-host >"$OUT/host.out"; then
    sed 's/^/   | /' "$OUT/host.out"
else
    fail "host program"
fi

# ---------------------------------------------------------------------------
M4=$EMB/target/thumbv7em-none-eabihf
QM4=(qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic -semihosting-config enable=on,target=native -kernel)
QM7=(qemu-system-arm -machine mps2-an500 -cpu cortex-m7 -nographic -semihosting-config enable=on,target=native -kernel)
sections() { # sections ELF -> ".text .rodata .data .bss" sizes
    arm-none-eabi-size -A "$1" | awk '$1==".text"{t=$2} $1==".rodata"{r=$2} $1==".data"{d=$2} $1==".bss"{b=$2} END{print t+0, r+0, d+0, b+0}'
}
if [ $HAVE_THUMB = 1 ]; then
    stage "Cortex-M4F: builds (stable, thumbv7em-none-eabihf)"
    cd "$EMB/m4"
    cargo clippy -q --release -- -D warnings || fail "clippy (m4)"
    cargo build -q --release || fail "m4 build (release)"
    cp "$M4/release/dqrrt-m4" "$OUT/m4.elf" 2>/dev/null
    cargo build -q --release --features defmt || fail "m4 build (release, defmt)"
    cp "$M4/release/dqrrt-m4" "$OUT/m4-defmt.elf" 2>/dev/null
    cargo build -q --profile release-s --bin size-plan --bin size-empty || fail "m4 size probes (opt-level s)"
    if [ $HAVE_ARM_BINUTILS = 1 ]; then
        for prof in release release-s; do
            key=O3; [ $prof = release-s ] && key=Os
            read -r pt pr pd pb <<<"$(sections "$M4/$prof/size-plan")"
            read -r et er ed eb <<<"$(sections "$M4/$prof/size-empty")"
            fig size "size.m4.$key.plan.text" "$pt"
            fig size "size.m4.$key.plan.rodata" "$pr"
            fig size "size.m4.$key.plan.data" "$pd"
            fig size "size.m4.$key.plan.bss" "$pb"
            fig size "size.m4.$key.planner.text" $(( pt - et ))
            fig size "size.m4.$key.planner.rodata" $(( pr - er ))
            fig size "size.m4.$key.planner.data" $(( pd - ed ))
            fig size "size.m4.$key.planner.bss" $(( pb - eb ))
        done
        read -r t r d b <<<"$(sections "$OUT/m4.elf")"
        fig size size.m4.O3.firmware.text "$t"
        read -r t r d b <<<"$(sections "$OUT/m4-defmt.elf")"
        fig size size.m4.O3.firmware-defmt.text "$t"
        echo "   FPU instructions in the M4 firmware:" \
            $(arm-none-eabi-objdump -d "$OUT/m4.elf" | grep -oE '\bv[a-z]+\.f(32|64)' | sort | uniq -c | sort -rn | head -8 | awk '{printf "%s %s, ", $2, $1}')
    fi
    if [ $HAVE_ARM_QEMU = 1 ]; then
        stage "Cortex-M4F / M7: runs under QEMU"
        if qemu_run m4 1 arm-none-eabi-nm "$OUT/m4.elf" "${QM4[@]}" "$OUT/m4.elf"; then
            insns m4 m4 f32 1; insns m4 m4 f32 2 body; insns m4 m4 f32 3 docking
            awk '$1=="dqrrt-size"{for(i=2;i<=NF;i++){split($i,kv,"="); print "size.m4.sizeof." kv[1], kv[2]}}' "$OUT/m4.out" >>"$OUT/size.txt"
        fi
        qemu_run m4-defmt 0 arm-none-eabi-nm "$OUT/m4-defmt.elf" "${QM4[@]}" "$OUT/m4-defmt.elf" \
            && { grep -q '^dqrrt-defmt bytes=[1-9]' "$OUT/m4-defmt.out" || fail "defmt build logged nothing"; }
        qemu_run m7 0 arm-none-eabi-nm "$OUT/m4.elf" "${QM7[@]}" "$OUT/m4.elf"
        qemu_run m4-size-plan 0 arm-none-eabi-nm "$M4/release/size-plan" "${QM4[@]}" "$M4/release/size-plan"
    else
        skip "Cortex-M4F/M7 runs (no qemu-system-arm)"
    fi
else
    skip "Cortex-M4F builds and runs (no thumbv7em-none-eabihf target)"
fi

# ---------------------------------------------------------------------------
# stack bound: stack TARGET PREC PREFIX ELF ROOT_STEP ROOT_PLAN RUN_NAME [body|docking]
# (with `body`: the body scenario's roots, keys stack.TARGET.PREC.body.*, and
# the painted figure of its dqrrt-stack-body line; `docking` likewise)
# compiler-builtins' ARM `__aeabi_uidivmod` is assembly (no .stack_sizes
# entry): `push {lr}; sub sp, sp, #4; bl __udivmodsi4; ...`, 8 bytes of its
# own (the callee is followed as usual); the grid index's cell arithmetic
# divides on the R5F, which has no ARM-state divide instruction
STACK_EXCL=(--exclude core::panicking:: --exclude __rustc::rust_begin_unwind --asm __aeabi_uidivmod=8)
stack() {
    [ $HAVE_PY = 1 ] || return 0
    local key="$1.$2" tag=dqrrt-stack
    [ -n "${8:-}" ] && { key="$1.$2.$8"; tag=dqrrt-stack-$8; }
    local log="$OUT/stack-$key.log"
    if python3 "$ROOT/tools/stack/worst_stack.py" --prefix "$3" --chain "${STACK_EXCL[@]}" "$4" "$5" "$6" >"$log"; then
        fig stack "stack.$key.step" "$(awk -v r="$5" '$1=="stack" && $2==r {print $3}' "$log")"
        fig stack "stack.$key.plan-bound" "$(awk -v r="$6" '$1=="stack" && $2==r {print $3}' "$log")"
        local p b
        p=$(painted "$7" "$2" "$tag"); b=$(awk -v r="$6" '$1=="stack" && $2==r {print $3}' "$log")
        if [ -n "$p" ]; then
            fig stack "stack.$key.plan-painted" "$p"
            [ "$p" -le "$b" ] || fail "$key: painted stack $p above the static bound $b"
        fi
        grep -E '^stack ' "$log" | sed 's/^/   | /'
    else
        fail "stack bound $1 $2"; cat "$log"
    fi
}

if [ $HAVE_NIGHTLY = 1 ]; then
    stage "big-endian Cortex-R5F (nightly -Zbuild-std, armebv7r-none-eabihf)"
    R5=$EMB/target/armebv7r-none-eabihf/release/dqrrt-r5
    cd "$EMB/r5"
    if RUSTFLAGS="-Z emit-stack-sizes" cargo +nightly build -q --release; then
        if [ $HAVE_ARM_QEMU = 1 ] && [ $HAVE_ARM_BINUTILS = 1 ]; then
            arm-none-eabi-objcopy -O binary "$R5" "$OUT/r5.bin"
            if qemu_run r5 1 arm-none-eabi-nm "$R5" qemu-system-arm -M none -cpu cortex-r5f -m 4M -display none \
                -monitor none -serial none -chardev stdio,id=con -semihosting-config enable=on,target=native,chardev=con \
                -device "loader,file=$OUT/r5.bin,addr=0x0,force-raw=on,cpu-num=0"; then
                grep -q '^dqrrt-target r5 .* big-endian$' "$OUT/r5.out" || fail "r5 did not run big-endian"
                insns r5 r5 f32 1; insns r5 r5 f64 2; insns r5 r5 f32 3 body; insns r5 r5 f64 4 body
                insns r5 r5 f32 5 docking; insns r5 r5 f64 6 docking
            fi
        else
            skip "R5F run (no qemu-system-arm or arm binutils)"
        fi
        if [ $HAVE_ARM_BINUTILS = 1 ]; then
            stack r5 f32 arm-none-eabi- "$R5" dqrrt_kernel::run_f32 dqrrt_r5::plan32 r5
            stack r5 f64 arm-none-eabi- "$R5" dqrrt_kernel::run_f64 dqrrt_r5::plan64 r5
            stack r5 f32 arm-none-eabi- "$R5" dqrrt_kernel::run_body_f32 dqrrt_r5::plan32_body r5 body
            stack r5 f64 arm-none-eabi- "$R5" dqrrt_kernel::run_body_f64 dqrrt_r5::plan64_body r5 body
            stack r5 f32 arm-none-eabi- "$R5" dqrrt_kernel::run_docking_f32 dqrrt_r5::plan32_docking r5 docking
            stack r5 f64 arm-none-eabi- "$R5" dqrrt_kernel::run_docking_f64 dqrrt_r5::plan64_docking r5 docking
        fi
    else
        fail "r5 build"
    fi

    stage "LEON3 (nightly -Zbuild-std, sparc-unknown-none-elf)"
    if [ $HAVE_SPARC_BINUTILS = 1 ]; then
        LEON3=$EMB/target/sparc-unknown-none-elf/release/dqrrt-leon3
        cd "$EMB/leon3"
        # RUSTFLAGS replaces the config's rustflags: repeat them
        if RUSTFLAGS="-C target-cpu=leon3 -C linker-flavor=ld -Z emit-stack-sizes" cargo +nightly build -q --release; then
            if [ $HAVE_SPARC_QEMU = 1 ]; then
                if qemu_run leon3 1 sparc64-linux-gnu-nm "$LEON3" qemu-system-sparc -M leon3_generic -nographic -kernel "$LEON3"; then
                    insns leon3 leon3 f32 1; insns leon3 leon3 f64 2
                    insns leon3 leon3 f32 3 body; insns leon3 leon3 f64 4 body
                    insns leon3 leon3 f32 5 docking; insns leon3 leon3 f64 6 docking
                fi
            else
                skip "LEON3 run (no qemu-system-sparc)"
            fi
            stack leon3 f32 sparc64-linux-gnu- "$LEON3" dqrrt_kernel::run_f32 dqrrt_leon3::plan32 leon3
            stack leon3 f64 sparc64-linux-gnu- "$LEON3" dqrrt_kernel::run_f64 dqrrt_leon3::plan64 leon3
            stack leon3 f32 sparc64-linux-gnu- "$LEON3" dqrrt_kernel::run_body_f32 dqrrt_leon3::plan32_body leon3 body
            stack leon3 f64 sparc64-linux-gnu- "$LEON3" dqrrt_kernel::run_body_f64 dqrrt_leon3::plan64_body leon3 body
            stack leon3 f32 sparc64-linux-gnu- "$LEON3" dqrrt_kernel::run_docking_f32 dqrrt_leon3::plan32_docking leon3 docking
            stack leon3 f64 sparc64-linux-gnu- "$LEON3" dqrrt_kernel::run_docking_f64 dqrrt_leon3::plan64_docking leon3 docking
        else
            fail "leon3 build"
        fi
    else
        skip "LEON3 build and run (no sparc binutils)"
    fi

    if [ $HAVE_ARM_BINUTILS = 1 ]; then
        stage "Cortex-M4F stack (nightly -Z emit-stack-sizes -Zbuild-std)"
        cd "$EMB/m4"
        if RUSTFLAGS="-Z emit-stack-sizes" cargo +nightly build -q --release --bin dqrrt-m4 --target-dir ../target-stack \
            -Zbuild-std=core,compiler_builtins -Zbuild-std-features=compiler-builtins-mem; then
            M4S=$EMB/target-stack/thumbv7em-none-eabihf/release/dqrrt-m4
            [ $HAVE_ARM_QEMU = 1 ] && qemu_run m4-stack 0 arm-none-eabi-nm "$M4S" "${QM4[@]}" "$M4S"
            stack m4 f32 arm-none-eabi- "$M4S" dqrrt_kernel::run_f32 dqrrt_m4::plan32 m4-stack
            stack m4 f32 arm-none-eabi- "$M4S" dqrrt_kernel::run_body_f32 dqrrt_m4::plan32_body m4-stack body
            stack m4 f32 arm-none-eabi- "$M4S" dqrrt_kernel::run_docking_f32 dqrrt_m4::plan32_docking m4-stack docking
        else
            fail "m4 stack-size build"
        fi
    fi
else
    skip "R5F, LEON3 and stack-size builds (no nightly with rust-src)"
fi

# ---------------------------------------------------------------------------
stage "hashes: every target against the host"
# line RUN PREC [TAG]: a run's hash line (TAG dqrrt-hash-body: the body
# scenario's, dqrrt-hash-docking: the docking scenario's)
line() { grep -E "^${3:-dqrrt-hash} $2 " "$OUT/$1.out" 2>/dev/null; }
for tag in dqrrt-hash dqrrt-hash-body dqrrt-hash-docking; do
    for prec in f32 f64; do
        want=$(line host $prec $tag)
        [ -n "$want" ] || { fail "no host $tag line for $prec"; continue; }
        echo "   host      $want"
        for run in m4 m4-defmt m7 m4-stack r5 leon3; do
            [ -f "$OUT/$run.out" ] || continue
            case "$run-$prec" in m4*-f64 | m7-f64) continue ;; esac
            got=$(line $run $prec $tag)
            if [ -z "$got" ]; then
                fail "$run printed no $tag $prec line (see $OUT/$run.out)"
            elif [ "$(printf '%s\n' "$got" | wc -l)" != 1 ]; then
                fail "$run printed more than one $tag $prec line"
            elif [ "$got" = "$want" ]; then
                printf '   %-9s same\n' "$run"
            else
                fail "$run $prec $tag differs from the host: $got"
            fi
        done
    done
done
# the library's square root (vsqrt on ARM hard-float) against libm, bit for bit
for rp in m4:f32 r5:f32 r5:f64 leon3:f32 leon3:f64; do
    run=${rp%%:*} prec=${rp#*:}
    [ -f "$OUT/$run.out" ] || continue
    if grep -qE "^dqrrt-sqrt $prec checked=[0-9]+ differ=0$" "$OUT/$run.out"; then
        printf '   %-9s sqrt %s: %s\n' "$run" "$prec" "$(grep -E "^dqrrt-sqrt $prec " "$OUT/$run.out" | cut -d' ' -f3-)"
    else
        fail "$run: sqrt $prec differs from libm: $(grep -E "^dqrrt-sqrt $prec " "$OUT/$run.out")"
    fi
done
for t in m4:"Cortex-M4F" r5:"Cortex-R5F (BE)" leon3:"LEON3 (BE)"; do
    [ -f "$OUT/${t%%:*}.out" ] || skip "no ${t#*:} hashes to compare (not run)"
done

# ---------------------------------------------------------------------------
stage "figures against .ci/expected"
compare() { # compare NAME
    local cur=$OUT/$1.txt exp=$EXPECTED/embedded-$1.txt
    [ -f "$cur" ] || { skip "no $1 figures measured"; return; }
    if [ $BLESS = 1 ]; then
        { echo "# $1 figures of .ci/embedded.sh (key value); rewrite with --bless after a reviewed change"
          cat "$cur"; } >"$exp"
        echo "   blessed $exp"
        return
    fi
    [ -f "$exp" ] || { fail "$exp missing (run with --bless)"; return; }
    local same_tc=1
    for tc in toolchain.stable toolchain.nightly; do
        [ "$(grep "^$tc " "$EXPECTED/embedded-size.txt" 2>/dev/null)" = "$(grep "^$tc " "$OUT/size.txt")" ] || same_tc=0
    done
    [ $same_tc = 1 ] || echo "WARN: the toolchains differ from the recorded ones: comparing $1 within 5 %"
    local skipped=0
    [ -f "$OUT/skipped.txt" ] && skipped=1
    python3 "$ROOT/tools/ci/compare_figures.py" "$exp" "$cur" "$same_tc" "$skipped" || FAILED=1
}
compare size
compare insns
compare stack

stage "done"
echo "embedded: $(ci_elapsed) s"
if [ $FAILED != 0 ]; then
    echo "embedded: FAILED"
    exit 1
fi
echo "embedded: ok"
