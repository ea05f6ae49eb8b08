#!/usr/bin/env bash
# CI step for the comparison example (examples/compare.rs): runs it on a small
# budget (3 seeds x 500 iterations, both steering modes) and checks the form of
# what it writes, not the numbers: the CSV header and row count, the SVGs are
# well-formed XML with drawn elements, and (when Chromium can be had) that the
# picture renders to a non-empty screenshot. About 1 min with a warm build
# cache (the release build of the example dominates; the run itself < 1 s).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

skip() { echo "SKIP: $*"; }
if ! declare -F apt_install >/dev/null; then
    apt_install() {
        local missing=()
        for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
        [ ${#missing[@]} -eq 0 ] && return 0
        apt-get update -qq >/dev/null 2>&1 || true
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null 2>&1
    }
fi

command -v python3 >/dev/null 2>&1 || apt_install python3 || true
if ! command -v python3 >/dev/null 2>&1; then
    echo "compare: python3 cannot be installed; the CSV/SVG checks need it"
    exit 1
fi

OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
SEEDS=3
cargo build --release --example compare
./target/release/examples/compare --seeds "$SEEDS" --iterations 500 \
    --csv "$OUT/runs.csv" --table "$OUT/table.md" --svg "$OUT/paths.svg" --cost-svg "$OUT/cost.svg" \
    > "$OUT/stdout.md" 2> "$OUT/stderr.txt"

python3 - "$OUT" "$SEEDS" <<'PY'
import csv, sys, xml.etree.ElementTree as ET
out, seeds = sys.argv[1], int(sys.argv[2])
header = ("scenario,steering,seed,iterations,solved,nodes,first_solution_iteration,first_solution_ms,"
          "wall_ms,us_per_iteration,cost,path_poses,translation_length_m,chord_length_m,rotation_angle_rad,"
          "direct_rotation_rad,excess_rotation_rad,linear_turn_sum_rad,linear_turn_max_rad,"
          "linear_turn_total_rad,body_turn_total_rad,angular_turn_sum_rad,angular_turn_max_rad,screw_axis_angle_mean_rad,"
          "screw_axis_distance_mean_m,screw_axis_pairs,min_clearance_m").split(",")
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
PY

# render check: the picture must draw something in a browser
CHROME=""
for c in chromium chromium-browser; do command -v "$c" >/dev/null 2>&1 && CHROME=$c && break; done
if [ -z "$CHROME" ] && apt_install chromium; then CHROME=chromium; fi
if [ -z "$CHROME" ]; then
    skip "chromium cannot be installed: SVG render check"
else
    mkdir -p "$OUT/profile"
    timeout 120 "$CHROME" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$OUT/profile" --screenshot="$OUT/paths.png" --window-size=2080,1110 \
        "file://$OUT/paths.svg" >/dev/null 2>&1 || true
    python3 - "$OUT/paths.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "no PNG screenshot"
# decode the PNG (8-bit RGB/RGBA, no interlace) and count non-white pixels
pos, idat, w, h, ch = 8, b"", 0, 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    chunk = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, colour = struct.unpack(">IIBB", chunk[:10])
        ch = {2: 3, 6: 4}[colour]
        assert depth == 8
    elif kind == b"IDAT":
        idat += chunk
    pos += 12 + n
raw, stride = zlib.decompress(idat), w * ch
prev, ink = bytearray(stride), 0
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - ch] if i >= ch else 0
        b, c = prev[i], prev[i - ch] if i >= ch else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    ink += sum(1 for x in range(0, stride, ch) if min(line[x:x + 3]) < 200)
    prev = line
frac = ink / (w * h)
print(f"render: {w}x{h} screenshot, {100 * frac:.1f}% of pixels drawn")
assert frac > 0.05, "the SVG rendered (nearly) empty"
PY
fi
echo "compare: CSV, table and SVGs well formed"
