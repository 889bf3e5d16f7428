# Private headers stay private: compiles one-line sources with the include path every other folder,
# bench/ and tests/ get (the published include directories of all game libraries) and checks that a
# published header compiles while each folder's private ones are not found.
#   cmake -DCXX=c++ -DINCLUDES="a|b|..." -DWORK=dir -P private_headers.cmake
file(MAKE_DIRECTORY "${WORK}")
string(REPLACE "|" ";" INCLUDES "${INCLUDES}")
set(flags -std=c++20 -fsyntax-only)
foreach(dir ${INCLUDES})
  list(APPEND flags "-I${dir}")
endforeach()
function(try_include header expect_ok)
  string(MAKE_C_IDENTIFIER "${header}" id)
  set(src "${WORK}/${id}.cpp")
  file(WRITE "${src}" "#include \"${header}\"\nint main() { return 0; }\n")
  execute_process(COMMAND ${CXX} ${flags} "${src}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(expect_ok AND NOT rc EQUAL 0)
    message(FATAL_ERROR "published header ${header} does not compile from outside its folder:\n${err}")
  elseif(NOT expect_ok AND rc EQUAL 0)
    message(FATAL_ERROR "private header ${header} can be included from outside its folder")
  endif()
endfunction()
foreach(h world/world.hpp npc/npc_system.hpp sim/simulation.hpp render/renderer.hpp cli/cli_parse.hpp audio/game_audio.hpp)
  try_include(${h} TRUE)
endforeach()
foreach(h world_state.hpp world/world_state.hpp world_rules.hpp physics_bridge.hpp world/physics_bridge.hpp
          entity_kinds.hpp npc_handles.hpp npc/npc_handles.hpp shaders.hpp level_picture.hpp
          command.hpp app/command.hpp play_session.hpp play_sound.hpp app/cli_parse.hpp)
  try_include(${h} FALSE)
endforeach()
message(STATUS "published headers compile, private ones are out of reach")
