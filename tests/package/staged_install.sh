#!/usr/bin/env bash
# The whole project installed into a staging directory (DESTDIR, prefix /usr) outside the source and
# build trees, then the installed game driven as a player would, from an empty working directory with a
# clean environment (no DEIXIS_DATA_DIR, no DISPLAY, HOME and the XDG places in the scratch directory).
#
# Usage: staged_install.sh BUILD_DIR SOURCE_DIR
#
# A binary inside its build tree takes its data from the source tree (game/files/include/files/dirs.hpp), so the
# staging must be outside both. To prove the installed data is what the game uses, the test adds a level
# and a brain to the staged data only and plays them by their relative names; the build tree's binary,
# run the same way, must not find them.
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
fail() { echo "staged install: $*" >&2; exit 1; }

work=$(realpath "$(mktemp -d "${TMPDIR:-/tmp}/deixis-staged.XXXXXX")")
trap 'rm -rf "$work"' EXIT
case "$work/" in
  "$source"/* | "$build"/*) fail "the scratch directory $work is inside the source or build tree (set TMPDIR elsewhere)" ;;
esac
stage=$work/stage
root=$stage/usr
data=$root/share/games/deixis
game=$root/games/deixis

# --- 1. Install everything (the game and the AI library) into the staging ---------------------------
DESTDIR=$stage cmake --install "$build" --prefix /usr > "$work/install.log" 2>&1 || { cat "$work/install.log" >&2; fail "cmake --install failed"; }

# --- 2. What was installed where ------------------------------------------------------------------
app_id=io.github.deixis.deixis
expect=(games/deixis share/games/deixis/assets/tiled/deixis.tsx share/games/deixis/assets/tiled/deixis.png
        "share/applications/$app_id.desktop" "share/metainfo/$app_id.metainfo.xml"
        share/bash-completion/completions/deixis share/man/man6/deixis.6.gz
        share/doc/deixis/copyright share/doc/deixis/changelog.gz
        lib/libdeixis_ai.a lib/cmake/deixis_ai/deixis_aiConfig.cmake include/deixis/ai/brain.hpp)
for f in "$source"/levels/*; do expect+=("share/games/deixis/levels/${f##*/}"); done
for f in "$source"/assets/brains/*; do expect+=("share/games/deixis/assets/brains/${f##*/}"); done
for size in 64 128 256; do expect+=("share/icons/hicolor/${size}x$size/apps/deixis.png"); done
for f in "${expect[@]}"; do [ -f "$root/$f" ] || fail "not installed: /usr/$f"; done
[ -x "$game" ] || fail "/usr/games/deixis is not executable"
[ ! -e "$data/assets/package" ] || fail "the packaging sources (assets/package) were installed as game data"
for size in 64 128 256; do
  # PNG signature, then the IHDR chunk's width and height (big-endian 32-bit at byte 16).
  read -r -a ihdr < <(od -An -tu1 -j16 -N8 "$root/share/icons/hicolor/${size}x$size/apps/deixis.png")
  w=$(( (ihdr[0] << 24) | (ihdr[1] << 16) | (ihdr[2] << 8) | ihdr[3] ))
  h=$(( (ihdr[4] << 24) | (ihdr[5] << 16) | (ihdr[6] << 8) | ihdr[7] ))
  [ "$w" = "$size" ] && [ "$h" = "$size" ] || fail "the ${size}x$size icon is ${w}x$h"
done
grep -qx "Exec=/usr/games/deixis play" "$root/share/applications/$app_id.desktop" || fail "the desktop entry does not run /usr/games/deixis play"

# --- 3. The desktop files validate, the man page renders without a warning --------------------------
desktop-file-validate "$root/share/applications/$app_id.desktop" || fail "desktop-file-validate failed"
appstreamcli validate --no-net --pedantic "$root/share/metainfo/$app_id.metainfo.xml" > "$work/appstream.log" 2>&1 ||
  { cat "$work/appstream.log" >&2; fail "appstreamcli validate failed"; }
man_warnings=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 man --warnings -E UTF-8 -l -Tutf8 -Z "$root/share/man/man6/deixis.6.gz" 2>&1 > "$work/man.out") ||
  fail "man could not render deixis.6.gz"
[ -z "$man_warnings" ] || fail "groff warns about deixis.6: $man_warnings"
for c in play record replay level brain sweep icon paths "level convert" "sweep merge" DEIXIS_DATA_DIR XDG_PICTURES_DIR; do
  zgrep -q "$c" "$root/share/man/man6/deixis.6.gz" || fail "the man page does not mention '$c'"
done
! zgrep -qE '^(test|bench)$' "$root/share/man/man6/deixis.6.gz" || fail "the man page lists the launcher's commands"

# --- 4. The installed game, from an unrelated directory -------------------------------------------
cwd=$work/cwd home=$work/home pics=$work/pictures xdgdata=$work/xdg-data
mkdir -p "$cwd" "$home"
# Only what a player's session has; the sanitizer settings of a Debug suite pass through.
keep=()
for v in ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS; do [ -n "${!v:-}" ] && keep+=("$v=${!v}"); done
play() { (cd "$cwd" && env -i "${keep[@]}" HOME="$home" PATH=/usr/bin:/bin XDG_PICTURES_DIR="$pics" XDG_DATA_HOME="$xdgdata" "$@"); }
run() {  # run EXPECTED_EXIT ARGS...: the installed binary; stdout in $work/out, stderr in $work/err
  local want=$1 rc=0
  shift
  play "$game" "$@" > "$work/out" 2> "$work/err" || rc=$?
  [ "$rc" = "$want" ] || { sed 's/^/  stderr: /' "$work/err" >&2; fail "deixis $* exited $rc, not $want"; }
}

run 0 --version
grep -qE '^deixis [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]{12}(-dirty)?|unknown)\)$' "$work/out" || fail "--version: $(cat "$work/out")"
run 0 --help
! grep -qE '^  (test|bench) ' "$work/out" || fail "the installed --help lists the launcher's commands"
run 0 paths
grep -qx "data       $data  (installed beside the binary)" "$work/out" || fail "paths: $(cat "$work/out")"
grep -qx "pictures   $pics/deixis" "$work/out" || fail "paths: $(cat "$work/out")"
grep -qx "user data  $xdgdata/deixis" "$work/out" || fail "paths: $(cat "$work/out")"

# A level and a brain only the staged data has, named as the shipped ones are: found there, and the
# brain resolves inside the data's assets/ (the confinement rules against the installed tree).
sed 's|^brain.grunt = .*|brain.grunt = ../assets/brains/staged_only.pl|' "$data/levels/tutorial.lvl" > "$data/levels/staged_only.lvl"
cp "$data/assets/brains/grunt.pl" "$data/assets/brains/staged_only.pl"
run 0 level check levels/staged_only.lvl
grep -q "^$data/levels/staged_only.lvl: ok" "$work/out" || fail "level check: $(cat "$work/out")"
run 0 play --headless --autopilot --ticks 120 levels/staged_only.lvl
rc=0
play "$build/deixis" level check levels/staged_only.lvl > /dev/null 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "the build tree's binary found the staged-only level (exit $rc): the test cannot tell the data apart"
# A brain path leading out of the data and the level's tree is refused, installed as in the tree.
echo 'chase(X) :- hero(X).' > "$work/outside.pl"
sed 's|^brain.grunt = .*|brain.grunt = ../../../../../../outside.pl|' "$data/levels/tutorial.lvl" > "$data/levels/escape.lvl"
run 1 level check levels/escape.lvl
grep -q "leads to '$work/outside.pl', outside this file's directory or the project's assets/ or levels/" "$work/err" ||
  fail "the escaping brain path was not refused: $(cat "$work/err")"

# The shipped level headless with the autopilot (what CI runs on the installed package).
run 0 play --headless --autopilot --ticks 600
grep -q "^play levels/tutorial.lvl (headless" "$work/out" || fail "play: $(cat "$work/out")"

# No display and nothing asked for: the picture to the XDG pictures place, the replay to XDG data.
run 0 play --ticks 300
[ -s "$pics/deixis/last.png" ] || fail "no $pics/deixis/last.png after a play with no display"
[ -s "$xdgdata/deixis/last.replay" ] || fail "no $xdgdata/deixis/last.replay after a play with no display"
grep -q "replay it: deixis replay $xdgdata/deixis/last.replay --verify" "$work/out" || fail "play's hint: $(cat "$work/out")"
[ -z "$(ls -A "$cwd")" ] || fail "play wrote into the working directory: $(ls -A "$cwd")"
run 0 replay "$xdgdata/deixis/last.replay" --verify
grep -q "^verified 300 ticks" "$work/out" || fail "replay --verify: $(cat "$work/out")"

# An explicit path wins; a recording of a shipped level verifies from anywhere.
run 0 record levels/dungeon.lvl --autopilot --ticks 240 --out run.replay
[ -s "$cwd/run.replay" ] || fail "record --out run.replay did not write it in the working directory"
run 0 replay run.replay --verify
run 0 play --headless --ticks 30 --screenshot shot.png
[ -s "$cwd/shot.png" ] || fail "--screenshot shot.png did not write it in the working directory"

# A Tiled map made from a shipped level names the installed tileset, and checks.
run 0 level convert levels/dungeon.lvl dungeon.tmx
grep -q "source=\"[./]*$(realpath --relative-to="$cwd" "$data")/assets/tiled/deixis.tsx\"" "$cwd/dungeon.tmx" ||
  fail "dungeon.tmx does not name the installed tileset: $(grep -m1 tileset "$cwd/dungeon.tmx")"
run 0 level check dungeon.tmx
grep -q "^dungeon.tmx: ok" "$work/out" || fail "level check dungeon.tmx: $(cat "$work/out")"

# DEIXIS_DATA_DIR replaces the installed data.
cp -r "$data" "$work/other-data"
mv "$work/other-data/levels/staged_only.lvl" "$work/other-data/levels/other_only.lvl"
keep+=("DEIXIS_DATA_DIR=$work/other-data")
run 0 paths
grep -qx "data       $work/other-data  (DEIXIS_DATA_DIR)" "$work/out" || fail "paths with DEIXIS_DATA_DIR: $(cat "$work/out")"
run 0 level check levels/other_only.lvl
run 2 level check levels/staged_only.lvl

# --- 5. Bash completion (bash-completion's helpers, as when it loads the installed file) ------------
completion=$root/share/bash-completion/completions/deixis
completions() {  # completions WORD...: what TAB offers for the last word after `deixis`, one per line, sorted
  play bash --norc --noprofile -c '
    source /usr/share/bash-completion/bash_completion
    source "$1"
    shift
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMP_LINE="$*"; COMP_POINT=${#COMP_LINE}
    _deixis "$1" "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
    printf "%s\n" "${COMPREPLY[@]}"' _ "$completion" "$game" "$@" | sort
}
offers() {  # offers "WORDS" EXPECTED...: each EXPECTED is among what TAB offers after `deixis WORDS `
  local words=$1 want line=()
  shift
  read -r -a line <<< "$words"
  completions "${line[@]}" "" > "$work/completions"
  for want in "$@"; do
    grep -qx -- "$want" "$work/completions" ||
      fail "TAB after 'deixis $words' does not offer '$want': $(tr '\n' ' ' < "$work/completions")"
  done
}
unset 'keep[-1]'  # DEIXIS_DATA_DIR: back to the installed data
offers "" play record replay level brain sweep icon paths --version
! grep -qxE 'test|bench' "$work/completions" || fail "TAB offers the launcher's commands"
offers "level" check convert tileset
offers "brain" check dump eval
offers "play" levels/tutorial.lvl levels/dungeon.lvl levels/icefield.lvl
offers "sweep" merge levels/dungeon.lvl
offers "replay" run.replay
completions play --re > "$work/completions"
grep -qx -- --record "$work/completions" || fail "TAB after 'deixis play --re' does not offer --record"
completions record --out "" > "$work/completions"
grep -qx run.replay "$work/completions" || fail "TAB after 'record --out' does not offer run.replay"

echo "staged install: the installed game found its data in $data and wrote to the XDG places"
