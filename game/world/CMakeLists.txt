# deixis_world: the world of one run: the entity table, the Box2D bridge, the game's rules, queries, the grid, events.
add_library(deixis_world STATIC
  world.cpp world_queries.cpp world_state.cpp   # the facade, its queries, births and deaths
  entity_table.cpp                              # entities: columns, side rows, rosters, the hash cache
  physics_bridge.cpp                            # everything Box2D knows
  rules_hero.cpp rules_damage.cpp rules_pickups.cpp rules_doors.cpp rules_generators.cpp rules_ice.cpp
  rules_lod.cpp                                 # simulation level of detail: far monsters off the step
  events.cpp grid.cpp static_index.cpp)
# Published headers in include/world/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_world PUBLIC deixis_level deixis_core box2d::box2d PRIVATE deixis_warnings)
