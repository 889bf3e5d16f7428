# The game, one library per folder. Each link line below states what a folder may use; nothing links
# upward (core <- level <- world <- npc <- sim <- replay, input <- render, audio <- sweep <- app).
add_subdirectory(cli)     # deixis_cli:    CLI11 parsing with one usage rule, --threads, exit codes (app and benches)
add_subdirectory(files)   # deixis_files:  reading, writing and watching files (the only place the product does)
add_subdirectory(core)    # deixis_core:   tick input, hash, RNG, task pool
add_subdirectory(level)   # deixis_level:  level parser, game parameters, brain files
add_subdirectory(world)   # deixis_world:  Box2D bodies, game mechanics, queries, grid, events
add_subdirectory(npc)     # deixis_npc:    role-passing monsters: sense, think, act
add_subdirectory(sim)     # deixis_sim:    Simulation: one run of a level, owning world, NPCs and brains
add_subdirectory(replay)  # deixis_replay: the replay format, recording and re-simulation
add_subdirectory(input)   # deixis_input:  the autopilot and input scripts
add_subdirectory(render)  # deixis_render: GL 3.3 renderer in an SDL2 window or an OSMesa buffer
add_subdirectory(audio)   # deixis_audio:  sound effects synthesized in code, a mixer on SDL2 audio, events to sounds
add_subdirectory(scrub)   # deixis_scrub:  seeking in replays (fork-based checkpoints), frames and minds for the replay window
add_subdirectory(sweep)   # deixis_sweep:  balance sweeps: many seeded runs, summaries, pictures
add_subdirectory(scores)  # deixis_scores: high-score tables, saved under a lock through a temporary and a rename
add_subdirectory(shell)   # deixis_shell:  campaign files, the level catalogue, menus and name entry (no window)
add_subdirectory(app)     # deixis:        the command line
