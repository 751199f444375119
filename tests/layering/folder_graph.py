#!/usr/bin/env python3
"""The folder graph of runtime/ and hal/ from their #include lines, and its cycles.

A folder depends on another when one of its files includes a file of the other ("runtime/core/x.h"
from runtime/sched/ makes runtime/sched depend on runtime/core). The layering is sound when this
graph has no cycle: every folder can be built and understood from the folders below it.

  folder_graph.py             check: exit 1 listing every cycle with an include line of each edge
  folder_graph.py --dot       the graph in Graphviz dot
"""

import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TREES = ("runtime", "hal")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def scan():
    """edges[(a, b)] = first 'file:line' where folder a includes a file of folder b."""
    edges = {}
    for tree in TREES:
        for dirpath, _, files in os.walk(os.path.join(ROOT, tree)):
            for f in files:
                if not f.endswith((".h", ".hpp", ".cpp", ".c")):
                    continue
                path = os.path.join(dirpath, f)
                src = os.path.relpath(dirpath, ROOT)
                with open(path, encoding="utf-8", errors="replace") as fh:
                    for n, line in enumerate(fh, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        if not target.startswith(tuple(t + "/" for t in TREES)):
                            continue  # generated/, third-party or the build tree
                        dst = os.path.dirname(target)
                        if dst != src:
                            edges.setdefault((src, dst), "%s:%d" % (os.path.relpath(path, ROOT), n))
    return edges


def cycles(edges):
    """Strongly connected components with more than one folder (Tarjan)."""
    graph = {}
    for a, b in edges:
        graph.setdefault(a, set()).add(b)
        graph.setdefault(b, set())
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dot", action="store_true", help="print the graph in Graphviz dot")
    args = ap.parse_args()
    edges = scan()
    if args.dot:
        print("digraph folders {")
        for a, b in sorted(edges):
            print('  "%s" -> "%s";' % (a, b))
        print("}")
        return 0
    found = cycles(edges)
    if not found:
        folders = {f for e in edges for f in e}
        print("folder_graph: %d folders, %d dependencies, no cycle" % (len(folders), len(edges)))
        return 0
    for comp in found:
        print("folder_graph: FAIL: these folders include each other: %s" % ", ".join(comp))
        for (a, b), where in sorted(edges.items()):
            if a in comp and b in comp:
                print("  %s -> %s   (%s)" % (a, b, where))
    return 1


if __name__ == "__main__":
    sys.exit(main())
