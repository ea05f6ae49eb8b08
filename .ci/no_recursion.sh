#!/usr/bin/env bash
# No-recursion check and x86_64 stack bound of one planning step (method in
# docs/robustness.md). Builds tests/recursion.rs (every public entry point,
# f32 and f64, behind #[inline(never)] wrappers) twice, non-PIE so that calls
# are direct: at opt-level 0 (no inlining, no tail-call elimination: the call
# graph is the source's) and in release (what ships). On both it disassembles
# the binary and .ci/callgraph.py fails on any cycle or indirect call reachable
# from the wrappers; on the release binary it prints the worst stack use of
# `step`. Needs stable Rust, binutils (objdump) and python3. About 3-5 min on
# 2 cores (two builds of the test with its dev-dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
have() { command -v "$1" >/dev/null 2>&1; }

need_pkg() { # command package
    have "$1" && return 0
    if [ -z "${APT_UPDATED:-}" ]; then apt-get update -qq >/dev/null 2>&1 || true; export APT_UPDATED=1; fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$2" >/dev/null 2>&1 || true
    have "$1"
}
if ! need_pkg objdump binutils; then echo "SKIP: no objdump (binutils): no-recursion check and stack bound NOT RUN"; exit 0; fi
if ! need_pkg python3 python3; then echo "SKIP: no python3: no-recursion check and stack bound NOT RUN"; exit 0; fi

export RUSTFLAGS="-C relocation-model=static"
export CARGO_TARGET_DIR=target/callgraph
out=$CARGO_TARGET_DIR
mkdir -p "$out"

exe_of() { # cargo args... -> path of the test executable
    cargo test "$@" --test recursion --no-run --message-format=json 2>/dev/null |
        python3 -c 'import sys, json
for l in sys.stdin:
    try: m = json.loads(l)
    except ValueError: continue
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "recursion":
        print(m["executable"])'
}

for mode in debug release; do
    flag=(); [ "$mode" = release ] && flag=(--release)
    cargo test "${flag[@]}" --test recursion --no-run -q
    exe=$(exe_of "${flag[@]}")
    [ -x "$exe" ] || { echo "no-recursion: could not find the $mode test binary"; exit 1; }
    "$exe" -q >/dev/null # the wrappers run: a solved plan through each
    objdump -d -C --no-show-raw-insn "$exe" > "$out/$mode.dis"
    echo "--- call graph, $mode build ($exe)"
    if [ "$mode" = release ]; then
        python3 .ci/callgraph.py "$out/$mode.dis" --stack recursion::step_f32 recursion::step_f64 | tee "$out/stack.txt" | grep -v '^panic path' 
        echo "($(grep -c '^panic path' "$out/stack.txt" || true) panic-path call sites, listed in $out/stack.txt)"
    else
        python3 .ci/callgraph.py "$out/$mode.dis" | grep -v '^panic path'
    fi
done
echo "no-recursion: OK"
