// Menu keys from SDL events (see menu_input.hpp).
#include "shell/menu_input.hpp"

#include "render/gamepads.hpp"

namespace deixis::game {

namespace {

std::optional<MenuKey> keyboardKey(SDL_Keycode k) {
    
    switch (k) {
        case SDLK_UP: case SDLK_w: return MenuKey::Up;
        case SDLK_DOWN: case SDLK_s: return MenuKey::Down;
        case SDLK_LEFT: case SDLK_a: return MenuKey::Left;
        case SDLK_RIGHT: case SDLK_d: return MenuKey::Right;
        case SDLK_RETURN: case SDLK_KP_ENTER: case SDLK_SPACE: return MenuKey::Select;
        case SDLK_ESCAPE: case SDLK_BACKSPACE: return MenuKey::Back;
        default: return std::nullopt;
    }
}

std::optional<MenuKey> padButton(Uint8 b) {
    
    switch (b) {
        case SDL_CONTROLLER_BUTTON_DPAD_UP: return MenuKey::Up;
        case SDL_CONTROLLER_BUTTON_DPAD_DOWN: return MenuKey::Down;
        case SDL_CONTROLLER_BUTTON_DPAD_LEFT: return MenuKey::Left;
        case SDL_CONTROLLER_BUTTON_DPAD_RIGHT: return MenuKey::Right;
        case SDL_CONTROLLER_BUTTON_A: return MenuKey::Select;
        case SDL_CONTROLLER_BUTTON_B: return MenuKey::Back;
        default: return std::nullopt;
    }
}

}  // namespace

std::optional<MenuKey> MenuInput::key(const SDL_Event& ev) {
    if (ev.type == SDL_KEYDOWN) return keyboardKey(ev.key.keysym.sym);  // key repeat scrolls a list
    if (ev.type == SDL_CONTROLLERBUTTONDOWN) return padButton(ev.cbutton.button);
    if (ev.type != SDL_CONTROLLERAXISMOTION) return std::nullopt;
    const int v = ev.caxis.value;
    const int dir = v > render::kStickDeadZone ? 1 : v < -render::kStickDeadZone ? -1 : 0;
    int& last = ev.caxis.axis == SDL_CONTROLLER_AXIS_LEFTX ? stickX_ : stickY_;
    if (ev.caxis.axis != SDL_CONTROLLER_AXIS_LEFTX && ev.caxis.axis != SDL_CONTROLLER_AXIS_LEFTY) return std::nullopt;
    if (dir == last) return std::nullopt;
    last = dir;
    if (dir == 0) return std::nullopt;
    if (ev.caxis.axis == SDL_CONTROLLER_AXIS_LEFTX) return dir > 0 ? MenuKey::Right : MenuKey::Left;
    return dir > 0 ? MenuKey::Down : MenuKey::Up;  // SDL's y axis grows downwards
}

}  // namespace deixis::game
