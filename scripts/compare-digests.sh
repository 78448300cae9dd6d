#!/usr/bin/env bash
# Compares the paper's detector on x86-64 (natively) and aarch64 (under qemu) over every view of the analytic
# worlds (libautoland/core/test/detector_digest), twice:
#  1. on the same depth bits (x86-64's rendering, read by both): every map and every candidate's pixel and
#     score must be equal bit for bit, the world points within 1e-9 m (the pose's sin and cos come from each
#     machine's libm); this decides the exit status;
#  2. each machine rendering its own depth: reported, not judged (the analytic worlds' rotations go through
#     libm's sin and cos too, whose last bit differs between the two, and a detector's thresholds turn a
#     1-ulp depth change into a different edge).
# Usage: scripts/compare-digests.sh X86_DIGEST_BIN AARCH64_DIGEST_BIN
set -euo pipefail
x86=${1:?usage: compare-digests.sh X86_BIN AARCH64_BIN}
arm=${2:?usage: compare-digests.sh X86_BIN AARCH64_BIN}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
emulate=(env AUTOLAND_TEST_OPENCV_THREADS=0 qemu-aarch64-static -L /usr/aarch64-linux-gnu)
mkdir -p "$work/depth"
"$x86" --write-depth "$work/depth" >"$work/x86.txt"
"${emulate[@]}" "$arm" --read-depth "$work/depth" >"$work/arm-same.txt"
"${emulate[@]}" "$arm" >"$work/arm-own.txt"
python3 - "$work/x86.txt" "$work/arm-same.txt" "$work/arm-own.txt" <<'PY'
import sys

def read(path):
    cands, maps, counts = {}, {}, {}
    for line in open(path):
        f = line.split()
        if f[0] == "cand":
            cands[(f[1], f[2], f[3], f[4])] = (f[5], [float.fromhex(x) for x in f[5:9]])
        elif f[0] == "maps":
            maps[(f[1], f[2])] = dict(zip(f[3::2], f[4::2]))
        elif f[0] == "view":
            counts[(f[1], f[2])] = f[3:]
    return cands, maps, counts

def compare(a, b):
    (ca, ma, na), (cb, mb, nb) = a, b
    names = list(next(iter(ma.values())).keys())
    per_map = {n: sum(ma[v][n] != mb.get(v, {}).get(n) for v in ma) for n in names}
    counts = sum(na[v] != nb.get(v) for v in na)
    common = set(ca) & set(cb)
    score_bits = sum(ca[k][0] != cb[k][0] for k in common)
    ds = max((abs(ca[k][1][0] - cb[k][1][0]) for k in common), default=0.0)
    dp = max((max(abs(ca[k][1][i] - cb[k][1][i]) for i in (1, 2, 3)) for k in common), default=0.0)
    only = len(set(ca) ^ set(cb))
    return per_map, counts, len(common), only, score_bits, ds, dp

x86, same, own = read(sys.argv[1]), read(sys.argv[2]), read(sys.argv[3])
views = len(x86[2])
per_map, counts, common, only, score_bits, ds, dp = compare(x86, same)
ok = all(v == 0 for v in per_map.values()) and counts == 0 and only == 0 and score_bits == 0 and dp <= 1e-9
maps_text = ", ".join(f"{n} {v}" for n, v in per_map.items())
print(f"compare-digests: same depth bits, {views} views: {'bit for bit' if ok else 'DIFFERENT'} "
      f"(views whose map bits differ: {maps_text}; counts differ in {counts}; {common} candidates in both, {only} in one only, "
      f"{score_bits} scores differ in any bit; world points within {dp:.2g} m)")
per_map, counts, common, only, score_bits, ds, dp = compare(x86, own)
maps_text = ", ".join(f"{n} {v}" for n, v in per_map.items())
print(f"compare-digests: each machine rendering its own depth: views whose bits differ: {maps_text}; counts differ in {counts}; "
      f"{common} candidates in both, {only} in one only; largest score difference {ds:.3g}, world point {dp:.3g} m")
sys.exit(0 if ok else 1)
PY
