#!/usr/bin/env python3
"""Compares measured embedded figures with the recorded ones (for .ci/embedded.sh).

usage: compare_figures.py EXPECTED CURRENT SAME_TOOLCHAINS SKIPPED

EXPECTED is a recorded .ci/expected/embedded-<kind>.txt, CURRENT the same
kind's figures of this run, both "key value" lines ("#" comments and blank
lines ignored; `toolchain.*` keys are not compared). SAME_TOOLCHAINS is 1
when the run's stable and nightly toolchains are the recorded ones: then
growth over 1 % fails and any other difference is a loud WARN; otherwise
any difference within 5 % is a WARN. SKIPPED is 1 when some embedded work
was skipped (its tools could not be had): a recorded figure not measured is
then a SKIP line, not a failure. A measured figure that is not recorded
fails. Prints one line per difference and exits 1 if any failed.
"""
import sys
def load(p):
    d = {}
    for line in open(p):
        if line.startswith("#") or not line.strip():
            continue
        k, _, v = line.rstrip("\n").partition(" ")
        d[k] = v
    return d
exp, cur = load(sys.argv[1]), load(sys.argv[2])
exact, skipped = sys.argv[3] == "1", sys.argv[4] == "1"
bad = 0
for k, v in exp.items():
    if k.startswith("toolchain."):
        continue
    if k not in cur:
        print(("SKIP" if skipped else "FAIL") + f": {k} not measured (expected {v})")
        bad += 0 if skipped else 1
        continue
    c = cur[k]
    if c == v:
        continue
    try:
        rel = abs(float(c) - float(v)) / max(abs(float(v)), 1.0)
    except ValueError:
        rel = 1.0
    # growth is a reviewed change: on the recorded toolchains growth over
    # 1 % fails (re-bless with --bless in the change that causes it); any
    # other difference is a loud warning; other toolchains: 5 % either way
    try:
        grew = float(c) > float(v)
    except ValueError:
        grew = True
    if (not exact and rel <= 0.05) or (exact and (not grew or rel <= 0.01)):
        print(f"WARN: {k} {c} (recorded {v}, {100 * rel:+.3f} %): re-bless with --bless in a reviewed change")
        continue
    print(f"FAIL: {k} {c} (recorded {v})")
    bad += 1
for k in cur:
    if k not in exp and not k.startswith("toolchain."):
        print(f"FAIL: {k} {cur[k]} is not recorded (run with --bless)")
        bad += 1
print(f"   {len(exp)} recorded, {bad} differ")
sys.exit(1 if bad else 0)
