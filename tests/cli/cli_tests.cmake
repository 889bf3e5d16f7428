# CLI smoke tests and scripted end-to-end checks (not Catch2). Each room adds its own block below.
#
# deixis_cli_test(NAME EXIT CODE [STDERR_RE re] [STDOUT_RE re] COMMAND args...) checks the exact exit
# code (a crash or abort never passes, unlike WILL_FAIL) and optional regexes on the output.
set(DEIXIS_BIN ${PROJECT_BINARY_DIR}/deixis)
set(DEIXIS_CLI_EXPECT ${CMAKE_CURRENT_LIST_DIR}/expect.cmake)

function(deixis_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDERR_RE;STDOUT_RE;WORKDIR" "COMMAND" ${ARGN})
  set(args -DEXIT=${T_EXIT})
  if(DEFINED T_STDERR_RE)
    list(APPEND args "-DSTDERR_RE=${T_STDERR_RE}")
  endif()
  if(DEFINED T_STDOUT_RE)
    list(APPEND args "-DSTDOUT_RE=${T_STDOUT_RE}")
  endif()
  if(NOT DEFINED T_WORKDIR)
    set(T_WORKDIR ${PROJECT_BINARY_DIR})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${T_COMMAND}" ${args} -DWORKDIR=${T_WORKDIR}
                                -P ${DEIXIS_CLI_EXPECT})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endfunction()

# --- app: dispatch ------------------------------------------------------------------------------
deixis_cli_test(cli.help EXIT 0 STDOUT_RE "usage: deixis <command>" COMMAND ${DEIXIS_BIN} --help)
deixis_cli_test(cli.unknown_command EXIT 2 STDERR_RE "unknown command 'frobnicate'"
                COMMAND ${DEIXIS_BIN} frobnicate)
deixis_cli_test(cli.no_command EXIT 2 COMMAND ${DEIXIS_BIN})

# --- bench: kernel benchmark smoke (benchkernel) --------------------------------------------------
# Tiny sizes, every engine incl. CLIPS and SWI-Prolog; exit 0 means every engine ran and computed the
# reference closure. No timing asserts: numbers belong to `./deixis bench kernel`, not to tests.
# add_test directly with an unescaped list: with CMake 3.25, "-DCMD=a\;b" reaches expect.cmake as the
# single argument "a;b" (checked in a scratch project), so the command is never found.
if(TARGET deixis-bench)
  set(DEIXIS_BENCH_BIN ${PROJECT_BINARY_DIR}/deixis-bench)
  add_test(NAME bench.kernel_quick COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BENCH_BIN};kernel;--quick;--json"
    -DEXIT=0
    "-DSTDOUT_RE=engine.: .batched.*input_ns_per_npc_tick.*engine.: .scalar.*engine.: .naive.*engine.: .end_to_end.*engine.: .clips.*engine.: .clips_incremental.*engine.: .clips_end_to_end.*engine.: .swipl.*ai_state_bytes_per_npc.*goals.*ns_per_npc_tick.*targets.*correct.: true"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  add_test(NAME bench.kernel_bad_slots COMMAND ${CMAKE_COMMAND}
    "-DCMD=${DEIXIS_BENCH_BIN};kernel;--quick;--slots;65" -DEXIT=2 "-DSTDERR_RE=--slots must be between 1 and 64"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  add_test(NAME bench.unknown COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BENCH_BIN};frobnicate" -DEXIT=2
    "-DSTDERR_RE=unknown benchmark 'frobnicate'" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  # Soak: half a simulated minute, every check at zero, the JSON's keys in order with every kind of
  # violation present, at least one restart. Then with 600 NPCs on two threads against the one-thread
  # twin (512 live NPCs or more fan out). Bad arguments: one stderr line, exit 2.
  set(_soak_keys "^[{].ticks.:1800,.ticks_per_s.:[0-9.e+]+,.peak_rss_bytes.:[1-9][0-9]*,.rss_growth_bytes.:-?[0-9]+,")
  string(APPEND _soak_keys ".violations.:[{].nonfinite.:0,.outside_map.:0,.count_mismatch.:0,.population_mismatch.:0,")
  string(APPEND _soak_keys ".hash_mismatch.:0,.hash_cache.:0,.rss_growth.:0[}],.first_violations.:[{][}],.npcs.:200,")
  string(APPEND _soak_keys ".*.restarts.:[1-9].*.targets.:")
  add_test(NAME bench.soak_quick COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BENCH_BIN};soak;--quick;--json" -DEXIT=0
    "-DSTDOUT_RE=${_soak_keys}" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  # The TSan build's scene (CI runs -R 'thread|sweep|soak' there): 1,200 monsters on two NPC threads.
  add_test(NAME bench.soak_crowd_threads COMMAND ${CMAKE_COMMAND}
    "-DCMD=${DEIXIS_BENCH_BIN};soak;--npcs;1200;--minutes;0.05;--threads;2" -DEXIT=0
    "-DSTDOUT_RE=hash_mismatch +0\n.*target: violations of every kind +0  bar +0  met"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  set_tests_properties(bench.soak_crowd_threads PROPERTIES TIMEOUT 600)
  add_test(NAME bench.soak_threads COMMAND ${CMAKE_COMMAND}
    "-DCMD=${DEIXIS_BENCH_BIN};soak;--npcs;600;--minutes;0.2;--threads;2" -DEXIT=0
    "-DSTDOUT_RE=hash_mismatch +0\n.*target: violations of every kind +0  bar +0  met"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  # Sound's cost (bench/audio.cpp): the JSON row is there, with cues heard; no timing is judged here.
  add_test(NAME bench.audio_quick COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BENCH_BIN};audio;--quick;--json" -DEXIT=0
    "-DSTDOUT_RE=^[{].level.: .levels/dungeon.lvl., .ticks.: 600, .events.: [1-9][0-9]*, .cues.: [1-9][0-9]*,.*sound_ns_per_tick_mean.: [0-9.]+,.*mix_full_us_per_buffer_max.: [0-9.]+[}]"
    -DWORKDIR=${PROJECT_SOURCE_DIR} -P ${DEIXIS_CLI_EXPECT})
  add_test(NAME bench.soak_bad_minutes COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BENCH_BIN};soak;--minutes;0" -DEXIT=2
    "-DSTDERR_RE=^deixis bench soak: --minutes must be a number above 0 \\(up to 100000\\)\n$"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  add_test(NAME bench.soak_bad_npcs COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BENCH_BIN};soak;--npcs;lots" -DEXIT=2
    "-DSTDERR_RE=^deixis bench soak: Could not convert: --npcs = lots \\(try deixis bench soak --help\\)\n$"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
endif()

# --- render: play in a window (Xvfb) and headless, screenshots ------------------------------------
# deixis_play_test(NAME PNG file [WIDTH w HEIGHT h] [STDOUT_RE re] [UNSET_DISPLAY] COMMAND args...):
# exit 0 and a real PNG at `file` (relative to the test's own work directory under test-out/).
# The command list goes through unescaped, as in the bench block above.
set(DEIXIS_PLAY_CHECK ${CMAKE_CURRENT_LIST_DIR}/play_screenshot.cmake)
function(deixis_play_test name)
  cmake_parse_arguments(T "UNSET_DISPLAY" "PNG;WIDTH;HEIGHT;STDOUT_RE" "COMMAND" ${ARGN})
  set(args "-DPNG=${T_PNG}" "-DWORKDIR=${PROJECT_BINARY_DIR}/test-out/${name}")
  if(DEFINED T_WIDTH)
    list(APPEND args "-DWIDTH=${T_WIDTH}" "-DHEIGHT=${T_HEIGHT}")
  endif()
  if(DEFINED T_STDOUT_RE)
    list(APPEND args "-DSTDOUT_RE=${T_STDOUT_RE}")
  endif()
  if(T_UNSET_DISPLAY)
    list(APPEND args "-DUNSET_DISPLAY=ON")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${T_COMMAND}" ${args} -P ${DEIXIS_PLAY_CHECK})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endfunction()

deixis_play_test(cli.play_headless_screenshot PNG shot.png WIDTH 1280 HEIGHT 720
  STDOUT_RE "play .*tutorial.lvl \\(headless, autopilot\\): 300 ticks"
  COMMAND ${DEIXIS_BIN} play ${PROJECT_SOURCE_DIR}/levels/tutorial.lvl --headless --autopilot --ticks 300
          --screenshot shot.png)
# --overlay draws what the monsters think (memory lines, behaviour labels) into the headless screenshot.
deixis_play_test(cli.play_headless_overlay PNG overlay.png WIDTH 1280 HEIGHT 720
  STDOUT_RE "play .*npc_thief.lvl \\(headless, autopilot\\): 240 ticks"
  COMMAND ${DEIXIS_BIN} play ${PROJECT_SOURCE_DIR}/tests/levels/npc_thief.lvl --headless --autopilot --ticks 240
          --overlay --screenshot overlay.png)
# No display, no arguments: the default level, autopilot, out/last.png + out/last.replay, and how to replay it.
deixis_play_test(cli.play_no_display_defaults PNG out/last.png UNSET_DISPLAY
  STDOUT_RE "no display: played levels/tutorial.lvl headless.*out/last.replay.*replay it: "
  COMMAND ${DEIXIS_BIN} play)
find_program(DEIXIS_XVFB_RUN xvfb-run)
if(DEIXIS_XVFB_RUN)
  # A real SDL2 window with a GLX (llvmpipe) context under Xvfb: 60 autopilot ticks, then a screenshot.
  deixis_play_test(cli.play_window_xvfb PNG window.png WIDTH 1280 HEIGHT 720
    STDOUT_RE "\\(window\\): 60 ticks"
    COMMAND ${DEIXIS_XVFB_RUN} -a -s "-screen 0 1280x720x24" ${DEIXIS_BIN} play
            ${PROJECT_SOURCE_DIR}/levels/tutorial.lvl --autopilot --ticks 60 --screenshot window.png)
endif()
add_test(NAME cli.play_help COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BIN};play;--help" -DEXIT=0
  "-DSTDOUT_RE=--screenshot" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
add_test(NAME cli.play_bad_ticks COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BIN};play;--ticks;abc" -DEXIT=2
  "-DSTDERR_RE=deixis play: .*ticks" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
add_test(NAME cli.play_missing_level COMMAND ${CMAKE_COMMAND}
  "-DCMD=${DEIXIS_BIN};play;no/such.lvl;--headless;--ticks;1" -DEXIT=2
  "-DSTDERR_RE=no/such.lvl: error: cannot read level file" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})

# --- sim: level check (gamesim) -------------------------------------------------------------------
add_test(NAME cli.level_check_shipped COMMAND ${CMAKE_COMMAND}
  "-DCMD=${DEIXIS_BIN};level;check;${PROJECT_SOURCE_DIR}/levels/tutorial.lvl;${PROJECT_SOURCE_DIR}/levels/dungeon.lvl;${PROJECT_SOURCE_DIR}/levels/icefield.lvl"
  -DEXIT=0 "-DSTDOUT_RE=tutorial.lvl: ok .*dungeon.lvl: ok .*icefield.lvl: ok "
  -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
add_test(NAME cli.level_check_unknown_char COMMAND ${CMAKE_COMMAND}
  "-DCMD=${DEIXIS_BIN};level;check;${PROJECT_SOURCE_DIR}/tests/levels/bad_char.lvl" -DEXIT=1
  "-DSTDERR_RE=bad_char.lvl:7:5: error: unknown map character '\\?'"
  -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
add_test(NAME cli.level_check_many_errors COMMAND ${CMAKE_COMMAND}
  "-DCMD=${DEIXIS_BIN};level;check;${PROJECT_SOURCE_DIR}/tests/levels/bad_many.lvl;${PROJECT_SOURCE_DIR}/levels/tutorial.lvl"
  -DEXIT=1
  "-DSTDERR_RE=bad_many.lvl:3:1: error: unknown key 'speeed'.*bad_many.lvl:4:14: error: bad number 'fast'.*bad_many.lvl:6:1: error: duplicate key 'seed'.*bad_many.lvl:10:6: error: ragged map row"
  "-DSTDOUT_RE=tutorial.lvl: ok" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
add_test(NAME cli.level_check_unreadable COMMAND ${CMAKE_COMMAND}
  "-DCMD=${DEIXIS_BIN};level;check;no/such/level.lvl" -DEXIT=2
  "-DSTDERR_RE=no/such/level.lvl: error: cannot read file" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
# A level may not name a brain by an absolute path: an error at the value, before any file is opened.
deixis_cli_test(cli.level_check_absolute_brain EXIT 1
  STDERR_RE "bad_brain_path.lvl:3:15: error: brain.grunt: '/etc/passwd' is an absolute path"
  COMMAND ${DEIXIS_BIN} level check ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_path.lvl)
deixis_cli_test(cli.level_check_escaping_brain EXIT 1
  STDERR_RE "bad_brain_escape.lvl:3:15: error: brain.grunt: '[./]+etc/passwd' leads to '/etc/passwd', outside"
  COMMAND ${DEIXIS_BIN} level check ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_escape.lvl)
deixis_cli_test(cli.level_check_broken_brain EXIT 1
  STDERR_RE "bad_thief.pl:4:1: error: expected an operator or '.'"
  COMMAND ${DEIXIS_BIN} level check ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_syntax.lvl)
deixis_cli_test(cli.play_absolute_brain EXIT 1 STDERR_RE "bad_brain_path.lvl:3:15: error: brain.grunt: "
  COMMAND ${DEIXIS_BIN} play ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_path.lvl --headless --ticks 1)
add_test(NAME cli.level_check_usage COMMAND ${CMAKE_COMMAND} "-DCMD=${DEIXIS_BIN};level;check" -DEXIT=2
  "-DSTDERR_RE=expected at least one FILE" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
# Tiled maps (.tmx/.tmj/.json): real Tiled exports, level convert, level tileset.
include(${CMAKE_CURRENT_LIST_DIR}/tiled_tests.cmake)

# --- ai rules: brain check / brain eval (airules) -----------------------------------------------
set(DEIXIS_BRAINS ${PROJECT_SOURCE_DIR}/tests/brains)
add_test(NAME cli.brain.check_ok COMMAND ${DEIXIS_BIN} brain check ${DEIXIS_BRAINS}/sit.pl)
add_test(NAME cli.brain.check_cycle_fails COMMAND ${DEIXIS_BIN} brain check ${DEIXIS_BRAINS}/bad_cycle.pl)
set_tests_properties(cli.brain.check_cycle_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.brain.check_cycle_position COMMAND ${DEIXIS_BIN} brain check ${DEIXIS_BRAINS}/bad_cycle.pl)
set_tests_properties(cli.brain.check_cycle_position PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_cycle.pl:3:23: error: recursion through negation: win/1 -> \\\\\\+ lose/1 -> win/1")
add_test(NAME cli.brain.check_syntax_position COMMAND ${DEIXIS_BIN} brain check ${DEIXIS_BRAINS}/bad_syntax.pl)
set_tests_properties(cli.brain.check_syntax_position PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_syntax.pl:3:1: error: expected an operator or '\\.'")
add_test(NAME cli.brain.eval COMMAND ${DEIXIS_BIN} brain eval ${DEIXIS_BRAINS}/eval_rules.pl ${DEIXIS_BRAINS}/eval_facts.pl)
set_tests_properties(cli.brain.eval PROPERTIES PASS_REGULAR_EXPRESSION "flee\\('the hero'\\)\\.\nflee\\(h2\\)\\.")
# --stats on the render fixture (no health drain, one grunt): 2 ticks, before the autopilot shoots anything.
add_test(NAME cli.play_stats COMMAND ${CMAKE_COMMAND}
  "-DCMD=${DEIXIS_BIN};play;${PROJECT_SOURCE_DIR}/tests/levels/render_small.lvl;--headless;--ticks;2;--stats;${PROJECT_BINARY_DIR}/test-out/play_stats.json"
  "-DJSON=${PROJECT_BINARY_DIR}/test-out/play_stats.json" -DTICKS=2 -DGRUNTS=1
  -P ${CMAKE_CURRENT_LIST_DIR}/play_stats.cmake)

# --- replay: record, verify, tamper, truncate, changed level, frames, timedemo, golden replays ---------
set(DEIXIS_REPLAY_OUT ${PROJECT_BINARY_DIR}/test-out/replay)
# Recordings name their level relative to the replay (replay refuses one elsewhere): a copy sits beside them.
set(DEIXIS_ARENA ${DEIXIS_REPLAY_OUT}/replay_arena.lvl)
configure_file(${PROJECT_SOURCE_DIR}/tests/replays/replay_arena.lvl ${DEIXIS_ARENA} COPYONLY)
file(MAKE_DIRECTORY ${DEIXIS_REPLAY_OUT})
# Golden replays: every tests/replays/*.replay must verify bit for bit (Release and Debug+sanitizers).
# Re-record after a deliberate behaviour change with tests/replays/rerecord.sh (see its README).
file(GLOB DEIXIS_GOLDEN_REPLAYS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/replays/*.replay)
foreach(replay IN LISTS DEIXIS_GOLDEN_REPLAYS)
  get_filename_component(name ${replay} NAME_WE)
  deixis_cli_test(replay.golden.${name} EXIT 0 STDOUT_RE "^verified [0-9]+ ticks, [0-9]+ checkpoints, final hash 0x"
                  COMMAND ${DEIXIS_BIN} replay ${replay} --verify)
  set_tests_properties(replay.golden.${name} PROPERTIES TIMEOUT 300)
endforeach()
# NPC threads change nothing a replay can see: a one-thread recording verifies on two threads.
deixis_cli_test(replay.golden_dungeon_two_threads EXIT 0 STDOUT_RE "^verified [0-9]+ ticks, [0-9]+ checkpoints, final hash"
                COMMAND ${DEIXIS_BIN} replay ${PROJECT_SOURCE_DIR}/tests/replays/dungeon.replay --verify --threads 2)
deixis_cli_test(cli.threads_out_of_range EXIT 2 STDERR_RE "deixis play: --threads: Value 0 not in range 1 to 16"
                COMMAND ${DEIXIS_BIN} play --headless --threads 0)
# Record in one process, verify in fresh ones (from another working directory: the level path resolves).
deixis_cli_test(replay.record EXIT 0 STDOUT_RE "recorded [0-9]+ ticks of .*replay_arena.lvl .* bytes/tick"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --autopilot --ticks 600 --out ${DEIXIS_REPLAY_OUT}/arena.replay)
deixis_cli_test(replay.record_script EXIT 0 STDOUT_RE "recorded 300 ticks"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --input ${PROJECT_SOURCE_DIR}/tests/replays/arena_fight.input
                        --ticks 300 --out ${DEIXIS_REPLAY_OUT}/script.replay)
deixis_cli_test(replay.verify_fresh_process EXIT 0 STDOUT_RE "^verified [0-9]+ ticks, 10 checkpoints" WORKDIR ${PROJECT_SOURCE_DIR}
                COMMAND ${DEIXIS_BIN} replay ${DEIXIS_REPLAY_OUT}/arena.replay --verify)
deixis_cli_test(replay.verify_script EXIT 0 STDOUT_RE "^verified 300 ticks, 5 checkpoints"
                COMMAND ${DEIXIS_BIN} replay ${DEIXIS_REPLAY_OUT}/script.replay --verify)
# A level with level of detail and its own solver iterations (lod_radius, velocity_iterations,
# position_iterations): recorded on one thread, it verifies on two (the header carries the iterations).
configure_file(${PROJECT_SOURCE_DIR}/tests/replays/lod_room.lvl ${DEIXIS_REPLAY_OUT}/lod_room.lvl COPYONLY)
deixis_cli_test(replay.lod_record EXIT 0 STDOUT_RE "recorded 600 ticks of .*lod_room.lvl"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_REPLAY_OUT}/lod_room.lvl --autopilot --ticks 600
                        --out ${DEIXIS_REPLAY_OUT}/lod_room.replay)
deixis_cli_test(replay.lod_verify_two_threads EXIT 0 STDOUT_RE "^verified 600 ticks"
                COMMAND ${DEIXIS_BIN} replay ${DEIXIS_REPLAY_OUT}/lod_room.replay --verify --threads 2)
# A fixture, not only DEPENDS: a run that selects the verify alone (CI's TSan run, -R 'thread|...') then
# records first instead of finding no replay.
set_tests_properties(replay.lod_record PROPERTIES FIXTURES_SETUP lod_replay_recorded)
set_tests_properties(replay.lod_verify_two_threads PROPERTIES FIXTURES_REQUIRED lod_replay_recorded)
# Drawing frames during playback reads a const world: every hash still matches.
deixis_cli_test(replay.render_keeps_hashes EXIT 0 STDOUT_RE "wrote [0-9]+ frames to .*verified [0-9]+ ticks"
                COMMAND ${DEIXIS_BIN} replay ${DEIXIS_REPLAY_OUT}/arena.replay --verify --render ${DEIXIS_REPLAY_OUT}/frames --every 100)
# Frames are named by the tick they show.
deixis_cli_test(replay.render_tick_names EXIT 0 STDOUT_RE "wrote 7 frames"
                COMMAND sh -c "rm -rf '${DEIXIS_REPLAY_OUT}/ticks' && '${DEIXIS_BIN}' replay '${DEIXIS_REPLAY_OUT}/arena.replay' --render '${DEIXIS_REPLAY_OUT}/ticks' --every 100 && test -f '${DEIXIS_REPLAY_OUT}/ticks/tick_000000.png' && test -f '${DEIXIS_REPLAY_OUT}/ticks/tick_000100.png' && test -f '${DEIXIS_REPLAY_OUT}/ticks/tick_000600.png' && ! ls '${DEIXIS_REPLAY_OUT}/ticks' | grep -v '^tick_[0-9]*[.]png$'")
set_tests_properties(replay.render_tick_names PROPERTIES DEPENDS replay.record)
# Levels outside the project: record and play --record store paths relative to the replay's folder.
add_test(NAME replay.paths_outside_project COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/replay_paths_test.sh ${DEIXIS_BIN}
                                                   ${PROJECT_BINARY_DIR}/test-out/replay_paths ${PROJECT_SOURCE_DIR})
set_tests_properties(replay.paths_outside_project PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "replay paths test: ok")
deixis_cli_test(replay.timedemo EXIT 0 STDOUT_RE "^[0-9]+ ticks in [0-9.]+ s \\([0-9]+ ticks/s\\)"
                COMMAND ${DEIXIS_BIN} replay ${DEIXIS_REPLAY_OUT}/arena.replay --timedemo)
# Damaged files: a byte flipped without re-sealing (checksum), and a truncated copy.
deixis_cli_test(replay.flipped_byte EXIT 1 STDERR_RE "flipped.replay: error: corrupt replay: checksum mismatch"
                COMMAND sh -c "cp '${DEIXIS_REPLAY_OUT}/arena.replay' '${DEIXIS_REPLAY_OUT}/flipped.replay' && printf Z | dd of='${DEIXIS_REPLAY_OUT}/flipped.replay' bs=1 seek=120 conv=notrunc 2>/dev/null && exec '${DEIXIS_BIN}' replay '${DEIXIS_REPLAY_OUT}/flipped.replay' --verify")
deixis_cli_test(replay.truncated EXIT 1 STDERR_RE "cut.replay: error: truncated replay: 200 bytes, the header says [0-9]+"
                COMMAND sh -c "head -c 200 '${DEIXIS_REPLAY_OUT}/arena.replay' > '${DEIXIS_REPLAY_OUT}/cut.replay' && exec '${DEIXIS_BIN}' replay '${DEIXIS_REPLAY_OUT}/cut.replay' --verify")
# A level edited after recording is refused; --force tries and reports where it desyncs; a deleted one is missing.
set(_lvl ${DEIXIS_REPLAY_OUT}/edited.lvl)
set(_rec "cp '${DEIXIS_ARENA}' '${_lvl}' && '${DEIXIS_BIN}' record '${_lvl}' --autopilot --ticks 600 --out '${DEIXIS_REPLAY_OUT}/edited.replay' >/dev/null && sed -i 's/generator_interval = 2/generator_interval = 3/' '${_lvl}'")
deixis_cli_test(replay.changed_level EXIT 1 STDERR_RE "edited.replay: error: level .*edited.lvl has changed since recording"
                COMMAND sh -c "${_rec} && exec '${DEIXIS_BIN}' replay '${DEIXIS_REPLAY_OUT}/edited.replay' --verify")
deixis_cli_test(replay.changed_level_force EXIT 1 STDERR_RE "warning: level .* has changed.*error: desync at tick [0-9]+: "
                COMMAND sh -c "${_rec} && exec '${DEIXIS_BIN}' replay '${DEIXIS_REPLAY_OUT}/edited.replay' --verify --force")
deixis_cli_test(replay.missing_level EXIT 2 STDERR_RE "gone.replay: error: level .*gone.lvl is missing"
                COMMAND sh -c "cp '${DEIXIS_ARENA}' '${DEIXIS_REPLAY_OUT}/gone.lvl' && '${DEIXIS_BIN}' record '${DEIXIS_REPLAY_OUT}/gone.lvl' --autopilot --ticks 60 --out '${DEIXIS_REPLAY_OUT}/gone.replay' >/dev/null && rm '${DEIXIS_REPLAY_OUT}/gone.lvl' && exec '${DEIXIS_BIN}' replay '${DEIXIS_REPLAY_OUT}/gone.replay' --verify")
deixis_cli_test(replay.unreadable EXIT 2 STDERR_RE "no/such.replay: error: cannot read replay file"
                COMMAND ${DEIXIS_BIN} replay no/such.replay --verify)
deixis_cli_test(replay.not_a_replay EXIT 1 STDERR_RE "tutorial.lvl: error: not a Deixis replay \\(bad magic\\)"
                COMMAND ${DEIXIS_BIN} replay ${PROJECT_SOURCE_DIR}/levels/tutorial.lvl --verify)
deixis_cli_test(replay.usage EXIT 2 STDERR_RE "deixis replay: " COMMAND ${DEIXIS_BIN} replay)
deixis_cli_test(record.usage_no_input EXIT 2 STDERR_RE "one of --autopilot or --input"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --out ${DEIXIS_REPLAY_OUT}/x.replay)
deixis_cli_test(record.bad_script EXIT 1 STDERR_RE "bad_script.input.txt:3:3: error: unknown direction 'NNE'"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --input ${PROJECT_SOURCE_DIR}/tests/replays/bad_script.input.txt
                        --out ${DEIXIS_REPLAY_OUT}/x.replay)
set_tests_properties(replay.record replay.record_script PROPERTIES FIXTURES_SETUP replay_recorded)
set_tests_properties(replay.verify_fresh_process replay.verify_script replay.render_keeps_hashes replay.timedemo
                     replay.flipped_byte replay.truncated PROPERTIES FIXTURES_REQUIRED replay_recorded)
set_tests_properties(replay.changed_level replay.changed_level_force PROPERTIES RESOURCE_LOCK replay_edited_level)
# Without --headless and with a display, the replay plays in an SDL2 window at 60 Hz (Xvfb here).
find_program(DEIXIS_REPLAY_XVFB xvfb-run)
if(DEIXIS_REPLAY_XVFB)
  deixis_cli_test(replay.window_xvfb EXIT 0 STDOUT_RE "^verified 300 ticks, 5 checkpoints"
                     COMMAND ${DEIXIS_REPLAY_XVFB} -a -s "-screen 0 1280x720x24" ${DEIXIS_BIN} replay ${DEIXIS_REPLAY_OUT}/script.replay)
  # GLX/X11 libraries dlopened under Xvfb keep unsymbolized process-lifetime allocations that
  # lsan.supp cannot name: leak checking is off for this one test (ASan still checks memory errors).
  set_tests_properties(replay.window_xvfb PROPERTIES FIXTURES_REQUIRED replay_recorded
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1")
endif()
# A Release recording verifies in the Debug+ASan/UBSan build: runs when build-debug/deixis exists and was
# built after this binary (an older one may predate today's sources), skipped otherwise.
if(NOT DEIXIS_SANITIZE)
  set(_debug ${PROJECT_SOURCE_DIR}/build-debug/deixis)
  add_test(NAME replay.release_recording_verifies_in_debug COMMAND sh -c
    "[ -x '${_debug}' ] && [ ! '${_debug}' -ot '${DEIXIS_BIN}' ] || { echo 'no fresh build-debug/deixis: skipped'; exit 77; }; '${DEIXIS_BIN}' record '${DEIXIS_ARENA}' --autopilot --ticks 600 --out '${DEIXIS_REPLAY_OUT}/for_debug.replay' >/dev/null && exec '${_debug}' replay '${DEIXIS_REPLAY_OUT}/for_debug.replay' --verify")
  set_tests_properties(replay.release_recording_verifies_in_debug PROPERTIES SKIP_RETURN_CODE 77
                       PASS_REGULAR_EXPRESSION "^verified 600 ticks" TIMEOUT 300)
endif()

# --- npc: frame benchmark smoke and the shipped brains (npc) ----------------------------------------
# A few seconds of small arenas: exit 0 and the JSON shape of the issue. No timing asserts.
if(TARGET deixis-bench)
  add_test(NAME bench.frame_quick COMMAND ${CMAKE_COMMAND}
    "-DCMD=${PROJECT_BINARY_DIR}/deixis-bench;frame;--quick;--json"
    -DEXIT=0
    "-DSTDOUT_RE=^\\{.scenarios.:\\[\\{.npcs.:100,.world_objects.:1000,.ms_per_tick.:\\{.sense.:[0-9.]+,.think.:[0-9.]+,.act.:[0-9.]+,.physics.:[0-9.]+,.mechanics.:[0-9.]+,.total.:[0-9.]+\\}"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  add_test(NAME bench.frame_quick_table COMMAND ${CMAKE_COMMAND}
    "-DCMD=${PROJECT_BINARY_DIR}/deixis-bench;frame;--quick;--out;${PROJECT_BINARY_DIR}/test-out/bench"
    -DEXIT=0 "-DSTDOUT_RE=npcs +thr +objects.*sense +think +act +physics +mech +total.*target: AI per NPC.*target: 500 NPCs on 2 threads.*wrote .*frame.csv"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  # The plot of a benchmark written into a directory a shell would misread: gnuplot gets no shell.
  add_test(NAME bench.frame_plot_hostile_dir COMMAND bash -c [=[
    set -eu; root=$1; dir="$root/it's \$(touch PWNED) \`touch BT\`"; rm -rf "$root"; mkdir -p "$root"; cd "$root"
    "$2" frame --quick --out "$dir" > log 2>&1 || { cat log; exit 1; }
    test -s "$dir/frame.png" || { echo "no frame.png: $(cat log)"; exit 1; }
    if ls | grep -qE '^(PWNED|BT)$'; then echo "a shell ran"; exit 1; fi
    echo "bench plot: ok"]=] bash ${PROJECT_BINARY_DIR}/test-out/bench_hostile ${PROJECT_BINARY_DIR}/deixis-bench)
  set_tests_properties(bench.frame_plot_hostile_dir PROPERTIES PASS_REGULAR_EXPRESSION "bench plot: ok")
  add_test(NAME bench.frame_bad_interval COMMAND ${CMAKE_COMMAND}
    "-DCMD=${PROJECT_BINARY_DIR}/deixis-bench;frame;--quick;--sense-interval;0" -DEXIT=2
    "-DSTDERR_RE=--sense-interval 1..64" -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
endif()
# The shipped brains pass `brain check` (exit 0, no warning line).
foreach(kind grunt ghost thief snobee)
  add_test(NAME cli.brain.check_shipped_${kind}
           COMMAND ${DEIXIS_BIN} brain check ${PROJECT_SOURCE_DIR}/assets/brains/${kind}.pl)
  set_tests_properties(cli.brain.check_shipped_${kind} PROPERTIES
    PASS_REGULAR_EXPRESSION "${kind}.pl: ok" FAIL_REGULAR_EXPRESSION "warning|error")
endforeach()

# --- input: the autopilot benchmark smoke, and the launcher (pilot) ------------------------------------
# A small map for a second: exit 0 and the JSON shape, no timing asserts (the ratio is the benchmark's).
if(TARGET deixis-bench)
  add_test(NAME bench.pilot_quick COMMAND ${CMAKE_COMMAND}
    "-DCMD=${PROJECT_BINARY_DIR}/deixis-bench;pilot;--quick;--json" -DEXIT=0
    "-DSTDOUT_RE=^\\{.map.:\\{.width.:120,.height.:90,.*.idle.:\\{.ms_per_tick.:[0-9.]+.*.autopilot.:\\{.ms_per_tick.:[0-9.]+.*.local_plans.:[1-9].*.targets.:\\{.autopilot_cost_ratio.:\\{.value.:[0-9.]+"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
  add_test(NAME bench.pilot_bad_ticks COMMAND ${CMAKE_COMMAND}
    "-DCMD=${PROJECT_BINARY_DIR}/deixis-bench;pilot;--ticks;0" -DEXIT=2 "-DSTDERR_RE=--ticks and --reps must be >= 1"
    -DWORKDIR=${PROJECT_BINARY_DIR} -P ${DEIXIS_CLI_EXPECT})
endif()
# The launcher, on a copy of itself in a scratch checkout with a one-file project: builds a fresh
# checkout, then stays quiet without asking dpkg or ninja, rebuilds after an edit or a new file, passes
# exit codes through, and never runs a stale binary after a failed build.
add_test(NAME launcher.stamps COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/launcher_test.sh ${PROJECT_SOURCE_DIR}/deixis
                                      ${PROJECT_BINARY_DIR}/test-out/launcher)
set_tests_properties(launcher.stamps PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "launcher test: ok")

# --- sweep: shards, workers and a GNU parallel fan-out all give the unsharded run's files byte for byte ---
add_test(NAME sweep.shards_jobs_parallel COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/sweep_test.sh ${DEIXIS_BIN}
                                                 ${PROJECT_BINARY_DIR}/test-out/sweep ${PROJECT_SOURCE_DIR}/levels/tutorial.lvl)
set_tests_properties(sweep.shards_jobs_parallel PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "sweep test: ok")
# Hostile and clashing level names: no shell runs, every picture has its own name in the output directory,
# nothing is created elsewhere; a missing gnuplot gets the right hint, a failing one is quoted.
add_test(NAME sweep.hostile_names COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/sweep_names_test.sh ${DEIXIS_BIN}
                                          ${PROJECT_BINARY_DIR}/test-out/sweep_names ${PROJECT_SOURCE_DIR}/levels/tutorial.lvl)
set_tests_properties(sweep.hostile_names PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "sweep names test: ok")
# Merges refuse two versions of a level, work from another directory; summary fields; a worst run's
# command reproduces it; --scale; the heat map of a 400x300 map has a sane size.
add_test(NAME sweep.merge_summary COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/sweep_merge_test.sh ${DEIXIS_BIN}
                                          ${PROJECT_BINARY_DIR}/test-out/sweep_merge ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.merge_summary PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "sweep merge test: ok")
# sweep --players N (co-op win rates), --set KEY=VALUE, their bad values.
add_test(NAME sweep.coop_players COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/coop_sweep_test.sh ${DEIXIS_BIN}
                                         ${PROJECT_BINARY_DIR}/test-out/coop_sweep ${PROJECT_SOURCE_DIR}/tests/levels/tune_arena.lvl)
set_tests_properties(sweep.coop_players PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "coop sweep test: ok")
# --- tune: a tiny arena tuned end to end (files, one changed line, resume, Ctrl-C, unreachable, bad input) ---
add_test(NAME tune.arena_end_to_end COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/tune_test.sh ${DEIXIS_BIN}
                                        ${PROJECT_BINARY_DIR}/test-out/tune ${PROJECT_SOURCE_DIR}/tests/levels/tune_arena.lvl)
set_tests_properties(tune.arena_end_to_end PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "tune test: ok")

# --- why: a monster's reasons at one tick (issue 22) ------------------------------------------------
# On the golden dungeon replay: grunt #31's chase at tick 818 (goal path, proof down to the sensors,
# grants), --json parsed by jq and compared with the text, --not one tick later when it stopped, bad
# input as one stderr line with exit 1 or 2, and the level with the autopilot giving the same answer.
add_test(NAME cli.why_dungeon COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/why_test.sh ${DEIXIS_BIN}
                                      ${PROJECT_BINARY_DIR}/test-out/why ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.why_dungeon PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "why test: ok")

# --- level check: design warnings, brains resolved, the exit-code rule, help texts (designer's loop) ---
# Warnings only (exit 0), each at the thing it is about; then the brain each monster kind uses.
deixis_cli_test(cli.level_check_design EXIT 0
  STDERR_RE "design_flaws.lvl:6:16: warning: no food on the map and health_drain = 1 per second: the hero lives at most 60 s \\(hero_health 60 / health_drain 1\\), less than the time_limit of 120 s.*design_flaws.lvl:10:7: warning: treasure at tile 6,1 cannot be reached: it is walled in.*design_flaws.lvl:10:13: warning: generator.grunt at tile 12,1 is walled in.*design_flaws.lvl:12:13: warning: exit at tile 12,3 cannot be reached with the keys on the map: the way there crosses 1 door \\(the first at tile 8,3\\) and the hero can collect no key"
  STDOUT_RE "design_flaws.lvl: ok \\(14 x 5, 2 objects\\)\n  grunt: [^\n]*assets/brains/grunt.pl \\(the default brain: the level names no brain.grunt\\)"
  COMMAND ${DEIXIS_BIN} level check ${PROJECT_SOURCE_DIR}/tests/levels/design_flaws.lvl)
deixis_cli_test(cli.level_check_brains_resolved EXIT 0
  STDOUT_RE "dungeon.lvl: ok [^\n]*\n  brain.grunt = assets/brains/grunt.pl \\(the project's copy\\)\n  brain.ghost = assets/brains/ghost.pl \\(the project's copy\\)\n  brain.thief = assets/brains/thief.pl \\(the project's copy\\)\n"
  WORKDIR ${PROJECT_SOURCE_DIR}
  COMMAND ${DEIXIS_BIN} level check levels/dungeon.lvl)
# A brain the level names that is missing is an invalid level: exit 1 from check, play and record alike.
deixis_cli_test(cli.level_check_missing_brain EXIT 1
  STDERR_RE "bad_brain_missing.lvl:3:15: error: cannot read brain.grunt file '[^']*no_such_brain.pl' for grunt monsters: no such file"
  COMMAND ${DEIXIS_BIN} level check ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_missing.lvl)
deixis_cli_test(cli.play_missing_brain EXIT 1 STDERR_RE "bad_brain_missing.lvl:3:15: error: cannot read brain.grunt file"
  COMMAND ${DEIXIS_BIN} play ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_missing.lvl --headless --ticks 1)
deixis_cli_test(cli.record_missing_brain EXIT 1 STDERR_RE "bad_brain_missing.lvl:3:15: error: cannot read brain.grunt file"
  COMMAND ${DEIXIS_BIN} record ${PROJECT_SOURCE_DIR}/tests/levels/bad_brain_missing.lvl --autopilot --ticks 1
          --out ${PROJECT_BINARY_DIR}/test-out/missing_brain.replay)
# Every command that takes a level says it may be a Tiled map.
deixis_cli_test(cli.play_help_tiled EXIT 0 STDOUT_RE "level file: .lvl, or a Tiled map \\(.tmx, .tmj, .json\\)"
  COMMAND ${DEIXIS_BIN} play --help)
deixis_cli_test(cli.record_help_tiled EXIT 0 STDOUT_RE "level file: .lvl, or a Tiled map \\(.tmx, .tmj, .json\\)"
  COMMAND ${DEIXIS_BIN} record --help)
# level convert names a tileset beside the map when there is one (--copy-tileset puts it there), so the
# map keeps working when its folder moves; otherwise the project's, and it says which.
set(_conv ${PROJECT_BINARY_DIR}/test-out/convert_tileset)
deixis_cli_test(cli.level_convert_copy_tileset EXIT 0
  STDOUT_RE "tileset: \\.\\./[^\n]*assets/tiled/deixis.tsx \\(the project's, by a relative path: moving the map breaks it; --copy-tileset puts a copy beside the map\\)\n.*tileset: deixis.tsx beside the map \\(copied there: --copy-tileset\\)\n.*tileset: deixis.tsx beside the map \\(a copy of the shipped one\\)\n.*moved/b.tmx: ok \\(26 x 14, 13 objects\\)"
  COMMAND sh -c "rm -rf '${_conv}' && mkdir -p '${_conv}/a' '${_conv}/b' && '${DEIXIS_BIN}' level convert '${PROJECT_SOURCE_DIR}/levels/tutorial.lvl' '${_conv}/a/a.tmx' && '${DEIXIS_BIN}' level convert --copy-tileset '${PROJECT_SOURCE_DIR}/levels/tutorial.lvl' '${_conv}/b/b.tmx' && '${DEIXIS_BIN}' level convert '${PROJECT_SOURCE_DIR}/levels/tutorial.lvl' '${_conv}/b/c.tmj' && mv '${_conv}/b' '${_conv}/moved' && exec '${DEIXIS_BIN}' level check '${_conv}/moved/b.tmx'")
deixis_cli_test(cli.level_convert_foreign_tileset EXIT 2
  STDERR_RE "deixis.tsx: error: a deixis.tsx or deixis.png that differs from the shipped tileset is in the way \\(not overwritten\\)"
  COMMAND sh -c "rm -rf '${_conv}-own' && mkdir -p '${_conv}-own' && echo mine > '${_conv}-own/deixis.tsx' && exec '${DEIXIS_BIN}' level convert --copy-tileset '${PROJECT_SOURCE_DIR}/levels/tutorial.lvl' '${_conv}-own/t.tmx'")

# Private headers per folder: what bench/ and tests/ see is only what each folder publishes.
set(_published "")
foreach(_lib deixis_cli deixis_core deixis_files deixis_level deixis_world deixis_npc deixis_sim deixis_replay
             deixis_input deixis_render deixis_audio deixis_sweep deixis_ai)
  string(APPEND _published "$<JOIN:$<TARGET_PROPERTY:${_lib},INTERFACE_INCLUDE_DIRECTORIES>,|>|")
endforeach()
add_test(NAME layout.private_headers_are_private
         COMMAND ${CMAKE_COMMAND} "-DCXX=${CMAKE_CXX_COMPILER}" "-DINCLUDES=${_published}"
                 "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/private_headers" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/private_headers.cmake)

# No string is handed to a shell from C or C++ (std::system, popen): programs are spawned from an
# argument vector (runProgram in game/files, run() in tests/test_spawn.hpp). The second test shows the
# check does catch both calls, at their lines, and leaves longer names (filesystem, posix_spawn) alone.
add_test(NAME layout.no_shell_strings
         COMMAND ${CMAKE_COMMAND} "-DROOTS=${PROJECT_SOURCE_DIR}/game|${PROJECT_SOURCE_DIR}/ai|${PROJECT_SOURCE_DIR}/bench|${PROJECT_SOURCE_DIR}/tests"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_shell.cmake)
add_test(NAME layout.no_shell_strings_catches_calls
         COMMAND ${CMAKE_COMMAND} "-DROOTS=${CMAKE_CURRENT_SOURCE_DIR}/cli/no_shell_fixture" "-DGLOBS=*.in"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_shell.cmake)
set_tests_properties(layout.no_shell_strings_catches_calls PROPERTIES
  PASS_REGULAR_EXPRESSION "shell_calls\\.cpp\\.in:8: error:[^:]*system\\(\\)[^:]*shell_calls\\.cpp\\.in:12: error:[^:]*popen\\(\\)"
  FAIL_REGULAR_EXPRESSION "shell_calls\\.cpp\\.in:[0-79]: ")

# Catch2 test names hold no ';': CTest's discovery cuts a name there, and the cut name runs nothing.
add_test(NAME layout.test_names_whole
         COMMAND ${CMAKE_COMMAND} "-DROOT=${PROJECT_SOURCE_DIR}/tests" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_names.cmake)

# --- co-op: players, per-player scripts, bad input --------------------------------------------------
deixis_cli_test(cli.coop_players_five EXIT 2 STDERR_RE "deixis play: --players: Value 5 not in range 1 to 4"
                COMMAND ${DEIXIS_BIN} play --headless --players 5)
deixis_cli_test(cli.coop_players_zero EXIT 2 STDERR_RE "deixis record: --players: Value 0 not in range 1 to 4"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --autopilot --players 0 --out ${DEIXIS_REPLAY_OUT}/none.replay)
deixis_cli_test(cli.coop_five_starts EXIT 1 STDERR_RE "bad_five_heroes.lvl:6:6: error: fifth hero start '@' \\(at most 4: one per player\\)"
                COMMAND ${DEIXIS_BIN} level check ${PROJECT_SOURCE_DIR}/tests/levels/bad_five_heroes.lvl)
deixis_cli_test(cli.coop_script_missing_player EXIT 2
                STDERR_RE "coop_three.input:4:1: error: input for player 3, but the run has 2 players \\(--players 3 plays it\\)"
                COMMAND ${DEIXIS_BIN} play ${DEIXIS_ARENA} --headless --players 2 --input ${PROJECT_SOURCE_DIR}/tests/replays/coop_three.input)
deixis_cli_test(cli.coop_autopilot_missing_player EXIT 2 STDERR_RE "--autopilot 3: no player 3 in a 2-player run"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --autopilot 3 --players 2 --out ${DEIXIS_REPLAY_OUT}/none.replay)
deixis_cli_test(cli.coop_two_players EXIT 0 STDOUT_RE "outcome [a-z_]+, score [0-9]+, health [0-9]+, .*\n  player 2: score [0-9]+, health"
                COMMAND ${DEIXIS_BIN} play ${DEIXIS_ARENA} --headless --players 2 --ticks 120 --stats ${DEIXIS_REPLAY_OUT}/coop_stats.json)
deixis_cli_test(cli.coop_autopilot_some EXIT 0 STDOUT_RE "recorded 120 ticks"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --autopilot 2-3 --players 3 --ticks 120 --out ${DEIXIS_REPLAY_OUT}/some.replay)
deixis_cli_test(cli.coop_script_three EXIT 0 STDOUT_RE "recorded 90 ticks"
                COMMAND ${DEIXIS_BIN} record ${DEIXIS_ARENA} --input ${PROJECT_SOURCE_DIR}/tests/replays/coop_three.input --players 3
                        --out ${DEIXIS_REPLAY_OUT}/three.replay)
deixis_cli_test(replay.coop_nine_players EXIT 1 STDERR_RE "corrupt replay: player count: declares 9 players, expected 1 to 4"
                COMMAND ${DEIXIS_BIN} replay ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/replay/nine_players.replay --verify)

# --- campaign: play --campaign headless (two small levels, carried score and health), bad campaign files,
# a level missing mid-campaign, and the high-score table through --scores (issue 20) ---
add_test(NAME cli.campaign_headless COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/campaign_test.sh ${DEIXIS_BIN}
                                            ${PROJECT_BINARY_DIR}/test-out/campaign ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.campaign_headless PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "campaign test: ok")

# --- replay --plot: one monster's behaviours, goals and memory over a replay (issue 22) ---------------
add_test(NAME cli.replay_plot COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/replay_plot_test.sh ${DEIXIS_BIN}
                                      ${PROJECT_BINARY_DIR}/test-out/replay_plot ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.replay_plot PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "replay plot test: ok")
