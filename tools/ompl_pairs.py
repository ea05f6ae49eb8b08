#!/usr/bin/env python3
"""Side by side with OMPL's RRT*, in per-seed pairs.

The machine this project is measured on drifts by up to 2x within minutes,
so a ratio is only taken between runs made seconds apart: for each seed, one
OMPL process for that seed (OMPL's seed only takes effect in a fresh
process), then ours for the same seed (both steerings); ROUNDS rounds. The
ratio OMPL / ours is computed per pair; medians and quartiles are printed,
with the costs and the solved counts.

    cargo build --release --example bench
    python3 tools/ompl_pairs.py OMPL_BENCH [--rounds 3] [--seeds 1-10]
        [--max-neighbours N] [SCENARIO ...]

OMPL_BENCH is the anchor harness binary (it runs OMPL on the same scenario
files; see docs/performance.md for how it is built and matched). Scenarios
are names of files in scenarios/ (default: the six reference problems).
--max-neighbours is passed to our bench (default: its own, 64); above 64
our neighbour set is the whole radius set, like OMPL's (which has no cap).
"""
import argparse
import json
import os
import statistics as st
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(ROOT, "target", "release", "examples", "bench")
DEFAULT = ["multi-obstacle-3d", "planar-2d", "rendezvous-hold-point", "narrow-gap",
           "clutter-300", "scale-50k"]


def seeds(spec):
    out = []
    for part in spec.split(","):
        a, _, b = part.partition("-")
        out.extend(range(int(a), int(b or a) + 1))
    return out


def lines(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return [json.loads(l) for l in r.stdout.splitlines() if l.strip().startswith("{")]


def quart(v):
    v = sorted(v)
    if len(v) < 4:
        return st.median(v), v[0], v[-1]
    q = st.quantiles(v, n=4)
    return q[1], q[0], q[2]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ompl_bench")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--max-neighbours", type=int, default=None)
    ap.add_argument("scenarios", nargs="*", default=DEFAULT)
    # intermixed: scenarios may come after the options, as the usage shows
    a = ap.parse_intermixed_args()
    for name in a.scenarios:
        path = os.path.join(ROOT, "scenarios", name + ".json")
        extra = ["--yaw-only"] if name.startswith("planar") else []
        ours = [] if a.max_neighbours is None else ["--max-neighbours", str(a.max_neighbours)]
        ratio = {"screw": [], "decoupled": []}
        us = {"ompl": [], "screw": [], "decoupled": []}
        cost = {"ompl": {}, "screw": {}, "decoupled": {}}
        solved = {"ompl": {}, "screw": {}, "decoupled": {}}
        for _ in range(a.rounds):
            for s in seeds(a.seeds):
                o = lines([a.ompl_bench, path, "--seeds", str(s), "--mode", "iters",
                           "--nbr", "fixed"] + extra)[0]
                us["ompl"].append(o["us_per_iter"])
                cost["ompl"][s], solved["ompl"][s] = o["cost"], o["solved"]
                for r in lines([BENCH, "--scenario", name, "--seeds", str(s), "--index", "grid"] + ours):
                    k = r["steering"]
                    us[k].append(r["us_per_iter"])
                    ratio[k].append(o["us_per_iter"] / r["us_per_iter"])
                    cost[k][s], solved[k][s] = r["cost"], r["solved"]
                    cap = r["max_neighbours"]  # what our bench ran with
        row = {"scenario": name, "pairs": len(ratio["screw"]), "max_neighbours": cap}
        for k in us:
            row[k + "_us"] = round(st.median(us[k]), 2)
            c = [v for v in cost[k].values() if v is not None]
            row[k + "_cost"] = round(st.median(c), 2) if c else None
            row[k + "_solved"] = sum(1 for v in solved[k].values() if v)
        for k in ratio:
            m, lo, hi = quart(ratio[k])
            row[k + "_ratio"] = [round(m, 2), round(lo, 2), round(hi, 2)]
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    sys.exit(main())
