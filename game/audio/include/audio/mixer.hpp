// A small software mixer: cues queued from the game's thread, voices mixed on the audio thread.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>

#include "audio/synth.hpp"

namespace deixis::audio {

/// One sound to play: which effect, where (pan -1 left .. 1 right) and how loud (0..1).
struct Cue {
    Effect effect = Effect::Fire;
    float pan = 0;
    float gain = 1;
};

/// Mixes the bank's sounds into interleaved int16 stereo. One producer thread calls submit (and the
/// volume and mute setters, which are atomics); one consumer, the audio callback, calls render. Cues
/// travel through a lock-free ring, so the producer never waits for the audio thread.
class Mixer {
public:
    static constexpr int kDefaultVoices = 12;
    static constexpr std::uint64_t kNow = std::numeric_limits<std::uint64_t>::max();

    /// `bank` must outlive the mixer. At most `voiceLimit` sounds play at once (1..kMaxVoices): a new
    /// one past the limit replaces the oldest playing.
    explicit Mixer(const SoundBank& bank, int voiceLimit = kDefaultVoices);

    // --- The game's thread -----------------------------------------------------------------------------
    /// Queues a cue to start at stream frame `startFrame` (kNow: at the start of the next buffer). A
    /// frame already mixed when the cue arrives starts it at once, counted as late. false when the
    /// queue is full (the cue is dropped).
    bool submit(const Cue& cue, std::uint64_t startFrame = kNow);
    /// Master volume 0..1 (clamped).
    void setVolume(float volume);
    float volume() const { return volume_.load(std::memory_order_relaxed); }
    /// Muted: render writes silence (voices still run on, so unmuting does not replay old sounds).
    void setMuted(bool muted) { muted_.store(muted, std::memory_order_relaxed); }
    bool muted() const { return muted_.load(std::memory_order_relaxed); }

    // --- The audio thread ------------------------------------------------------------------------------
    /// Mixes the next `frames` frames into `out` (2 * frames int16, left then right).
    void render(std::int16_t* out, std::size_t frames);

    // --- Counters, readable from any thread ------------------------------------------------------------
    /// Frames mixed since the mixer was made: the stream clock startFrame refers to.
    std::uint64_t framesRendered() const { return frames_.load(std::memory_order_acquire); }
    std::uint64_t started() const { return started_.load(std::memory_order_relaxed); }
    std::uint64_t stolen() const { return stolen_.load(std::memory_order_relaxed); }
    std::uint64_t late() const { return late_.load(std::memory_order_relaxed); }
    std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
    /// Voices playing or waiting for their start after the last render (the audio thread's view).
    int activeVoices() const { return active_.load(std::memory_order_relaxed); }
    int voiceLimit() const { return voiceLimit_; }
    static constexpr int kMaxVoices = 32;

private:
    struct Command {
        Cue cue;
        std::uint64_t startFrame = 0;
    };
    struct Voice {
        const std::int16_t* samples = nullptr;
        std::size_t length = 0, position = 0;
        std::uint64_t startFrame = 0;  // stream frame of its first sample
        std::uint64_t order = 0;       // when it was started: the smallest is stolen first
        float left = 0, right = 0;
        bool active = false;
    };
    void startVoice(const Command& command, std::uint64_t bufferStart);

    static constexpr std::size_t kQueue = 256;  // a power of two
    const SoundBank& bank_;
    int voiceLimit_;
    std::array<Command, kQueue> queue_{};
    std::atomic<std::size_t> head_{0}, tail_{0};  // producer writes head, consumer tail
    std::array<Voice, kMaxVoices> voices_{};
    std::array<float, 2 * 1024> scratch_{};
    std::uint64_t order_ = 0;
    std::atomic<float> volume_{0.8f};
    std::atomic<bool> muted_{false};
    std::atomic<std::uint64_t> frames_{0}, started_{0}, stolen_{0}, late_{0}, dropped_{0};
    std::atomic<int> active_{0};
};

}  // namespace deixis::audio
