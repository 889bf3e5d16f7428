# deixis_render: one GL 3.3 renderer over a const world, in an SDL2 window or an OSMesa buffer.
file(GLOB DEIXIS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(deixis_render STATIC ${DEIXIS_RENDER_SOURCES})
# Published headers in include/render/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_render PUBLIC deixis_sim SDL2::SDL2 PkgConfig::OSMESA PkgConfig::STB
                                    PRIVATE deixis_files deixis_warnings)
include(EmbedText)
deixis_embed_text(deixis_render NAMESPACE deixis::render::shaders OUTPUT shaders.cpp
                  FILES shaders/quad.vert=kQuadVert shaders/quad.frag=kQuadFrag
                        shaders/line.vert=kLineVert shaders/line.frag=kLineFrag)
