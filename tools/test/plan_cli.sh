#!/usr/bin/env bash
# autoland plan: a trajectory from a site and from sites.json, and the requests it must refuse.
# Usage: plan_cli.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
"$bin" dataset analytic --world flat-roof --out "$work/d" >/dev/null || fail "dataset"
if "$bin" plan --dataset "$work/d" --site 0,0,6 --start -8,0,15 --out "$work/p1" >"$work/out.txt"; then
  pass "plan to the roof: $(cat "$work/out.txt")"
else
  fail "plan to the roof"
fi
# A start at a frame's own camera position (the UAV's position when it took that frame) plans: the map
# knows the volume the UAV flew through as free, although its downward camera never saw it.
# The highest frame's camera: no other frame sees that space, so without the cleared volume it is unknown.
cam=$(jq -s -r 'max_by(.T_W_C[11]) | .T_W_C | "\(.[3]),\(.[7]),\(.[11])"' "$work/d/analytic-flat-roof/frames.jsonl")
if "$bin" plan --dataset "$work/d" --site 0,0,6 --start "$cam" --out "$work/p0" >"$work/out.txt" 2>"$work/err.txt"; then
  pass "plan from the highest frame's camera position $cam"
else
  fail "plan from the highest frame's camera position $cam: $(cat "$work/err.txt")"
fi
one_line_error "without the cleared volume, that camera position is unknown space" \
  "$bin" plan --dataset "$work/d" --site 0,0,6 --start "$cam" --clear-radius 0 --out "$work/x0"
for f in trajectory.json waypoints.csv plan.png; do [[ -s "$work/p1/$f" ]] || fail "missing $f"; done
grep -q '"states_100hz"' "$work/p1/trajectory.json" && head -n1 "$work/p1/waypoints.csv" | grep -q "t_s,x_m" \
  && pass "trajectory.json and waypoints.csv" || fail "output contents"
# Descend and confirm: the trajectory stops at the look point (height_m above the site, stood back along -x so
# that the tilted camera sees the site on its axis) at at_s, then ends on the site.
jq -e '.confirm as $c | .site_W as $s | (.states_100hz | min_by((.t - $c.at_s) | fabs)) as $at | .states_100hz[-1] as $last
  | ([range(3)] | all(($at.p[.] - $c.hover_W[.]) | fabs < 0.02)) and (($at.v | map(. * .) | add | sqrt) < 0.02)
  and ((($c.hover_W[2] - $s[2]) - $c.height_m) | fabs < 1e-6) and ($c.hover_W[0] <= $s[0]) and ($c.depth_m >= $c.height_m)
  and ([range(3)] | all(($last.p[.] - $s[.]) | fabs < 0.02))' "$work/p1/trajectory.json" >/dev/null \
  && pass "the trajectory stops at the look point $(jq -c '.confirm.hover_W | map(. * 100 | round / 100)' "$work/p1/trajectory.json") and ends on the site" \
  || fail "the look point: $(jq -c '.confirm' "$work/p1/trajectory.json")"
"$bin" detect --dataset "$work/d" --out "$work/det" --remote-station 0,0,0 >/dev/null || fail "detect"
for mode in planned low-battery lost-link; do
  "$bin" plan --dataset "$work/d" --from-sites "$work/det/analytic-flat-roof/sites.json" --mode "$mode" --start -8,0,15 \
    --out "$work/p-$mode" >/dev/null && pass "plan --from-sites --mode $mode" || fail "plan --from-sites --mode $mode"
done
one_line_error "site inside the building" "$bin" plan --dataset "$work/d" --site 0,0,3 --start -8,0,15 --out "$work/x1"
one_line_error "site in unknown space" "$bin" plan --dataset "$work/d" --site 0,200,0 --start -8,0,15 --out "$work/x2"
one_line_error "start inside the building" "$bin" plan --dataset "$work/d" --site 0,0,6 --start 0,0,3 --out "$work/x3"
one_line_error "absurd limits" "$bin" plan --dataset "$work/d" --site 0,0,6 --v-max -2 --out "$work/x4"
one_line_error "no site given" "$bin" plan --dataset "$work/d" --out "$work/x5"
one_line_error "missing dataset" "$bin" plan --dataset "$work/none" --site 0,0,6 --out "$work/x6"
echo '{"format": "autoland-sites", "version": 1, "method": "mittal", "scene": "d", "clusters": []}' >"$work/empty_sites.json"
one_line_error "no clusters to choose from" "$bin" plan --dataset "$work/d" --from-sites "$work/empty_sites.json" --out "$work/x7"
echo '{"format": "autoland-sites", "version": 2, "method": "mittal", "scene": "d", "clusters": []}' >"$work/newer_sites.json"
one_line_error "sites.json of a newer version" "$bin" plan --dataset "$work/d" --from-sites "$work/newer_sites.json" --out "$work/x8"
grep -q "newer" "$work/err.txt" || fail "the newer version is not named: $(cat "$work/err.txt")"
echo '{"format": "autoland-golden-sites", "version": 1, "clusters": []}' >"$work/foreign_sites.json"
one_line_error "a foreign file as sites.json" "$bin" plan --dataset "$work/d" --from-sites "$work/foreign_sites.json" --out "$work/x9"
# A site far outside the map: our one line, not OctoMap's own out-of-bounds lines.
one_line_error "site out of the map's range" "$bin" plan --dataset "$work/d" --site 1e9,1e9,4 --out "$work/x10"
grep -q "OcTree" "$work/err.txt" && fail "OctoMap's own message reached stderr"
for o in x0 x1 x2 x3 x4 x5 x6 x7 x8 x9 x10; do [[ -e "$work/$o/trajectory.json" ]] && fail "$o: a trajectory was written"; done
finish
