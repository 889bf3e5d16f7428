// Game controllers driven by SDL's virtual joystick: attach, claim with Start, stick and buttons, unplug and replug.
#include <catch2/catch.hpp>

#include <SDL2/SDL.h>

#include <string>
#include <vector>

#include "render/gamepads.hpp"
#include "shell/menu_input.hpp"

namespace deixis::render {
namespace {

/// A virtual controller SDL maps as a standard one (buttons and axes in SDL_GameController order).
struct VirtualPad {
    int device = -1;
    SDL_Joystick* joystick = nullptr;
    explicit VirtualPad(const char* name) {
        SDL_VirtualJoystickDesc d{};
        d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
        d.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
        d.naxes = SDL_CONTROLLER_AXIS_MAX;
        d.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
        d.name = name;
        device = SDL_JoystickAttachVirtualEx(&d);
        if (device >= 0) joystick = SDL_JoystickOpen(device);
    }
    ~VirtualPad() { unplug(); }
    void unplug() {
        if (!joystick) return;
        const SDL_JoystickID id = SDL_JoystickInstanceID(joystick);
        SDL_JoystickClose(joystick);
        joystick = nullptr;
        for (int i = 0; i < SDL_NumJoysticks(); ++i)
            if (SDL_JoystickGetDeviceInstanceID(i) == id) SDL_JoystickDetachVirtual(i);
    }
    void button(SDL_GameControllerButton b, bool down) { SDL_JoystickSetVirtualButton(joystick, b, down ? 1 : 0); }
    void axis(SDL_GameControllerAxis a, int value) { SDL_JoystickSetVirtualAxis(joystick, a, static_cast<Sint16>(value)); }
};

/// Pumps SDL's events through the controllers; the game-relevant ones, in order.
std::vector<Gamepads::Event> pump(Gamepads& pads, const std::vector<int>& claimable) {
    std::vector<Gamepads::Event> out;
    SDL_PumpEvents();
    for (SDL_Event e; SDL_PollEvent(&e);)
        if (const Gamepads::Event g = pads.handle(e, claimable); g.action != Gamepads::Action::None) out.push_back(g);
    return out;
}

bool has(const std::vector<Gamepads::Event>& events, Gamepads::Action action, int player) {
    for (const Gamepads::Event& e : events)
        if (e.action == action && e.player == player) return true;
    return false;
}

void press(VirtualPad& pad, SDL_GameControllerButton b, Gamepads& pads, const std::vector<int>& claimable,
           std::vector<Gamepads::Event>& seen) {
    pad.button(b, true);
    for (const Gamepads::Event& e : pump(pads, claimable)) seen.push_back(e);
    pad.button(b, false);
    for (const Gamepads::Event& e : pump(pads, claimable)) seen.push_back(e);
}

}  // namespace

TEST_CASE("a stick gives one of 8 unit directions outside its dead zone, whatever its extremes", "[gamepad]") {
    int dx = 9, dy = 9;
    stickDirection(0, 0, dx, dy);
    CHECK((dx == 0 && dy == 0));
    stickDirection(kStickDeadZone - 1, 0, dx, dy);
    CHECK((dx == 0 && dy == 0));
    stickDirection(32767, 0, dx, dy);
    CHECK((dx == 1 && dy == 0));
    stickDirection(-32768, -32768, dx, dy);  // up-left: SDL's y grows downwards
    CHECK((dx == -1 && dy == 1));
    stickDirection(0, 32767, dx, dy);
    CHECK((dx == 0 && dy == -1));
    stickDirection(30000, 12000, dx, dy);  // 22 degrees below east: still east
    CHECK((dx == 1 && dy == 0));
}

TEST_CASE("virtual controllers: Start claims a player, the stick moves it, unplugged it stands, replugged it resumes", "[gamepad]") {
    Gamepads pads;
    std::string why;
    REQUIRE(pads.open(&why));
    const std::vector<int> claimable{1, 2};  // players 2 and 3, in that order (player 1 on the keyboard, say)
    VirtualPad pad("Deixis test pad");
    REQUIRE(pad.device >= 0);
    REQUIRE(pad.joystick != nullptr);
    pump(pads, claimable);
    CHECK(pads.connected() == 1);
    CHECK_FALSE(pads.state(1).connected);  // plugged in, but Start not pressed yet

    std::vector<Gamepads::Event> seen;
    press(pad, SDL_CONTROLLER_BUTTON_START, pads, claimable, seen);
    CHECK(has(seen, Gamepads::Action::Joined, 1));  // the first of the claim order
    pad.axis(SDL_CONTROLLER_AXIS_LEFTX, 32767);
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, -32768);
    pad.button(SDL_CONTROLLER_BUTTON_A, true);
    pump(pads, claimable);
    PadState s = pads.state(1);
    CHECK(s.connected);
    CHECK((s.dx == 1 && s.dy == 1));  // north-east at full tilt: still one unit direction
    CHECK(s.fire);
    CHECK_FALSE(s.use);
    pad.button(SDL_CONTROLLER_BUTTON_A, false);
    pad.axis(SDL_CONTROLLER_AXIS_LEFTX, 0);
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, 0);
    pad.button(SDL_CONTROLLER_BUTTON_DPAD_LEFT, true);
    pump(pads, claimable);
    s = pads.state(1);
    CHECK((s.dx == -1 && s.dy == 0));  // the d-pad moves too
    pad.button(SDL_CONTROLLER_BUTTON_DPAD_LEFT, false);

    seen.clear();
    press(pad, SDL_CONTROLLER_BUTTON_START, pads, claimable, seen);
    CHECK(has(seen, Gamepads::Action::Pause, 1));
    seen.clear();
    press(pad, SDL_CONTROLLER_BUTTON_BACK, pads, claimable, seen);
    CHECK(has(seen, Gamepads::Action::Restart, 1));

    pad.unplug();
    seen = pump(pads, claimable);
    CHECK(has(seen, Gamepads::Action::Lost, 1));
    CHECK_FALSE(pads.state(1).connected);  // its hero stands
    CHECK(pads.connected() == 0);

    VirtualPad again("Deixis test pad");  // the same controller (same GUID) plugged back in
    REQUIRE(again.device >= 0);
    seen = pump(pads, claimable);
    CHECK(has(seen, Gamepads::Action::Resumed, 1));
    CHECK(pads.state(1).connected);

    // A second controller takes the next free player; a third finds none.
    VirtualPad second("Deixis second pad");
    pump(pads, claimable);
    seen.clear();
    press(second, SDL_CONTROLLER_BUTTON_START, pads, claimable, seen);
    CHECK(has(seen, Gamepads::Action::Joined, 2));
    VirtualPad third("Deixis third pad");
    pump(pads, claimable);
    seen.clear();
    press(third, SDL_CONTROLLER_BUTTON_START, pads, claimable, seen);
    CHECK(has(seen, Gamepads::Action::NoFreePlayer, -1));
}

}  // namespace deixis::render

namespace deixis::render {

TEST_CASE("a controller works the menus: d-pad and stick move once per push, A picks, B goes back", "[gamepad][menu]") {
    using game::MenuKey;
    Gamepads pads;  // opens the controllers, so their events arrive (none of them claims a player in a menu)
    std::string why;
    REQUIRE(pads.open(&why));
    VirtualPad pad("Deixis menu pad");
    REQUIRE(pad.device >= 0);
    game::MenuInput input;
    // What the menu gets from the events since the last call.
    auto keys = [&] {
        std::vector<MenuKey> out;
        SDL_PumpEvents();
        for (SDL_Event e; SDL_PollEvent(&e);) {
            pads.handle(e, {});
            if (const std::optional<MenuKey> k = input.key(e)) out.push_back(*k);
        }
        return out;
    };
    keys();
    auto tap = [&](SDL_GameControllerButton b) {
        pad.button(b, true);
        std::vector<MenuKey> got = keys();
        pad.button(b, false);
        for (MenuKey k : keys()) got.push_back(k);
        return got;
    };
    CHECK(tap(SDL_CONTROLLER_BUTTON_DPAD_DOWN) == std::vector<MenuKey>{MenuKey::Down});
    CHECK(tap(SDL_CONTROLLER_BUTTON_DPAD_UP) == std::vector<MenuKey>{MenuKey::Up});
    CHECK(tap(SDL_CONTROLLER_BUTTON_DPAD_RIGHT) == std::vector<MenuKey>{MenuKey::Right});
    CHECK(tap(SDL_CONTROLLER_BUTTON_A) == std::vector<MenuKey>{MenuKey::Select});
    CHECK(tap(SDL_CONTROLLER_BUTTON_B) == std::vector<MenuKey>{MenuKey::Back});
    // The stick: one key per push out of the dead zone, however long it is held or how far it moves.
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, 20000);
    CHECK(keys() == std::vector<MenuKey>{MenuKey::Down});
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, 32767);
    CHECK(keys().empty());
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, 0);
    CHECK(keys().empty());
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, -32768);
    CHECK(keys() == std::vector<MenuKey>{MenuKey::Up});
    pad.axis(SDL_CONTROLLER_AXIS_LEFTY, 0);
    pad.axis(SDL_CONTROLLER_AXIS_LEFTX, -30000);
    CHECK(keys() == std::vector<MenuKey>{MenuKey::Left});
}

}  // namespace deixis::render
