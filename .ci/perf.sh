#!/usr/bin/env bash
# CI step for the performance work: builds the criterion benches, runs the
# benchmark harness on a tiny budget and checks that it prints well-formed
# JSON lines (and the scaling mode its summary lines). No timed assertions:
# benchmark numbers go in docs/performance.md, not in CI.
# About 3-4 minutes on 2 cores from a cold target directory, under 30 s warm.
set -euo pipefail
# shellcheck source=.ci/lib.sh
. "$(dirname "$0")/lib.sh" || exit 1

if ! have cargo; then
    skip "cargo not found: performance step not run"
    exit 0
fi
need python3 || true

part "build the criterion benches"
cargo bench --bench micro --no-run

part "bench harness, tiny budget (both indexes, both steerings, f64 and f32)"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
cargo run --release --quiet --example bench -- --scenario multi-obstacle-3d,planar-2d --seeds 1-2 --iterations 300 >"$out"
cargo run --release --quiet --example bench -- --scenario clutter-300 --seeds 1 --iterations 200 --precision f32 >>"$out"
cargo run --release --quiet --example bench -- --scenario narrow-gap --seeds 1 --iterations 200 --no-shortcut --index grid >>"$out"
cargo run --release --quiet --example bench -- --scenario planar-2d --seeds 1 --iterations 300 --index grid --steering screw --max-neighbours 256 >>"$out"
cargo run --release --quiet --example bench -- --scaling --iterations 2000 --steering screw --index grid --seeds 1 >>"$out"

if have python3; then
    python3 tools/ci/check_bench_json.py "$out"
else
    skip "python3 not available: JSON lines not validated (only produced)"
    test -s "$out"
fi
