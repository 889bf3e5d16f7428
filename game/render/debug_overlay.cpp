// The F1 overlay hook and its built-in version (monster kinds, headings, who can see the hero).
#include "render/debug_overlay.hpp"

#include "render/renderer.hpp"
#include "world/world.hpp"

#include <string>

namespace deixis::render {
namespace {

DebugOverlay& installed() {
    static DebugOverlay overlay = nullptr;  // function-local: safe from static-initialization order
    return overlay;
}

}  // namespace

void setDebugOverlay(DebugOverlay overlay) { installed() = overlay; }

DebugOverlay debugOverlay() { return installed() ? installed() : &defaultDebugOverlay; }

void defaultDebugOverlay(const game::World& world, Renderer& renderer) {
    const game::HeroView hero = world.hero();
    const float radius = world.params().perceptionRadius;
    constexpr Colour kSees{1.0f, 0.25f, 0.2f, 0.9f};
    constexpr Colour kHeading{1.0f, 1.0f, 1.0f, 0.7f};
    for (const game::EntityId id : world.monsters()) {
        if (!world.alive(id)) continue;
        const game::EntityView m = world.entity(id);
        const Point at{m.position.x, m.position.y};
        if (hero.alive) {
            const float dx = hero.position.x - m.position.x, dy = hero.position.y - m.position.y;
            if (dx * dx + dy * dy <= radius * radius && world.lineOfSight(m.position, hero.position))
                renderer.addLine(at, {hero.position.x, hero.position.y}, kSees);
        }
        // Half a second of travel at the current velocity.
        renderer.addLine(at, {m.position.x + m.velocity.x * 0.5f, m.position.y + m.velocity.y * 0.5f}, kHeading);
        std::string label = game::monsterKindName(m.monsterKind);
        if (m.flags & game::kFlagAfraid) label += " afraid";
        if (m.flags & game::kFlagCarrying) label += " loot";
        renderer.addLabel({at.x, at.y + m.radius + 0.1f}, label,
                          (m.flags & game::kFlagAfraid) ? palette::kIce : palette::kHudText);
    }
}

}  // namespace deixis::render
