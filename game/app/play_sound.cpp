// Opening the game's sound for play and replay, and its keys (M, -, =).
#include "play_sound.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace deixis::app {

std::unique_ptr<audio::GameAudio> openSound(const char* command, bool muted, bool paced) {
    audio::AudioOptions options;
    options.muted = muted;
    options.paced = paced;
    std::string why;
    std::unique_ptr<audio::GameAudio> sound = audio::GameAudio::open(options, &why);
    if (!sound) {
        std::fprintf(stderr, "deixis %s: %s; playing silent\n", command, why.c_str());
        return nullptr;
    }
    if (paced) {
        std::printf("%s%s\n", sound->description().c_str(), muted ? " (muted)" : "");
        std::fflush(stdout);
    }
    return sound;
}

bool handleSoundKey(audio::GameAudio* sound, SDL_Keycode key, std::uint32_t tick) {
    switch (key) {
        case SDLK_m:
            if (!sound) return false;
            sound->toggleMute();
            std::printf("sound %s at tick %u\n", sound->muted() ? "muted" : "on", tick);
            break;
        case SDLK_MINUS:
        case SDLK_KP_MINUS:
        case SDLK_EQUALS:
        case SDLK_PLUS:
        case SDLK_KP_PLUS:
            if (!sound) return false;
            sound->stepVolume(key == SDLK_MINUS || key == SDLK_KP_MINUS ? -1 : 1);
            std::printf("volume %d%% at tick %u\n", static_cast<int>(std::lround(sound->volume() * 100)), tick);
            break;
        default: return false;
    }
    std::fflush(stdout);
    return true;
}

}  // namespace deixis::app
