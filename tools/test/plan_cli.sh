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
for f in trajectory.json waypoints.csv plan.png; do [[ -s "$work/p1/$f" ]] || fail "missing $f"; done
grep -q '"states_100hz"' "$work/p1/trajectory.json" && head -n1 "$work/p1/waypoints.csv" | grep -q "t_s,x_m" \
  && pass "trajectory.json and waypoints.csv" || fail "output contents"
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
echo '{"clusters": []}' >"$work/empty_sites.json"
one_line_error "no clusters to choose from" "$bin" plan --dataset "$work/d" --from-sites "$work/empty_sites.json" --out "$work/x7"
for o in x1 x2 x3 x4 x5 x6 x7; do [[ -e "$work/$o/trajectory.json" ]] && fail "$o: a trajectory was written"; done
finish
