// The F1 overlay for thinking monsters: a line to every object in working memory, the active behavior as a label.
#include "render/npc_overlay.hpp"

#include <sstream>
#include <string>

#include "render/debug_overlay.hpp"
#include "render/renderer.hpp"
#include "npc/npc_system.hpp"
#include "world/world.hpp"

namespace deixis::render {
namespace {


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

void npcOverlay(const game::World& world, Renderer& renderer) {
    const game::NpcSystem* npcs = game::npcSystemOf(world);
    if (!npcs) {
        defaultDebugOverlay(world, renderer);  // monsters without brains: what the world knows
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
                          (m.flags & game::kFlagAfraid) ? palette::kIce : palette::kHudText);
    }
}

const DebugOverlayRegistration kRegistration{npcOverlay};

}  // namespace

std::optional<std::uint32_t> pickMonster(const game::World& world, Point at) {
    std::optional<std::uint32_t> best;
    float bestD2 = 1.0f;  // one metre: a click on or right beside the body
    for (const game::EntityId id : world.monsters()) {
        if (!world.alive(id)) continue;
        const game::EntityView m = world.entity(id);
        const float dx = m.position.x - at.x, dy = m.position.y - at.y;
        const float d2 = dx * dx + dy * dy;
        if (d2 < bestD2 || (d2 == bestD2 && best && id.index < *best)) {
            bestD2 = d2;
            best = id.index;
        }
    }
    return best;
}

std::string inspectorText(const game::World& world, std::uint32_t entity) {
    const game::NpcSystem* npcs = game::npcSystemOf(world);
    return npcs ? npcs->traceText(world, entity) : std::string{};
}

bool drawInspector(const game::World& world, Renderer& renderer, std::uint32_t entity, float lineSpacing) {
    const std::string text = inspectorText(world, entity);
    if (text.empty()) return false;
    const game::NpcSystem& npcs = *game::npcSystemOf(world);
    const game::EntityView m = world.entity(entity);
    const Point at{m.position.x, m.position.y};
    for (const game::EntityId held : npcs.memoryOf(world, entity)) {
        const game::EntityView o = world.entity(held);
        renderer.addLine(at, {o.position.x, o.position.y}, slotColour(o.kind));
    }
    // The column starts above the monster and runs down, one dump line per label.
    std::istringstream lines(text);
    std::string line;
    float y = m.position.y + m.radius + lineSpacing;
    constexpr Colour kInspect{1.0f, 1.0f, 0.75f, 1.0f};
    while (std::getline(lines, line)) {
        renderer.addLabel({m.position.x, y}, line, kInspect);
        y -= lineSpacing;
    }
    return true;
}
}  // namespace deixis::render
