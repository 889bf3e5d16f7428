// Game controllers driven by SDL's virtual joystick: attach, claim with Start, stick and buttons, unplug and replug.
#include <catch2/catch.hpp>

#include <SDL2/SDL.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "level/level.hpp"
#include "render/gamepads.hpp"
#include "shell/menu_input.hpp"
#include "sim/simulation.hpp"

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
std::vector<Gamepads::Event> pump(Gamepads& pads, const std::vector<int>& claimable, const std::function<int()>& add = {}) {
    std::vector<Gamepads::Event> out;
    SDL_PumpEvents();
    for (SDL_Event e; SDL_PollEvent(&e);)
        if (const Gamepads::Event g = pads.handle(e, claimable, add); g.action != Gamepads::Action::None) out.push_back(g);
    return out;
}

bool has(const std::vector<Gamepads::Event>& events, Gamepads::Action action, int player) {
    for (const Gamepads::Event& e : events)
        if (e.action == action && e.player == player) return true;
    return false;
}

void press(VirtualPad& pad, SDL_GameControllerButton b, Gamepads& pads, const std::vector<int>& claimable,
           std::vector<Gamepads::Event>& seen, const std::function<int()>& add = {}) {
    pad.button(b, true);
    for (const Gamepads::Event& e : pump(pads, claimable, add)) seen.push_back(e);
    pad.button(b, false);
    for (const Gamepads::Event& e : pump(pads, claimable, add)) seen.push_back(e);
}

/// One tick's input of player `player` from its controller, as the window turns PadState into keys.
game::TickInput padInput(const Gamepads& pads, int player) {
    const PadState s = pads.state(player);
    constexpr std::uint8_t kDir[3][3] = {{6, 7, 8}, {5, 0, 1}, {4, 3, 2}};
    game::TickInput in;
    in.move = kDir[s.dy + 1][s.dx + 1];
    if (s.fire) in.buttons |= game::TickInput::kFire;
    return in;
}

void tickPads(game::Simulation& sim, const Gamepads& pads, int ticks) {
    for (int t = 0; t < ticks; ++t) {
        game::PlayerInputs in{};
        for (int p = 0; p < sim.players(); ++p) in[static_cast<std::size_t>(p)] = padInput(pads, p);
        sim.tickPlayers(in);
    }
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

TEST_CASE("hot-plug: Start on a new controller mid-level adds a hero next to player 1, unplugged it stands", "[gamepad][coop]") {
    game::LevelParse lp = game::parseLevel("health_drain = 0\ntime_limit = 0\nmap:\n############\n#..........#\n#.@......X.#\n#..........#\n############\n",
                                           "hotplug.lvl");
    REQUIRE(lp.level);
    game::Simulation sim(*lp.level, nullptr);
    Gamepads pads;
    std::string why;
    REQUIRE(pads.open(&why));
    const std::vector<int> claimable{0};  // one player, on the keyboard: the first controller shares it
    const auto add = [&] { return sim.joinPlayer(); };
    VirtualPad first("Deixis hot-plug pad one");
    REQUIRE(first.device >= 0);
    pump(pads, claimable, add);
    std::vector<Gamepads::Event> seen;
    press(first, SDL_CONTROLLER_BUTTON_START, pads, claimable, seen, add);
    CHECK(has(seen, Gamepads::Action::Joined, 0));
    tickPads(sim, pads, 60);  // the level runs a second
    REQUIRE(sim.players() == 1);

    VirtualPad second("Deixis hot-plug pad two");
    REQUIRE(second.device >= 0);
    pump(pads, claimable, add);
    seen.clear();
    press(second, SDL_CONTROLLER_BUTTON_START, pads, claimable, seen, add);
    REQUIRE(has(seen, Gamepads::Action::Added, 1));
    REQUIRE(sim.players() == 2);
    const game::Vec2 one = sim.world().hero(0).position, two = sim.world().hero(1).position;
    CHECK(std::abs(one.x - two.x) + std::abs(one.y - two.y) <= 2.5f);  // next to player 1

    second.axis(SDL_CONTROLLER_AXIS_LEFTX, 32767);  // player 2 walks east
    pump(pads, claimable, add);
    tickPads(sim, pads, 20);
    const float walked = sim.world().hero(1).position.x;
    CHECK(walked > two.x + 0.5f);
    CHECK(sim.world().hero(0).position.x == Approx(one.x));  // player 1 stood

    second.unplug();  // its hero stands, the stick forgotten
    seen = pump(pads, claimable, add);
    CHECK(has(seen, Gamepads::Action::Lost, 1));
    tickPads(sim, pads, 30);
    const float stood = sim.world().hero(1).position.x;
    tickPads(sim, pads, 30);
    CHECK(sim.world().hero(1).position.x == Approx(stood));
    CHECK(sim.players() == 2);  // the hero stays in the game

    VirtualPad back("Deixis hot-plug pad two");  // the same controller again: it resumes player 2
    REQUIRE(back.device >= 0);
    seen = pump(pads, claimable, add);
    CHECK(has(seen, Gamepads::Action::Resumed, 1));
    back.axis(SDL_CONTROLLER_AXIS_LEFTX, -32768);
    pump(pads, claimable, add);
    tickPads(sim, pads, 20);
    CHECK(sim.world().hero(1).position.x < stood - 0.5f);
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
