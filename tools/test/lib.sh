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

# page_in_chromium PAGE MIN_FIGURES WHAT: opens an HTML page of autoland's in headless Chromium; its own check
# (<body data-status>) must say ok with at least MIN_FIGURES figures, and the console must show no script
# error. The rendered DOM is left in $work/dom.html; returns non-zero when Chromium is missing.
page_in_chromium() {
  local page=$1 min_figures=$2 what=$3
  local chromium_bin
  chromium_bin=$(command -v chromium || command -v chromium-browser || true)
  if [[ -z $chromium_bin ]]; then
    fail "chromium is not installed (scripts/install-deps.sh --tests installs it)"
    return 1
  fi
  timeout 120 "$chromium_bin" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run \
    --user-data-dir="$work/chromium-profile" --virtual-time-budget=10000 --dump-dom "file://$(realpath "$page")" \
    >"$work/dom.html" 2>"$work/chromium.err"
  local status figures
  status=$(grep -o 'data-status="[^"]*"' "$work/dom.html" | head -n1)
  figures=$(grep -o 'data-figures="[0-9]*"' "$work/dom.html" | grep -o '[0-9]*')
  if [[ $status == 'data-status="ok"' && ${figures:-0} -ge $min_figures ]]; then
    pass "chromium loaded $what: $status, $figures figures"
  else
    fail "chromium on $what: ${status:-no status} figures=${figures:-none}"
    tail -n 5 "$work/chromium.err"
  fi
  grep -q 'Uncaught' "$work/chromium.err" && fail "script errors in the console: $(grep Uncaught "$work/chromium.err")"
  return 0
}

finish() {
  echo "$passes passed, $failures failed"
  [[ $failures -eq 0 ]]
}
