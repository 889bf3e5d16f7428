#!/usr/bin/env bash
# Sweep merges and summaries: shards of two versions of a level are refused by name; a merge from another
# directory finds the level beside the shards' plan (or says it is needed only for pictures); the
# summary's fields; an earliest death's command reproduces that run; --scale; a 400x300 map's heat map.
set -euo pipefail
deixis=$1
root=$2
src=$3   # the source tree (levels/)
rm -rf "$root"
mkdir -p "$root/proj" "$root/elsewhere"
fail() { echo "sweep merge test: FAILED: $*" >&2; exit 1; }
cd "$root/proj"
cp "$src/levels/tutorial.lvl" crypt.lvl

# Two versions of one level between the shards: refused, naming the level.
"$deixis" sweep crypt.lvl --runs 4 --shard 0/2 --out s0 > s0.log 2>&1 || fail "shard 0: $(tail -3 s0.log)"
sed -i 's/^time_limit = .*/time_limit = 170/' crypt.lvl
"$deixis" sweep crypt.lvl --runs 4 --shard 1/2 --out s1 > s1.log 2>&1 || fail "shard 1"
set +e
"$deixis" sweep merge s0 s1 --out m > m.log 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "merging two versions of a level: exit $rc, expected 1"
grep -q "s1: error: level crypt.lvl differs from shard s0's (content hash 0x[0-9a-f]* here, 0x[0-9a-f]* there)" m.log \
  || fail "no refusal naming the level: $(cat m.log)"

# Merge from another directory: the level is found relative to the shards' plan.
"$deixis" sweep crypt.lvl --runs 4 --shard 0/2 --out s0 > s0.log 2>&1 || fail "shard 0 again"
cd "$root/elsewhere"
"$deixis" sweep merge ../proj/s0 ../proj/s1 --out m > m.log 2>&1 || fail "merge from elsewhere: $(tail -3 m.log)"
[ -s m/crypt-damage.png ] && [ -s m/crypt-outcomes.png ] || fail "merge from elsewhere: no pictures: $(cat m.log)"
# ... and without the level, the numbers are merged and the message says why there are no pictures.
mv ../proj/crypt.lvl ../proj/crypt.moved
set +e
"$deixis" sweep merge ../proj/s0 ../proj/s1 --out m2 > m2.log 2>&1
rc=$?
set -e
mv ../proj/crypt.moved ../proj/crypt.lvl
[ "$rc" -eq 2 ] || fail "merge without the level: exit $rc, expected 2"
grep -q "crypt.lvl: not found (looked for .*); the level is needed only for its pictures" m2.log || fail "no clear message: $(cat m2.log)"
cmp -s m/runs.jsonl m2/runs.jsonl && cmp -s m/summary.json m2/summary.json || fail "numbers differ without the level"

# The summary: time in seconds, time-ups, medians, damage with an interval, the earliest deaths.
jq -e '.levels[0] | has("finish_s_median") and has("finish_s_p90") and has("time_up") and has("score_median")
       and has("health_end_median") and has("treasure_median") and has("thefts_median") and has("kills_median")
       and (.damage_per_run | has("median") and has("mean") and (.mean_ci95 | length == 2)) and has("worst_runs")
       and (has("ticks_median") | not)' m/summary.json > /dev/null || fail "summary.json fields: $(cat m/summary.json)"
head -1 m/summary.csv | grep -q 'time_up,deaths,finish_s_median,finish_s_p90,score_median,health_end_median,treasure_median,thefts_median,kills_median,damage_per_run_median,damage_per_run_mean,damage_per_run_mean_lo,damage_per_run_mean_hi' \
  || fail "summary.csv header: $(head -1 m/summary.csv)"
grep -q 'to finish, s' m.log && grep -q 'time' m.log || fail "the table has no labelled time unit"

# An earliest death replays alone: run 2 of the dungeon (sweep seed 1) dies; its command records it.
cd "$root/proj"
"$deixis" sweep "$src/levels/dungeon.lvl" --runs 14 --shard 2/14 --out d > d.log 2>&1 || fail "dungeon run 2: $(tail -3 d.log)"
command=$(jq -r '.levels[0].worst_runs[0].command' d/summary.json)
[ "$(jq -r '.levels[0].worst_runs[0].run' d/summary.json)" = 2 ] || fail "run 2 is not listed as a death: $command"
grep -qF -- "$command" d.log || fail "the table does not print the command"
case "$command" in *" play "*" --headless --autopilot --seed "*" --ticks "*" --record "*) ;; *) fail "command: $command";; esac
eval "\"\$deixis\" ${command#* }" > play.log 2>&1 || fail "the printed command failed: $command: $(cat play.log)"
replay=${command##* --record }
"$deixis" replay "$replay" --verify > verify.log 2>&1 || fail "its replay does not verify: $(cat verify.log)"
want=$(jq -r 'select(.run == 2) | .hash' d/runs.jsonl)
grep -q "final hash $want" verify.log || fail "the replayed run ends with another hash than run 2 ($want): $(cat verify.log)"
jq -r 'select(.run == 2) | .outcome' d/runs.jsonl | grep -qx died || fail "run 2 did not die"

# --scale fixes the top of the colour scale (two sweeps compare by colour): same runs, other picture.
"$deixis" sweep "$src/levels/dungeon.lvl" --runs 14 --shard 2/14 --scale 500 --out d500 > d500.log 2>&1 || fail "--scale"
cmp -s d/runs.jsonl d500/runs.jsonl || fail "--scale changed the runs"
cmp -s d/dungeon-damage.png d500/dungeon-damage.png && fail "--scale 500 drew the same heat map"
if "$deixis" sweep crypt.lvl --runs 1 --scale -3 --out bad > bad.log 2>&1; then fail "--scale -3 accepted"; fi

# A 400x300 map: a heat map of sane size (the map's longer side at most 1600 px), damage visible.
python3 - <<'PY'
w, h = 400, 300
rows = [['#'] * w] + [['#'] + ['.'] * (w - 2) + ['#'] for _ in range(h - 2)] + [['#'] * w]
rows[1][1] = '@'; rows[h - 2][w - 2] = 'X'
for x in (3, 4, 5): rows[2][x] = 'g'
open('big.lvl', 'w').write('name = Big Field\ntime_limit = 60\nmap:\n' + '\n'.join(''.join(r) for r in rows) + '\n')
PY
"$deixis" sweep big.lvl --runs 2 --ticks 600 --out big > big.log 2>&1 || fail "400x300 sweep: $(tail -3 big.log)"
size=$(file big/big-damage.png | grep -o '[0-9]* x [0-9]*')
width=${size% x *}
height=${size#* x }
[ "$width" -le 1700 ] && [ "$height" -le 1500 ] && [ "$width" -ge 800 ] || fail "400x300 heat map is $size px"
echo "sweep merge test: ok"
