# deixis_shell: what the arcade shell around a level knows without a window: campaign files, the level
# catalogue, the carry-over rule, menus and arcade name entry, and menu keys from SDL events (the window
# draws them; tests drive them).
add_library(deixis_shell STATIC campaign.cpp menu.cpp menu_input.cpp)
target_include_directories(deixis_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_shell PUBLIC deixis_level deixis_files deixis_render PRIVATE deixis_warnings)  # render: SDL events, the sticks' dead zone
