#!/usr/bin/env bash
# CI step for the performance work: builds the criterion benches, runs the
# benchmark harness on a tiny budget and checks that it prints well-formed
# JSON lines (and the scaling mode its summary lines). No timed assertions:
# benchmark numbers go in docs/performance.md, not in CI.
# About 3-4 minutes on 2 cores from a cold target directory, under 30 s warm.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
export PATH="$HOME/.cargo/bin:$PATH"

if ! command -v cargo >/dev/null 2>&1; then
    echo "SKIP: cargo not found: performance step not run"
    exit 0
fi
if ! command -v python3 >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1; then
        (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3) >/dev/null 2>&1 || true
    fi
fi

echo "=== perf: build the criterion benches"
cargo bench --bench micro --no-run

echo "=== perf: bench harness, tiny budget (both indexes, both steerings, f64 and f32)"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
cargo run --release --quiet --example bench -- --scenario multi-obstacle-3d,planar-2d --seeds 1-2 --iterations 300 >"$out"
cargo run --release --quiet --example bench -- --scenario clutter-300 --seeds 1 --iterations 200 --precision f32 >>"$out"
cargo run --release --quiet --example bench -- --scenario narrow-gap --seeds 1 --iterations 200 --no-shortcut --index grid >>"$out"
cargo run --release --quiet --example bench -- --scenario planar-2d --seeds 1 --iterations 300 --index grid --steering screw --max-neighbours 256 >>"$out"
cargo run --release --quiet --example bench -- --scaling --iterations 2000 --steering screw --index grid --seeds 1 >>"$out"

if command -v python3 >/dev/null 2>&1; then
    python3 - "$out" <<'EOF'
import json, sys
runs = scal = summ = 0
need = ["scenario", "seed", "steering", "index", "iterations", "wall_ms", "us_per_iter",
        "first_solution_iteration", "first_solution_ms", "solved", "cost", "nodes", "bytes"]
for line in open(sys.argv[1]):
    r = json.loads(line)
    if "scaling_at_nodes" in r:
        summ += 1
    elif "ms_per_1000" in r:
        scal += 1
    else:
        missing = [k for k in need if k not in r]
        assert not missing, f"missing {missing} in {line}"
        assert r["iterations"] > 0 and r["nodes"] >= 1 and r["bytes"] > 0, line
        runs += 1
        if r["max_neighbours"] == 256:
            wide = r
        elif (r["scenario"], r["seed"], r["steering"], r["index"], r.get("precision")) == \
                ("planar-2d", 1, "screw", "grid", "f64"):
            narrow = r
assert runs == 2 * 2 * 2 * 2 + 4 + 2 + 1, runs
# the wide run's planner is built with room for 256 neighbours, and says so
assert wide["bytes"] > narrow["bytes"] and narrow["max_neighbours"] == 64, (wide, narrow)
assert scal == 2 and summ == 3, (scal, summ)
print(f"perf: {runs} run lines, {scal} scaling lines, {summ} summary lines: OK")
EOF
else
    echo "SKIP: python3 not available: JSON lines not validated (only produced)"
    test -s "$out"
fi
