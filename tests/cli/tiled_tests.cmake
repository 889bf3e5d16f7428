# CLI tests of Tiled maps: the real Tiled's JSON export plays like the .lvl; convert, check and tileset commands.
set(DEIXIS_TILED_OUT ${PROJECT_BINARY_DIR}/test-out/tiled)
set(DEIXIS_RICH_TMX ${PROJECT_SOURCE_DIR}/tests/levels/tiled_rich.tmx)

# Every shipped level: .lvl, `level convert` to TMX, Tiled's own JSON export of that TMX: one final hash.
# A map beyond .lvl (layers in three encodings, objects with their own properties): TMX and its export.
foreach(level tutorial dungeon icefield tiled_rich)
  if(level STREQUAL "tiled_rich")
    set(_in ${DEIXIS_RICH_TMX})
  else()
    set(_in ${PROJECT_SOURCE_DIR}/levels/${level}.lvl)
  endif()
  add_test(NAME cli.tiled_export_${level} COMMAND ${CMAKE_COMMAND} -DDEIXIS=${DEIXIS_BIN} -DLEVEL=${_in}
           -DWORKDIR=${DEIXIS_TILED_OUT}/${level} -P ${CMAKE_CURRENT_LIST_DIR}/tiled_export.cmake)
  set_tests_properties(cli.tiled_export_${level} PROPERTIES TIMEOUT 300
                       SKIP_REGULAR_EXPRESSION "SKIPPED: tiled is not installed")
endforeach()

deixis_cli_test(cli.level_check_tiled EXIT 0 STDOUT_RE "tiled_rich.tmx: ok \\(12 x 8, 9 objects\\)"
                COMMAND ${DEIXIS_BIN} level check ${DEIXIS_RICH_TMX})
# What a .lvl cannot say is refused by name, nothing is written.
deixis_cli_test(cli.level_convert_lossy EXIT 1
                STDERR_RE "rich.lvl: error: a .lvl file cannot say this: name 'Tiled Rich # Test' contains '#'.*generator.ghost at tile 2,1 has its own cap = 1"
                COMMAND ${DEIXIS_BIN} level convert ${DEIXIS_RICH_TMX} ${DEIXIS_TILED_OUT}/rich.lvl)
deixis_cli_test(cli.level_convert_roundtrip EXIT 0 STDOUT_RE "converted .*back.lvl \\(26 x 14, 13 objects\\)"
                COMMAND sh -c "mkdir -p '${DEIXIS_TILED_OUT}' && '${DEIXIS_BIN}' level convert '${PROJECT_SOURCE_DIR}/levels/tutorial.lvl' '${DEIXIS_TILED_OUT}/t.tmj' && exec '${DEIXIS_BIN}' level convert '${DEIXIS_TILED_OUT}/t.tmj' '${DEIXIS_TILED_OUT}/back.lvl'")
deixis_cli_test(cli.level_convert_bad_map EXIT 1 STDERR_RE "bad.tmx:2:[0-9]+: error: orientation 'isometric' is not supported"
                COMMAND sh -c "mkdir -p '${DEIXIS_TILED_OUT}' && sed 's/orthogonal/isometric/' '${DEIXIS_RICH_TMX}' > '${DEIXIS_TILED_OUT}/bad.tmx' && exec '${DEIXIS_BIN}' level convert '${DEIXIS_TILED_OUT}/bad.tmx' '${DEIXIS_TILED_OUT}/bad.lvl'")
deixis_cli_test(cli.level_convert_unreadable EXIT 2 STDERR_RE "no/such.tmx: error: cannot read file: no such file"
                COMMAND ${DEIXIS_BIN} level convert no/such.tmx out.lvl)
deixis_cli_test(cli.level_convert_usage EXIT 2 STDERR_RE "deixis level convert: .*OUT"
                COMMAND ${DEIXIS_BIN} level convert ${DEIXIS_RICH_TMX})
# A Tiled map records and replays like a .lvl (the replay names the map and hashes its bytes).
deixis_cli_test(cli.tiled_record_replay EXIT 0 STDOUT_RE "^verified 600 ticks"
                COMMAND sh -c "mkdir -p '${DEIXIS_TILED_OUT}' && '${DEIXIS_BIN}' record '${DEIXIS_RICH_TMX}' --autopilot --ticks 600 --out '${DEIXIS_TILED_OUT}/rich.replay' > /dev/null && exec '${DEIXIS_BIN}' replay '${DEIXIS_TILED_OUT}/rich.replay' --level '${DEIXIS_RICH_TMX}' --verify")
# The tileset command writes the committed .tsx byte for byte (the PNG is compared in the render tests).
deixis_cli_test(cli.level_tileset EXIT 0 STDOUT_RE "wrote .*deixis.tsx and .*deixis.png \\(256 x 96 pixels\\)"
                COMMAND sh -c "'${DEIXIS_BIN}' level tileset '${DEIXIS_TILED_OUT}/tileset' && exec cmp '${DEIXIS_TILED_OUT}/tileset/deixis.tsx' '${PROJECT_SOURCE_DIR}/assets/tiled/deixis.tsx'")
