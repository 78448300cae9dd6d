#!/usr/bin/env python3
"""The size limits of docs/architecture.md: no source file over 700 lines, no function over 120 lines, outside tests,
benchmarks and fuzz targets. A function is a definition whose header starts at column 0 or 2 (a method defined in its
class), over one line or several up to the one that ends with '{', and whose body ends at the '}' of the header's
indentation. Prints each breach and exits 1 if any.
Usage: scripts/check-sizes.py [--list N]   (--list N: the N longest functions as well)
"""
import os
import re
import sys

ROOTS = ["libautoland", "io", "datasets", "scenes", "eval", "mission", "ros1", "tools", "examples"]
SKIP = re.compile(r"/(test|bench|testing)/")
MAX_FILE, MAX_FUNCTION = 700, 120
START = re.compile(r"^( {0,2})[A-Za-z_~]")
NOT_FUNCTION = re.compile(r"^\s*(if|for|while|switch|namespace|class|struct|enum|union|return|else|do)\b|=\s*\[|\]\s*\(")


def functions(lines):
    """(first line, length, header) of each definition whose header starts at column 0 or 2 and may run over several
    lines until the one that ends with '{'."""
    i = 0
    while i < len(lines):
        m = START.match(lines[i])
        if m and "(" in lines[i] and not NOT_FUNCTION.search(lines[i]) and not lines[i].rstrip().endswith(";"):
            j = i
            while j < len(lines) and j < i + 8 and not lines[j].rstrip().endswith(("{", ";", "}")):
                j += 1
            if j < len(lines) and lines[j].rstrip().endswith("{") and not re.search(r"=\s*\{?\s*$", lines[j]):
                close = re.compile("^" + m.group(1) + r"\}")
                k = j + 1
                while k < len(lines) and not close.match(lines[k]):
                    k += 1
                yield i + 1, k - i + 1, lines[i].strip()
                i = k + 1
                continue
        i += 1


def main():
    top = int(sys.argv[2]) if len(sys.argv) > 2 and sys.argv[1] == "--list" else 0
    breaches, found = [], []
    for root in ROOTS:
        for d, _, names in os.walk(root):
            for n in sorted(names):
                path = os.path.join(d, n)
                if not n.endswith((".cpp", ".hpp")) or SKIP.search("/" + path):
                    continue
                lines = open(path, encoding="utf-8").read().split("\n")
                if len(lines) - 1 > MAX_FILE:
                    breaches.append(f"{path}: {len(lines) - 1} lines (at most {MAX_FILE})")
                for line, length, text in functions(lines):
                    found.append((length, f"{path}:{line}", text[:90]))
                    if length > MAX_FUNCTION:
                        breaches.append(f"{path}:{line}: a function of {length} lines (at most {MAX_FUNCTION}): {text[:80]}")
    for length, where, text in sorted(found, reverse=True)[:top]:
        print(f"{length:4d}  {where}  {text}")
    for b in breaches:
        print(b)
    print(f"check-sizes: {len(breaches)} over the limits" if breaches else
          f"check-sizes: every source file within {MAX_FILE} lines, every function within {MAX_FUNCTION}")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
