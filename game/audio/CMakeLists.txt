# deixis_audio: sound effects synthesized at start-up, a small mixer on SDL2 audio, and the mapping from
# a finished tick's WorldEvents to effects. It reads the world and never changes it; the app links it.
file(GLOB DEIXIS_AUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(deixis_audio STATIC ${DEIXIS_AUDIO_SOURCES})
# Published headers in include/audio/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_audio PUBLIC deixis_world SDL2::SDL2 PRIVATE deixis_warnings)
