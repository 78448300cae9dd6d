#!/usr/bin/env bash
# autoland render under faults: bad arguments, a killed run (SIGKILL) that is resumed, a write limit
# standing in for a full disk, a sweep with no valid camera. Usage: render_faults.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

"$bin" scene generate --preset city-block --size 40 --seed 3 --out "$work/scene" >/dev/null || fail "scene"

one_line_error "shard 5/4" "$bin" render --scene "$work/scene" --out "$work/d1" --shard 5/4
one_line_error "shard 0/2" "$bin" render --scene "$work/scene" --out "$work/d1" --shard 0/2
one_line_error "missing scene" "$bin" render --scene "$work/nope" --out "$work/d2"
mkdir -p "$work/corrupt" && echo '{}' >"$work/corrupt/scene.json" && head -c 500 /dev/urandom >"$work/corrupt/scene.ply"
one_line_error "corrupt scene" "$bin" render --scene "$work/corrupt" --out "$work/d3"
one_line_error "absurd positions" "$bin" render --scene "$work/scene" --out "$work/d4" --positions 0
"$bin" scene generate --preset test-flat --size 40 --param flat_size_m=30 --param flat_height_m=60 --out "$work/tower" >/dev/null
one_line_error "no valid camera" "$bin" render --scene "$work/tower" --out "$work/d5"
[[ -e "$work/d1/dataset.json" || -e "$work/d5/dataset.json" ]] && fail "a refused render wrote a dataset"
touch "$work/afile"
one_line_error "unwritable output" "$bin" render --scene "$work/scene" --out "$work/afile/d"
one_line_error "bad intrinsics" "$bin" render --scene "$work/scene" --out "$work/d6" --intrinsics 640,480,-1,320,320,240
"$bin" render --scene "$work/scene" --out "$work/small" --positions 1 --intrinsics 320,240,160,160,160,120 --stereo none --scene-id s >/dev/null \
  && "$bin" dataset verify "$work/small" >/dev/null && grep -q '"width": 320' "$work/small/dataset.json" \
  && pass "configurable intrinsics (320x240)" || fail "configurable intrinsics"
# The stereo rig: absurd baselines, a rig too short for the sweep's height (refused, or warned with --force).
one_line_error "zero baseline" "$bin" render --scene "$work/scene" --out "$work/b0" --baseline-m 0
one_line_error "negative baseline" "$bin" render --scene "$work/scene" --out "$work/b1" --baseline-m -0.12
one_line_error "absurd baseline" "$bin" render --scene "$work/scene" --out "$work/b2" --baseline-m 50
one_line_error "non-numeric baseline" "$bin" render --scene "$work/scene" --out "$work/b3" --baseline-m nan
one_line_error "stereo on egl" "$bin" render --scene "$work/scene" --out "$work/b4" --backend egl --stereo sgbm
one_line_error "rig under 1 px at the top" "$bin" render --scene "$work/scene" --out "$work/b5" --baseline-m 0.03
[[ -e "$work/b0/dataset.json" || -e "$work/b5/dataset.json" ]] && fail "a refused rig wrote a dataset"
"$bin" render --scene "$work/scene" --out "$work/b6" --positions 1 --baseline-m 0.03 --force >/dev/null 2>"$work/err.txt" \
  && grep -q "under 1 px" "$work/err.txt" && grep -q "under 1 px" "$work/b6/dataset.json" \
  && pass "--force goes on, warned on stderr and in the manifest" || fail "--force with a short rig"
one_line_error "resume with another rig" "$bin" render --scene "$work/scene" --out "$work/b6" --positions 1
"$bin" render --scene "$work/scene" --out "$work/b7" --positions 1 --stereo none >/dev/null || fail "render without stereo"
one_line_error "resume with another clearance" "$bin" render --scene "$work/scene" --out "$work/b7" --positions 1 --stereo none --clearance 3
one_line_error "resume adding stereo" "$bin" render --scene "$work/scene" --out "$work/b7" --positions 1
one_line_error "verify of no dataset" "$bin" dataset verify "$work/none"

# The reference: one uninterrupted render, of 2 positions (16 frames, each with its stereo pair and SGBM): the kill,
# the resume and the write failure below are the same as with 48 (6 positions, before the suite had to fit CI's
# time), at a third of the cost.
positions=2
"$bin" render --scene "$work/scene" --out "$work/whole" --positions $positions --scene-id s >/dev/null || fail "whole render"
total=$(wc -l <"$work/whole/s/frames.jsonl")
[[ $total -eq $((positions * 8)) ]] && pass "whole render: $total frames" || fail "whole render has $total frames"

# Killed with SIGKILL part-way, then resumed.
"$bin" render --scene "$work/scene" --out "$work/killed" --positions $positions --scene-id s >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 400); do
  n=$( [[ -f "$work/killed/s/frames.jsonl" ]] && wc -l <"$work/killed/s/frames.jsonl" || echo 0)
  [[ $n -ge 8 ]] && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
n=$(wc -l <"$work/killed/s/frames.jsonl")
if [[ $n -lt $total ]]; then pass "killed after $n of $total frames"; else fail "the render finished before the kill ($n)"; fi
"$bin" render --scene "$work/scene" --out "$work/killed" --positions $positions --scene-id s >"$work/out.txt" || fail "resume"
grep -q "$n already complete" "$work/out.txt" && pass "resume skipped the $n complete frames" || { fail "resume count"; cat "$work/out.txt"; }
"$bin" dataset verify "$work/killed" >/dev/null && pass "verify after resume" || fail "verify after resume"
if diff -r "$work/whole" "$work/killed" >/dev/null; then pass "resumed dataset equals the uninterrupted one, file for file"; else
  fail "resumed dataset differs"; diff -rq "$work/whole" "$work/killed" | head; fi

# A write limit (the shell's file-size limit, SIGXFSZ ignored) makes writes fail as on a full disk.
(
  trap '' XFSZ
  ulimit -f 150
  exec "$bin" render --scene "$work/scene" --out "$work/full" --positions $positions --scene-id s
) >"$work/out.txt" 2>"$work/err.txt"
rc=$?
if [[ $rc -ne 0 && $(wc -l <"$work/err.txt") -eq 1 ]]; then pass "write failure: $(cat "$work/err.txt")"; else
  fail "write failure: rc=$rc"; cat "$work/err.txt"; fi
# Whatever is listed is whole: verify may only complain about files no frame lists.
"$bin" dataset verify "$work/full" >"$work/verify.txt" 2>/dev/null
if grep "^problem:" "$work/verify.txt" | grep -v "extra file" | grep -v "no frames" | grep -q .; then
  fail "a listed frame is not whole after the write failure"; grep "^problem:" "$work/verify.txt" | head
else
  pass "no listed frame is incomplete after the write failure"
fi
"$bin" render --scene "$work/scene" --out "$work/full" --positions $positions --scene-id s >/dev/null || fail "render after the failure"
"$bin" dataset verify "$work/full" >/dev/null && pass "verify once the space is back" || fail "verify once the space is back"

# The EGL backend writes a dataset that verifies, from the job's worker threads.
"$bin" render --scene "$work/scene" --out "$work/egl" --positions 1 --backend egl --scene-id s >/dev/null 2>"$work/err.txt" \
  && "$bin" dataset verify "$work/egl" >/dev/null && pass "egl backend render verifies" || { fail "egl backend"; cat "$work/err.txt"; }

finish
