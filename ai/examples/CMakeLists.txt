# Examples of the AI library, built as an outside project would build them: against the installed package.
#   cmake --install build --prefix /opt/deixis --component deixis_ai
#   cmake -S ai/examples -B build-examples -G Ninja -DCMAKE_PREFIX_PATH=/opt/deixis
#   cmake --build build-examples && build-examples/sit_npc ai/examples/sit.pl
cmake_minimum_required(VERSION 3.25)
project(deixis_ai_examples LANGUAGES CXX)

find_package(deixis_ai 0.1 REQUIRED)   # deixis::ai (brings C++20 with it)

add_executable(sit_npc sit_npc.cpp)
target_link_libraries(sit_npc PRIVATE deixis::ai)
# Empty unless the package was installed from the sanitizer (Debug) build, whose archive needs the runtimes.
target_link_options(sit_npc PRIVATE ${deixis_ai_SANITIZE_FLAGS})
