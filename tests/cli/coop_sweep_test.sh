#!/usr/bin/env bash
# sweep --players N: co-op runs (every hero on the autopilot), each run line naming its heroes; --set
# changes a level key for every run; bad values exit 2 with one line.
set -euo pipefail
deixis=$1
root=$2
level=$3   # tests/levels/tune_arena.lvl: a small arena
rm -rf "$root"
mkdir -p "$root"
fail() { echo "coop sweep test: FAILED: $*" >&2; exit 1; }

"$deixis" sweep "$level" --runs 8 --jobs 2 --out "$root/one" > "$root/one.log" 2>&1 || fail "1 player: $(tail -2 "$root/one.log")"
"$deixis" sweep "$level" --runs 8 --jobs 2 --players 2 --out "$root/two" > "$root/two.log" 2>&1 || fail "2 players: $(tail -2 "$root/two.log")"
"$deixis" sweep "$level" --runs 8 --jobs 1 --players 2 --out "$root/two1" > "$root/two1.log" 2>&1 || fail "2 players, 1 job"
cmp -s "$root/two/runs.jsonl" "$root/two1/runs.jsonl" || fail "co-op runs depend on the number of workers"
python3 - "$root" <<'PY' || fail "run lines"
import json, sys
d = sys.argv[1]
one = [json.loads(l) for l in open(d + "/one/runs.jsonl")]
two = [json.loads(l) for l in open(d + "/two/runs.jsonl")]
assert all("players" not in r for r in one), "a one-player line changed"
assert all(r["players"] == 2 and len(r["heroes"]) == 2 for r in two), two[0]
assert json.load(open(d + "/two/sweep.json"))["players"] == 2
assert [r["hash"] for r in one] != [r["hash"] for r in two], "two heroes played like one"
PY

# --set: the runs play the changed value (the arena's monsters at speed 4 always win).
"$deixis" sweep "$level" --runs 8 --jobs 2 --set monster_speed=4 --out "$root/set" > "$root/set.log" 2>&1 || fail "--set"
python3 -c "import json,sys; r=[json.loads(l) for l in open(sys.argv[1])]; assert all(x['outcome']!='completed' for x in r), r" \
  "$root/set/runs.jsonl" || fail "--set monster_speed=4 still won"

bad() {
  local want=$1; shift
  rc=0; "$deixis" sweep "$level" --runs 2 "$@" --out "$root/bad" > "$root/bad.log" 2>&1 || rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, not 2"
  grep -q -- "$want" "$root/bad.log" || fail "$*: message $(cat "$root/bad.log")"
}
bad "players" --players 5
bad "players" --players 0
bad "--set expects KEY=VALUE" --set monster_speed
bad "unknown key 'monster_sped'" --set monster_sped=2
bad "out of range" --set monster_speed=99
bad "cannot read brain.thief file" --set brain.thief=nope.pl   # a brain named by --set is loaded, not ignored
echo "coop sweep test: ok"
