#!/usr/bin/env bash
# Runs every libFuzzer target of the asan build (fuzz/, docs/reliability.md), one per core side by side, and prints each
# target's executions. A crash, leak, timeout or out-of-memory input is written to build/asan/fuzz/findings/<target>/
# and makes the exit status non-zero. The repository's seeds (fuzz/corpus, fuzz/regressions) are read, never
# written. Builds the asan preset first.
#
# Usage: scripts/fuzz.sh [SECONDS]      each target for SECONDS (default 60); new inputs are kept in
#                                       build/asan/fuzz/work/<target>, so that a later run goes on from them
#        scripts/fuzz.sh --runs N       each target for exactly N executions from the seeds alone, in a fresh
#                                       working corpus (CI): the same amount of work on any machine, where a
#                                       time limit would give a slower machine less
# A fixed seed (AUTOLAND_FUZZ_SEED, default 1) makes a run close to repeatable, not exactly: two runs of --runs 4000
# here reached coverage within 7 % of each other (the scratch paths carry the process id, and time and threads
# reach some readers). The files the targets write go to TMPDIR (default /dev/shm where it exists: the targets
# write a file or a dataset per execution).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=time
limit=${1:-60}
if [[ ${1:-} == --runs ]]; then
  mode=runs
  limit=${2:-}
fi
[[ $limit =~ ^[0-9]+$ && $limit -ge 1 ]] || {
  echo "fuzz.sh: give SECONDS or --runs N, a positive whole number, not '$limit'" >&2
  exit 2
}
seed=${AUTOLAND_FUZZ_SEED:-1}
scripts/build.sh asan >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-suppressions=$PWD/scripts/sanitizers/asan.supp:detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitizers/lsan.supp:print_suppressions=0}
[[ -z ${TMPDIR:-} && -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm
out=build/asan/fuzz
mkdir -p "$out/work"
# One target: its line of the table in $out/work/<target>.row; a finding, with its report, in <target>.report.
run_target() {
  local exe=$1 name=${1##*/fuzz_}
  local work=$out/work/$name stop
  if [[ $mode == runs ]]; then
    work=$out/work-runs/$name
    rm -rf "$work"
    stop=(-runs="$limit")
  else
    stop=(-max_total_time="$limit")
  fi
  mkdir -p "$work" "$out/findings/$name"
  touch "$out/work/$name.started"  # this run's findings are the files newer than this
  local seeds=(fuzz/corpus/"$name")
  [[ -d fuzz/regressions/$name ]] && seeds+=(fuzz/regressions/"$name")
  local log=$out/work/$name.log rc=0 start=$SECONDS
  rm -f "$out/work/$name.report"
  "$exe" -seed="$seed" "${stop[@]}" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$out/findings/$name/" "$work" "${seeds[@]}" >"$log" 2>&1 || rc=$?
  local execs rate findings secs=$((SECONDS - start))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  findings=$(find "$out/findings/$name" -type f -newer "$out/work/$name.started" | wc -l)
  printf '%-18s %12s %8s %10s %8s %s\n' "$name" "${execs:-?}" "$secs" "${rate:-?}" "$(ls "$work" | wc -l)" "$findings" \
    >"$out/work/$name.row"
  if [[ $rc -ne 0 || $findings -ne 0 ]]; then
    {
      echo "fuzz.sh: $name found something (exit $rc); its report:"
      grep -m 1 -A 25 -E "ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|fuzz finding|==ERROR" "$log" || tail -n 30 "$log"
    } >"$out/work/$name.report"
  fi
}
# The targets run side by side, as many at once as there are cores (AUTOLAND_JOBS), each on one; the table and
# any report are printed in the targets' order once all have ended.
jobs_max=${AUTOLAND_JOBS:-$(nproc)}
targets=()
for exe in "$out"/fuzz_*; do
  [[ -x $exe ]] || continue
  targets+=("$exe")
  while [[ $(jobs -rp | wc -l) -ge $jobs_max ]]; do wait -n || true; done
  run_target "$exe" &
done
wait
status=0
printf '%-18s %12s %8s %10s %8s %s\n' target executions seconds "execs/s" corpus findings
for exe in "${targets[@]}"; do
  name=${exe##*/fuzz_}
  cat "$out/work/$name.row" 2>/dev/null || echo "$name: no result" >&2
  if [[ -s $out/work/$name.report || ! -s $out/work/$name.row ]]; then
    status=1
    cat "$out/work/$name.report" >&2 2>/dev/null || true
  fi
done
exit $status
