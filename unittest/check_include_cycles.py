#!/usr/bin/env python3
"""Fails if the files of src/MCA include each other in a circle: a file's header included,
directly or through others, by a file whose header it includes. A file and its header are one
node (pair_mca.cpp and pair_mca.h), an edge goes from a node to each node whose header it
includes."""
import os
import re
import sys

folder = sys.argv[1]
nodes = {}
for name in os.listdir(folder):
    stem, ext = os.path.splitext(name)
    if ext not in (".h", ".cpp"):
        continue
    with open(os.path.join(folder, name)) as f:
        for header in re.findall(r'^#include "([^"]+)\.h"', f.read(), re.M):
            if header != stem and os.path.exists(os.path.join(folder, header + ".h")):
                nodes.setdefault(stem, set()).add(header)
    nodes.setdefault(stem, set())


def cycle_from(start):
    """a path start -> ... -> start, or None"""
    stack, seen = [(start, [start])], set()
    while stack:
        node, path = stack.pop()
        for nxt in sorted(nodes.get(node, ())):
            if nxt == start:
                return path + [start]
            if nxt not in seen:
                seen.add(nxt)
                stack.append((nxt, path + [nxt]))
    return None


cycles = {tuple(sorted(set(c))): c for c in map(cycle_from, sorted(nodes)) if c}
for c in cycles.values():
    print("include circle: " + " -> ".join(c))
sys.exit(1 if cycles else 0)
