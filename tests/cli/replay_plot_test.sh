#!/usr/bin/env bash
# deixis replay FILE --npc ID --plot OUT.png on the golden dungeon replay: a PNG of grunt #31's minute
# (chase then wander), and bad input is one stderr line with exit 1 or 2.
set -euo pipefail
deixis=$1
root=$2
src=$3
rm -rf "$root"
mkdir -p "$root"
cd "$src"
fail() { echo "replay plot test: FAILED: $*" >&2; exit 1; }
replay=tests/replays/dungeon.replay

"$deixis" replay $replay --npc 31 --plot "$root/g31.png" > "$root/out.txt" || fail "plot: exit $?"
grep -q "^wrote $root/g31.png: grunt #31 in $replay, ticks 1-3000, 2 behaviours, 3 goals$" "$root/out.txt" || fail "summary: $(cat $root/out.txt)"
[ "$(head -c 8 "$root/g31.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "not a PNG"
[ "$(stat -c %s "$root/g31.png")" -gt 20000 ] || fail "a PNG with nothing in it"

set +e
"$deixis" replay $replay --npc 100000 --plot "$root/none.png" > /dev/null 2> "$root/err.txt"
rc=$?
set -e
[ $rc -eq 2 ] || fail "a monster never alive: exit $rc"
grep -q "entity 100000 is never a live monster with a mind in this replay" "$root/err.txt" || fail "message: $(cat $root/err.txt)"
[ ! -e "$root/none.png" ] || fail "wrote a picture of nothing"
set +e
"$deixis" replay $replay --plot "$root/x.png" > /dev/null 2> "$root/err.txt"
rc=$?
set -e
[ $rc -eq 2 ] || fail "--plot without --npc: exit $rc"
echo "replay plot test: ok"
