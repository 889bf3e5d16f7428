// The libFuzzer entry point of one target: cmake/Fuzz.cmake compiles it once per target, naming it.
#include <cstdio>
#include <cstdlib>

#include "harness.hpp"

#ifndef DEIXIS_FUZZ_TARGET
#error "DEIXIS_FUZZ_TARGET names the target (cmake/Fuzz.cmake defines it)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const deixis::fuzz::Target* const target = [] {
        const deixis::fuzz::Target* t = deixis::fuzz::findTarget(DEIXIS_FUZZ_TARGET);
        if (!t) {
            std::fprintf(stderr, "fuzz: no harness for target '%s' (tests/fuzz/harness.cpp)\n", DEIXIS_FUZZ_TARGET);
            std::abort();
        }
        return t;
    }();
    target->run({data, size});
    return 0;
}
