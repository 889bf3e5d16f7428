// The F1 overlay for thinking monsters: a line to every object in working memory, the active behavior as a label.
#include "render/debug_overlay.hpp"
#include "render/renderer.hpp"
#include "sim/npc_system.hpp"
#include "sim/world.hpp"

namespace deixis::app {
namespace {

using render::Colour;
using render::Point;

/// Line colour by what the slot holds, so a glance tells "hunting the hero" from "after the gold".
Colour slotColour(game::EntityKind kind) {
    switch (kind) {
        case game::EntityKind::Hero: return {1.0f, 0.3f, 0.25f, 0.9f};
        case game::EntityKind::Treasure:
        case game::EntityKind::Key: return {1.0f, 0.85f, 0.2f, 0.9f};
        case game::EntityKind::Block: return {0.55f, 0.85f, 1.0f, 0.9f};
        default: return {0.8f, 0.8f, 0.8f, 0.6f};
    }
}

void npcOverlay(const game::World& world, render::Renderer& renderer) {
    const game::NpcSystem* npcs = game::npcSystemOf(world);
    if (!npcs) {
        render::defaultDebugOverlay(world, renderer);  // monsters without brains: what the world knows
        return;
    }
    for (const game::EntityId id : world.monsters()) {
        if (!world.alive(id)) continue;
        const game::EntityView m = world.entity(id);
        const Point at{m.position.x, m.position.y};
        for (const game::EntityId held : npcs->memoryOf(world, id.index)) {
            const game::EntityView o = world.entity(held);
            renderer.addLine(at, {o.position.x, o.position.y}, slotColour(o.kind));
        }
        std::string label = npcs->activeBehavior(id.index);
        if (label.empty()) label = "idle";
        label += " #" + std::to_string(id.index);  // the id --trace takes
        renderer.addLabel({at.x, at.y + m.radius + 0.1f}, label,
                          (m.flags & game::kFlagAfraid) ? render::palette::kIce : render::palette::kHudText);
    }
}

const render::DebugOverlayRegistration kRegistration{npcOverlay};

}  // namespace
}  // namespace deixis::app
