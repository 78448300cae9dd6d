# Shared helpers of the command-line test scripts: counters, pass/fail lines and the one-line-error check.
# Source it from a script called as `SCRIPT AUTOLAND WORKDIR`: it sets $bin and $work and empties the work
# directory (a script that sets $work itself keeps it). End with `finish`.
if [[ -z ${work:-} ]]; then
  bin=$1
  work=$2
  rm -rf "$work"
  mkdir -p "$work"
fi
failures=0
passes=0
pass() { echo "ok   $1"; passes=$((passes + 1)); }
fail() { echo "FAIL $1"; failures=$((failures + 1)); }

# one_line_error NAME COMMAND...: the command must exit non-zero with exactly one line on stderr.
one_line_error() {
  local name=$1
  shift
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local rc=$?
  if [[ $rc -ne 0 && $(wc -l <"$work/err.txt") -eq 1 ]]; then
    pass "$name: rc=$rc: $(cat "$work/err.txt")"
  else
    fail "$name: rc=$rc, stderr:"
    cat "$work/err.txt"
  fi
}

finish() {
  echo "$passes passed, $failures failed"
  [[ $failures -eq 0 ]]
}
