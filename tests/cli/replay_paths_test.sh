#!/usr/bin/env bash
# Replays of levels outside the project: `record crypt.lvl --out sub/c.replay`, `record /abs/crypt.lvl`
# and `play --record` store the level (and brain) paths relative to the replay's folder, as `replay`
# reads them, so each replay verifies from any working directory; a changed level there is refused.
set -euo pipefail
deixis=$1
root=$2
src=$3
rm -rf "$root"
mkdir -p "$root/levels" "$root/elsewhere"
fail() { echo "replay paths test: FAILED: $*" >&2; exit 1; }
cd "$root/levels"
cp "$src/assets/brains/grunt.pl" grunt.pl
sed 's|^brain.grunt = .*|brain.grunt = grunt.pl|' "$src/levels/tutorial.lvl" > crypt.lvl
verify() {  # verify REPLAY from another directory
  (cd "$root/elsewhere" && "$deixis" replay "$1" --verify) > verify.log 2>&1 || fail "$2: $(cat verify.log)"
  grep -q '^verified 300 ticks' verify.log || fail "$2: $(cat verify.log)"
}

# 1. A relative level, the replay in a subfolder: stored as ../crypt.lvl.
"$deixis" record crypt.lvl --autopilot --ticks 300 --out sub/c.replay > rec1.log 2>&1 || fail "record 1: $(cat rec1.log)"
grep -q 'warning' rec1.log && fail "record warned: $(cat rec1.log)"
grep -aq '\.\./crypt\.lvl' sub/c.replay || fail "sub/c.replay does not name ../crypt.lvl"
grep -aq '\.\./grunt\.pl' sub/c.replay || fail "sub/c.replay does not name its brain as ../grunt.pl"
verify "$root/levels/sub/c.replay" "record crypt.lvl --out sub/c.replay"

# 2. An absolute level path: stored relative to the replay, not absolute.
"$deixis" record "$root/levels/crypt.lvl" --autopilot --ticks 300 --out "$root/out/abs.replay" > rec2.log 2>&1 \
  || fail "record 2: $(cat rec2.log)"
grep -aq '\.\./levels/crypt\.lvl' "$root/out/abs.replay" || fail "abs.replay does not name ../levels/crypt.lvl"
grep -aqF "$root/levels/crypt.lvl" "$root/out/abs.replay" && fail "abs.replay stores the absolute path"
verify "$root/out/abs.replay" "record /abs/crypt.lvl"

# 3. play --record.
"$deixis" play crypt.lvl --headless --autopilot --ticks 300 --record deep/er/p.replay > play.log 2>&1 || fail "play: $(cat play.log)"
grep -aq '\.\./\.\./crypt\.lvl' deep/er/p.replay || fail "p.replay does not name ../../crypt.lvl"
verify "$root/levels/deep/er/p.replay" "play --record"

# The level beside a replay's folder is opened only as the file recorded: an edit is refused.
sed -i 's/^time_limit = .*/time_limit = 170/' crypt.lvl
set +e
(cd "$root/elsewhere" && "$deixis" replay "$root/levels/sub/c.replay" --verify) > changed.log 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a changed level outside the replay's folder: exit $rc, expected 1"
grep -q "outside .*it is the recorded file, and it has changed" changed.log || fail "message: $(cat changed.log)"
echo "replay paths test: ok"
