# deixis_npc: the role-passing monsters: brains compiled for the game, perception into working memory,
# batched thinking, arbitrated behaviors.
add_library(deixis_npc STATIC npc_brain.cpp npc_system.cpp npc_sense.cpp npc_act.cpp npc_trace.cpp
                              npc_perception.cpp npc_navigation.cpp npc_why.cpp)
# Published headers in include/npc/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_npc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_npc PUBLIC deixis_world deixis_ai PRIVATE nlohmann_json::nlohmann_json deixis_warnings)
