// How a 64-bit hash is written wherever people read one: 0x and sixteen hex digits (files, messages, JSON).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace deixis::game {

inline std::string hashHex(std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
    return buf;
}

}  // namespace deixis::game
