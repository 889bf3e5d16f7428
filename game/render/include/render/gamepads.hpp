// Game controllers through SDL2's GameController API: hot-plug, players claimed with Start, sticks to 8 directions.
#pragma once

#include <SDL2/SDL.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace deixis::render {

/// What one player's controller holds now: a direction (dx, dy in -1..1, y up) and the two buttons.
struct PadState {
    int dx = 0, dy = 0;
    bool fire = false, use = false;
    bool connected = false;  // a controller is plugged in for this player
};

/// Stick deflection below which the left stick reads as centred (SDL axes run -32768..32767).
inline constexpr int kStickDeadZone = 8000;

/// The 8-way direction of a stick at (x, y) in SDL's axis units (y grows downwards), or {0, 0} inside
/// the dead zone: the sector of its angle, so a stick pushed to any extreme still gives one unit
/// direction (the hero never moves faster than hero_speed, whatever a controller sends).
void stickDirection(int x, int y, int& dx, int& dy);

/// The game controllers. SDL's GameController subsystem is started with them, so its built-in mapping
/// database and SDL_GAMECONTROLLERCONFIG apply. A controller plugged in is opened at once but plays
/// only once its Start is pressed: then it claims the first player of the caller's claim order that
/// no controller holds; with none left, the caller may add a player for it (a hero joining mid-level).
/// Unplugged, its player keeps the claim and stands still; the same controller (by GUID)
/// plugged in again resumes it. On a claimed controller Start pauses and Back restarts.
class Gamepads {
public:
    Gamepads() = default;
    ~Gamepads();
    Gamepads(const Gamepads&) = delete;
    Gamepads& operator=(const Gamepads&) = delete;

    /// Starts SDL's game controller subsystem and opens the controllers already plugged in. false and
    /// *why when SDL cannot (the game plays on without controllers).
    bool open(std::string* why);

    /// What a controller event meant for the game.
    enum class Action { None, Joined, Resumed, Lost, Pause, Restart, NoFreePlayer, Added };
    struct Event {
        Action action = Action::None;
        int player = -1;  // 0-based
    };
    /// One SDL event (others are ignored): devices added and removed, Start and Back pressed.
    /// `claimOrder`: the players (0-based) a controller may claim, in the order they are claimed.
    /// `addPlayer`: called when Start finds none of them free; it adds a player and returns it (0-based),
    /// or -1 (then NoFreePlayer). The controller claims the added player (Added).
    Event handle(const SDL_Event& event, const std::vector<int>& claimOrder, const std::function<int()>& addPlayer = {});
    /// Controllers of players `players` and above let them go (a restart with fewer heroes): their
    /// next Start claims or adds a player again.
    void releaseFrom(int players);

    /// What player `player`'s controller holds now (nothing when it has none, or it is unplugged).
    PadState state(int player) const;
    /// Controllers open now (plugged in), claimed or not.
    int connected() const;

private:
    struct Pad {
        SDL_GameController* controller = nullptr;  // null while unplugged
        SDL_JoystickID instance = -1;
        std::string guid;
        int player = -1;  // -1: plugged in, Start not pressed yet
    };
    Pad* find(SDL_JoystickID instance);
    Event add(int deviceIndex);  // opens a device: Resumed when it takes back its player

    std::vector<Pad> pads_;
    bool started_ = false;
};

}  // namespace deixis::render
