#!/usr/bin/env bash
# `deixis tune` end to end on a tiny arena: the files it writes, a tuned level that differs in one line,
# an unreachable target (exit 1), bad input (exit 2), a resume that continues exactly, and Ctrl-C.
set -euo pipefail
deixis=$1
root=$2
level=$3   # tests/levels/tune_arena.lvl: monster_speed from 1 to 4 takes the win rate from 100% to 0%
rm -rf "$root"
mkdir -p "$root"
fail() { echo "tune test: FAILED: $*" >&2; exit 1; }
tune=(tune "$level" --param monster_speed --range 1..4 --target 0.5 --tolerance 0.1 --runs-per-step 32 --max-runs 800 --jobs 2)

"$deixis" "${tune[@]}" --out "$root/a" > "$root/a.log" 2>&1 || fail "tune exited $?: $(tail -3 "$root/a.log")"
for f in tuned.lvl steps.csv steps.jsonl tune.png summary.json tune.json; do [ -s "$root/a/$f" ] || fail "no $f"; done
file "$root/a/tune.png" | grep -q 'PNG image' || fail "tune.png is not a PNG"
changed=$(diff "$level" "$root/a/tuned.lvl" || true)
[ "$(grep -c '^[<>]' <<< "$changed")" -eq 2 ] || fail "tuned.lvl differs in more than one line: $changed"
grep -q '^> monster_speed = [0-9.]*$' <<< "$changed" || fail "the changed line is not monster_speed: $changed"
python3 - "$root/a" <<'PY' || fail "summary.json or the step files are wrong"
import json, sys, csv
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
assert s["verdict"] == "found" and s["direction"] == "falls", s
lo, hi = s["search"]["win_rate_ci95"]
assert 0.4 <= lo and hi <= 0.6, s["search"]
v = s["verification"]
assert v["runs"] >= 256 and "contains_target" in v, v
steps = [json.loads(l) for l in open(d + "/steps.jsonl")]
rows = list(csv.DictReader(open(d + "/steps.csv")))
assert len(steps) == len(rows) == s["steps"] and sum(x["runs"] for x in steps) == s["runs_used"] <= 800
assert len({x["seed"] for x in steps} | {v["seed"]}) == len(steps) + 1, "seeds repeat"
PY

# Fan-out: every step's sweep as 4 shards through GNU parallel on this machine (--sshlogin :), as over
# ssh hosts: the same runs on the same seeds, so the same steps and the same tuned value.
"$deixis" "${tune[@]}" --sshlogin : --shards 4 --out "$root/f" > "$root/f.log" 2>&1 || fail "fan-out tune exited $?: $(tail -3 "$root/f.log")"
cmp -s "$root/a/steps.jsonl" "$root/f/steps.jsonl" || fail "the fanned-out tune took other steps"
cmp -s "$root/a/tuned.lvl" "$root/f/tuned.lvl" || fail "the fanned-out tune chose another value"
python3 -c "import json,sys; a,f=(json.load(open(d+'/summary.json'))['verification'] for d in sys.argv[1:]); assert a==f,(a,f)" \
  "$root/a" "$root/f" || fail "the fanned-out verification differs"
[ ! -e "$root/f/fanout/step0" ] || fail "the fan-out left its shards behind"

# Co-op: --players 2 tunes two autopilot heroes' win rate; tune.json and summary.json keep the count.
rc=0; "$deixis" tune "$level" --param monster_speed --range 1..4 --target 0.5 --runs-per-step 16 --max-runs 48 --jobs 2 \
  --players 2 --out "$root/p2" > "$root/p2.log" 2>&1 || rc=$?
[ "$rc" -le 1 ] || fail "a 2-player tune exited $rc: $(tail -2 "$root/p2.log")"
python3 -c "import json,sys; d=sys.argv[1]; assert json.load(open(d+'/tune.json'))['players']==2; assert json.load(open(d+'/summary.json'))['players']==2" \
  "$root/p2" || fail "the player count is not kept"
[ "$(wc -l < "$root/p2/steps.jsonl")" -ge 3 ] || fail "the 2-player tune measured fewer than the three first steps"

# The same arena as a TMX map: the same steps, and tuned.tmx differs from the map in that property only.
"$deixis" level convert "$level" "$root/arena.tmx" > /dev/null 2>&1 || fail "level convert"
"$deixis" tune "$root/arena.tmx" "${tune[@]:2}" --out "$root/t" > "$root/t.log" 2>&1 || fail "tune of a TMX map exited $?: $(tail -3 "$root/t.log")"
cmp -s "$root/a/steps.jsonl" "$root/t/steps.jsonl" || fail "the TMX map was tuned through other steps than the .lvl"
changed=$(diff "$root/arena.tmx" "$root/t/tuned.tmx" || true)
[ "$(grep -c '^[<>]' <<< "$changed")" -eq 2 ] || fail "tuned.tmx differs in more than one line: $changed"
grep -q '^>   <property name="monster_speed" type="float" value="[0-9.]*"/>$' <<< "$changed" || fail "tuned.tmx: $changed"

# Resume: the first three steps kept, the rest played again gives the same steps as the whole run.
mkdir -p "$root/b" && cp "$root/a/tune.json" "$root/b/" && head -3 "$root/a/steps.jsonl" > "$root/b/steps.jsonl"
"$deixis" tune --resume "$root/b" --jobs 1 > "$root/b.log" 2>&1 || fail "resume exited $?: $(tail -3 "$root/b.log")"
grep -q 'resuming .*: 3 complete steps kept' "$root/b.log" || fail "resume does not say what it kept"
cmp -s "$root/a/steps.jsonl" "$root/b/steps.jsonl" || fail "a resumed tune took other steps"
cmp -s "$root/a/tuned.lvl" "$root/b/tuned.lvl" || fail "a resumed tune chose another value"

# Ctrl-C: the step files stay complete and the message says what was kept and how to go on.
"$deixis" "${tune[@]}" --out "$root/c" > "$root/c.log" 2>&1 &
pid=$!
for _ in $(seq 50); do [ -s "$root/c/steps.jsonl" ] && break; sleep 0.1; done
kill -INT "$pid"
rc=0; wait "$pid" || rc=$?
if [ "$rc" -ne 0 ]; then
  [ "$rc" -eq 130 ] || fail "Ctrl-C exited $rc"
  grep -q "interrupted: .* keep the [0-9]* complete step.*Continue with: deixis tune --resume" "$root/c.log" || fail "Ctrl-C message: $(tail -2 "$root/c.log")"
  python3 -c "import json,sys; [json.loads(l) for l in open(sys.argv[1])]" "$root/c/steps.jsonl" || fail "steps.jsonl is not complete"
fi

# Unreachable: at 3.5 and more the autopilot never wins.
rc=0; "$deixis" tune "$level" --param monster_speed --range 3.5..4 --target 0.5 --runs-per-step 32 --jobs 2 --out "$root/u" > "$root/u.log" 2>&1 || rc=$?
[ "$rc" -eq 1 ] || fail "unreachable target exited $rc"
grep -q 'target unreachable: even at monster_speed = 3.5 the autopilot wins [0-9]*% .*, below the target 0.5' "$root/u.log" || fail "unreachable message: $(tail -1 "$root/u.log")"
[ ! -e "$root/u/tuned.lvl" ] || fail "an unreachable tune wrote tuned.lvl"

# Bad input: one line, exit 2, no runs.
bad() {
  local want=$1; shift
  rc=0; "$deixis" tune "$level" "$@" --out "$root/bad" > "$root/bad.log" 2>&1 || rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, not 2"
  [ "$(wc -l < "$root/bad.log")" -eq 1 ] || fail "$*: more than one line: $(cat "$root/bad.log")"
  grep -q -- "$want" "$root/bad.log" || fail "$*: message $(cat "$root/bad.log")"
}
bad "unknown key 'monster_sped' (did you mean monster_speed?)" --param monster_sped --target 0.5
bad "'name' is not a numeric level key" --param name --target 0.5
bad "'brain.grunt' is not a numeric level key" --param brain.grunt --target 0.5
bad "outside the range of monster_speed (0..50 in the level schema)" --param monster_speed --range 1..60 --target 0.5
bad "--target 1.5 is not a win rate" --param monster_speed --target 1.5
bad "--tolerance 0 is out of range" --param monster_speed --target 0.5 --tolerance 0
bad "--players: Value 5 not in range 1 to 4" --param monster_speed --target 0.5 --players 5
bad "--range expects LO..HI" --param monster_speed --range fast --target 0.5
bad "the range 3..1 is empty" --param monster_speed --range 3..1 --target 0.5
echo "tune test: ok"
