# Deixis: role-passing NPC brains in a Box2D arcade game. Targets and options only.
cmake_minimum_required(VERSION 3.25)
project(deixis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEIXIS_WERROR   "Treat warnings in project code as errors (CI turns this on)" OFF)
option(DEIXIS_SANITIZE "Build project code with AddressSanitizer and UBSan" OFF)
option(DEIXIS_TSAN     "Build project code with ThreadSanitizer (DEIXIS_BUILD_TYPE=TSan ./deixis)" OFF)
option(DEIXIS_TESTS    "Build the test suite" ON)
option(DEIXIS_BENCH    "Build the benchmarks (deixis-bench)" ON)
option(DEIXIS_FUZZ     "Build the libFuzzer targets (clang; ./deixis fuzz uses build-fuzz/)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)      # deixis_warnings: -Wall -Wextra, -ffp-contract=off
include(Sanitizers)    # deixis_sanitizers: ASan + UBSan when DEIXIS_SANITIZE
include(BuildId)       # DEIXIS_BUILD_ID: version, compiler, fp-affecting flags
include(Dependencies)  # imported targets of the Debian packages
include(InstallDirs)   # the FHS/Debian games layout of an install (the binary finds its data by it)

add_subdirectory(ai)
add_subdirectory(game)
add_subdirectory(bench)  # deixis-bench when DEIXIS_BENCH; the shared arena scenarios always
if(DEIXIS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(Fuzz)          # fuzz_<target> executables when DEIXIS_FUZZ
include(Install)       # cmake --install: the game, its data, desktop entry, icons, man page
include(Package)       # ./deixis package: the .deb (CPack)
