#!/usr/bin/env python3
"""The digest of every file under OUT_DIR that scripts/output-digest.sh wrote, one line per file (sha256, path).

JSON, JSONL and CSV are digested as read back, without wall-clock fields (timing, *_ms, a detector's stages, wall_s, extract_s, measure_s)
and the git revision (with eval's dataset_sha256, a hash of a dataset.json that names it), and with OUT_DIR's absolute path replaced by OUT (eval's shard.json names its dataset);
mission.html and report.html, which print timings, are left out. Usage: output-digest.py OUT_DIR
"""
import csv
import hashlib
import io
import json
import os
import re
import sys

TIMED = re.compile(r"(^|_)ms($|_|:)|^(stages|wall_s|extract_s|measure_s|simulated_s_per_wall_s|git_revision|dataset_sha256|timing)$")


def clean(v):
    if isinstance(v, dict):
        return {k: clean(x) for k, x in v.items() if not TIMED.search(k)}
    if isinstance(v, list):
        return [clean(x) for x in v]
    return v


def normalised(path, out):
    data = open(path, "rb").read()
    if not re.search(r"\.(json|jsonl|csv)$", path):
        return data
    text = data.decode().replace(out, "OUT")
    if path.endswith(".json"):
        text = json.dumps(clean(json.loads(text)), sort_keys=True)
    elif path.endswith(".jsonl"):
        text = "\n".join(json.dumps(clean(json.loads(l)), sort_keys=True) for l in text.splitlines() if l.strip())
    else:
        rows = list(csv.reader(io.StringIO(text)))
        keep = [i for i, h in enumerate(rows[0]) if not TIMED.search(h)] if rows else []
        text = "\n".join(",".join(r[i] for i in keep if i < len(r)) for r in rows
                         if not any(TIMED.search(c) for c in r[1:2]))
    return text.encode()


def main():
    out = os.path.abspath(sys.argv[1])
    files = []
    for root, _, names in os.walk(out):
        for n in names:
            if n in ("log.txt", "mission.html", "report.html"):
                continue
            files.append(os.path.relpath(os.path.join(root, n), out))
    for rel in sorted(files):
        print(hashlib.sha256(normalised(os.path.join(out, rel), out)).hexdigest(), " ./" + rel)


if __name__ == "__main__":
    main()
