#!/usr/bin/env bash
# Runs every libFuzzer target of the asan build (fuzz/, docs/reliability.md) for SECONDS each, one after another,
# and prints each target's executions. New inputs go to build/asan/fuzz/work/<target> (the repository's seeds in
# fuzz/corpus are read, never written); a crash, leak, timeout or out-of-memory input is written to
# build/asan/fuzz/findings/<target>/ and makes the exit status non-zero. Builds the asan preset first.
# Usage: scripts/fuzz.sh [SECONDS]   (default 60; CI runs 30 for each of the five targets)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
# A fixed seed (AUTOLAND_FUZZ_SEED, default 1): a run explores the same inputs in the same order on any machine, a
# slower one a prefix of a faster one's, so that a CI run finds nothing a longer run here has not already met.
seed=${AUTOLAND_FUZZ_SEED:-1}
[[ $seconds =~ ^[0-9]+$ && $seconds -ge 1 ]] || { echo "fuzz.sh: SECONDS must be a positive whole number, not '$seconds'" >&2; exit 2; }
scripts/build.sh asan >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitizers/lsan.supp:print_suppressions=0}
out=build/asan/fuzz
status=0
printf '%-18s %12s %8s %10s %8s %s\n' target executions seconds "execs/s" corpus findings
for exe in "$out"/fuzz_*; do
  [[ -x $exe ]] || continue
  name=${exe##*/fuzz_}
  mkdir -p "$out/work/$name" "$out/findings/$name"
  seeds=(fuzz/corpus/"$name")
  [[ -d fuzz/regressions/$name ]] && seeds+=(fuzz/regressions/"$name")
  log=$out/work/$name.log
  rc=0
  "$exe" -seed="$seed" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$out/findings/$name/" "$out/work/$name" "${seeds[@]}" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  secs=$(sed -n 's/^stat::total_time_in_seconds: *//p' "$log" | tail -n 1)  # absent in older libFuzzers
  secs=${secs:-$seconds}
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  findings=$(find "$out/findings/$name" -type f | wc -l)
  printf '%-18s %12s %8s %10s %8s %s\n' "$name" "${execs:-?}" "$secs" "${rate:-?}" "$(ls "$out/work/$name" | wc -l)" "$findings"
  if [[ $rc -ne 0 || $findings -ne 0 ]]; then
    status=1
    echo "fuzz.sh: $name found something (exit $rc); its report:" >&2
    grep -m 1 -A 25 -E "ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|fuzz finding|==ERROR" "$log" >&2 || tail -n 30 "$log" >&2
  fi
done
exit $status
