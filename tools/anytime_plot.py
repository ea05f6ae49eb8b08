#!/usr/bin/env python3
"""Median best cost against wall-clock time, one panel per scenario, from
JSON lines of `bench --anytime` and of OMPL's `ompl_anytime` (the same
shape: `scenario`, `planner`, `checkpoints_ms`, `cost_at`), as an SVG with
no dependencies. Usage: anytime_plot.py RUNS.jsonl OUT.svg (lines may carry
a leading tag word before the JSON, as the side-by-side script writes)."""
import json, statistics, sys
from collections import defaultdict
from math import log10

runs = defaultdict(list)
for line in open(sys.argv[1]):
    js = line[line.index('{'):]
    d = json.loads(js)
    runs[(d['scenario'], d['planner'])].append(d)
scenes = sorted({s for s, _ in runs}, key=['multi-obstacle-3d', 'narrow-gap', 'clutter-300'].index)
colours = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#ff7f0e']
planners = sorted({p for _, p in runs}, key=lambda p: (not p.startswith('dqrrt'), p))
W, H, M = 360, 300, 50
out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W * len(scenes)}" height="{H + 40 + 16 * len(planners)}" font-family="sans-serif" font-size="11">']
for k, sc in enumerate(scenes):
    x0 = k * W
    series = {}
    for p in planners:
        ds = runs.get((sc, p))
        if not ds:
            continue
        cps = ds[0]['checkpoints_ms']
        med = [statistics.median([d['cost_at'][i] if d['cost_at'][i] is not None else float('inf') for d in ds]) for i in range(len(cps))]
        series[p] = [(t, c) for t, c in zip(cps, med) if c != float('inf')]
    ys = [c for s in series.values() for _, c in s]
    lo, hi = min(ys), max(ys)
    pad = (hi - lo) * 0.05 or 1.0
    lo, hi = lo - pad, hi + pad
    tx = lambda t: x0 + M + (log10(t) - 1) / 2 * (W - M - 20)
    ty = lambda c: 30 + (hi - c) / (hi - lo) * (H - 70)
    out.append(f'<text x="{x0 + W / 2}" y="18" text-anchor="middle" font-size="13">{sc}</text>')
    out.append(f'<rect x="{x0 + M}" y="30" width="{W - M - 20}" height="{H - 70}" fill="none" stroke="#888"/>')
    for t in [10, 20, 50, 100, 200, 500, 1000]:
        out.append(f'<text x="{tx(t)}" y="{H - 25}" text-anchor="middle">{t}</text>')
    out.append(f'<text x="{x0 + W / 2}" y="{H - 10}" text-anchor="middle">wall-clock time (ms, log)</text>')
    for i in range(5):
        c = lo + (hi - lo) * i / 4
        out.append(f'<text x="{x0 + M - 4}" y="{ty(c) + 4}" text-anchor="end">{c:.0f}</text>')
    for j, p in enumerate(planners):
        pts = series.get(p)
        if pts:
            path = ' '.join(f'{tx(t):.1f},{ty(c):.1f}' for t, c in pts)
            out.append(f'<polyline points="{path}" fill="none" stroke="{colours[j % len(colours)]}" stroke-width="2"/>')
for j, p in enumerate(planners):
    y = H + 30 + 16 * j
    out.append(f'<line x1="20" y1="{y - 4}" x2="44" y2="{y - 4}" stroke="{colours[j % len(colours)]}" stroke-width="2"/><text x="50" y="{y}">{p}</text>')
out.append('</svg>')
open(sys.argv[2], 'w').write('\n'.join(out))
