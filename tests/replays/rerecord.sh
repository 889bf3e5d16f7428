#!/usr/bin/env bash
# Re-records every golden replay in tests/replays/ after a deliberate change of game behaviour.
# Usage (from anywhere):  tests/replays/rerecord.sh            uses ./deixis (builds Release first)
#                         DEIXIS=build-x/deixis tests/replays/rerecord.sh   uses that binary
# Always record with a Release build: Debug/sanitizer builds must verify what Release recorded.
set -euo pipefail
cd "$(dirname "$0")/../.."
deixis=${DEIXIS:-./deixis}
out=tests/replays

# name                 level                            input                                   ticks  players
golden=(
  "tutorial            levels/tutorial.lvl              --autopilot                             3600"
  "dungeon             levels/dungeon.lvl               --autopilot                             3600"
  "icefield            levels/icefield.lvl              --autopilot                             3600"
  "tutorial_patrol     levels/tutorial.lvl              --input=$out/tutorial_patrol.input      3600"
  "icefield_patrol     levels/icefield.lvl              --input=$out/icefield_patrol.input      3600"
  "arena_autopilot     tests/replays/replay_arena.lvl    --autopilot                             1800"
  "arena_fight         tests/replays/replay_arena.lvl    --input=$out/arena_fight.input          900"
  "crowd               tests/replays/crowd.lvl           --autopilot                             600"
  "coop_dungeon        levels/dungeon.lvl               --autopilot                             3600   2"
  "coop_arena4         tests/replays/replay_arena.lvl    --autopilot                             1800   4"
)
for line in "${golden[@]}"; do
  read -r name level input ticks players <<<"$line"
  "$deixis" record "$level" "$input" --ticks "$ticks" --players "${players:-1}" --out "$out/$name.replay"
done
