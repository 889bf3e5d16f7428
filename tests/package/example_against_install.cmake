# Installs deixis_ai from a build into a scratch prefix, then builds and runs ai/examples against it as an outside project.
#
# cmake -DBUILD_DIR=<build> -DSOURCE_DIR=<repo> -DWORK=<scratch dir> -DCXX=<compiler> -DMAKE_PROGRAM=<ninja>
#       -DBUILD_TYPE=<Release|Debug> -DEXPECTED=<expected stdout> -P example_against_install.cmake
#
# What a user of the package would notice, checked in order: the install holds the public headers, the
# archive and the package config and nothing else (no ai/src, no game); the exported target carries no
# flag of this build (warnings, sanitizers) and no path into the tree; every installed header compiles
# on its own through find_package; the example finds the package in the prefix, includes and links
# from there only, and prints exactly the expected scene; a broken brain gives one positioned error.
cmake_minimum_required(VERSION 3.25)
foreach(v BUILD_DIR SOURCE_DIR WORK CXX MAKE_PROGRAM BUILD_TYPE EXPECTED)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()
set(prefix ${WORK}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

# Configure a consumer project in `src` into `bin`, the way a user outside the tree would.
function(configure_consumer src bin)
  run("configuring ${src}" ${CMAKE_COMMAND} -S ${src} -B ${bin} -G Ninja -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}
      -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
      "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror")
endfunction()

# --- 1. Install the one component into a fresh prefix ----------------------------------------------
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${BUILD_TYPE}
    --component deixis_ai)

# --- 2. What was installed ------------------------------------------------------------------------
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
file(GLOB public RELATIVE ${SOURCE_DIR}/ai/include ${SOURCE_DIR}/ai/include/deixis/ai/*.hpp)
set(headers "")
foreach(f IN LISTS installed)
  if(f MATCHES "^include/(deixis/ai/[a-z_]+\\.hpp)$")
    list(APPEND headers ${CMAKE_MATCH_1})
  elseif(NOT f MATCHES "^lib(64)?/(libdeixis_ai\\.a|cmake/deixis_ai/deixis_ai(Config|ConfigVersion|Targets|Targets-[a-z]+)\\.cmake)$")
    message(FATAL_ERROR "installed a file that is not part of the package: ${f}")
  endif()
endforeach()
list(SORT headers)
list(SORT public)
if(NOT headers STREQUAL public)
  message(FATAL_ERROR "installed headers differ from ai/include:\n  installed: ${headers}\n  public:    ${public}")
endif()
foreach(lib IN ITEMS libdeixis_ai.a cmake/deixis_ai/deixis_aiConfig.cmake cmake/deixis_ai/deixis_aiConfigVersion.cmake)
  if(NOT "lib/${lib}" IN_LIST installed AND NOT "lib64/${lib}" IN_LIST installed)
    message(FATAL_ERROR "not installed: lib/${lib}")
  endif()
endforeach()
file(GLOB exports ${prefix}/lib*/cmake/deixis_ai/deixis_aiTargets*.cmake)
foreach(f IN LISTS exports)
  file(READ ${f} text)
  foreach(leak IN ITEMS deixis_warnings deixis_sanitizers -fsanitize -Werror -ffp-contract ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${text}" "${leak}" at)
    if(at GREATER -1)
      message(FATAL_ERROR "${f} exports a build-tree requirement: '${leak}'")
    endif()
  endforeach()
endforeach()

# --- 3. Every installed header compiles on its own, through find_package ----------------------------
set(hsrc ${WORK}/headers)
set(tus "")
foreach(h IN LISTS headers)
  get_filename_component(name ${h} NAME_WE)
  file(WRITE ${hsrc}/${name}.cpp "#include <${h}>\n")
  list(APPEND tus ${name}.cpp)
endforeach()
file(WRITE ${hsrc}/CMakeLists.txt
  "cmake_minimum_required(VERSION 3.25)\nproject(deixis_ai_headers LANGUAGES CXX)\n"
  "find_package(deixis_ai REQUIRED)\nadd_library(headers OBJECT ${tus})\n"
  "target_link_libraries(headers PRIVATE deixis::ai)\n")
configure_consumer(${hsrc} ${WORK}/headers-build)
run("compiling each installed header alone" ${CMAKE_COMMAND} --build ${WORK}/headers-build)

# --- 4. The example, copied out of the tree, against the prefix only -------------------------------
file(COPY ${SOURCE_DIR}/ai/examples/ DESTINATION ${WORK}/example)
set(bin ${WORK}/example-build)
configure_consumer(${WORK}/example ${bin})
file(STRINGS ${bin}/CMakeCache.txt found REGEX "^deixis_ai_DIR:")
if(NOT found STREQUAL "deixis_ai_DIR:PATH=${prefix}/lib/cmake/deixis_ai"
   AND NOT found STREQUAL "deixis_ai_DIR:PATH=${prefix}/lib64/cmake/deixis_ai")
  message(FATAL_ERROR "find_package(deixis_ai) did not use the scratch prefix: ${found}")
endif()
file(READ ${bin}/compile_commands.json commands)
string(REGEX MATCHALL "-(I|isystem) *[^ \"]+" includes "${commands}")
if(includes STREQUAL "")
  message(FATAL_ERROR "the example compiles with no include path from the package:\n${commands}")
endif()
foreach(flag IN LISTS includes)
  string(REGEX REPLACE "^-(I|isystem) *" "" dir "${flag}")
  if(NOT dir STREQUAL "${prefix}/include")
    message(FATAL_ERROR "the example includes from '${dir}', not from the package (${prefix}/include)")
  endif()
endforeach()
file(READ ${bin}/build.ninja ninja)
foreach(leak IN ITEMS ${SOURCE_DIR}/ai/include ${SOURCE_DIR}/ai/src ${BUILD_DIR}/ai/)
  string(FIND "${ninja}${commands}" "${leak}" at)
  if(at GREATER -1)
    message(FATAL_ERROR "the example's build refers to the source tree: '${leak}'")
  endif()
endforeach()
string(FIND "${ninja}" "${prefix}/lib/libdeixis_ai.a" at)
string(FIND "${ninja}" "${prefix}/lib64/libdeixis_ai.a" at64)
if(at EQUAL -1 AND at64 EQUAL -1)
  message(FATAL_ERROR "the example does not link the installed libdeixis_ai.a")
endif()
run("building the example" ${CMAKE_COMMAND} --build ${bin})

# --- 5. Run it: the scene, exactly; then a broken brain --------------------------------------------
execute_process(COMMAND ${bin}/sit_npc ${WORK}/example/sit.pl
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${WORK}/sit_npc.out "${out}")
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "sit_npc exited ${rc}:\n${err}")
endif()
file(READ ${EXPECTED} expected)
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "sit_npc printed something else than ${EXPECTED}; diff ${EXPECTED} ${WORK}/sit_npc.out:\n${out}")
endif()
execute_process(COMMAND ${bin}/sit_npc ${SOURCE_DIR}/tests/brains/bad_syntax.pl
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "^[^\n]*/bad_syntax\\.pl:3:1: error: [^\n]+\n")
  message(FATAL_ERROR "a broken brain should exit 1 with 'bad_syntax.pl:3:1: error: ...', got ${rc}:\n${err}")
endif()
message(STATUS "deixis::ai installed, found and linked from ${prefix}; sit_npc output matches")
