// Game controllers: SDL2 GameController devices opened on hot-plug, bound to players by Start, read as 8-way sticks.
#include "render/gamepads.hpp"

#include <cmath>

namespace deixis::render {

void stickDirection(int x, int y, int& dx, int& dy) {
    dx = dy = 0;
    // In double: x * x of two extreme axes would overflow an int.
    const double fx = x, fy = -static_cast<double>(y);  // SDL's y grows downwards; the game's north is +y
    if (std::hypot(fx, fy) < kStickDeadZone) return;
    // The sector of the angle, E N W S and the diagonals between: 45 degrees each.
    constexpr double kPi = 3.14159265358979323846;
    const long sector = std::lround(std::atan2(fy, fx) / (kPi / 4.0));
    constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    const auto s = static_cast<std::size_t>((sector % 8 + 8) % 8);
    dx = kDx[s];
    dy = kDy[s];
}

Gamepads::~Gamepads() {
    for (Pad& p : pads_)
        if (p.controller) SDL_GameControllerClose(p.controller);
    if (started_) SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

bool Gamepads::open(std::string* why) {
    if (!started_) {
        if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
            *why = std::string("no game controllers: ") + SDL_GetError();
            return false;
        }
        started_ = true;
    }
    for (int i = 0; i < SDL_NumJoysticks(); ++i)
        if (SDL_IsGameController(i)) add(i);
    return true;
}

Gamepads::Pad* Gamepads::find(SDL_JoystickID instance) {
    for (Pad& p : pads_)
        if (p.controller && p.instance == instance) return &p;
    return nullptr;
}

Gamepads::Event Gamepads::add(int deviceIndex) {
    // SDL also reports the controllers present at start-up as added: open each one once.
    const SDL_JoystickID instance = SDL_JoystickGetDeviceInstanceID(deviceIndex);
    if (instance < 0 || find(instance)) return {};
    SDL_GameController* c = SDL_GameControllerOpen(deviceIndex);
    if (!c) return {};
    char guid[64] = {};
    SDL_JoystickGetGUIDString(SDL_JoystickGetDeviceGUID(deviceIndex), guid, sizeof guid);
    // The same controller plugged in again takes back the player it left standing.
    for (Pad& p : pads_)
        if (!p.controller && p.guid == guid) {
            p.controller = c;
            p.instance = instance;
            return {Action::Resumed, p.player};
        }
    pads_.push_back({c, instance, guid, -1});
    return {};
}

void Gamepads::releaseFrom(int players) {
    for (Pad& p : pads_)
        if (p.player >= players) p.player = -1;
    std::erase_if(pads_, [](const Pad& p) { return p.player < 0 && !p.controller; });
}

Gamepads::Event Gamepads::handle(const SDL_Event& e, const std::vector<int>& claimOrder, const std::function<int()>& addPlayer) {
    switch (e.type) {
        case SDL_CONTROLLERDEVICEADDED: return add(e.cdevice.which);
        case SDL_CONTROLLERDEVICEREMOVED: {
            Pad* p = find(e.cdevice.which);
            if (!p) return {};
            SDL_GameControllerClose(p->controller);
            p->controller = nullptr;
            p->instance = -1;
            const int player = p->player;
            if (player < 0) {  // never played: forget it
                pads_.erase(pads_.begin() + (p - pads_.data()));
                return {};
            }
            return {Action::Lost, player};
        }
        case SDL_CONTROLLERBUTTONDOWN: {
            Pad* p = find(e.cbutton.which);
            if (!p) return {};
            if (e.cbutton.button == SDL_CONTROLLER_BUTTON_START) {
                if (p->player >= 0) return {Action::Pause, p->player};
                for (const int player : claimOrder) {
                    bool held = false;
                    for (const Pad& q : pads_) held = held || q.player == player;
                    if (held) continue;
                    p->player = player;
                    return {Action::Joined, player};
                }
                if (const int added = addPlayer ? addPlayer() : -1; added >= 0) {
                    p->player = added;
                    return {Action::Added, added};
                }
                return {Action::NoFreePlayer, -1};
            }
            if (e.cbutton.button == SDL_CONTROLLER_BUTTON_BACK && p->player >= 0) return {Action::Restart, p->player};
            return {};
        }
        default: return {};
    }
}

PadState Gamepads::state(int player) const {
    PadState s;
    for (const Pad& p : pads_) {
        if (p.player != player || !p.controller) continue;
        SDL_GameController* c = p.controller;
        s.connected = true;
        stickDirection(SDL_GameControllerGetAxis(c, SDL_CONTROLLER_AXIS_LEFTX), SDL_GameControllerGetAxis(c, SDL_CONTROLLER_AXIS_LEFTY),
                       s.dx, s.dy);
        // The d-pad wins over the stick when pressed.
        const int px = SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_DPAD_RIGHT) - SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_DPAD_LEFT);
        const int py = SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_DPAD_UP) - SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_DPAD_DOWN);
        if (px != 0 || py != 0) {
            s.dx = px;
            s.dy = py;
        }
        s.fire = SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_A) != 0;
        s.use = SDL_GameControllerGetButton(c, SDL_CONTROLLER_BUTTON_B) != 0;
        break;
    }
    return s;
}

int Gamepads::connected() const {
    int n = 0;
    for (const Pad& p : pads_) n += p.controller != nullptr;
    return n;
}

}  // namespace deixis::render
