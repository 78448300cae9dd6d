#!/usr/bin/env bash
# A real full disk (the reliability issue, item 4): a size-limited tmpfs mounted as root. A render into it stops with
# one line, no frame it lists is incomplete, and once the file system is grown the resume completes, byte-identical to
# a render elsewhere; the same for eval's outputs and a campaign's. Skips (exit 77, with the reason) where mounting is refused.
# Usage: full_disk.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
disk=$work/disk
mkdir -p "$disk"
[[ $(id -u) -eq 0 ]] || { echo "SKIP: not root (mounting a small file system needs root)"; exit 77; }
mount -t tmpfs -o size=8m tmpfs "$disk" 2>"$work/mount.err" || { echo "SKIP: this machine refuses mounts: $(cat "$work/mount.err")"; exit 77; }
trap 'umount "$disk" 2>/dev/null' EXIT
pass "tmpfs of 8 MiB mounted at $disk"

"$bin" scene generate --preset city-block --size 40 --seed 3 --out "$work/scene" >/dev/null || fail "scene"
# 3 positions (24 frames: they overfill the 8 MiB file system after a few of them, as 48 did; the suite's time on
# CI's 2 cores is the limit, docs/performance.md).
positions=3
render=("$bin" render --scene "$work/scene" --positions $positions --scene-id s --stereo none)
"${render[@]}" --out "$work/whole" >/dev/null || fail "the render elsewhere"
pass "the render elsewhere: $(du -sk "$work/whole" | cut -f1) KiB"

# no_torn_frames DATASET: verify may only report files that no frame lists (the frame being written when space ran out).
no_torn_frames() {
  "$bin" dataset verify "$1" >"$work/verify.txt" 2>/dev/null
  ! grep "^problem:" "$work/verify.txt" | grep -v "extra file" | grep -v "no frames" | grep -q .
}

"${render[@]}" --out "$disk/d" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
listed=$( [[ -f $disk/d/s/frames.jsonl ]] && wc -l <"$disk/d/s/frames.jsonl" || echo 0)
if [[ $rc -ne 0 && $(wc -l <"$work/err.txt") -eq 1 ]]; then
  pass "the render into the full disk stopped after $listed of $((positions * 8)) frames: $(cat "$work/err.txt")"
else
  fail "render into the full disk: rc=$rc"
  cat "$work/err.txt"
fi
no_torn_frames "$disk/d" && pass "no listed frame is incomplete" || { fail "a listed frame is incomplete"; grep "^problem:" "$work/verify.txt" | head -3; }
mount -o remount,size=64m "$disk" && pass "the file system grown to 64 MiB" || fail "remount"
"${render[@]}" --out "$disk/d" >"$work/out.txt" 2>&1 || { fail "the resume"; cat "$work/out.txt"; }
if diff -r "$work/whole" "$disk/d" >/dev/null; then pass "the resume completes, byte-identical to the render elsewhere"; else
  fail "the resumed render differs"; diff -rq "$work/whole" "$disk/d" | head -3; fi

# eval's outputs on a full disk: the dataset elsewhere, the outputs on a file system with a little room.
rm -rf "${disk:?}/d"
mount -o remount,size=1m "$disk"
# The ground truth cached elsewhere first, so that what runs out of room is the evaluation's own outputs.
eval_cmd=("$bin" eval --dataset "$work/whole" --methods mittal --resamples 50 --truth-cache "$work/truth-cache" --out "$disk/ev")
"$bin" eval --dataset "$work/whole" --methods mittal --resamples 50 --truth-cache "$work/truth-cache" --out "$work/ev-elsewhere" \
  >/dev/null || fail "eval elsewhere"
"${eval_cmd[@]}" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
if [[ $rc -ne 0 && $(wc -l <"$work/err.txt") -eq 1 ]]; then pass "eval into the full disk: $(cat "$work/err.txt")"; else
  fail "eval into the full disk: rc=$rc"; cat "$work/err.txt"; fi
torn=0
if [[ -e $disk/ev/metrics.json ]] && ! python3 -c 'import json, sys; json.load(open(sys.argv[1]))["methods"]' "$disk/ev/metrics.json" 2>/dev/null; then torn=1; fi
if [[ -e $disk/ev/report.html ]] && ! grep -q '</html>' "$disk/ev/report.html"; then torn=1; fi
[[ $torn -eq 0 ]] && pass "no torn metrics.json or report.html" || fail "a torn eval output"
mount -o remount,size=64m "$disk"
"${eval_cmd[@]}" >"$work/out.txt" 2>&1 && [[ -s $disk/ev/metrics.json ]] && grep -q '</html>' "$disk/ev/report.html" \
  && pass "eval completes once there is room" || { fail "eval after the space came back"; tail -3 "$work/out.txt"; }

# A campaign on a full disk: one line and a non-zero exit, no record of a mission whose files did not all land; once
# there is room it resumes and finishes.
rm -rf "${disk:?}/ev"
mount -o remount,size=1m "$disk"
campaign=("$bin" campaign --presets test-flat --seeds 1-2 --depth truth --duration-s 8 --altitude-m 15 --methods mittal
          --confirm-looks 1 --out "$disk/c")
"${campaign[@]}" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
if [[ $rc -ne 0 && $(wc -l <"$work/err.txt") -eq 1 ]]; then pass "a campaign into the full disk: $(cat "$work/err.txt")"; else
  fail "campaign into the full disk: rc=$rc"; cat "$work/err.txt"; fi
records=$disk/c/shards/shard-1-of-1/records.jsonl
recorded_ok=1
if [[ -f $records ]]; then
  while read -r id; do [[ -s $disk/c/missions/$id/mission.json ]] || recorded_ok=0; done < <(jq -r .id "$records")
fi
[[ $recorded_ok -eq 1 ]] && pass "every recorded mission has its mission.json" || fail "a mission recorded without its files"
mount -o remount,size=64m "$disk"
"${campaign[@]}" >"$work/out.txt" 2>&1 && jq -e '(.missions | length) == 2' "$disk/c/campaign.json" >/dev/null \
  && pass "the campaign resumes and finishes once there is room" || { fail "the campaign after the space came back"; tail -3 "$work/out.txt"; }
finish
