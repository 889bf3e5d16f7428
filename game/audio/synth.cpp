// The effects' recipes and the sfxr-style renderer that turns one into int16 samples.
#include "audio/synth.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::audio {

namespace {

constexpr double kTwoPi = 6.283185307179586;

/// xorshift32: the synth's own noise, so rendering never touches the world's RNG.
struct Noise {
    std::uint32_t state;
    float next() {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return static_cast<float>(state >> 8) / 8388608.0f - 1.0f;  // [-1, 1)
    }
};

/// Envelope at time t: linear attack, a flat sustain, a linear decay to zero.
float envelope(const SfxParams& p, double t) {
    if (t < p.attack) return static_cast<float>(t / p.attack);
    t -= p.attack;
    if (t < p.sustain) return 1.0f;
    t -= p.sustain;
    if (p.decay <= 0 || t >= p.decay) return 0.0f;
    return static_cast<float>(1.0 - t / p.decay);
}

SfxParams make(Wave wave, float startHz, float endHz, float attack, float sustain, float decay, float volume) {
    SfxParams p;
    p.wave = wave;
    p.startHz = startHz;
    p.endHz = endHz;
    p.attack = attack;
    p.sustain = sustain;
    p.decay = decay;
    p.volume = volume;
    return p;
}

}  // namespace

const char* effectName(Effect effect) {
    static constexpr const char* kNames[kEffectCount] = {"fire",   "hit",        "monster_death", "pickup",
                                                         "key",    "door",       "generator_destroyed",
                                                         "hero_hurt", "low_health", "level_complete", "death"};
    return kNames[static_cast<int>(effect)];
}

SfxParams effectParams(Effect effect) {
    SfxParams p;
    switch (effect) {
        case Effect::Fire:  // a short falling zap
            p = make(Wave::Square, 900, 300, 0.002f, 0.02f, 0.09f, 0.30f);
            p.duty = 0.3f;
            break;
        case Effect::Hit:  // a dull thud: a low square smeared with noise
            p = make(Wave::Square, 300, 150, 0.001f, 0.01f, 0.06f, 0.35f);
            p.noise = 0.5f;
            p.seed = 11;
            break;
        case Effect::MonsterDeath:  // a noise burst falling in pitch
            p = make(Wave::Noise, 600, 80, 0.002f, 0.03f, 0.25f, 0.40f);
            p.seed = 23;
            break;
        case Effect::Pickup:  // the coin: two notes a fifth apart
            p = make(Wave::Square, 700, 700, 0.002f, 0.06f, 0.15f, 0.30f);
            p.arpeggioSteps = 2;
            p.arpeggioRatio = 1.5f;
            break;
        case Effect::Key:  // three rising bell-ish notes
            p = make(Wave::Triangle, 880, 880, 0.003f, 0.12f, 0.20f, 0.45f);
            p.arpeggioSteps = 3;
            p.arpeggioRatio = 1.335f;
            p.vibratoHz = 6;
            p.vibratoDepth = 0.01f;
            break;
        case Effect::Door:  // a low grinding slide
            p = make(Wave::Saw, 120, 60, 0.01f, 0.15f, 0.25f, 0.35f);
            p.noise = 0.3f;
            p.seed = 37;
            break;
        case Effect::GeneratorDestroyed:  // a long rumbling explosion
            p = make(Wave::Noise, 300, 40, 0.005f, 0.10f, 0.50f, 0.45f);
            p.vibratoHz = 8;
            p.vibratoDepth = 0.2f;
            p.seed = 41;
            break;
        case Effect::HeroHurt:  // a rough falling grunt
            p = make(Wave::Saw, 220, 110, 0.002f, 0.04f, 0.12f, 0.40f);
            p.noise = 0.2f;
            p.seed = 53;
            break;
        case Effect::LowHealth:  // a two-tone alarm, high then low
            p = make(Wave::Square, 440, 440, 0.005f, 0.25f, 0.10f, 0.30f);
            p.duty = 0.25f;
            p.arpeggioSteps = 2;
            p.arpeggioRatio = 0.75f;
            break;
        case Effect::LevelComplete:  // a rising four-note fanfare
            p = make(Wave::Square, 523.25f, 523.25f, 0.005f, 0.50f, 0.30f, 0.30f);
            p.arpeggioSteps = 4;
            p.arpeggioRatio = 1.26f;
            p.vibratoHz = 5;
            p.vibratoDepth = 0.01f;
            break;
        case Effect::Death:  // a long wobbling fall
            p = make(Wave::Saw, 440, 55, 0.01f, 0.40f, 0.60f, 0.40f);
            p.vibratoHz = 7;
            p.vibratoDepth = 0.05f;
            break;
    }
    return p;
}

std::vector<std::int16_t> synthesize(const SfxParams& p, int sampleRate) {
    const double rate = std::max(1, sampleRate);
    const double total = std::max(0.0, static_cast<double>(p.attack) + p.sustain + p.decay);
    // One sample past the envelope's end, so the last one is exactly zero.
    const std::size_t frames = static_cast<std::size_t>(std::floor(total * rate)) + 2;
    std::vector<std::int16_t> out(frames, 0);
    Noise noise{p.seed == 0 ? 1u : p.seed};
    const double slide = p.startHz > 0 && p.endHz > 0 ? std::log(static_cast<double>(p.endHz) / p.startHz) : 0.0;
    const int steps = std::max(1, p.arpeggioSteps);
    const float volume = std::clamp(p.volume, 0.0f, 1.0f);
    double phase = 0;
    float held = noise.next();  // the Noise wave: a value held for 1/16 of a period, as sfxr does
    for (std::size_t i = 0; i + 1 < frames; ++i) {
        const double t = static_cast<double>(i) / rate;
        const double u = total > 0 ? t / total : 0;
        double hz = p.startHz * std::exp(slide * u);
        const int step = std::min(steps - 1, static_cast<int>(u * steps));
        hz *= std::pow(static_cast<double>(p.arpeggioRatio), step);
        if (p.vibratoDepth != 0) hz *= 1.0 + p.vibratoDepth * std::sin(kTwoPi * p.vibratoHz * t);
        const double before = phase;
        phase += std::max(0.0, hz) / rate;
        phase -= std::floor(phase);
        float osc = 0;
        switch (p.wave) {
            case Wave::Square: osc = phase < p.duty ? 1.0f : -1.0f; break;
            case Wave::Saw: osc = static_cast<float>(2 * phase - 1); break;
            case Wave::Triangle: osc = static_cast<float>(1 - 4 * std::abs(phase - 0.5)); break;
            case Wave::Sine: osc = static_cast<float>(std::sin(kTwoPi * phase)); break;
            case Wave::Noise:
                if (std::floor(phase * 16) != std::floor(before * 16)) held = noise.next();
                osc = held;
                break;
        }
        const float mixNoise = std::clamp(p.noise, 0.0f, 1.0f);
        if (mixNoise > 0) osc = osc * (1 - mixNoise) + noise.next() * mixNoise;
        const float s = std::clamp(osc, -1.0f, 1.0f) * envelope(p, t) * volume;
        out[i] = static_cast<std::int16_t>(std::lround(s * 32767.0f));
    }
    return out;
}

SoundBank::SoundBank(int sampleRate) : sampleRate_(sampleRate) {
    for (int e = 0; e < kEffectCount; ++e) sounds_[e] = synthesize(effectParams(static_cast<Effect>(e)), sampleRate);
}

std::size_t SoundBank::longestFrames() const {
    std::size_t n = 0;
    for (const auto& s : sounds_) n = std::max(n, s.size());
    return n;
}

}  // namespace deixis::audio
