// World -> instance lists: what the renderer draws, in world metres, plus the HUD numbers and the palette.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "level/monster_kinds.hpp"

namespace deixis::game {
class World;
}

namespace deixis::render {

/// Linear RGBA in 0..1.
struct Colour {
    float r = 1, g = 1, b = 1, a = 1;
};

/// A point in world metres (x east, y north) or, for screen-space helpers, in pixels.
struct Point {
    float x = 0, y = 0;
};

/// What the fragment shader draws in an instance's quad. Values are mirrored in renderer.cpp's shader.
enum class Shape : std::uint8_t {
    Floor = 0, Wall = 1, Door = 2, Exit = 3,
    Hero = 10, Grunt = 11, Ghost = 12, Thief = 13, SnoBee = 14, Generator = 15,
    Treasure = 16, Food = 17, Key = 18, Potion = 19, IceBlock = 20, Egg = 21, Bolt = 22,
    Panel = 30, Glyph = 31,
};

/// Style bits of an instance (Instance::flags).
enum InstanceFlag : std::uint32_t {
    kInstPowered = 1u << 0,   // hero under a potion: golden pulsing halo
    kInstAfraid = 1u << 1,    // fleeing monster: blue body, white wobbly mouth (Pac-Man's frightened ghost)
    kInstSliding = 1u << 2,   // ice block in motion: bright with speed streaks
    kInstCarrying = 1u << 3,  // thief holding loot: a gem in its hands
    kInstHurt = 1u << 4,      // took damage this tick: white flash
};

/// One instanced quad, 48 bytes, uploaded as-is. The quad spans centre +- half, rotated by angle;
/// entity shapes draw their body inside radius 0.7 of the quad (kBodyFraction), leaving room for halos.
struct Instance {
    float x = 0, y = 0;          // centre
    float halfW = 0, halfH = 0;  // half extents
    Colour colour;               // the body colour; shapes derive outlines/highlights from it
    float shape = 0;             // Shape as float (one vertex attribute of 4 floats)
    float angle = 0;             // radians counter-clockwise; the hero's facing, a bolt's flight
    float flags = 0;             // InstanceFlag bits as float (exact below 2^24)
    float param = 0;             // per-shape: glyph index, generator health fraction, egg hatch progress
};
static_assert(sizeof(Instance) == 48, "Instance is uploaded to GL as 12 floats");

/// Part of an entity quad its body fills: quad half size = body radius / kBodyFraction.
inline constexpr float kBodyFraction = 0.7f;

/// How a HUD message reads: green (done), amber (a warning: it runs, but look), red (an error).
enum class Tone : std::uint8_t { Good, Warning, Error };

/// One problem line of the live-editing panel (`file:line:col: error: ...`), coloured by its tone.
struct HudProblem {
    std::string text;
    Tone tone = Tone::Error;
};

/// One player's numbers in a co-op HUD.
struct HudPlayer {
    std::int32_t score = 0, health = 0, keys = 0, poweredTicks = 0;
    bool alive = true;
    Colour colour;  // its hero's (palette::heroColour)
};

/// One line of a menu card's text (a score table row, a control, a diagnostic): monospaced, in its colour.
struct HudLine {
    std::string text;
    Colour colour{0.92f, 0.92f, 0.95f, 1};
};

/// A menu card over the frame (title screen, pause menu, high scores, name entry), drawn by the HUD's
/// font over a dimmed picture; nothing when `title` is empty. Drawn even when the HUD bar is not.
struct HudMenu {
    std::string title;
    bool banner = false;          // the title in the title screen's large letters
    std::vector<HudLine> lines;   // text between the title and the items
    std::vector<std::string> items;
    int selected = -1;            // the highlighted item
    std::string footer;           // key hints at the card's foot
};

/// The numbers the HUD shows. The sim has no clock: fps comes from the caller (FrameInfo).
struct Hud {
    std::string levelName;
    std::int32_t score = 0;
    std::int32_t health = 0;
    std::int32_t maxHealth = 1;
    std::int32_t keys = 0;
    std::uint32_t tick = 0;
    std::int32_t poweredTicks = 0;
    /// With two players or more, every player (the fields above are player 1's); empty with one, and
    /// the bar is drawn as it always was.
    std::vector<HudPlayer> players;
    std::string status;  // "", "PAUSED", "LEVEL COMPLETE", "YOU DIED", "TIME UP"
    /// Live editing: the errors of the files saved broken and the warnings of what runs, in a panel at
    /// the bottom (red with any error, amber with warnings only), wrapped to the window's width, until
    /// they are fixed; the game keeps running the last good version.
    std::vector<HudProblem> problems;
    std::string problemsTitle;  // the panel's first line; empty: chosen by the tones of the problems
    std::string notice;         // one line at the top left under the bar, e.g. "reloaded grunt.pl"
    Tone noticeTone = Tone::Good;
    HudMenu menu;  // a menu over everything (the arcade shell's screens)
};

/// Everything one frame draws, in world metres. Tile instances are in row order; entities in draw order
/// (items, blocks, generators, monsters, hero, bolts: later ones on top).
struct Scene {
    int mapWidth = 0, mapHeight = 0;  // tiles (= metres)
    std::vector<Instance> tiles;
    std::vector<Instance> entities;
    bool hasHero = false;
    Point hero;  // the living heroes' centre (player 1's alone in a one-player run), for a following camera
    std::vector<Point> heroes;  // every living hero's position, player order (the co-op camera keeps them in view)
    Hud hud;

    void clear();
};

/// Fills `scene` (reusing its storage) from a const world: never changes simulation state.
void buildScene(const game::World& world, Scene& scene);

/// The palette: body colours of everything, shared with tests that check pixels.
namespace palette {
inline constexpr Colour kBackground{0.03f, 0.03f, 0.05f, 1};  // letterbox around the map
inline constexpr Colour kFloor{0.16f, 0.15f, 0.19f, 1};
inline constexpr Colour kFloorAlt{0.18f, 0.17f, 0.21f, 1};  // checkerboard partner, so distance reads
inline constexpr Colour kWall{0.42f, 0.36f, 0.56f, 1};
inline constexpr Colour kDoor{0.60f, 0.38f, 0.16f, 1};
inline constexpr Colour kExit{0.10f, 0.75f, 0.55f, 1};
inline constexpr Colour kHero{0.20f, 0.62f, 1.00f, 1};  // player 1 (blue)
/// The hero colour of player `player` (0-based): blue, red, yellow, green as Gauntlet's four.
inline Colour heroColour(int player) {
    constexpr Colour kColours[4] = {kHero, {1.00f, 0.32f, 0.28f, 1}, {1.00f, 0.86f, 0.20f, 1}, {0.30f, 0.90f, 0.40f, 1}};
    return kColours[player >= 0 && player < 4 ? player : 0];
}
inline constexpr Colour kAfraid{0.22f, 0.30f, 0.95f, 1};
inline constexpr Colour kTreasure{1.00f, 0.82f, 0.18f, 1};
inline constexpr Colour kFood{0.92f, 0.30f, 0.30f, 1};
inline constexpr Colour kKey{0.98f, 0.90f, 0.40f, 1};
inline constexpr Colour kPotion{0.85f, 0.35f, 0.95f, 1};
inline constexpr Colour kIce{0.62f, 0.90f, 1.00f, 1};
inline constexpr Colour kEgg{0.98f, 0.95f, 0.82f, 1};
inline constexpr Colour kBolt{1.00f, 0.95f, 0.55f, 1};
inline constexpr Colour kHudPanel{0.0f, 0.0f, 0.0f, 0.72f};
inline constexpr Colour kHudText{0.92f, 0.92f, 0.95f, 1};
inline constexpr Colour kHudHealth{0.30f, 0.85f, 0.35f, 1};
inline constexpr Colour kHudHealthLow{0.95f, 0.25f, 0.20f, 1};
/// Body colour of a monster kind (index = game::MonsterKind): its row's (level/monster_kinds.hpp).
inline constexpr std::array<Colour, game::kMonsterKindCount> kMonster = [] {
    std::array<Colour, game::kMonsterKindCount> a{};
    for (int k = 0; k < game::kMonsterKindCount; ++k) {
        const float* c = game::kMonsterKinds[k].colour;
        a[static_cast<std::size_t>(k)] = {c[0], c[1], c[2], c[3]};
    }
    return a;
}();
}  // namespace palette

}  // namespace deixis::render
