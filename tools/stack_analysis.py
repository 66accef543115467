"""Worst-case stack from GCC -fcallgraph-info=su files (.ci): the deepest call path, summing each
function's static frame. Calls to functions without stack data (libgcc, libm) are charged
EXTERNAL_ALLOWANCE bytes; an indirect call (task/handler function pointer) is charged the deepest
path of any function in the image, which is conservative. A call cycle means recursion, which the
house rules forbid: it is reported as an error."""
import re
from pathlib import Path

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
EXTERNAL_ALLOWANCE = 128


def load(obj_dir, linked=None):
    """linked: names of the functions in the image (nm); others are left out (--gc-sections)."""
    frames, edges = {}, {}
    for ci in Path(obj_dir).rglob("*.ci"):
        text = ci.read_text()
        for title, label in NODE.findall(text):
            m = re.search(r"(\d+) bytes", label)
            name = title.split(":")[-1].split(".")[0]
            if m and (linked is None or name in linked):
                frames[title] = int(m.group(1))
        for src, dst in EDGE.findall(text):
            edges.setdefault(src, set()).add(dst)
    # static functions are titled "file:name"; plain names resolve to a global definition
    return frames, edges


def worst_stack(obj_dir, roots=("main",), linked=None):
    frames, edges = load(obj_dir, linked)
    memo, onpath = {}, set()
    cycles = []

    def depth(fn, indirect_cap):
        if fn == "__indirect_call":
            return indirect_cap
        if fn not in frames:
            return EXTERNAL_ALLOWANCE
        if fn in memo:
            return memo[fn]
        if fn in onpath:
            cycles.append(fn)
            return 0
        onpath.add(fn)
        d = frames[fn] + max((depth(c, indirect_cap) for c in edges.get(fn, ())), default=0)
        onpath.discard(fn)
        memo[fn] = d
        return d

    # first pass: deepest path of any function without counting indirect calls
    cap = max((depth(f, 0) for f in frames), default=0)
    memo.clear()
    worst = max((depth(r, cap) for r in roots if r in frames), default=0)
    return worst, sorted(set(cycles))
