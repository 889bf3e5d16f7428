// Menu keys from SDL events: arrows/WASD + Enter/Esc on the keyboard, d-pad or left stick + A/B on a controller.
#pragma once

#include <SDL2/SDL.h>

#include <optional>

#include "shell/menu.hpp"

namespace deixis::game {

/// Turns events into menu keys. A stick counts once each time it leaves the centre (no auto-repeat).
class MenuInput {
public:
    std::optional<MenuKey> key(const SDL_Event& ev);

private:
    int stickX_ = 0, stickY_ = 0;  // the left stick's last direction (-1, 0, 1)
};

}  // namespace deixis::game
