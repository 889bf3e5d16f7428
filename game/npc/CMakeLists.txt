# deixis_npc: the role-passing monsters: perception into working memory, batched brains, arbitrated behaviours.
add_library(deixis_npc STATIC npc_system.cpp npc_perception.cpp npc_navigation.cpp)
target_link_libraries(deixis_npc PUBLIC deixis_world deixis_ai PRIVATE deixis_warnings)
