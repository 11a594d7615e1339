#!/usr/bin/python3
"""stack-report.py - worst-case stack depth of a call tree, from GCC's
-fcallgraph-info=su output (one .ci file per object, VCG format: a node per
function with its frame size from -fstack-usage, an edge per call site).

Usage: stack-report.py [--max BYTES] [--elf ELF] [--call CALLER=CALLEE ...]
                       ROOT [ROOT ...] -- FILE.ci [FILE.ci ...]

For each ROOT (a function name; static functions may be written
"path/file.c:name") prints the deepest call chain and its total, e.g.

    ps_sim_step: 1234 bytes
      ps_sim_step                       96  src/sim.c:40
      rk_stage                         208  src/rk.c:12
      ...

The total is exact for what GCC knows: every frame is "static" (fixed size)
or "dynamic,bounded" (GCC's figure is then a reliable maximum, e.g. an
x86-64 call whose arguments are pushed; marked "(bounded)" in the chain),
and every callee is defined in the given objects. Anything else makes the
figure a lower bound and is listed under "unknown" (and the exit status is
1): a dynamic frame (alloca/VLA), an indirect call (function pointer),
recursion, or a callee without a .ci file (libgcc helpers: hand-written
assembly whose frames are small, listed by name so they can be checked).
--max fails (exit 1) when a total exceeds BYTES.

--elf ELF: frames of functions without a .ci file (libgcc's assembly
helpers) are read from their prologue in the image's disassembly
(push/vpush/sub sp before the first branch) and marked "(prologue)"; they
then no longer make the figure a lower bound.
--call CALLER=CALLEE[,CALLEE...]: resolve CALLER's indirect calls (a
function pointer whose possible targets are known, e.g. the RK stepper's
right-hand side) to these callees.
"""
import subprocess
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')
WHERE = re.compile(r'\\n([^\\]+:\d+:\d+)\\n')


def load(files):
    frames = {}   # title -> (bytes, kind, where)
    edges = {}    # title -> set of callee titles
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for m in NODE.finditer(text):
            title, label = m.group(1), m.group(2)
            fm = FRAME.search(label)
            if fm:
                wm = WHERE.search(label + "\\n")
                frames[title] = (int(fm.group(1)), fm.group(2), wm.group(1) if wm else "?")
        for m in EDGE.finditer(text):
            edges.setdefault(m.group(1), set()).add(m.group(2))
    return frames, edges


PUSH = re.compile(r'\t(push|stmdb)(\.w)?\t(sp!, )?\{([^}]*)\}')
VPUSH = re.compile(r'\tvpush\t\{([^}]*)\}')
SUBSP = re.compile(r'\tsub(\.w|w)?\tsp, (sp, )?#(\d+)')


def reg_count(regs):
    n = 0
    for part in regs.split(","):
        part = part.strip()
        m = re.match(r'([a-z]+)(\d+)-[a-z]+(\d+)', part)
        n += int(m.group(3)) - int(m.group(2)) + 1 if m else 1
    return n


def prologue_frame(elf, name):
    """Bytes a function pushes before its first branch, from objdump."""
    try:
        text = subprocess.run(["arm-none-eabi-objdump", "-d", "--disassemble=" + name, elf],
                              capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    body = text.split("<%s>:" % name, 1)
    if len(body) < 2:
        return None
    size = 0
    for line in body[1].splitlines():
        m = PUSH.search(line)
        if m:
            size += 4 * reg_count(m.group(4))
            continue
        m = VPUSH.search(line)
        if m:
            width = 8 if "d" in m.group(1) else 4
            size += width * reg_count(m.group(1))
            continue
        m = SUBSP.search(line)
        if m:
            size += int(m.group(3))
            continue
        if re.search(r'\t(b|bl|bx|blx|cbz|cbnz|b\.w|b[a-z][a-z](\.[nw])?)\t', line):
            break
    return size


def worst(root, frames, edges):
    """(total, chain, unknown) of the deepest path from root."""
    memo = {}
    unknown = set()

    def visit(fn, stack):
        if fn in stack:
            unknown.add("recursion: " + " -> ".join(stack[stack.index(fn):] + [fn]))
            return 0, []
        if fn in memo:
            return memo[fn]
        if fn == "__indirect_call":
            unknown.add("indirect call from " + stack[-1])
            return 0, []
        if fn not in frames:
            unknown.add("no frame information: " + fn)
            return 0, [(fn, 0, "?")]
        size, kind, where = frames[fn]
        if kind == "dynamic,bounded":
            where += " (bounded)"
        elif kind != "static":
            unknown.add("%s frame (%s): %s" % (kind, where, fn))
        best = (0, [])
        for callee in sorted(edges.get(fn, ())):
            sub = visit(callee, stack + [fn])
            if sub[0] > best[0] or not best[1]:
                best = sub
        result = (size + best[0], [(fn, size, where)] + best[1])
        memo[fn] = result
        return result

    total, chain = visit(root, [])
    return total, chain, sorted(unknown)


def main(argv):
    limit = None
    elf = None
    calls = []
    while len(argv) >= 2 and argv[0] in ("--max", "--elf", "--call"):
        if argv[0] == "--max":
            limit = int(argv[1])
        elif argv[0] == "--elf":
            elf = argv[1]
        else:
            calls.append(argv[1])
        argv = argv[2:]
    if "--" not in argv:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    sep = argv.index("--")
    roots, files = argv[:sep], argv[sep + 1:]
    if not roots or not files:
        print("stack-report: need ROOT ... -- FILE.ci ...", file=sys.stderr)
        return 2
    frames, edges = load(files)
    for spec in calls:
        caller, _, callees = spec.partition("=")
        targets = edges.setdefault(caller, set())
        targets.discard("__indirect_call")
        targets.update(c for c in callees.split(",") if c)
    if elf:
        for callees in list(edges.values()):
            for fn in callees:
                if fn not in frames and fn != "__indirect_call":
                    size = prologue_frame(elf, fn)
                    if size is not None:
                        frames[fn] = (size, "static", "(prologue)")
    status = 0
    for root in roots:
        if root not in frames:
            print("%s: not found in the call graph" % root)
            status = 1
            continue
        total, chain, unknown = worst(root, frames, edges)
        print("%s: %d bytes%s" % (root, total, " (lower bound)" if unknown else ""))
        for fn, size, where in chain:
            print("  %-44s %6d  %s" % (fn.split(":")[-1], size, where))
        for u in unknown:
            print("  unknown: " + u)
        if unknown:
            status = 1
        if limit is not None and total > limit:
            print("  over the limit of %d bytes" % limit)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
