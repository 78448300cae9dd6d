#!/usr/bin/env bash
# The baselines from the command line: train hinzmann on a rendered dataset, detect with all four methods,
# tune one on an analytic dataset and use the result; bad models and parameter files.
# Usage: baselines_cli.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

"$bin" scene generate --preset city-block --size 60 --seed 2 --out "$work/scene" >/dev/null || fail "scene"
"$bin" render --scene "$work/scene" --out "$work/data" --positions 3 --scene-id city >/dev/null || fail "render"
if "$bin" train hinzmann --dataset "$work/data" --out "$work/model.yml" >"$work/out.txt"; then
  pass "train hinzmann: $(cat "$work/out.txt")"
else
  fail "train hinzmann"
fi
for m in mittal park forster hinzmann px4slp; do
  extra=()
  [[ $m == hinzmann ]] && extra=(--model "$work/model.yml")
  [[ $m == px4slp ]] && extra=(--preset px4-sim)
  # Eight frames of each: hinzmann takes about 0.4 s a frame.
  if "$bin" detect --method "$m" "${extra[@]}" --dataset "$work/data" --max-frames 8 --out "$work/det-$m" --save-costmaps >"$work/out.txt" \
    && grep -q "\"method\": \"$m\"" "$work/det-$m/city/sites.json"; then
    pass "detect $m: $(head -n1 "$work/out.txt")"
  else
    fail "detect $m"
  fi
done
# Without --save-costmaps too, hinzmann gets the frames' colour and uses its forest (not degraded).
"$bin" detect --method hinzmann --model "$work/model.yml" --dataset "$work/data" --max-frames 4 --out "$work/det-plain" >/dev/null \
  && grep -q '"degraded": 0' "$work/det-plain/city/sites.json" && pass "hinzmann uses its forest without pictures" \
  || fail "hinzmann ran degraded without --save-costmaps"
"$bin" dataset analytic --world flat-roof --out "$work/analytic" >/dev/null || fail "analytic dataset"
if "$bin" tune --method park --dataset "$work/analytic" --out "$work/park.json" >"$work/out.txt"; then
  pass "tune park: $(cat "$work/out.txt")"
else
  fail "tune park"; cat "$work/out.txt"
fi
"$bin" detect --method park --params "$work/park.json" --dataset "$work/analytic" --out "$work/det-tuned" >/dev/null \
  && pass "detect with the tuned parameters" || fail "detect with the tuned parameters"

one_line_error "missing model" "$bin" detect --method hinzmann --model "$work/none.yml" --dataset "$work/data" --out "$work/x1"
echo "not: a model" >"$work/bad.yml"
one_line_error "foreign model" "$bin" detect --method hinzmann --model "$work/bad.yml" --dataset "$work/data" --out "$work/x2"
echo "{" >"$work/bad.json"
one_line_error "corrupt params file" "$bin" detect --method park --params "$work/bad.json" --dataset "$work/data" --out "$work/x3"
echo '{"params": {"wings": 2}}' >"$work/wings.json"
one_line_error "unknown parameter in params file" "$bin" detect --method park --params "$work/wings.json" --dataset "$work/data" --out "$work/x4"
one_line_error "preset for a baseline" "$bin" detect --method forster --preset real --dataset "$work/data" --out "$work/x5"
one_line_error "px4slp with mittal's preset" "$bin" detect --method px4slp --preset sim --dataset "$work/data" --out "$work/x6"
one_line_error "px4slp with an absurd grid" "$bin" detect --method px4slp --grid-m -5 --dataset "$work/data" --out "$work/x7"
one_line_error "a model for a method that reads none" "$bin" detect --method px4slp --model "$work/model.yml" --dataset "$work/data" --out "$work/x8"
one_line_error "a fraction for an integer parameter" "$bin" detect --method px4slp --param n_points_threshold=2.5 --dataset "$work/data" --out "$work/x9"
"$bin" detect --method px4slp --grid-m 20 --max-frames 2 --dataset "$work/data" --out "$work/det-grid20" >/dev/null \
  && grep -q '"grid_size_m": 20' "$work/det-grid20/city/sites.json" && pass "px4slp --grid-m 20 reaches its params" \
  || fail "px4slp --grid-m 20"
one_line_error "train on no dataset" "$bin" train hinzmann --dataset "$work/none" --out "$work/m2.yml"
for o in x1 x2 x3 x4 x5 x6 x7 x8 x9; do [[ -e "$work/$o" ]] && fail "$o: output written despite the error"; done
finish
