#!/usr/bin/env bash
# Fuzzing CI step (issue 6; docs/robustness.md): seed corpora from
# scenarios/*.json, then each fuzz target run for FUZZ_SECONDS (default 30)
# with cargo-fuzz on the nightly toolchain. Without nightly or cargo-fuzz: a
# loud SKIP line. The no-recursion check and stack bound are a step of
# their own (.ci/no_recursion.sh).
# Exits non-zero on a crash (the input is saved under fuzz/artifacts/<target>/
# and the reproduce command printed). Run time: about 3 min build +
# FUZZ_SECONDS per target.
set -euo pipefail
# shellcheck source=.ci/lib.sh
. "$(dirname "$0")/lib.sh" || exit 1
SECS=${FUZZ_SECONDS:-30}
TARGETS=(pose_math planner scenario_json)
[ -f fuzz/fuzz_targets/capi.rs ] && TARGETS+=(capi)

part "fuzzing (${SECS}s per target: ${TARGETS[*]})"
if ! have_nightly; then
    skip "no nightly toolchain: fuzz targets NOT built or run (rustup toolchain install nightly to enable)"
    exit 0
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked >/dev/null 2>&1 || true
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
    skip "cargo-fuzz could not be installed: fuzz targets NOT built or run"
    exit 0
fi
cargo +nightly fuzz build
# seeds: written by the (instrumented) gen_seeds binary of the same build
"fuzz/target/$(host_triple)/release/gen_seeds" fuzz/corpus
fail=0
for t in "${TARGETS[@]}"; do
    log=fuzz/target/fuzz-$t.log
    if cargo +nightly fuzz run "$t" "fuzz/corpus/$t" -- -max_total_time="$SECS" -print_final_stats=1 >"$log" 2>&1; then
        echo "$t: $(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1)"
    else
        fail=1
        echo "FUZZ CRASH in target $t:"
        grep -E 'panicked at|^(thread|SUMMARY|ERROR)' "$log" | head -5 || true
        grep -A1 -E 'panicked at' "$log" | head -4 || true
        grep -E 'cargo fuzz run|Test unit written' "$log" | head -3 || true
    fi
done
exit $fail
