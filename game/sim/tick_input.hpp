// TickInput: the one small record per tick that is all the simulation ever hears from the player.
#pragma once

#include <cstdint>

namespace deixis::game {

/// Quantized hero command for one tick (DOOM's ticcmd_t idea). Keyboard, replay file, script and
/// autopilot all produce exactly this; recording writes it and the live game plays on what was written.
struct TickInput {
    /// 0 = stand still; 1..8 = one of eight directions, counter-clockwise from east:
    /// 1 E, 2 NE, 3 N, 4 NW, 5 W, 6 SW, 7 S, 8 SE (y grows upward, north is +y).
    std::uint8_t move = 0;
    /// Bit set of kFire / kUse.
    std::uint8_t buttons = 0;

    static constexpr std::uint8_t kFire = 1u << 0;  // shoot a bolt in the facing direction
    static constexpr std::uint8_t kUse = 1u << 1;   // push an ice block / use

    friend bool operator==(const TickInput&, const TickInput&) = default;
};

/// Unit vector of a TickInput::move direction (0 gives {0,0}). Exact values, shared by sim and autopilot.
struct MoveVector {
    float x, y;
};
inline MoveVector moveVector(std::uint8_t move) {
    constexpr float d = 0.70710678f;
    constexpr MoveVector table[9] = {{0, 0}, {1, 0}, {d, d}, {0, 1}, {-d, d}, {-1, 0}, {-d, -d}, {0, -1}, {d, -d}};
    return move <= 8 ? table[move] : table[0];
}

}  // namespace deixis::game
