# The game: deterministic simulation (sim/), OpenGL renderer and contexts (render/), command line (app/).
file(GLOB DEIXIS_SIM_SOURCES    CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
file(GLOB DEIXIS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
file(GLOB DEIXIS_APP_SOURCES    CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)

# deixis_game: the simulation. Never reads the clock, keyboard or files during a tick.
add_library(deixis_game STATIC ${DEIXIS_SIM_SOURCES})
target_include_directories(deixis_game PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_game PUBLIC deixis_ai box2d::box2d Threads::Threads deixis_sanitizers PRIVATE deixis_warnings)
target_compile_definitions(deixis_game PUBLIC DEIXIS_BUILD_ID="${DEIXIS_BUILD_ID}")

# deixis_render: one GL 3.3 renderer over a const world, in an SDL2 window or an OSMesa buffer.
add_library(deixis_render STATIC ${DEIXIS_RENDER_SOURCES})
target_include_directories(deixis_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_render PUBLIC deixis_game SDL2::SDL2 PkgConfig::OSMESA PkgConfig::STB
                                    PRIVATE deixis_warnings)

# deixis: the command line (play, record, replay, level/brain check, brain eval).
add_executable(deixis ${DEIXIS_APP_SOURCES})
target_link_libraries(deixis PRIVATE deixis_render deixis_game nlohmann_json::nlohmann_json CLI11::CLI11
                                     deixis_warnings)
set_target_properties(deixis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
