// GameAudio: SDL2's audio device with the mixer as its callback, paced or not, and the tick hook.
#include "audio/game_audio.hpp"

#include <SDL2/SDL.h>
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

namespace deixis::audio {

namespace {

/// ALSA's library prints a line of its own to stderr when it finds no device ("ALSA lib pcm.c:...:
/// Unknown PCM default") before SDL reports the same failure, which the game prints as its one notice.
/// While the device opens, ALSA's printer (when SDL has loaded ALSA) is a no-op; then it is ALSA's again.
class QuietAlsa {
public:
    QuietAlsa() {
        void* lib = dlopen("libasound.so.2", RTLD_LAZY | RTLD_NOLOAD);  // only if SDL loaded it
        if (!lib) return;
        if (void* symbol = dlsym(lib, "snd_lib_error_set_handler")) std::memcpy(&set_, &symbol, sizeof set_);
        dlclose(lib);  // SDL still holds it
        if (set_) set_(&quiet);
    }
    ~QuietAlsa() {
        if (set_) set_(nullptr);  // ALSA's default printer
    }
    QuietAlsa(const QuietAlsa&) = delete;
    QuietAlsa& operator=(const QuietAlsa&) = delete;

private:
    using Handler = void (*)(const char*, int, const char*, int, const char*, ...);
    static void quiet(const char*, int, const char*, int, const char*, ...) {}
    int (*set_)(Handler) = nullptr;
};

}  // namespace

GameAudio::GameAudio(const AudioOptions& options) : options_(options), bank_(kSampleRate), mixer_(bank_) {
    mixer_.setMuted(options.muted);
    mixer_.setVolume(options.volume);
    tickCues_.reserve(kEffectCount);
}

std::unique_ptr<GameAudio> GameAudio::open(const AudioOptions& options, std::string* why) {
    if (!SDL_WasInit(SDL_INIT_AUDIO) && SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
        if (why) *why = std::string("SDL audio init failed: ") + SDL_GetError();
        return nullptr;
    }
    std::unique_ptr<GameAudio> audio(new GameAudio(options));  // the bank is made before the device runs
    SDL_AudioSpec want{};
    want.freq = kSampleRate;
    want.format = AUDIO_S16SYS;
    want.channels = 2;
    want.samples = kBufferFrames;
    want.callback = &GameAudio::callback;
    want.userdata = audio.get();
    SDL_AudioSpec have{};
    // No allowed changes: SDL converts to what the hardware wants, so the mixer's clock is always 48 kHz.
    {
        const QuietAlsa quiet;
        audio->device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
    }
    if (audio->device_ == 0) {
        if (why) *why = std::string("no audio device: ") + SDL_GetError();
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        return nullptr;
    }
    const char* driver = SDL_GetCurrentAudioDriver();
    audio->driver_ = driver ? driver : "unknown driver";
    SDL_PauseAudioDevice(audio->device_, 0);
    return audio;
}

void GameAudio::playOut() {
    if (device_ == 0 || !options_.paced) return;
    // A paced run is a recording of its sound: keep its end.
    const std::uint64_t until = lastScheduled_ + bank_.longestFrames() + kBufferFrames;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (mixer_.framesRendered() < until && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

GameAudio::~GameAudio() {
    if (device_ == 0) return;
    playOut();
    SDL_CloseAudioDevice(device_);
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

void GameAudio::callback(void* self, std::uint8_t* stream, int bytes) {
    auto* audio = static_cast<GameAudio*>(self);
    audio->mixer_.render(reinterpret_cast<std::int16_t*>(stream), static_cast<std::size_t>(bytes) / (2 * sizeof(std::int16_t)));
}

void GameAudio::beforeTick(std::uint32_t tickCount) {
    if (!options_.paced) return;
    if (tickCount < lastTick_) runStart_ = mixer_.framesRendered();  // a new run starts at the stream's now
    lastTick_ = tickCount;
    // The tick about to run ends at tickCount + 1; its sounds are due kPacedLeadFrames after the audio
    // clock reaches its frame, so waiting for that frame keeps the game exactly the lead ahead.
    const std::uint64_t due = runStart_ + std::uint64_t{tickCount + 1} * kFramesPerTick;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);  // a stalled device
    while (mixer_.framesRendered() < due && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void GameAudio::afterTick(const game::World& world) {
    tickCues_.clear();
    cues_.map(world, tickCues_);
    const std::uint64_t at = options_.paced ? runStart_ + pacedFrameOfTick(world.tickCount()) : Mixer::kNow;
    for (const Cue& cue : tickCues_) mixer_.submit(cue, at);
    if (options_.paced && !tickCues_.empty()) lastScheduled_ = at;
}

void GameAudio::play(const std::vector<Cue>& cues) {
    for (const Cue& cue : cues) mixer_.submit(cue, Mixer::kNow);
}

void GameAudio::stepVolume(int steps) {
    // Whole steps, so ten presses always reach 0 or 1 exactly.
    const float v = std::round(mixer_.volume() / kVolumeStep + static_cast<float>(steps)) * kVolumeStep;
    mixer_.setVolume(std::clamp(v, 0.0f, 1.0f));
}

std::string GameAudio::description() const {
    return "audio: " + driver_ + ", " + std::to_string(kSampleRate) + " Hz stereo, " + std::to_string(kBufferFrames) +
           "-frame buffer" + (options_.paced ? ", paced: tick N sounds at frame N*" + std::to_string(kFramesPerTick) + "+" +
                                                   std::to_string(kPacedLeadFrames)
                                             : "");
}

std::string GameAudio::summary() const {
    return "audio: " + std::to_string(mixer_.started()) + " sounds (" + std::to_string(mixer_.late()) + " late, " +
           std::to_string(mixer_.stolen()) + " stolen, " + std::to_string(mixer_.dropped()) + " dropped), " +
           std::to_string(mixer_.framesRendered()) + " frames";
}

}  // namespace deixis::audio
