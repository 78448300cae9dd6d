#!/usr/bin/env bash
# The terrain map through the command line (docs/detector.md, "Sites on the terrain map"; docs/eval.md, "Site
# states"): `detect --map` writes each site's state, `eval states` counts the states against the truth of an
# analytic world, and bad input is one line and a non-zero exit.
# Usage: map_cli.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
py=$(command -v python3)

"$bin" dataset analytic --world ground --out "$work/ground" >/dev/null || fail "dataset analytic ground"

if "$bin" detect --map --dataset "$work/ground" --out "$work/det" >"$work/det.txt" 2>"$work/det.err"; then
  pass "detect --map: $(head -1 "$work/det.txt")"
else
  fail "detect --map: $(cat "$work/det.err")"
fi
if out=$($py - "$work/det/analytic-ground/sites.json" 2>&1 <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d['method'] == 'mittal+map', d['method']
states = [c.get('state') for f in d['frames'] for c in f['candidates']]
assert states and all(s in ('resolved-safe', 'unresolved') for s in states), set(states)
first = [c for c in d['frames'][0]['candidates']]
assert first[0]['state'] == 'resolved-safe' and first[0]['score'] >= d['min_safe_score'], first[0]
params = dict(d['params'])
assert params['map_resets'] == 0, params['map_resets']
print('%d candidates over %d frames, %d resolved-safe' % (len(states), len(d['frames']), states.count('resolved-safe')))
PY
); then
  pass "sites.json carries the states: $out"
else
  fail "sites.json states: $out"
fi

if "$bin" eval states --dataset "$work/ground" --methods mittal,mittal+map --json "$work/states.json" >"$work/states.txt" 2>"$work/states.err"; then
  pass "eval states: $(grep -c . "$work/states.txt") lines"
else
  fail "eval states: $(cat "$work/states.err")"
fi
if out=$($py - "$work/states.json" 2>&1 <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d['format'] == 'autoland-states' and d['version'] == 1
rows = {(r['method'], r['group']): r for r in d['rows']}
m = rows[('mittal+map', 'all')]
safe = m['by_state']['resolved-safe']
assert safe['n'] > 0 and safe['safe'] == safe['n'], safe
assert 0.0 < safe['lo'] < 1.0 and safe['hi'] == 1.0, safe
assert rows[('mittal', 'all')]['by_state']['frame']['n'] > 0
print('resolved-safe %d of %d safe, Wilson [%.3f, %.3f]' % (safe['safe'], safe['n'], safe['lo'], safe['hi']))
PY
); then
  pass "states.json: $out"
else
  fail "states.json: $out"
fi

one_line_error "detect --map: a method without a map" "$bin" detect --map --method park --dataset "$work/ground" --out "$work/x1"
one_line_error "detect: a map parameter out of range" "$bin" detect --method mittal+map --param map_cell_m=100 --dataset "$work/ground" \
  --out "$work/x2"
one_line_error "eval states: an unknown method" "$bin" eval states --dataset "$work/ground" --methods mittal+mapp
one_line_error "eval states: no such dataset" "$bin" eval states --dataset "$work/none"
one_line_error "eval states: an absurd level" "$bin" eval states --dataset "$work/ground" --level 2
one_line_error "eval states: stereo depth the dataset has not" "$bin" eval states --dataset "$work/ground" --depth stereo
finish
