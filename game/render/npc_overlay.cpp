// The F1 overlay (working memory as lines, active behavior as a label) and click-to-inspect.
#include "render/npc_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>
#include <string>

#include "render/renderer.hpp"
#include "sim/simulation.hpp"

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

constexpr Colour kLodText{0.6f, 0.6f, 0.6f, 0.55f};

/// Every other segment of a 16-gon: a dashed ring, unlike the solid lines of working memory.
void addLodRing(OverlayOps& ops, Point centre, float radius) {
    constexpr Colour kLodRing{0.7f, 0.7f, 0.7f, 0.6f};
    constexpr int kSides = 16;
    for (int k = 0; k < kSides; k += 2) {
        const float a0 = 6.2831853f * static_cast<float>(k) / kSides, a1 = 6.2831853f * static_cast<float>(k + 1) / kSides;
        ops.lines.push_back({{centre.x + radius * std::cos(a0), centre.y + radius * std::sin(a0)},
                             {centre.x + radius * std::cos(a1), centre.y + radius * std::sin(a1)}, kLodRing});
    }
}

}  // namespace

void OverlayOps::drawInto(Renderer& renderer) const {
    for (const Line& l : lines) renderer.addLine(l.a, l.b, l.colour);
    for (const Callout& c : callouts) renderer.addCallout(c.centre, c.radius, c.text, c.colour);
}

void drawNpcOverlay(const game::Simulation& sim, Renderer& renderer, const OverlayFocus& focus) {
    OverlayOps ops;
    collectNpcOverlay(sim, ops, focus);
    ops.drawInto(renderer);
}

std::vector<OverlayOps::Line> memoryLines(const game::Simulation& sim, std::uint32_t entity) {
    std::vector<OverlayOps::Line> out;
    const game::World& world = sim.world();
    const game::NpcSystem& npcs = sim.npcs();
    const game::EntityView m = world.entity(entity);
    for (const game::EntityId held : npcs.memoryOf(world, entity)) {
        const game::EntityView o = world.entity(held);
        out.push_back({{m.position.x, m.position.y}, {o.position.x, o.position.y}, slotColour(o.kind)});
    }
    return out;
}

void collectNpcOverlay(const game::Simulation& sim, OverlayOps& ops, const OverlayFocus& focus) {
    ops.lines.clear();
    ops.callouts.clear();
    const game::World& world = sim.world();
    const game::NpcSystem& npcs = sim.npcs();
    constexpr Colour kHeading{1.0f, 1.0f, 1.0f, 0.7f};
    // Labels in the order they get the room: the selected one, then nearest the focus first.
    const game::HeroView hero = world.hero();
    const Point at = focus.point ? *focus.point : Point{hero.position.x, hero.position.y};
    struct Ranked {
        bool selected;
        float d2;
        std::uint32_t index;
        game::EntityId id;
    };
    std::vector<Ranked> order;
    for (const game::EntityId id : world.monsters()) {
        if (!world.alive(id)) continue;
        const game::EntityView m = world.entity(id);
        const float dx = m.position.x - at.x, dy = m.position.y - at.y;
        order.push_back({focus.selected && *focus.selected == id.index, dx * dx + dy * dy, id.index, id});
    }
    std::sort(order.begin(), order.end(), [](const Ranked& a, const Ranked& b) {
        if (a.selected != b.selected) return a.selected;
        return a.d2 != b.d2 ? a.d2 < b.d2 : a.index < b.index;
    });
    for (const Ranked& r : order) {
        const game::EntityView m = world.entity(r.id);
        const Point centre{m.position.x, m.position.y};
        std::string label;
        if (npcs.population(m.monsterKind)) {
            for (const game::EntityId held : npcs.memoryOf(world, r.index)) {
                const game::EntityView o = world.entity(held);
                ops.lines.push_back({centre, {o.position.x, o.position.y}, slotColour(o.kind)});
            }
            label = npcs.activeBehavior(r.index);
            if (label.empty()) label = "idle";
        } else {
            // No mind: what the world knows, half a second of travel at the current velocity.
            ops.lines.push_back({centre, {m.position.x + m.velocity.x * 0.5f, m.position.y + m.velocity.y * 0.5f}, kHeading});
            label = game::monsterKindName(m.monsterKind);
        }
        label += " #" + std::to_string(r.index);  // the id --trace takes
        if (m.flags & game::kFlagLod) {
            // Out of the Box2D step (lod_radius): a dashed grey ring around the body and a dim label,
            // so the overlay shows where the level of detail begins.
            addLodRing(ops, centre, m.radius + 0.12f);
            ops.callouts.push_back({centre, m.radius, label + " lod", kLodText});
            continue;
        }
        ops.callouts.push_back({centre, m.radius, label, (m.flags & game::kFlagAfraid) ? palette::kIce : palette::kHudText});
    }
}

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

std::string inspectorText(const game::Simulation& sim, std::uint32_t entity) {
    return sim.npcs().traceText(sim.world(), entity);
}

bool drawInspector(const game::Simulation& sim, Renderer& renderer, std::uint32_t entity, float lineSpacing) {
    const std::string text = inspectorText(sim, entity);
    if (text.empty()) return false;
    const game::World& world = sim.world();
    const game::NpcSystem& npcs = sim.npcs();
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
