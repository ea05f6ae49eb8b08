#!/usr/bin/env bash
# CI step for the comparison example (examples/compare.rs): runs it on a small
# budget (3 seeds x 500 iterations, both steering modes) and checks the form of
# what it writes, not the numbers: the CSV header and row count, the SVGs are
# well-formed XML with drawn elements, and (when Chromium can be had) that the
# picture renders to a non-empty screenshot. About 1 min with a warm build
# cache (the release build of the example dominates; the run itself < 1 s).
set -euo pipefail
# shellcheck source=.ci/lib.sh
. "$(dirname "$0")/lib.sh" || exit 1

need python3 || die "compare: python3 cannot be installed; the CSV/SVG checks need it"

OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
SEEDS=3
cargo build --release --example compare
./target/release/examples/compare --seeds "$SEEDS" --iterations 500 \
    --csv "$OUT/runs.csv" --table "$OUT/table.md" --svg "$OUT/paths.svg" --cost-svg "$OUT/cost.svg" \
    > "$OUT/stdout.md" 2> "$OUT/stderr.txt"

python3 tools/ci/check_compare_output.py "$OUT" "$SEEDS"

# render check: the picture must draw something in a browser
CHROME=""
for c in chromium chromium-browser; do have "$c" && CHROME=$c && break; done
if [ -z "$CHROME" ] && apt_install chromium; then CHROME=chromium; fi
if [ -z "$CHROME" ]; then
    skip "chromium cannot be installed: SVG render check"
else
    mkdir -p "$OUT/profile"
    timeout 120 "$CHROME" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$OUT/profile" --screenshot="$OUT/paths.png" --window-size=2080,1110 \
        "file://$OUT/paths.svg" >/dev/null 2>&1 || true
    python3 tools/ci/check_png_ink.py "$OUT/paths.png"
fi
echo "compare: CSV, table and SVGs well formed"
