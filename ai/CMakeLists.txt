# deixis_ai: the role-passing library. Standard library only: no Box2D, SDL, GL or file I/O.
file(GLOB DEIXIS_AI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(deixis_ai STATIC ${DEIXIS_AI_SOURCES})
target_include_directories(deixis_ai PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(deixis_ai PRIVATE deixis_warnings PUBLIC deixis_sanitizers)
