#!/usr/bin/env bash
# play --campaign headless: one line per level and an end line, the second level started with the first's
# score and health; bad campaign files and a level missing mid-campaign as one clear error each; the
# high-score table through --scores (written, read again, broken files moved aside, unwritable places,
# two games saving at once).
set -euo pipefail
deixis=$1
root=$2
src=$3
rm -rf "$root"
mkdir -p "$root"
cd "$src"
fail() { echo "campaign test: FAILED: $*" >&2; exit 1; }
levels=tests/levels

# --- two levels: two lines, then the end line; the totals add up, health carries --------------------
"$deixis" play --campaign $levels/campaign_two.txt --headless --autopilot > "$root/two.out" 2> "$root/two.err" \
  || fail "two-level campaign: exit $? ($(cat "$root/two.err"))"
o=$root/two.out
[ "$(grep -c '^campaign level ' $o)" = 2 ] || fail "not two level lines: $(cat $o)"
re='^campaign level ([0-9])/2 ([^:]*): ([a-z_]*), score ([0-9]+) \(total ([0-9]+)\), health ([0-9]+), ([0-9]+) ticks$'
l1=$(sed -n 1p $o); l2=$(sed -n 2p $o)
[[ $l1 =~ $re ]] || fail "line 1: $l1"
[ "${BASH_REMATCH[1]}" = 1 ] && [ "${BASH_REMATCH[2]}" = tests/levels/campaign_one.lvl ] && [ "${BASH_REMATCH[3]}" = completed ] \
  || fail "level 1 not completed: $l1"
s1=${BASH_REMATCH[4]}; h1=${BASH_REMATCH[6]}; t1=${BASH_REMATCH[7]}
[ "$s1" = 200 ] || fail "level 1 scored $s1, not its two treasures: $l1"
[[ $l2 =~ $re ]] || fail "line 2: $l2"
[ "${BASH_REMATCH[2]}" = tests/levels/campaign_two.lvl ] && [ "${BASH_REMATCH[3]}" = completed ] || fail "level 2: $l2"
s2=${BASH_REMATCH[4]}; total2=${BASH_REMATCH[5]}; h2=${BASH_REMATCH[6]}; t2=${BASH_REMATCH[7]}
[ "$total2" = $((s1 + s2)) ] || fail "level 2 did not start with level 1's score: $l1 / $l2"
# No drain, nothing hurts: level 2 starts with level 1's 60 (more than half its own hero_health 100), not 100.
[ "$h1" = 60 ] && [ "$h2" = 60 ] || fail "health not carried: $l1 / $l2"
grep -qx "campaign $levels/campaign_two.txt: completed, 2/2 levels, score $total2, $((t1 + t2)) ticks" $o \
  || fail "end line: $(tail -1 $o)"

# --- the same campaign twice gives the same lines (the autopilot, the levels: all deterministic) -------
"$deixis" play --campaign $levels/campaign_two.txt --headless > "$root/again.out" 2>/dev/null
cmp -s "$o" "$root/again.out" || fail "a second run differs: $(diff "$o" "$root/again.out")"

# --- bad input: one clear line each, DESIGN's exit codes -----------------------------------------------
set +e
"$deixis" play --campaign $levels/campaign_bad.txt --headless > /dev/null 2> "$root/bad.err"; rc=$?
set -e
[ $rc = 1 ] || fail "bad campaign: exit $rc"
grep -qx "tests/levels/campaign_bad.txt:3:3: error: 'campaign_two.txt' is not a level file (one path a line: .lvl, .tmx, .tmj or .json; # starts a comment)" \
  "$root/bad.err" || fail "bad campaign message: $(cat "$root/bad.err")"
set +e
"$deixis" play --campaign $levels/campaign_missing.txt --headless > "$root/missing.out" 2> "$root/missing.err"; rc=$?
set -e
[ $rc = 2 ] || fail "missing level: exit $rc"
grep -q '^campaign level 1/2 .*: completed' "$root/missing.out" || fail "level 1 not played before the missing one: $(cat "$root/missing.out")"
grep -q "no_such_level.lvl" "$root/missing.err" || fail "the missing level is not named: $(cat "$root/missing.err")"
grep -qx "tests/levels/campaign_missing.txt:3:1: error: level 2 of 2 (no_such_level.lvl) did not load: the campaign stops here" \
  "$root/missing.err" || fail "no campaign position: $(cat "$root/missing.err")"
set +e
"$deixis" play --campaign "$root/nothing.txt" --headless > /dev/null 2> "$root/none.err"; rc=$?
set -e
[ $rc = 2 ] && [ "$(wc -l < "$root/none.err")" = 1 ] && grep -q "nothing.txt" "$root/none.err" || fail "missing campaign: exit $rc, $(cat "$root/none.err")"
set +e
"$deixis" play levels/tutorial.lvl --campaign --headless > /dev/null 2> "$root/both.err"; rc=$?
[ $rc = 2 ] || fail "LEVEL and --campaign: exit $rc"
"$deixis" play --campaign --headless --record "$root/x.replay" > /dev/null 2> "$root/rec.err"; rc=$?
[ $rc = 2 ] && grep -q -- "--record takes one level" "$root/rec.err" || fail "--campaign --record: exit $rc, $(cat "$root/rec.err")"
"$deixis" play --campaign levels/tutorial.lvl --headless > /dev/null 2> "$root/lvl.err"; rc=$?
[ $rc = 2 ] && [ "$(wc -l < "$root/lvl.err")" = 1 ] || fail "--campaign LEVEL: exit $rc, $(cat "$root/lvl.err")"
set -e

# --- high scores: a run writes the table, a second run reads it and ranks against it ---------------------
table=$root/scores/scores.json
"$deixis" play --campaign $levels/campaign_two.txt --headless --scores "$table" --name ann > "$root/s1.out" 2>&1 || fail "scores run 1"
grep -qx "high score: ANN $total2 is number 1 of campaign:campaign_two ($table)" "$root/s1.out" || fail "run 1: $(cat "$root/s1.out")"
"$deixis" play --campaign $levels/campaign_two.txt --headless --scores "$table" --name bob > "$root/s2.out" 2>&1 || fail "scores run 2"
grep -qx "high score: BOB $total2 is number 2 of campaign:campaign_two ($table)" "$root/s2.out" || fail "run 2 did not read run 1's table: $(cat "$root/s2.out")"
[ "$(jq -r '.tables["campaign:campaign_two"] | map(.name) | join(",")' "$table")" = "ANN,BOB" ] || fail "table: $(cat "$table")"
# One level, headless: its own table, under the level's name.
"$deixis" play $levels/campaign_one.lvl --headless --ticks 600 --scores "$table" > "$root/s3.out" 2>&1 || fail "level scores"
grep -q "^high score: BOT 200 is number 1 of level:Campaign one" "$root/s3.out" || fail "level table: $(cat "$root/s3.out")"
# Without --scores a headless run writes no table, not even the user's.
XDG_DATA_HOME=$root/xdg "$deixis" play $levels/campaign_one.lvl --headless --ticks 600 > /dev/null 2>&1
[ ! -e "$root/xdg/deixis/scores.json" ] || fail "a headless run without --scores wrote the user's table"

# A cut-short file: moved aside (named), a fresh table, exit 0.
printf '{"version": 1, "tables": {"campaign:campaign_two": [{"name": "AN' > "$root/cut.json"
"$deixis" play --campaign $levels/campaign_two.txt --headless --scores "$root/cut.json" > "$root/cut.out" 2> "$root/cut.err" \
  || fail "cut-short table: exit $?"
grep -q "cut.json.broken-1" "$root/cut.err" || fail "cut-short file not named as moved aside: $(cat "$root/cut.err")"
[ -f "$root/cut.json.broken-1" ] && jq -e '.tables["campaign:campaign_two"] | length == 1' "$root/cut.json" > /dev/null \
  || fail "after a cut-short file: $(cat "$root/cut.json")"
# A directory in its place: moved aside too.
mkdir -p "$root/dir.json/inside"
"$deixis" play --campaign $levels/campaign_two.txt --headless --scores "$root/dir.json" > /dev/null 2> "$root/dir.err" || fail "directory: exit $?"
grep -q "dir.json.broken-1" "$root/dir.err" && [ -d "$root/dir.json.broken-1/inside" ] && [ -f "$root/dir.json" ] \
  || fail "directory in the table's place: $(cat "$root/dir.err")"
# Nowhere to write (a file where the folder should be; also read-only when not root): one line, exit 0.
touch "$root/plain"
"$deixis" play --campaign $levels/campaign_two.txt --headless --scores "$root/plain/deixis/scores.json" > /dev/null 2> "$root/ro.err" \
  || fail "unwritable place: exit $?"
[ "$(wc -l < "$root/ro.err")" = 1 ] && grep -q "plain/deixis/scores.json" "$root/ro.err" || fail "unwritable place: $(cat "$root/ro.err")"
mkdir -p "$root/ro"; chmod 0555 "$root/ro"
"$deixis" play --campaign $levels/campaign_two.txt --headless --scores "$root/ro/deixis/scores.json" > /dev/null 2> "$root/ro2.err" \
  || fail "read-only place: exit $?"
if [ "$(id -u)" != 0 ]; then grep -q "ro/deixis/scores.json" "$root/ro2.err" || fail "read-only place: $(cat "$root/ro2.err")"; fi
chmod 0755 "$root/ro"

# Two games saving at once, many times: the file always parses, and holds every entry that made the table.
for i in 1 2 3 4 5; do
  "$deixis" play $levels/campaign_one.lvl --headless --ticks 300 --scores "$root/race.json" --name aaa > /dev/null 2>&1 &
  "$deixis" play $levels/campaign_one.lvl --headless --ticks 300 --scores "$root/race.json" --name bbb > /dev/null 2>&1 &
  wait
  jq -e . "$root/race.json" > /dev/null || fail "concurrent saves left an unreadable file: $(cat "$root/race.json")"
done
[ "$(jq '.tables["level:Campaign one"] | length' "$root/race.json")" = 10 ] || fail "entries lost: $(cat "$root/race.json")"
ls "$root"/race.json.broken-* > /dev/null 2>&1 && fail "a concurrent save was taken for a broken file"
echo "campaign test: ok"
