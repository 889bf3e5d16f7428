#!/usr/bin/env bash
# deixis why on the golden dungeon replay: grunt #31 chases the hero's last-seen place until tick 818 and
# stops at 819 (the hero drank a potion); the text and --json say the same; --not names the failing atom;
# bad input is one stderr line with exit 1 or 2.
set -euo pipefail
deixis=$1
root=$2
src=$3
rm -rf "$root"
mkdir -p "$root"
cd "$src"   # brain files then print as assets/brains/grunt.pl
fail() { echo "why test: FAILED: $*" >&2; exit 1; }
replay=tests/replays/dungeon.replay

# The chase, as text: the behaviour, its goal path with file:line, the proof down to sensors, the grants.
"$deixis" why $replay --npc 31 --tick 818 > "$root/818.txt" || fail "why at 818: exit $?"
t=$root/818.txt
grep -qx "grunt #31 after tick 818 (brain assets/brains/grunt.pl)" $t || fail "heading: $(head -1 $t)"
grep -q "^behaviour chase on slot 0 = hero #0 at [0-9.]* m.*: strength 1 (its target this tick)$" $t || fail "no chase: $(cat $t)"
grep -q "goal path: goal(near, 1, last_seen) at assets/brains/grunt.pl:25 asserts 1 (last_seen(0) holds) -> near(0) strength 1 (false) -> chase" $t \
  || fail "goal path: $(cat $t)"
grep -q "last_seen(0) is true, by assets/brains/grunt.pl:20  last_seen(X) :- hero(X), \\\\+ visible(X), \\\\+ heard(X), \\\\+ lost(X), \\\\+ hero_powered." $t \
  || fail "proof: $(cat $t)"
grep -q '^        \\+ hero_powered holds (hero_powered false): sensor, the hero is not powered$' $t || fail "sensor leaf: $(cat $t)"
grep -q "^  legs: chase (slot 0, priority 2, .*); lost by wander (priority 0.3, " $t || fail "grants: $(cat $t)"
grep -q "^state: the replay's checkpoint hash at tick 840 matched" $t || fail "no check against the replay: $(tail -1 $t)"

# The same as JSON: it parses, and agrees with the text.
"$deixis" why $replay --npc 31 --tick 818 --json > "$root/818.json" || fail "--json: exit $?"
j=$root/818.json
[ "$(jq -r '.entity, .kind, .tick, .brain' $j | tr '\n' ' ')" = "31 grunt 818 assets/brains/grunt.pl " ] || fail "json heading: $(head -c 300 $j)"
[ "$(jq -r '[.behaviors[] | "\(.behavior)(\(.slot))"] | join(",")' $j)" = "chase(0),wander(0)" ] || fail "json behaviours"
[ "$(jq -r '.behaviors[0].paths[0].text' $j)" = "$(sed -n 's/^  goal path: //p' $t | head -1)" ] || fail "json path text differs from the text"
[ "$(jq -r '.behaviors[0].conditions[0] | "\(.atom) \(.truth) \(.rule.at)"' $j)" = "last_seen(0) true assets/brains/grunt.pl:20" ] \
  || fail "json proof"
[ "$(jq -r '.behaviors[0].conditions[0].children[4] | "\(.atom) \(.negated) \(.holds) \(.kind)"' $j)" = "hero_powered true true sensor" ] \
  || fail "json sensor leaf"
[ "$(jq -r '.resources[] | select(.resource == "legs") | "\(.holder) \(.lost[0].behavior)"' $j)" = "chase wander" ] || fail "json grants"
jq -e '.checked | test("checkpoint hash at tick 840 matched")' $j > /dev/null || fail "json check"

# One tick later it has stopped: --not on chase and on the atom name the literal that failed.
"$deixis" why $replay --npc 31 --tick 819 chase --not > "$root/819.txt" || fail "why --not: exit $?"
grep -q "goal path: goal(near, 1, last_seen) at assets/brains/grunt.pl:25: not asserted, its condition last_seen(0) does not hold" "$root/819.txt" \
  || fail "--not path: $(cat $root/819.txt)"
"$deixis" why $replay --npc 31 --tick 819 'last_seen(0)' --not > "$root/819a.txt" || fail "why atom --not: exit $?"
grep -q "^last_seen(0) is false, no rule for it holds$" "$root/819a.txt" || fail "--not root: $(cat $root/819a.txt)"
grep -q '^    \\+ hero_powered fails (hero_powered true): sensor, the hero drank a potion and is powered$' "$root/819a.txt" \
  || fail "--not names the failing atom: $(cat $root/819a.txt)"
[ "$("$deixis" why $replay --npc 31 --tick 819 'last_seen(0)' --not --json | jq -r '.atoms[0].children[0] | "\(.atom) \(.negated) \(.truth) \(.fails_rule.at)"')" \
  = "hero_powered true true assets/brains/grunt.pl:20" ] || fail "--not json"

# Bad input: one line on stderr, exit 1 or 2, never a crash.
bad() {
  local want=$1 re=$2
  shift 2
  set +e
  "$deixis" "$@" > "$root/bad.out" 2> "$root/bad.err"
  local rc=$?
  set -e
  [ "$rc" -eq "$want" ] || fail "$*: exit $rc, expected $want ($(cat $root/bad.err))"
  [ "$(wc -l < "$root/bad.err")" -eq 1 ] || fail "$*: not one line: $(cat $root/bad.err)"
  grep -q -- "$re" "$root/bad.err" || fail "$*: message: $(cat $root/bad.err)"
  [ ! -s "$root/bad.out" ] || fail "$*: printed something on stdout"
}
head -c 300 $replay > "$root/cut.replay"
bad 1 "cut.replay: error: truncated replay" why "$root/cut.replay" --npc 31 --tick 818
bad 2 "error: tick 4000 is past the end of the replay (3000 ticks)" why $replay --npc 31 --tick 4000
bad 2 "error: tick 700: no live monster with id 27" why $replay --npc 27 --tick 700
bad 2 "error: tick 818: entity 0 is a hero, not a monster with a brain" why $replay --npc 0 --tick 818
bad 2 "error: tick 818: unknown predicate 'frob' (not in this brain)" why $replay --npc 31 --tick 818 'frob(0)'
bad 2 "'prey' is about a slot: write prey(SLOT), SLOT 0..7" why $replay --npc 31 --tick 818 prey
bad 2 "cannot read replay file" why "$root/missing.replay" --npc 31 --tick 818
bad 2 "is a level: say who plays the hero" why levels/dungeon.lvl --npc 31 --tick 818

# A level with the autopilot re-simulates the same run as the replay recorded.
"$deixis" why levels/dungeon.lvl --autopilot --npc 31 --tick 818 > "$root/level.txt" || fail "why LEVEL --autopilot: exit $?"
diff <(sed '$d' $t) <(sed '$d' "$root/level.txt") > /dev/null || fail "the level's run explains differently: $(diff <(sed '$d' $t) <(sed '$d' "$root/level.txt") | head)"
echo "why test: ok"
