#!/usr/bin/env python3
"""The include graph of autoland's parts: the part each file belongs to (by folder), the parts its `#include
<autoland/...>` lines name, as a table of arrows with their counts, and a check that every arrow runs down the layers
of docs/architecture.md: a part includes only parts below it. A part's tests count as the part and may also include
the test support (autoland::testing, and autoland::sim's analytic worlds); benchmarks sit at the top beside the
program. Prints the arrows, then each one that runs up or sideways, and exits 1 if there is any.
Usage: scripts/include-graph.py [--dot FILE]   (--dot: the graph in Graphviz's format as well)
"""
import collections
import os
import re
import sys

# Layers, bottom first: a part may include the parts of lower layers only. Parts of one layer do not include each other.
LAYERS = [
    ["base"], ["json"], ["core"], ["sim", "sensor", "baselines", "plan"], ["detectors", "io", "testing"],
    ["scenes", "ros1"], ["datasets"], ["eval"], ["jobs"], ["mission"], ["cli", "examples", "fuzz", "bench"],
]
RANK = {p: i for i, layer in enumerate(LAYERS) for p in layer}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]autoland/([a-z0-9_]+)[/.]')
# config.hpp is generated with the core; the header names that are not folders map to their part.
HEADER_PART = {"config": "core"}
TEST_SUPPORT = {"testing", "sim"}


def part_of(path):
    p = path.split(os.sep)
    if p[0] == "libautoland":
        return "testing" if p[1] == "testing" else (p[1] if p[1] != "bench" else "bench")
    if p[0] == "tools":
        return "jobs" if p[1] == "jobs" else "cli"
    if "bench" in p:
        return "bench"
    if p[0] in ("io", "datasets", "scenes", "eval", "mission", "ros1", "examples", "fuzz"):
        return p[0]
    return None


def main():
    edges = collections.Counter()
    where = collections.defaultdict(list)
    for root in ["libautoland", "io", "datasets", "scenes", "eval", "mission", "ros1", "tools", "examples", "fuzz"]:
        for d, _, names in os.walk(root):
            for n in sorted(names):
                if not n.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(d, n)
                src = part_of(path)
                is_test = "test" in path.split(os.sep)
                for line in open(path, encoding="utf-8"):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    dst = HEADER_PART.get(m.group(1), m.group(1))
                    if dst == src or (is_test and dst in TEST_SUPPORT):
                        continue
                    edges[(src, dst)] += 1
                    where[(src, dst)].append(path)
    bad = []
    print("part -> part it includes (files)")
    for (src, dst), n in sorted(edges.items(), key=lambda e: (-RANK.get(e[0][0], 99), e[0])):
        ok = RANK.get(dst, 99) < RANK.get(src, -1)
        print(f"  {src:10s} -> {dst:10s} {n:4d}{'' if ok else '   <- runs up'}")
        if not ok:
            bad.append(f"{src} -> {dst}: {', '.join(sorted(set(where[(src, dst)]))[:4])}")
    if len(sys.argv) > 2 and sys.argv[1] == "--dot":
        with open(sys.argv[2], "w") as f:
            f.write("digraph autoland {\n  rankdir=BT;\n")
            for i, layer in enumerate(LAYERS):
                f.write("  { rank=same; " + " ".join(f'"{p}"' for p in layer) + " }\n")
            for (src, dst), n in sorted(edges.items()):
                f.write(f'  "{src}" -> "{dst}" [label="{n}"];\n')
            f.write("}\n")
    for b in bad:
        print("up:", b)
    print(f"include-graph: {len(edges)} arrows, " + (f"{len(bad)} run up" if bad else "none runs up"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
