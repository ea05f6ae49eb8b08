#!/usr/bin/env bash
# No-recursion check and x86_64 stack bound of one planning step (method in
# docs/robustness.md). Builds tests/recursion.rs (every public entry point,
# f32 and f64, behind #[inline(never)] wrappers) twice, non-PIE so that calls
# are direct: at opt-level 0 (no inlining, no tail-call elimination: the call
# graph is the source's) and in release (what ships). On both it disassembles
# the binary and .ci/callgraph.py fails on any cycle or indirect call reachable
# from the wrappers; on the release binary it prints the worst stack use of
# `step`; then the same for the C API's exports (every_export.c linked with
# the release static library, when gcc is there). Needs stable Rust, binutils
# (objdump) and python3. About 3-5 min on
# 2 cores (two builds of the test with its dev-dependencies).
set -euo pipefail
# shellcheck source=.ci/lib.sh
. "$(dirname "$0")/lib.sh" || exit 1

if ! need objdump binutils; then skip "no objdump (binutils): no-recursion check and stack bound NOT RUN"; exit 0; fi
if ! need python3; then skip "no python3: no-recursion check and stack bound NOT RUN"; exit 0; fi

# non-PIE code for the target only: an explicit --target keeps RUSTFLAGS off
# build scripts and proc macros (which must stay position-independent)
export RUSTFLAGS="-C relocation-model=static"
export CARGO_TARGET_DIR=target/callgraph
HOST=$(host_triple)
out=$CARGO_TARGET_DIR
mkdir -p "$out"

exe_of() { # cargo args... -> path of the test executable
    cargo test "$@" --target "$HOST" --test recursion --no-run --message-format=json 2>/dev/null |
        python3 tools/ci/test_executable.py recursion
}

# opt-level 0 for the debug pass whatever [profile.test] says (the crate
# optimises its tests): no inlining, no tail calls turned into loops
export CARGO_PROFILE_TEST_OPT_LEVEL=0 CARGO_PROFILE_DEV_OPT_LEVEL=0
for mode in debug release; do
    flag=(); [ "$mode" = release ] && flag=(--release)
    cargo test "${flag[@]}" --target "$HOST" --test recursion --no-run -q
    exe=$(exe_of "${flag[@]}")
    [ -x "$exe" ] || die "no-recursion: could not find the $mode test binary"
    "$exe" -q >/dev/null # the wrappers run: a solved plan through each
    objdump -d -C --no-show-raw-insn "$exe" > "$out/$mode.dis"
    part "call graph, $mode build ($exe)"
    if [ "$mode" = release ]; then
        python3 .ci/callgraph.py "$out/$mode.dis" --stack recursion::step_f32 recursion::step_f64 recursion::step_grid_f32 recursion::step_grid_f64 recursion::fly_f32 recursion::fly_f64 | tee "$out/stack.txt" | grep -v '^panic path' 
        echo "($(grep -c '^panic path' "$out/stack.txt" || true) panic-path call sites, listed in $out/stack.txt)"
    else
        python3 .ci/callgraph.py "$out/$mode.dis" | grep -v '^panic path'
    fi
done
# the C API: every export, as linked into the C program that calls them all
if [ -f ffi/Cargo.toml ] && [ -f examples/c/every_export.c ]; then
    if have gcc; then
        cargo build -q -p dqrrt-ffi --release --target "$HOST"
        gcc -std=c99 -O2 -no-pie -Iinclude examples/c/every_export.c "$out/$HOST/release/libdqrrt_ffi.a" -lm -o "$out/every_export"
        "$out/every_export" >/dev/null
        objdump -d -C --no-show-raw-insn "$out/every_export" > "$out/ffi.dis"
        part "call graph, C API exports (examples/c/every_export.c, release static library)"
        # the trajectory exports, both precisions: every one a stack root
        traj=()
        for f in rate_limits_default rate_limits_validate orbit_init orbit_at_altitude \
            trajectory_time trajectory_sample_len trajectory_sample trajectory_state_at \
            trajectory_effort trajectory_cw_reference cw_propagate cw_transfer; do
            traj+=("dqrrt_$f" "dqrrt_${f}_f32")
        done
        python3 .ci/callgraph.py "$out/ffi.dis" --roots '^dqrrt_[a-z0-9_]+$' --stack \
            dqrrt_planner_init dqrrt_planner_init_f32 dqrrt_planner_set_start_goal dqrrt_planner_set_start_goal_f32 \
            dqrrt_planner_set_approach dqrrt_planner_set_approach_f32 \
            dqrrt_planner_add_keep_in_cones dqrrt_planner_add_keep_out_cones \
            dqrrt_planner_run dqrrt_planner_run_f32 dqrrt_planner_path dqrrt_planner_dense_path "${traj[@]}" |
            tee "$out/ffi-stack.txt" | grep -E '^(callgraph|stack|RECURSION|INDIRECT)'
        # a stack root missing from the binary would be skipped silently
        for f in "${traj[@]}"; do
            grep -q "^stack $f: worst" "$out/ffi-stack.txt" || die "no-recursion: $f is not in the C program's call graph"
        done
        echo "($(grep -c '^panic path' "$out/ffi-stack.txt" || true) panic-path call sites)"
    else
        skip "no gcc: the C API's call graph NOT checked"
    fi
fi
echo "no-recursion: OK"
