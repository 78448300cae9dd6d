#!/usr/bin/env bash
# Abstention and top-1 safe rate by method, scene preset and height, from an evaluation's frames.csv, each with
# a 95 % Wilson interval. A frame abstains when the method has no candidate; the top-1 safe rate is over the
# frames with one. Usage: scripts/by-height.sh EVAL_DIR/frames.csv
set -euo pipefail
csv=${1:?usage: by-height.sh EVAL_DIR/frames.csv}
awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  {
    m = $col["method"]; h = $col["height_m"]
    for (pass = 0; pass < 2; ++pass) {
      k = m "," (pass ? "all" : $col["preset"]) "," h
      n[k]++
      if ($col["candidates"] + 0 == 0) ab[k]++
      else if ($col["top1"] != "") { with[k]++; safe[k] += $col["top1"] }
    }
  }
  function wilson(x, t,    p, d, c, w) {
    if (t == 0) return "-"
    p = x / t; d = 1 + 3.8416 / t; c = (p + 1.9208 / t) / d
    w = 1.96 * sqrt(p * (1 - p) / t + 0.9604 / (t * t)) / d
    return sprintf("\"%.2f [%.2f, %.2f]\"", p, (c - w < 0 ? 0 : c - w), (c + w > 1 ? 1 : c + w))
  }
  END {
    print "method,preset,height_m,frames,abstained,abstention,with_candidates,top1_safe,top1_safe_rate"
    for (k in n) printf "%s,%d,%d,%s,%d,%d,%s\n", k, n[k], ab[k], wilson(ab[k], n[k]), with[k], safe[k], wilson(safe[k], with[k])
  }' "$csv" | sort
