#!/usr/bin/env python3
"""Checks the JSON lines of the bench harness's tiny CI runs (for .ci/perf.sh).

usage: check_bench_json.py LINES_FILE

LINES_FILE is what the five `cargo run --release --example bench` calls of
.ci/perf.sh printed, one JSON object per line: per-run lines (every field
present, positive iterations, nodes and bytes), the scaling mode's
`ms_per_1000` lines and its `scaling_at_nodes` summary lines. Checks the
form and the counts of each kind, and that the run with room for 256
neighbours reports more bytes than the matching 64-neighbour run; no
timings are asserted. Exits non-zero (an AssertionError) on the first
check that fails.
"""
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
