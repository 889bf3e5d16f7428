// TickInput: the one small record per tick that is all the simulation ever hears from the player.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace deixis::game {

/// One of the eight directions of TickInput::move, counter-clockwise from east (y grows upward,
/// north is +y), or None. The values are TickInput::move's, so they convert both ways with a cast.
enum class Direction : std::uint8_t { None, E, NE, N, NW, W, SW, S, SE };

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
    static constexpr std::uint8_t kMaxMove = 8;
    static constexpr std::uint8_t kButtonMask = kFire | kUse;

    friend bool operator==(const TickInput&, const TickInput&) = default;
};

/// Players in one run at most (heroes 1..4).
inline constexpr int kMaxPlayers = 4;

/// One tick's input for every player, player 1 first; entries past the run's player count are ignored.
using PlayerInputs = std::array<TickInput, kMaxPlayers>;

/// Unit vector of a TickInput::move direction (0 gives {0,0}). Exact values, shared by sim and autopilot.
struct MoveVector {
    float x, y;
};
inline MoveVector moveVector(std::uint8_t move) {
    constexpr float d = 0.70710678f;
    constexpr MoveVector table[9] = {{0, 0}, {1, 0}, {d, d}, {0, 1}, {-d, d}, {-1, 0}, {-d, -d}, {0, -1}, {d, -d}};
    return move <= 8 ? table[move] : table[0];
}

inline MoveVector moveVector(Direction d) { return moveVector(static_cast<std::uint8_t>(d)); }

/// A run of identical inputs.
struct InputRun {
    TickInput input;
    std::uint32_t count = 0;  // ticks, >= 1
    friend bool operator==(const InputRun&, const InputRun&) = default;
};

/// Walks the run list tick by tick (the replay side of DOOM's G_ReadDemoTiccmd).
class InputCursor {
public:
    explicit InputCursor(const std::vector<InputRun>& runs) : runs_(&runs) {}
    /// The input of the next tick; idle input once the runs are exhausted.
    TickInput next();

private:
    const std::vector<InputRun>* runs_;
    std::size_t run_ = 0;
    std::uint32_t used_ = 0;
};

/// Appends one tick's input to a run list (merging into the last run when identical).
void appendInput(std::vector<InputRun>& runs, TickInput input);

/// The quantized form of an input: what a replay can store, and so what the live game must play on.
TickInput quantize(TickInput input);

}  // namespace deixis::game
