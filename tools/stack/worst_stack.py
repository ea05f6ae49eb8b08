#!/usr/bin/env python3
"""Worst-case stack use of functions in a bare-metal ELF, from the
`.stack_sizes` section (rustc nightly `-Z emit-stack-sizes`) and the call
graph in the disassembly.

usage: worst_stack.py [--prefix arm-none-eabi-] [--chain] [--exclude NAME]... ELF ROOT [ROOT...]

ROOT is matched against demangled function names: a name equal to ROOT, or
starting with ROOT followed by "::h" (the legacy hash suffix), or, when
neither exists, containing ROOT. For each root it prints

    stack ROOT BYTES

and with --chain the call chain that reaches the worst case (frame of each
function). worst(f) = frame(f) + max over callees worst(callee). Edges are
direct calls and direct branches into another function (tail calls, counted
as calls: that can only over-estimate). The script FAILS (exit status 1)
when the bound is not sound: an indirect call or branch reachable from a
root, recursion, or a reachable function without a frame size (assembly is
listed by name with `--asm NAME=BYTES`). Handles ARM/Thumb and SPARC.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def stack_sizes(elf, objcopy):
    """{address: frame bytes} from .stack_sizes ((addr, ULEB128 size) pairs)."""
    with open(elf, "rb") as f:
        ident = f.read(6)
    ptr = 4 if ident[4] == 1 else 8
    endian = "little" if ident[5] == 1 else "big"
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "ss.bin")
        subprocess.run(
            [objcopy, "--dump-section", ".stack_sizes=" + out, elf, os.path.join(d, "junk")],
            check=True,
            capture_output=True,
        )
        data = open(out, "rb").read()
    sizes, i = {}, 0
    while i < len(data):
        addr = int.from_bytes(data[i : i + ptr], endian)
        i += ptr
        size = shift = 0
        while True:
            b = data[i]
            i += 1
            size |= (b & 0x7F) << shift
            shift += 7
            if b < 0x80:
                break
        sizes[addr & ~1] = max(size, sizes.get(addr & ~1, 0))
    return sizes


FUNC = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSN = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
TARGET = re.compile(r"\b([0-9a-f]+) <([^>]+)>")


def parse(elf, objdump):
    """Functions {addr: name}, edges {addr: set(addr)}, indirect {addr: [insn]}."""
    text = subprocess.run(
        [objdump, "-d", "-C", "--no-show-raw-insn", elf], capture_output=True, text=True, check=True
    ).stdout
    names, body = {}, {}
    cur = None
    for line in text.splitlines():
        m = FUNC.match(line)
        if m:
            cur = int(m.group(1), 16)
            names[cur] = m.group(2)
            body[cur] = []
            continue
        m = INSN.match(line)
        if m and cur is not None:
            body[cur].append((m.group(2), m.group(3)))
    starts = sorted(names)
    end = {a: (starts[i + 1] if i + 1 < len(starts) else 1 << 64) for i, a in enumerate(starts)}
    edges, indirect = {}, {}
    for f, insns in body.items():
        out, ind = set(), []
        for k, (mnem, ops) in enumerate(insns):
            m = mnem.split(".")[0]
            t = TARGET.search(ops)
            # direct calls and branches into another function's first insn
            if t:
                dst = int(t.group(1), 16)
                if dst != f and dst in names and (m.startswith("b") or m == "call" or m.startswith("cb")):
                    out.add(dst)
                continue
            # ARM/Thumb indirect: blx rN; bx rN (not lr); writes to pc other than pop
            if m == "blx" or (m == "bx" and ops.split()[0] != "lr"):
                ind.append(f"{mnem} {ops}")
            elif m in ("mov", "ldr", "add") and ops.split(",")[0].strip() == "pc":
                if not (m == "ldr" and jump_table(insns, k, f, end[f])):
                    ind.append(f"{mnem} {ops}")
            elif m.startswith("tb") and "[pc" in ops.replace(" ", ""):
                pass  # tbb/tbh: a jump table inside the function
            # SPARC indirect: call %reg, jmpl other than ret/retl
            elif m == "call" and "%" in ops:
                ind.append(f"{mnem} {ops}")
            elif m == "jmp" or m == "jmpl":
                o = ops.replace(" ", "")
                if not (o.startswith("%i7+8") or o.startswith("%o7+8")):
                    ind.append(f"{mnem} {ops}")
        edges[f] = out
        if ind:
            indirect[f] = ind
    return names, edges, indirect


def jump_table(insns, k, lo, hi):
    """ARM-state switch: `ldr pc, [rT, rI, lsl #2]` followed by `.word`
    entries that all point inside the function: a local jump, not a call."""
    words = []
    for mnem, ops in insns[k + 1 :]:
        if mnem != ".word":
            break
        words.append(int(ops.split()[0], 16))
    return bool(words) and all(lo <= w < hi for w in words)


def find(names, root):
    exact = [a for a, n in names.items() if n == root or n.startswith(root + "::h")]
    if exact:
        return exact
    return [a for a, n in names.items() if root in n]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--prefix", default="arm-none-eabi-")
    ap.add_argument("--chain", action="store_true")
    ap.add_argument("--asm", action="append", default=[], help="NAME=BYTES for a function written in assembly")
    ap.add_argument(
        "--exclude",
        action="append",
        default=[],
        help="do not follow calls into functions whose name starts with this (reported)",
    )
    ap.add_argument("elf")
    ap.add_argument("roots", nargs="+")
    a = ap.parse_args()
    sizes = stack_sizes(a.elf, a.prefix + "objcopy")
    names, edges, indirect = parse(a.elf, a.prefix + "objdump")
    asm = {}
    for kv in a.asm:
        k, v = kv.split("=")
        asm[k] = int(v)

    excluded = {f for f, n in names.items() if any(n.startswith(x) for x in a.exclude)}
    for f in edges:
        edges[f] = {c for c in edges[f] if c not in excluded}
    problems = []
    worst, via = {}, {}

    def frame(f):
        if f in sizes:
            return sizes[f]
        if names[f] in asm:
            return asm[names[f]]
        problems.append(f"no frame size for {names[f]} at {f:#x}")
        return 0

    def solve(root):
        # iterative DFS with an explicit stack (no recursion here either)
        state = {}
        stack = [(root, iter(sorted(edges.get(root, ()))))]
        state[root] = "open"
        while stack:
            f, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                stack.pop()
                best, arg = 0, None
                for c in edges.get(f, ()):
                    if worst.get(c, 0) > best:
                        best, arg = worst[c], c
                worst[f] = frame(f) + best
                via[f] = arg
                if f in indirect:
                    problems.append(f"indirect call in {names[f]}: " + "; ".join(indirect[f][:3]))
                state[f] = "done"
                continue
            s = state.get(nxt)
            if s == "open":
                problems.append(f"recursion: {names[f]} -> {names[nxt]}")
            elif s is None and nxt not in worst:
                state[nxt] = "open"
                stack.append((nxt, iter(sorted(edges.get(nxt, ())))))

    status = 0
    for r in a.roots:
        hits = find(names, r)
        if len(hits) != 1:
            print(f"error: root {r!r} matches {len(hits)} functions: " + ", ".join(names[h] for h in hits[:5]))
            status = 1
            continue
        f = hits[0]
        problems.clear()
        worst.clear()
        via.clear()
        solve(f)
        print(f"stack {r} {worst[f]}")
        if a.chain:
            c = f
            while c is not None:
                print(f"    {frame(c):6}  {names[c]}")
                c = via.get(c)
        for p in sorted(set(problems)):
            print(f"error: {r}: {p}")
            status = 1
    if excluded:
        print("note: calls not followed into: " + ", ".join(sorted({names[f] for f in excluded})))
    return status


if __name__ == "__main__":
    sys.exit(main())
