# deixis_input: where the hero's input comes from besides the keyboard: the autopilot and input scripts.
add_library(deixis_input STATIC autopilot.cpp input_script.cpp)
target_link_libraries(deixis_input PUBLIC deixis_world PRIVATE deixis_warnings)
