// The game's sound: the effect bank, the mixer on an SDL2 audio device, and the cues of each finished tick.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "audio/mixer.hpp"
#include "audio/sound_cues.hpp"
#include "audio/synth.hpp"
#include "world/world.hpp"

namespace deixis::audio {

struct AudioOptions {
    bool muted = false;   // --mute: start silent (M toggles)
    float volume = 0.8f;  // master volume, 0..1
    /// Paced (headless with --audio): the caller's ticks wait for the audio clock, and each tick's
    /// sounds start at a fixed stream frame (pacedFrameOfTick), so the output lines up with the ticks
    /// sample for sample. Unpaced (the window): sounds start at the next buffer.
    bool paced = false;
};

/// Sound for a play session. Open it once; hand it every finished tick (afterTick). It reads the world
/// after the tick and never writes to it, so a run's hashes are the same with sound, muted or without.
class GameAudio {
public:
    static constexpr int kSampleRate = 48000;
    static constexpr int kBufferFrames = 512;                       // about 11 ms per callback
    static constexpr int kFramesPerTick = kSampleRate / 60;         // 800: a tick is exactly 800 frames
    static constexpr std::uint32_t kPacedLeadTicks = 8;             // paced: sounds start 8 ticks late...
    static constexpr std::uint64_t kPacedLeadFrames = std::uint64_t{kPacedLeadTicks} * kFramesPerTick;
    /// ...at this stream frame, for the tick that ended with `tickCount` ticks done: the lead is the
    /// room the game's thread has to hand a cue over before the audio thread mixes its frame.
    static std::uint64_t pacedFrameOfTick(std::uint32_t tickCount) {
        return std::uint64_t{tickCount} * kFramesPerTick + kPacedLeadFrames;
    }
    static constexpr float kVolumeStep = 0.1f;

    /// Opens the default audio device (SDL's audio subsystem; SDL_AUDIODRIVER picks the driver) as
    /// int16 stereo at 48 kHz with a callback. Null with *why set when there is no device.
    static std::unique_ptr<GameAudio> open(const AudioOptions& options, std::string* why);
    ~GameAudio();
    GameAudio(const GameAudio&) = delete;
    GameAudio& operator=(const GameAudio&) = delete;

    /// Paced: waits until the audio clock has mixed up to the tick about to run (`tickCount` ticks done
    /// so far). Unpaced: returns at once. A tick count lower than the last one is a new run (a restart,
    /// a reloaded level): its tick 0 is then the stream's current frame, not frame 0.
    void beforeTick(std::uint32_t tickCount);
    /// The tick `world` just finished: its cues go to the mixer.
    void afterTick(const game::World& world);
    /// The same for cues mapped elsewhere (the replay window's frames carry their tick's cues).
    void play(const std::vector<Cue>& cues);
    /// Paced: waits (at most 3 s) until the last sound queued has been mixed to its end, so the stream
    /// holds the whole run. The destructor does it too. Unpaced: returns at once.
    void playOut();

    void toggleMute() { mixer_.setMuted(!mixer_.muted()); }
    bool muted() const { return mixer_.muted(); }
    /// Master volume up (+1) or down (-1) one step of kVolumeStep.
    void stepVolume(int steps);
    float volume() const { return mixer_.volume(); }
    /// "audio: pulseaudio, 48000 Hz stereo, 512-frame buffer".
    std::string description() const;
    /// "audio: 14 sounds (0 late, 0 stolen), 345600 frames": what a run played.
    std::string summary() const;

    const Mixer& mixer() const { return mixer_; }
    const SoundBank& bank() const { return bank_; }

private:
    GameAudio(const AudioOptions& options);
    static void callback(void* self, std::uint8_t* stream, int bytes);

    AudioOptions options_;
    SoundBank bank_;
    Mixer mixer_;
    SoundCues cues_;
    std::vector<Cue> tickCues_;
    std::uint32_t device_ = 0;
    std::string driver_;
    std::uint64_t lastScheduled_ = 0;
    std::uint64_t runStart_ = 0;   // paced: the stream frame of this run's tick 0 (0 for the first run)
    std::uint32_t lastTick_ = 0;
};

}  // namespace deixis::audio
