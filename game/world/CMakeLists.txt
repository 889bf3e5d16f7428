# deixis_world: the Box2D world: entities and bodies, game mechanics, queries, the grid, the state hash, events.
add_library(deixis_world STATIC world.cpp world_bodies.cpp world_mechanics.cpp world_queries.cpp world_hash.cpp events.cpp
                                grid.cpp static_index.cpp)
target_link_libraries(deixis_world PUBLIC deixis_level deixis_core box2d::box2d PRIVATE deixis_warnings)
