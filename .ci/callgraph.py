#!/usr/bin/env python3
"""Call-graph check of an x86_64 binary's disassembly (objdump -d -C).

Usage: callgraph.py DISASSEMBLY [--roots REGEX] [--stack ROOT...] [--stack-sizes FILE]

Roots are the `recursion::<entry>_<f32|f64>` wrappers of tests/recursion.rs,
or the functions whose names match REGEX (e.g. `^dqrrt_` for the C API's
exports in a C program that calls them all).
From them it follows every direct call and every jump into another function
(tail calls), and
  1. fails (exit 1) on any cycle in the reachable call graph (recursion,
     direct or mutual), printing the cycle;
  2. fails on any indirect call (`call *...`) in the reachable graph, since
     its target is unknown to this check (the library dispatches statically);
  3. with --stack, prints for each named root the worst stack use of one
     call: the largest sum, over a call chain, of each function's frame
     (return address + pushes + `sub $n,%rsp`, stack probes included; every
     push and every sub counted, so shrink-wrapped or multi-path prologues are
     over-, never under-counted). With --stack-sizes, frame sizes come from
     `llvm-readobj --stack-sizes` output (nightly `-Z emit-stack-sizes`)
     where it has them, else from the disassembly.
Functions are nodes by address: two instantiations of one generic share a
demangled name but not an address.
"""

import re
import sys
from collections import defaultdict

HEAD = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSN = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")
TARGET = re.compile(r"^([0-9a-f]+) <(.+)>")
ROOT = re.compile(r"^recursion::(new|step|run|reset|path|dense|math|fly)(_grid)?_f(32|64)$")
ROOTS_EXPECTED = 20
# libc primitives the compiler calls for large copies (through the GOT or the
# PLT): leaves, not recursive; their stack use is taken as LIBC_FRAME bytes.
LIBC = {"memcpy", "memmove", "memset", "memcmp", "bcmp"}
LIBC_FRAME = 128
EXTERN = re.compile(r"<(\w+)@(?:GLIBC[^>]*|plt)>")
# The panic entry points: sinks (the panic runtime is the user's: in firmware
# the `#[panic_handler]`), listed as panic paths.
PANIC = re.compile(r"^core::(panicking::|option::.*fail|result::.*fail|slice::.*fail)")
LOAD = re.compile(r"^0x[0-9a-f]+\(%rip\),(%\w+)\s+#.*" + EXTERN.pattern)
# x86-64 sub-register names -> the 64-bit register they are part of
_LEGACY = {"ax": "rax", "bx": "rbx", "cx": "rcx", "dx": "rdx", "si": "rsi",
           "di": "rdi", "bp": "rbp", "sp": "rsp"}


def place(operand):
    """Where an operand lives: its 64-bit register (`%r14d` -> `%r14`), or
    the memory operand's text (a stack slot such as `0x8(%rsp)`)."""
    r = operand.strip()
    if not r.startswith("%"):
        return r or None
    r = r[1:]
    m = re.match(r"^(r(?:8|9|1[0-5]))[dwb]?$", r)
    if m:
        return "%" + m.group(1)
    for k, v in _LEGACY.items():
        if r in (v, "e" + k, k, k[0] + "l", k + "l", k[0] + "h"):
            return "%" + v
    return "%" + r


def parse(path):
    funcs = {}  # addr -> dict(name, insns)
    cur = None
    with open(path, errors="replace") as f:
        for line in f:
            m = HEAD.match(line)
            if m:
                cur = int(m.group(1), 16)
                funcs[cur] = {"name": m.group(2), "insns": []}
                continue
            m = INSN.match(line)
            if m and cur is not None:
                funcs[cur]["insns"].append((int(m.group(1), 16), m.group(2), m.group(3)))
    return funcs


def build(funcs):
    starts = sorted(funcs)
    import bisect

    def owner(addr):
        i = bisect.bisect_right(starts, addr) - 1
        return starts[i] if i >= 0 else None

    edges = defaultdict(set)
    indirect = defaultdict(list)
    frame = {}
    dynamic = set()
    for a, fn in funcs.items():
        pushes, subs, probe = 0, 0, 0
        r11_from_rsp = False
        # register or stack slot -> libc symbol loaded from the GOT, and
        # its copies (`mov %r14,%rbp`; debug builds spill it: `mov
        # %rax,(%rsp)` ... `mov (%rsp),%rax`); any other write forgets it
        loaded = {}
        for (at, op, args) in fn["insns"]:
            dst = place(args.rsplit(",", 1)[-1]) if "," in args else None
            m = LOAD.match(args) if op == "mov" else None
            src = place(args.split(",", 1)[0]) if op == "mov" and "," in args else None
            if m:
                loaded[place(m.group(1))] = m.group(2)
            elif src in loaded and dst:
                loaded[dst] = loaded[src]
            elif dst in loaded:
                del loaded[dst]
            if op.startswith("call") or op.startswith("j"):
                if args.startswith("*"):
                    x = EXTERN.search(args)
                    if not x and place(args[1:]) in loaded:
                        x = re.match(r"(\w+)", loaded[place(args[1:])])
                    if x and x.group(1) in LIBC:
                        edges[a].add(("libc", x.group(1)))
                    elif op.startswith("call"):
                        indirect[a].append((at, op + " " + args))
                    # other `jmp *...` are jump tables inside the function
                    continue
                m = TARGET.match(args)
                if not m:
                    continue
                x = EXTERN.search(args)
                if x and x.group(1) in LIBC:
                    edges[a].add(("libc", x.group(1)))
                    continue
                t = int(m.group(1), 16)
                o = owner(t)
                if o is None:
                    continue
                if o != a:
                    edges[a].add(o)
                elif op.startswith("call"):
                    edges[a].add(a)  # a call into itself: recursion
            elif op == "push":
                pushes += 1
            elif op == "sub" and args.endswith(",%rsp"):
                m = re.match(r"^\$0x([0-9a-f]+),%rsp$", args)
                if m:
                    subs += int(m.group(1), 16)
                else:
                    dynamic.add(a)
            elif op == "mov" and args == "%rsp,%r11":
                r11_from_rsp = True
            elif op == "sub" and args.endswith(",%r11") and r11_from_rsp:
                m = re.match(r"^\$0x([0-9a-f]+),%r11$", args)
                if m:
                    probe += int(m.group(1), 16)
                    r11_from_rsp = False
        # a probe loop's `sub $0x1000,%rsp` steps are part of the probed amount
        if probe:
            subs = probe + sum(
                int(m.group(1), 16)
                for (_, op, args) in fn["insns"]
                if op == "sub"
                for m in [re.match(r"^\$0x([0-9a-f]+),%rsp$", args)]
                if m and int(m.group(1), 16) != 0x1000
            )
        frame[a] = 8 + 8 * pushes + subs
    return edges, indirect, frame, dynamic


def reachable(edges, roots, sinks=frozenset()):
    seen, todo = set(roots), list(roots)
    while todo:
        n = todo.pop()
        if n in sinks:
            continue
        for m in edges.get(n, ()):
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return seen


def sccs(nodes, edges):
    """Iterative Tarjan: the strongly connected components of the subgraph."""
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = 0
    for s in nodes:
        if s in index:
            continue
        work = [(s, iter(sorted(edges.get(s, set()) & nodes, key=str)))]
        index[s] = low[s] = counter
        counter += 1
        stack.append(s)
        on.add(s)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(edges.get(w, set()) & nodes, key=str))))
                    advanced = True
                    break
                elif w in on:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                out.append(comp)
    return out


def worst_stack(root, nodes, edges, frame):
    """Longest frame-weighted path from root in the (acyclic) graph."""
    best, via = {}, {}
    order, seen, work = [], set(), [(root, False)]
    while work:
        n, done = work.pop()
        if done:
            order.append(n)
            continue
        if n in seen:
            continue
        seen.add(n)
        work.append((n, True))
        for m in edges.get(n, ()):
            if m in nodes and m not in seen:
                work.append((m, False))
    for n in order:  # post-order: callees first
        kids = [m for m in edges.get(n, ()) if m in nodes]
        k = max(kids, key=lambda m: best[m], default=None)
        best[n] = frame[n] + (best[k] if k is not None else 0)
        via[n] = k
    chain, n = [], root
    while n is not None:
        chain.append(n)
        n = via[n]
    return best[root], chain


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    funcs = parse(argv[1])
    stack_roots, sizes_file, root_re = [], None, None
    i = 2
    while i < len(argv):
        if argv[i] == "--stack":
            i += 1
            while i < len(argv) and not argv[i].startswith("--"):
                stack_roots.append(argv[i])
                i += 1
        elif argv[i] == "--roots":
            root_re = re.compile(argv[i + 1])
            i += 2
        elif argv[i] == "--stack-sizes":
            sizes_file = argv[i + 1]
            i += 2
        else:
            print(f"unknown argument {argv[i]}")
            return 2
    edges, indirect, frame, dynamic = build(funcs)
    if sizes_file:
        by_name = defaultdict(list)
        for a, fn in funcs.items():
            by_name[fn["name"]].append(a)
        text = open(sizes_file, errors="replace").read()
        for m in re.finditer(r"Functions: \[(.*?)\]\s*Size: (0x[0-9a-f]+|\d+)", text, re.S):
            size = int(m.group(2), 0)
            for name in m.group(1).split(","):
                for a in by_name.get(name.strip(), []):
                    frame[a] = max(size + 8, 8)  # + return address
    pattern = root_re or ROOT
    roots = [a for a, fn in funcs.items() if pattern.search(fn["name"])]
    if root_re is not None and not roots:
        print(f"callgraph: no function matches {root_re.pattern}")
        return 1
    if root_re is None and len(roots) < ROOTS_EXPECTED:
        print(f"callgraph: expected {ROOTS_EXPECTED} wrapper roots, found {len(roots)}: is this the recursion test binary?")
        return 1
    sinks = {a for a, fn in funcs.items() if PANIC.match(fn["name"])}
    for a in sinks:
        edges[a] = set()
    for a in list(edges):
        for m in edges[a]:
            if isinstance(m, tuple):
                frame[m] = LIBC_FRAME
    nodes = reachable(edges, roots, sinks)

    def name(a):
        return "libc " + a[1] if isinstance(a, tuple) else funcs[a]["name"]

    print(f"callgraph: {len(funcs)} functions in the binary, {len(nodes)} reachable from {len(roots)} entry points")
    bad = 0
    for comp in sccs(nodes, {k: {m for m in v} for k, v in edges.items()}):
        if len(comp) > 1 or comp[0] in edges.get(comp[0], ()):
            bad += 1
            print("RECURSION: cycle through " + " -> ".join(name(a) for a in comp))
    for a in sorted((n for n in nodes if not isinstance(n, tuple) and n not in sinks)):
        for at, insn in indirect.get(a, []):
            bad += 1
            print(f"INDIRECT CALL (target unknown) in {name(a)} at {at:x}: {insn}")
    if bad:
        print(f"callgraph: FAILED ({bad} problems)")
        return 1
    print("callgraph: no recursion, no indirect call")
    for a in sorted(n for n in nodes if not isinstance(n, tuple)):
        for m in sorted((m for m in edges.get(a, ()) if m in sinks), key=str):
            print(f"panic path: {name(a)} -> {name(m)}")
    for r in stack_roots:
        for a in [a for a in roots if name(a) == r]:
            if any(n in dynamic for n in reachable(edges, [a], sinks)):
                print(f"stack {r}: a reachable function adjusts %rsp by a register: no static bound")
                return 1
            total, chain = worst_stack(a, nodes, edges, frame)
            print(f"stack {r}: worst {total} bytes, depth {len(chain)}")
            for n in chain:
                print(f"    {frame[n]:6d}  {name(n)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
