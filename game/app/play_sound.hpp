// Sound in the app: opening it with its one notice, and the keys that mute it and change its volume.
#pragma once

#include <SDL2/SDL.h>

#include <cstdint>
#include <memory>

#include "audio/game_audio.hpp"

namespace deixis::app {

/// The game's sound, or null after one notice on stderr when there is no audio device (the game then
/// runs silent). `paced`: headless with --audio (ticks keep time with the device; its line on stdout).
std::unique_ptr<audio::GameAudio> openSound(const char* command, bool muted, bool paced);

/// M mutes and unmutes, - and = (or +, also on the keypad) step the volume; each prints one line with
/// the tick. false for any other key (or without sound, where they do nothing).
bool handleSoundKey(audio::GameAudio* sound, SDL_Keycode key, std::uint32_t tick);

}  // namespace deixis::app
