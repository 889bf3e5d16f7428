// What the NPC system's source files share: entity <-> working-memory handles, small vector maths, padding.
#pragma once

#include <cmath>
#include <vector>

#include "deixis/ai/working_memory.hpp"
#include "world/entity.hpp"

namespace deixis::game {

inline constexpr float kSteerGain = 0.35f;  // fraction of the velocity error corrected per tick
inline constexpr int kBreakTicks = 20;      // a sno-bee breaks an ice block after pushing it this long
inline constexpr int kMaxRequests = 64;     // resource requests one NPC makes in a tick, at most

/// Working-memory handles are entity ids plus one (0 is the library's empty slot), generation in the
/// high word: a handle names one entity for life and never depends on an address.
inline ai::Handle toHandle(EntityId id) { return ((static_cast<ai::Handle>(id.generation) << 32) | id.index) + 1; }
inline EntityId fromHandle(ai::Handle h) {
    const ai::Handle v = h - 1;
    return {static_cast<std::uint32_t>(v & 0xffffffffu), static_cast<std::uint32_t>(v >> 32)};
}

inline Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline float len(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline Vec2 normalized(Vec2 a) {
    const float l = len(a);
    return l > 1e-6f ? Vec2{a.x / l, a.y / l} : Vec2{0, 0};
}
inline float dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

/// Gives a per-part scratch vector 128 bytes of unused capacity after its elements, so the next heap
/// block (often another part's scratch, allocated right after) never shares a cache line with the bytes
/// this part writes for every NPC: without it, two cores writing neighbouring small vectors made the
/// parallel phases slower than one thread.
template <class T>
void padTail(std::vector<T>& v) {
    std::vector<T> w;
    w.reserve(v.size() + 128 / sizeof(T) + 1);
    w.assign(v.begin(), v.end());
    v.swap(w);
}

}  // namespace deixis::game
