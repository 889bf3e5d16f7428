#!/usr/bin/env bash
# Launcher test: a copy of ./deixis in a scratch checkout whose project is one C++ file built as `deixis`.
# Usage: launcher_test.sh LAUNCHER SCRATCH_DIR   (SCRATCH_DIR is wiped first)
set -euo pipefail
launcher=$1
dir=$2
unset DEIXIS_BUILD_TYPE  # the scratch project is always the Release one, whichever suite runs this
fail() { echo "launcher test: $*" >&2; [ -f "$dir/err" ] && sed 's/^/  stderr: /' "$dir/err" >&2; exit 1; }
# Whether a traced run of the launcher started a command: `+ ninja -C ...` and the like.
ran() { grep -qE "^\++ $1" "$dir/trace"; }

rm -rf "$dir"
mkdir -p "$dir/src"
cp "$launcher" "$dir/deixis"
cat > "$dir/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(scratch LANGUAGES CXX)
add_subdirectory(src)
CMAKE
cat > "$dir/src/CMakeLists.txt" <<'CMAKE'
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(deixis ${sources})
set_target_properties(deixis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
CMAKE
write_main() {
  printf '#include <cstdio>\n#include <cstdlib>\nint main(int argc, char** argv) { std::puts("%s"); return argc > 1 ? std::atoi(argv[1]) : 0; }\n' \
    "$1" > "$dir/src/main.cpp"
}
cd "$dir"

# 1. A fresh checkout: it checks the packages, configures, builds, says so, then runs the binary.
write_main one
out=$(./deixis 0 2>err) || fail "first call failed"
[ "$out" = one ] || fail "first call printed '$out', not 'one'"
grep -q "configuring Release build" err || fail "first call did not say it configures"
[ -x build/deixis ] || fail "no build/deixis after the first call"

# 2. Nothing changed: quiet, the exit code passes through, and neither dpkg nor ninja is asked.
rc=0
./deixis 3 > out 2> err || rc=$?
[ "$rc" = 3 ] || fail "exit code 3 came back as $rc"
[ "$(cat out)" = one ] || fail "an up-to-date call printed '$(cat out)'"
[ ! -s err ] || fail "an up-to-date call was not quiet"
bash -x ./deixis 0 > /dev/null 2> trace
! ran dpkg-query || fail "an up-to-date call queried dpkg"
! ran "ninja " && ! ran "cmake " || fail "an up-to-date call ran ninja or cmake"

# 3. A source edit: rebuilt, and the new code runs.
write_main two
out=$(./deixis 0 2>err) || fail "call after an edit failed"
[ "$out" = two ] || fail "after an edit the old binary ran (printed '$out')"
grep -q "built Release" err || fail "an edit did not announce the rebuild"

# 4. A new source file: the build runs again (the glob picks it up); then quiet again.
printf 'int helper() { return 1; }\n' > src/helper.cpp
bash -x ./deixis 0 > /dev/null 2> trace
ran "cmake --build" || fail "a new source file did not trigger a build"
./deixis 0 > /dev/null 2> err
[ ! -s err ] || fail "the call after the rebuild was not quiet"

# 5. A build that fails: exit 2, and the next call tries again instead of running the old binary.
printf 'int broken( {\n' > src/helper.cpp
rc=0
./deixis 0 > /dev/null 2> err || rc=$?
[ "$rc" = 2 ] || fail "a failed build exited $rc, not 2"
rc=0
./deixis 0 > /dev/null 2> err || rc=$?
[ "$rc" = 2 ] || fail "the call after a failed build exited $rc, not 2 (it skipped the build)"
# 6. Many launchers at once after an edit (a sweep's GNU parallel jobs): one builds, the others wait for
#    it, and every one runs the new binary; two ninjas in one build directory would fail some of them.
printf 'int helper() { return 3; }\n' > src/helper.cpp
write_main three
for i in 1 2 3 4; do (./deixis 0 > "par$i.out" 2> "par$i.err"; echo $? > "par$i.rc") & done
wait
for i in 1 2 3 4; do
  [ "$(cat "par$i.rc")" = 0 ] || { cp "par$i.err" err; fail "concurrent call $i exited $(cat "par$i.rc")"; }
  [ "$(cat "par$i.out")" = three ] || fail "concurrent call $i printed '$(cat "par$i.out")', not 'three'"
done
[ "$(cat par*.err | grep -c "built Release")" = 1 ] || fail "not exactly one of the concurrent calls built"
echo "launcher test: ok"
