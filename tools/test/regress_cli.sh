#!/usr/bin/env bash
# The CI regression on scored sites: a small seeded scene and dataset made here, three detectors, and
# `autoland eval regress` against the golden file committed in the repository. It must pass on the
# detectors as they are, fail with a readable diff on changed sites, and --update must rewrite only the
# file it is given.
# Usage: regress_cli.sh AUTOLAND WORKDIR GOLDEN
set -u
golden=$3
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

# Embree's ISA is pinned so that every machine runs the same kernels.
"$bin" scene generate --preset rubble-field --size 30 --seed 3 --out "$work/scenes/rubble-small" >/dev/null || fail "scene"
"$bin" render --scene "$work/scenes/rubble-small" --out "$work/data" --sweep quick --positions 1 --isa sse4.2 >/dev/null || fail "render"
sites=()
for m in mittal park forster; do
  "$bin" detect --method "$m" --dataset "$work/data" --out "$work/det-$m" >/dev/null || fail "detect $m"
  sites+=(--sites "$work/det-$m/rubble-small/sites.json")
done

if "$bin" eval regress --golden "$golden" "${sites[@]}" >"$work/out.txt" 2>"$work/err.txt"; then
  pass "sites match the golden file: $(tail -n1 "$work/out.txt")"
else
  fail "regression against the golden file:"
  grep -v '^  note' "$work/out.txt" | head -n 40
  cat "$work/err.txt"
fi

# A changed detector: a higher threshold drops and shifts sites.
"$bin" detect --method mittal --threshold 0.78 --dataset "$work/data" --out "$work/det-changed" >/dev/null || fail "detect changed"
changed=(--sites "$work/det-changed/rubble-small/sites.json" --sites "$work/det-park/rubble-small/sites.json"
  --sites "$work/det-forster/rubble-small/sites.json")
one_line_error "changed sites fail" "$bin" eval regress --golden "$golden" "${changed[@]}"
if grep -q '^mittal / rubble-small: [0-9]* difference(s)' "$work/out.txt" && grep -q '^  disappeared #' "$work/out.txt" \
  && grep -q '^park / rubble-small: ok' "$work/out.txt"; then
  pass "the diff names the set and each site: $(grep -m1 '^  disappeared' "$work/out.txt")"
else
  fail "unreadable diff:"; head -n 10 "$work/out.txt"
fi
# Tolerances from the command line override the golden file's.
"$bin" eval regress --golden "$golden" "${sites[@]}" --score-tol 0.01 --position-tol 0.05 >/dev/null \
  && pass "tolerances from the command line" || fail "tolerances from the command line"
one_line_error "a missing set" "$bin" eval regress --golden "$golden" --sites "$work/det-mittal/rubble-small/sites.json"

# --update rewrites the file it is given (a copy here), and the copy then passes on the changed sites.
cp "$golden" "$work/golden-copy.json"
"$bin" eval regress --golden "$work/golden-copy.json" "${changed[@]}" --update >/dev/null || fail "--update"
"$bin" eval regress --golden "$work/golden-copy.json" "${changed[@]}" >/dev/null && pass "--update makes a golden file that passes" \
  || fail "the updated golden file does not pass"
cmp -s "$golden" "$work/golden-copy.json" && fail "--update did not change the copy"

one_line_error "one set given twice" "$bin" eval regress --golden "$golden" "${sites[@]}" --sites "$work/det-park/rubble-small/sites.json"
one_line_error "missing golden file" "$bin" eval regress --golden "$work/none.json" "${sites[@]}"
echo '{"format": "autoland-golden-sites", "version": 9}' >"$work/v9.json"
one_line_error "golden file of another version" "$bin" eval regress --golden "$work/v9.json" "${sites[@]}"
echo '[' >"$work/torn.json"
one_line_error "torn sites file" "$bin" eval regress --golden "$golden" --sites "$work/torn.json"
finish
