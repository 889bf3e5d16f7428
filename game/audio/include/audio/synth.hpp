// Sound effects made in code at start-up, sfxr-style: one oscillator, an ADSR envelope, a pitch slide, noise.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace deixis::audio {

/// Every effect the game plays. The order is the bank's; names come from effectName.
enum class Effect : std::uint8_t {
    Fire,                // the hero's bolt
    Hit,                 // a monster or generator damaged (not killed)
    MonsterDeath,        // a monster killed
    Pickup,              // treasure, food or potion taken
    Key,                 // a key taken
    Door,                // a door opened
    GeneratorDestroyed,  // a generator destroyed
    HeroHurt,            // the hero lost hit points to a monster
    LowHealth,           // the hero's health fell below the warning threshold
    LevelComplete,       // the hero reached the exit
    Death,               // the hero died (or time ran out)
};
inline constexpr int kEffectCount = 11;
/// "fire", "hit", "monster_death", ... (logs, benches).
const char* effectName(Effect effect);

/// The oscillator's shape.
enum class Wave : std::uint8_t { Square, Saw, Triangle, Sine, Noise };

/// One effect's recipe, in sfxr's terms. Times in seconds, pitches in Hz.
struct SfxParams {
    Wave wave = Wave::Square;
    float startHz = 440;       // pitch at the start
    float endHz = 440;         // pitch at the end (an exponential slide from startHz)
    float duty = 0.5f;         // square: the fraction of a period that is high
    float attack = 0.005f;     // envelope: 0 -> 1
    float sustain = 0.05f;     // held at 1
    float decay = 0.1f;        // 1 -> 0, ending in silence
    float vibratoHz = 0;       // pitch wobble rate
    float vibratoDepth = 0;    // pitch wobble, a fraction of the pitch
    float noise = 0;           // 0..1: how much white noise is mixed into the oscillator
    int arpeggioSteps = 1;     // >1: the pitch jumps by arpeggioRatio this many times, equally spaced
    float arpeggioRatio = 1;
    float volume = 0.5f;       // peak amplitude, 0..1 of int16's range
    std::uint32_t seed = 1;    // the noise's own generator (never the world's RNG)
};

/// The recipe of one of the game's effects.
SfxParams effectParams(Effect effect);

/// Renders a recipe as mono int16 at `sampleRate`: the same recipe always gives the same samples, the
/// envelope ends at exactly zero, and no sample is clipped (|s| <= volume * 32767).
std::vector<std::int16_t> synthesize(const SfxParams& params, int sampleRate);

/// Every effect rendered once at one sample rate (the mixer's sounds; immutable once made).
class SoundBank {
public:
    explicit SoundBank(int sampleRate);
    int sampleRate() const { return sampleRate_; }
    const std::vector<std::int16_t>& sound(Effect effect) const { return sounds_[static_cast<int>(effect)]; }
    /// The longest effect, in frames (tests: how long after a cue the output can still sound).
    std::size_t longestFrames() const;

private:
    int sampleRate_;
    std::array<std::vector<std::int16_t>, kEffectCount> sounds_;
};

}  // namespace deixis::audio
