#!/usr/bin/env bash
# autoland campaign: a grid of two short missions flown in two shards and merged equals the same grid in one process;
# a rerun shard flies nothing it has recorded; a killed campaign resumes to the same result; another campaign's shard and
# bad input are one line each.
# Usage: campaign_cli.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

grid=(--presets rubble-field --seeds 7-8 --strategy lawnmower --depth truth --altitude-m 15 --methods mittal --confirm-looks 1)
for k in 1 2; do
  "$bin" campaign "${grid[@]}" --duration-s 8 --shard "$k/2" --out "$work/c" >"$work/shard$k.txt" 2>"$work/err.txt" \
    && pass "shard $k/2: $(head -n1 "$work/shard$k.txt")" || { fail "shard $k/2"; cat "$work/err.txt"; }
done
"$bin" campaign merge "$work/c" >"$work/merge.txt" 2>"$work/err.txt" && pass "merge: $(head -n1 "$work/merge.txt")" \
  || { fail "merge"; cat "$work/err.txt"; }
"$bin" campaign "${grid[@]}" --duration-s 8 --out "$work/one" >/dev/null 2>"$work/err.txt" || { fail "the one-process campaign"; cat "$work/err.txt"; }
if [[ -s $work/c/campaign.json ]] && diff <(jq -S . "$work/c/campaign.json") <(jq -S . "$work/one/campaign.json") >/dev/null; then
  pass "two shards merged equal the one-process campaign"
else
  fail "the merged campaign.json differs from the one-process one"
fi
jq -e '.format == "autoland-campaign" and (.missions | length) == 2 and (.conditions | length) == 2
       and ([.missions[] | select(.cause | length > 0)] | length) == 2
       and (.conditions[-1].missions == 2) and (.conditions[-1].landing_rate.n == 2)' "$work/c/campaign.json" >/dev/null \
  && pass "campaign.json: every mission with its cause, the conditions counted" || fail "campaign.json's content"
[[ $(wc -l <"$work/c/missions.csv") -eq 3 ]] && pass "missions.csv has a row per mission" || fail "missions.csv"
for id in rubble-field-s7-lawnmower rubble-field-s8-lawnmower; do
  [[ -s $work/c/missions/$id/mission.json && -s $work/c/missions/$id/mission.html ]] || fail "mission $id's files"
done
grep -q 'missions/rubble-field-s7-lawnmower/mission.html' "$work/c/report.html" && pass "the report links each mission's page" \
  || fail "report.html"
page_in_chromium "$work/c/report.html" 0 "the campaign's report"

# A rerun shard resumes: everything is recorded, nothing is flown again.
"$bin" campaign "${grid[@]}" --duration-s 8 --shard 1/2 --out "$work/c" >"$work/again.txt" 2>&1
grep -q '0 flown now (0 threw), 1 recorded before' "$work/again.txt" && pass "a rerun shard flies nothing it has recorded" \
  || { fail "the rerun shard"; cat "$work/again.txt"; }

# A kill (SIGKILL) while the second mission flies: the record of the first is complete, none of the second; the
# rerun flies only the second, and the campaign equals the uninterrupted one.
"$bin" campaign "${grid[@]}" --duration-s 8 --out "$work/killed" >/dev/null 2>&1 &
pid=$!
records=$work/killed/shards/shard-1-of-1/records.jsonl
for _ in $(seq 1 600); do
  [[ -s $records ]] && break
  sleep 0.1
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
n=$( [[ -f $records ]] && wc -l <"$records" || echo 0)
if [[ $n -eq 1 ]] && jq -e '.cause | length > 0' "$records" >/dev/null && [[ ! -e $work/killed/missions/rubble-field-s8-lawnmower/mission.json ]]; then
  pass "killed during the second mission: one complete record, no mission.json of the second"
else
  fail "the kill: $n records"
fi
"$bin" campaign "${grid[@]}" --duration-s 8 --out "$work/killed" >"$work/resumed.txt" 2>&1 || { fail "the resume after the kill"; cat "$work/resumed.txt"; }
grep -q '1 flown now (0 threw), 1 recorded before' "$work/resumed.txt" && pass "the resume flies only the mission the kill cut" \
  || { fail "the resume"; cat "$work/resumed.txt"; }
diff <(jq -S . "$work/killed/campaign.json") <(jq -S . "$work/one/campaign.json") >/dev/null \
  && pass "the resumed campaign equals the uninterrupted one" || fail "the resumed campaign.json differs"

one_line_error "another campaign in the same directory" "$bin" campaign "${grid[@]}" --duration-s 9 --shard 1/2 --out "$work/c"
one_line_error "seeds backwards" "$bin" campaign --seeds 9-7 --out "$work/bad"
one_line_error "an unknown preset" "$bin" campaign --presets moon --out "$work/bad"
one_line_error "an unknown strategy" "$bin" campaign --strategy spiral --out "$work/bad"
one_line_error "a duration of zero" "$bin" campaign --duration-s 0 --out "$work/bad"
one_line_error "a shard outside its count" "$bin" campaign "${grid[@]}" --duration-s 8 --shard 3/2 --out "$work/bad"
echo '{"presets": ["rubble-field"], "seedz": [1]}' >"$work/bad.json"
one_line_error "a campaign file with an unknown key" "$bin" campaign --file "$work/bad.json" --out "$work/bad"
echo '{"presets": []}' >"$work/empty.json"
one_line_error "an empty grid" "$bin" campaign --file "$work/empty.json" --out "$work/bad"
one_line_error "merge of no campaign" "$bin" campaign merge "$work/nothing-here"
[[ ! -e $work/bad/shards ]] && pass "bad input wrote nothing" || fail "bad input left $work/bad/shards"
finish
