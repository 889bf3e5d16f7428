# deixis_world: the Box2D world: entities and bodies, game mechanics, queries, the grid, the state hash.
add_library(deixis_world STATIC world.cpp grid.cpp static_index.cpp monsters.cpp)
target_link_libraries(deixis_world PUBLIC deixis_level deixis_core box2d::box2d PRIVATE deixis_warnings)
