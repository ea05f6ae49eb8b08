#!/usr/bin/env python3
"""Checks the form of what examples/compare.rs writes (for .ci/compare.sh).

usage: check_compare_output.py OUT_DIR SEEDS

OUT_DIR holds runs.csv, table.md, stdout.md, paths.svg and cost.svg of one
`compare --seeds SEEDS --iterations 500` run. Checks the form, not the
numbers: the CSV header and one row per seed and steering mode, the table
equal to what the example printed, the SVGs well-formed XML with at least
the drawn elements and labels each picture needs. Exits non-zero (an
AssertionError naming what differs) on the first check that fails.
"""
import csv, sys, xml.etree.ElementTree as ET
out, seeds = sys.argv[1], int(sys.argv[2])
header = ("scenario,steering,seed,iterations,solved,nodes,first_solution_iteration,first_solution_ms,"
          "wall_ms,us_per_iteration,cost,path_poses,translation_length_m,chord_length_m,rotation_angle_rad,"
          "direct_rotation_rad,excess_rotation_rad,linear_turn_sum_rad,linear_turn_max_rad,"
          "linear_turn_total_rad,body_turn_total_rad,angular_turn_sum_rad,angular_turn_max_rad,screw_axis_angle_mean_rad,"
          "screw_axis_distance_mean_m,screw_axis_pairs,min_clearance_m,motion_cost").split(",")
rows = list(csv.reader(open(f"{out}/runs.csv")))
assert rows and rows[0] == header, f"CSV header differs: {rows[:1]}"
body = rows[1:]
assert len(body) == 2 * seeds, f"CSV has {len(body)} rows, expected {2 * seeds}"
assert all(len(r) == len(header) for r in body), "a CSV row has the wrong number of fields"
assert sorted({r[1] for r in body}) == ["decoupled", "screw"], "CSV steering column"
assert all(r[3] == "500" for r in body), "CSV iterations column"
print(f"CSV: header ok, {len(body)} rows")
table = open(f"{out}/table.md").read()
assert table == open(f"{out}/stdout.md").read() and "| measure |" in table, "table"

def svg(name, need):
    root = ET.parse(f"{out}/{name}").getroot()  # raises on malformed XML
    assert root.tag.endswith("svg"), f"{name}: root is {root.tag}"
    count = {}
    for e in root.iter():
        t = e.tag.split("}")[-1]
        count[t] = count.get(t, 0) + 1
    for t, n in need.items():
        assert count.get(t, 0) >= n, f"{name}: {count.get(t, 0)} <{t}> elements, expected >= {n}"
    texts = [e.text or "" for e in root.iter() if e.tag.split("}")[-1] == "text"]
    print(f"{name}: well-formed, elements {dict(sorted(count.items()))}")
    return texts

# paths: 2 modes x 4 views, 30 zones each as a filled polygon
t = svg("paths.svg", {"polyline": 8, "polygon": 2 * 4 * 30, "text": 20, "circle": 8})
assert sum("oblique view" in x for x in t) == 2 and any("x (m)" in x for x in t), "paths.svg labels"
t = svg("cost.svg", {"polyline": 2, "text": 5})
assert any("iteration" in x for x in t) and any("median" in x for x in t), "cost.svg labels"
