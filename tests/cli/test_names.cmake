# Fails naming file:line of a Catch2 TEST_CASE whose name holds ';': catch_discover_tests splits names on
# it, so such a test would run nothing under CTest and still pass.   cmake -DROOT=tests -P test_names.cmake
file(GLOB_RECURSE files LIST_DIRECTORIES false "${ROOT}/*.cpp")
list(SORT files)
set(found "")
foreach(f ${files})
  file(STRINGS "${f}" lines)
  set(n 0)
  foreach(l IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(l MATCHES "TEST_CASE\\(\"[^\"]*;")
      string(APPEND found "${f}:${n}: error: a test name with ';' is cut there by CTest; use ',' or ':'\n")
    endif()
  endforeach()
endforeach()
if(found)
  # NOTICE prints as is: a FATAL_ERROR's text is wrapped as a paragraph, which splits "file:line:"
  # from its "error:" once the clone's path is long enough.
  message(NOTICE "${found}")
  message(FATAL_ERROR "the lines above")
endif()
message(STATUS "no ';' in the test names under ${ROOT}")
