# deixis_embed_text(TARGET NAMESPACE ns OUTPUT name.cpp FILES a.vert=kName ...): compiles text files into
# the target as `const char* const ns::kName`, regenerated whenever a file changes (shaders live as
# files an editor highlights, not as C++ string literals).
function(deixis_embed_text target)
  cmake_parse_arguments(E "" "NAMESPACE;OUTPUT" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${E_OUTPUT})
  set(inputs "")
  set(pairs "")
  foreach(entry ${E_FILES})
    string(REPLACE "=" ";" parts ${entry})
    list(GET parts 0 file)
    list(GET parts 1 name)
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    list(APPEND pairs "${CMAKE_CURRENT_SOURCE_DIR}/${file}=${name}")
  endforeach()
  string(REPLACE ";" "|" pairs "${pairs}")
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} "-DOUT=${out}" "-DNAMESPACE=${E_NAMESPACE}" "-DPAIRS=${pairs}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_run.cmake
    DEPENDS ${inputs} ${PROJECT_SOURCE_DIR}/cmake/embed_text_run.cmake
    COMMENT "Embedding ${E_OUTPUT}" VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
