#!/usr/bin/env python3
"""Folds insnwin's `prof=1` output into instructions per function.

usage: profile.py ELF PLUGIN_OUTPUT [NM] [TOP]

Each `insnprof: 0xADDR N` line is a translation block and the instructions
it executed inside the windows; the block is charged to the function whose
symbol (from `NM -C -S`) contains ADDR. Prints the TOP functions with their
share of the windows' instructions.
"""
import bisect
import re
import subprocess
import sys


def main():
    elf, log = sys.argv[1], sys.argv[2]
    nm = sys.argv[3] if len(sys.argv) > 3 else "arm-none-eabi-nm"
    top = int(sys.argv[4]) if len(sys.argv) > 4 else 25
    syms = []
    out = subprocess.run([nm, "-C", "-S", "--defined-only", elf], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        p = line.split(None, 3)
        if len(p) == 4 and p[2] in "tTwW":
            syms.append((int(p[0], 16) & ~1, int(p[1], 16), p[3]))
    syms.sort()
    starts = [s[0] for s in syms]
    per = {}
    total = 0
    for line in open(log, encoding="utf-8", errors="replace"):
        m = re.match(r"insnprof: 0x([0-9a-f]+) (\d+)", line)
        if not m:
            continue
        addr, n = int(m.group(1), 16), int(m.group(2))
        total += n
        i = bisect.bisect_right(starts, addr) - 1
        name = "?"
        if i >= 0 and addr < syms[i][0] + max(syms[i][1], 1):
            name = syms[i][2]
        per[name] = per.get(name, 0) + n
    for name, n in sorted(per.items(), key=lambda kv: -kv[1])[:top]:
        print(f"{n:14} {100.0 * n / max(total, 1):6.2f}%  {name}")
    print(f"{total:14} 100.00%  (all blocks inside windows)")


if __name__ == "__main__":
    main()
