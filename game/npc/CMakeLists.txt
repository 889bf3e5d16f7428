# deixis_npc: the role-passing monsters: brains compiled for the game, perception into working memory,
# batched thinking, arbitrated behaviors.
add_library(deixis_npc STATIC npc_brain.cpp npc_system.cpp npc_sense.cpp npc_act.cpp npc_trace.cpp
                              npc_perception.cpp npc_navigation.cpp)
target_link_libraries(deixis_npc PUBLIC deixis_world deixis_ai PRIVATE deixis_warnings)
