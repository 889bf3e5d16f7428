# deixis_input: where the hero's input comes from besides the keyboard: the autopilot and input scripts.
add_library(deixis_input STATIC autopilot.cpp input_script.cpp)
# Published headers in include/input/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_input PUBLIC deixis_world PRIVATE deixis_warnings)
