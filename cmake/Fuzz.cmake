# libFuzzer targets (DEIXIS_FUZZ; clang only): `./deixis fuzz` configures build-fuzz/ with it. One
# executable fuzz_<name> per line of tests/fuzz/targets.txt: the shared harnesses of tests/fuzz/ (which
# the normal suite also runs on the seeds and regressions) plus the libFuzzer entry point.
if(NOT DEIXIS_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DEIXIS_FUZZ needs clang and libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# Coverage feedback and the sanitizers reach every project target through deixis_sanitizers (usage
# requirements resolve when the build is generated, so adding them here, after the targets, is enough).
# -O1 keeps it fast; the standard library's assertions turn an out-of-range operator[] into a crash.
target_compile_options(deixis_sanitizers INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g -D_GLIBCXX_ASSERTIONS)
target_link_options(deixis_sanitizers INTERFACE -fsanitize=address,undefined)

set(_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
file(GLOB _fuzz_harness CONFIGURE_DEPENDS ${_fuzz_dir}/harness*.cpp)
add_library(deixis_fuzz_harness STATIC ${_fuzz_harness})
target_include_directories(deixis_fuzz_harness PUBLIC ${_fuzz_dir})
target_link_libraries(deixis_fuzz_harness PUBLIC deixis_replay deixis_input deixis_level deixis_ai
                                          PRIVATE deixis_warnings)
# The Tiled harnesses read their inputs as maps beside the shipped tileset (tests/levels/ of this tree).
target_compile_definitions(deixis_fuzz_harness PRIVATE DEIXIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(deixis_fuzz)
file(STRINGS ${_fuzz_dir}/targets.txt _fuzz_lines REGEX "^[a-z_]+")
foreach(_line IN LISTS _fuzz_lines)
  string(REGEX MATCH "^[a-z_]+" _name "${_line}")
  add_executable(fuzz_${_name} ${_fuzz_dir}/entry/fuzz_entry.cpp)
  target_compile_definitions(fuzz_${_name} PRIVATE DEIXIS_FUZZ_TARGET="${_name}")
  target_link_libraries(fuzz_${_name} PRIVATE deixis_fuzz_harness deixis_warnings)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(deixis_fuzz fuzz_${_name})
endforeach()
