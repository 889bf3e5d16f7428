#!/usr/bin/env bash
# Sweeps of hostile and clashing level names: no shell ever runs ($(...), backticks, quotes, ';', a
# newline), every picture is written under its own name inside the output directory and nothing else
# is created; a missing or failing gnuplot is reported truthfully.
set -euo pipefail
deixis=$1
root=$2
level=$3   # a small level to copy (the tutorial)
rm -rf "$root"
mkdir -p "$root/levels" "$root/work"
fail() { echo "sweep names test: FAILED: $*" >&2; exit 1; }

names=('$(touch PWNED)' 'back`touch BT`tick' "bob's crypt" 'say "hi"' 'x;touch SEMI' 'two  words' $'new\nline' 'créé ü')
paths=()
for n in "${names[@]}"; do cp "$level" "$root/levels/$n.lvl"; paths+=("$root/levels/$n.lvl"); done
before=$(cd "$root" && find . -path ./work/out -prune -o -print | LC_ALL=C sort)
cd "$root/work"
"$deixis" sweep "${paths[@]}" --runs 2 --jobs 2 --out out > sweep.log 2>&1 || fail "sweep exited $?: $(tail -5 sweep.log)"
for n in "${names[@]}"; do
  picture=${n//$'\n'/_}   # a control character becomes '_' in a picture name
  for kind in damage outcomes; do
    [ -s "out/$picture-$kind.png" ] || fail "missing picture out/$picture-$kind.png: $(ls out)"
    grep -qF -- "out/$picture-$kind.png" sweep.log || fail "the real name of $picture-$kind.png is not printed"
  done
done
[ "$(find out -name '*.png' | wc -l)" -eq 16 ] || fail "expected 16 pictures: $(ls out)"
after=$(cd "$root" && find . -path ./work/out -prune -o -print | grep -v '^./work/sweep.log$' | LC_ALL=C sort)
[ "$before" = "$after" ] || fail "files appeared outside the output directory: $(diff <(echo "$before") <(echo "$after"))"
for marker in PWNED BT SEMI; do
  if find "$root" / -maxdepth 1 -name "$marker" 2>/dev/null | grep -q .; then fail "a shell ran: $marker exists"; fi
done
file "out/bob's crypt-outcomes.png" | grep -q 'PNG image' || fail "the outcome plot is not a PNG"

# Levels with the same stem keep their own pictures: arena.lvl vs arena.tmx, a/crypt.lvl vs b/crypt.lvl.
mkdir -p "$root/same/a" "$root/same/b"
cp "$level" "$root/same/arena.lvl"
"$deixis" level convert "$root/same/arena.lvl" "$root/same/arena.tmx" > /dev/null 2>&1 || fail "level convert"
cp "$level" "$root/same/a/crypt.lvl"
cp "$level" "$root/same/b/crypt.lvl"
sed -i 's/^seed = .*/seed = 99/' "$root/same/b/crypt.lvl"
"$deixis" sweep "$root/same/arena.lvl" "$root/same/arena.tmx" "$root/same/a/crypt.lvl" "$root/same/b/crypt.lvl" \
  --runs 2 --out same > same.log 2>&1 || fail "same-stem sweep: $(tail -5 same.log)"
for p in arena.lvl arena.tmx a-crypt.lvl b-crypt.lvl; do
  for kind in damage outcomes; do
    [ -s "same/$p-$kind.png" ] || fail "missing same/$p-$kind.png: $(ls same)"
    grep -qF "same/$p-$kind.png" same.log || fail "same/$p-$kind.png not printed"
  done
done
[ "$(find same -name '*.png' | wc -l)" -eq 8 ] || fail "expected 8 distinct pictures: $(ls same)"
cmp -s same/a-crypt.lvl-damage.png same/b-crypt.lvl-damage.png && cmp -s same/a-crypt.lvl-outcomes.png same/b-crypt.lvl-outcomes.png \
  && fail "a/crypt.lvl and b/crypt.lvl got the same pictures"

# No gnuplot: the hint says so (and how to install it); the heat map is still drawn; exit 2.
set +e
PATH=/nonexistent "$deixis" sweep "${paths[0]}" --runs 1 --out nognuplot > nognuplot.log 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "no gnuplot: exit $rc, expected 2"
grep -q "cannot run gnuplot for .*apt install gnuplot-nox" nognuplot.log || fail "no hint for a missing gnuplot: $(cat nognuplot.log)"
[ -s 'nognuplot/$(touch PWNED)-damage.png' ] || fail "no heat map without gnuplot"

# A gnuplot that fails: its own words are printed.
mkdir -p fakebin
printf '#!/bin/sh\ncat > /dev/null\necho "fake gnuplot: line 7: something broke" >&2\nexit 1\n' > fakebin/gnuplot
chmod +x fakebin/gnuplot
set +e
PATH="$PWD/fakebin:$PATH" "$deixis" sweep "${paths[2]}" --runs 1 --out fakegp > fakegp.log 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "failing gnuplot: exit $rc, expected 2"
grep -q "gnuplot failed for .*(exit status 1): fake gnuplot: line 7: something broke" fakegp.log \
  || fail "gnuplot's error not shown: $(cat fakegp.log)"
echo "sweep names test: ok"
