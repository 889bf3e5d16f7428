// What a finished tick sounds like: the world's events (and outcome, and the hero's health) as cues.
#pragma once

#include <cstdint>
#include <vector>

#include "audio/mixer.hpp"
#include "world/world.hpp"

namespace deixis::audio {

/// Maps each finished tick to the effects it plays. It only reads the world, after the tick (never
/// inside one), so it cannot change the simulation. It keeps the little state sounds need across
/// ticks (the outcome and the low-health warning), and starts over when the tick count goes back (a
/// restart or a reloaded level).
class SoundCues {
public:
    /// The warning sounds when health falls below this fraction of the level's starting health...
    static constexpr float kLowHealthFraction = 0.25f;
    /// ...and again every this many ticks while it stays there (4 s).
    static constexpr std::uint32_t kLowHealthRepeatTicks = 240;
    /// The view an x is panned against, when the map is wider: about what a 1280-pixel window shows
    /// at the smallest tile size (the renderer then follows the hero).
    static constexpr float kMaxHalfView = 40.0f;

    /// Appends the cues of the tick `world` just finished (at most one per effect: ten doors opening
    /// at once are one door sound, at the first one's place).
    void map(const game::World& world, std::vector<Cue>& out);

    /// Pan of a world x for this world's view: -1 at the left edge .. 1 at the right (scaled down so
    /// nothing is in one ear only).
    static float panOf(const game::World& world, float x);

private:
    std::uint32_t lastTick_ = 0;
    game::Outcome lastOutcome_ = game::Outcome::Running;
    bool low_ = false;
    std::uint32_t lowSoundedAt_ = 0;
};

}  // namespace deixis::audio
