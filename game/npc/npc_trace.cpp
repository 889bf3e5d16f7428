// Reading the NPCs' minds: behavior totals, per-NPC traces (JSON and text), overlay queries.
#include <algorithm>
#include <bit>
#include <cstdio>
#include <span>

#include "deixis/ai/introspect.hpp"
#include "npc_handles.hpp"
#include "npc/npc_system.hpp"

namespace deixis::game {

std::vector<std::pair<std::string, std::uint64_t>> NpcSystem::behaviorTicks() const {
    std::vector<std::pair<std::string, std::uint64_t>> out;
    auto add = [&](const std::string& name, std::uint64_t n) {
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == name; });
        if (it == out.end()) out.emplace_back(name, n);
        else it->second += n;
    };
    for (const auto& [name, n] : retiredTicks_) add(name, n);
    for (const auto& pp : kinds_) {
        if (!pp) continue;
        const NpcBrainDef& d = pp->brain();
        for (int i = 0; i < d.behaviorCount(); ++i) {
            std::uint64_t n = 0;  // each part counts its own NPCs (no shared counter across cores)
            for (const PartScratch& ps : parts_) n += ps.ticks[static_cast<std::size_t>(d.kind)][static_cast<std::size_t>(i)];
            add(d.brain.spec.behaviors[static_cast<std::size_t>(i)].name, n);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

struct Dump {
    ai::NpcView view;
    ai::NameTable names;
    std::vector<ai::SlotMask> masks;  // every predicate of the NPC, as the executor holds them
};

// Goal strengths are recomputed for this one NPC (evaluateBatch keeps only the chosen targets).
void makeDump(const NpcPopulation& p, int npc, std::uint32_t tick, Dump& d) {
    const NpcBrainDef& def = p.brain();
    const ai::BrainSpec& spec = def.brain.spec;
    for (const ai::PredicateInfo& info : spec.predicates) d.names.predicates.push_back(info.name);
    for (const ai::BehaviorDecl& bd : spec.behaviors) d.names.behaviors.push_back(bd.name);
    d.names.resources = spec.resources;
    for (const int f : spec.functions) d.names.functions.push_back(spec.predicates[static_cast<std::size_t>(f)].name);
    for (int pr = 0; pr < p.stride; ++pr) d.masks.push_back(p.executor->mask(npc, pr));
    const ai::SlotMask* row = d.masks.data();
    const float* functions = def.functionCount() > 0 ? p.functions.row(npc) : nullptr;
    def.brain.goals->evaluate(row, nullptr, functions, p.scratch, p.memory.occupied(npc));
    d.view.npc = npc;
    d.view.tick = tick;
    d.view.memory = &p.memory;
    d.view.masks = std::span<const ai::SlotMask>(row, static_cast<std::size_t>(p.stride));
    d.view.goals = &*def.brain.goals;
    d.view.scratch = &p.scratch;
    const auto nr = static_cast<std::size_t>(p.arbiter.resources());
    d.view.grants = std::span<const ai::ResourceGrant>(p.grants.data() + static_cast<std::size_t>(npc) * nr, nr);
    d.view.arbiter = &p.arbiter;
    d.view.functions = def.functionCount() > 0 ? &p.functions : nullptr;
}

}  // namespace

std::string NpcSystem::traceJson(const World& world, std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r || !world.aliveAt(entityIndex) || world.idAt(entityIndex).generation != r->generation) return {};
    const NpcPopulation& p = *kinds_[static_cast<std::size_t>(r->kind)];
    Dump d;
    makeDump(p, r->npc, tick_, d);
    const NpcBody& body = p.body[static_cast<std::size_t>(r->npc)];
    char head[256];
    std::snprintf(head, sizeof head, "{\"entity\":%u,\"kind\":\"%s\",\"position\":[%.9g,%.9g],\"carrying\":%s,\"mind\":",
                  entityIndex, monsterKindName(p.kind()), static_cast<double>(body.position.x),
                  static_cast<double>(body.position.y), body.carrying ? "true" : "false");
    return std::string(head) + ai::dumpJson(d.view, d.names) + "}";
}

std::string NpcSystem::traceText(const World& world, std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r || !world.aliveAt(entityIndex) || world.idAt(entityIndex).generation != r->generation) return {};
    const NpcPopulation& p = *kinds_[static_cast<std::size_t>(r->kind)];
    Dump d;
    makeDump(p, r->npc, tick_, d);
    return std::string(monsterKindName(p.kind())) + " #" + std::to_string(entityIndex) + "\n" + ai::dumpText(d.view, d.names);
}

std::pair<const NpcPopulation*, int> NpcSystem::mindOf(const World& world, std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r || !world.aliveAt(entityIndex) || world.idAt(entityIndex).generation != r->generation) return {nullptr, -1};
    return {kinds_[static_cast<std::size_t>(r->kind)].get(), r->npc};
}

std::string NpcSystem::activeBehavior(std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r) return {};
    const NpcPopulation& p = *kinds_[static_cast<std::size_t>(r->kind)];
    const NpcBrainDef& d = p.brain();
    const auto nr = static_cast<std::size_t>(p.arbiter.resources());
    const ai::ResourceGrant* g = p.grants.data() + static_cast<std::size_t>(r->npc) * nr;
    for (int res : {d.legs, d.hands, d.gaze})
        if (res >= 0 && g[res].behavior >= 0) return d.brain.spec.behaviors[static_cast<std::size_t>(g[res].behavior)].name;
    return {};
}

EntityId NpcSystem::legsTarget(const World& world, std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r) return {};
    const NpcPopulation& p = *kinds_[static_cast<std::size_t>(r->kind)];
    const NpcBrainDef& d = p.brain();
    if (d.legs < 0) return {};
    const auto nr = static_cast<std::size_t>(p.arbiter.resources());
    const ai::ResourceGrant& g = p.grants[static_cast<std::size_t>(r->npc) * nr + static_cast<std::size_t>(d.legs)];
    if (g.behavior < 0 || g.slot < 0) return {};
    const ai::Handle h = p.memory.handle(r->npc, g.slot);
    return h != 0 && world.alive(fromHandle(h)) ? fromHandle(h) : EntityId{};
}

std::vector<EntityId> NpcSystem::memoryOf(const World& world, std::uint32_t entityIndex) const {
    std::vector<EntityId> out;
    const Ref* r = ref(entityIndex);
    if (!r) return out;
    const NpcPopulation& p = *kinds_[static_cast<std::size_t>(r->kind)];
    for (int s = 0; s < p.slots; ++s) {
        const ai::Handle h = p.memory.handle(r->npc, s);
        if (h != 0 && world.alive(fromHandle(h))) out.push_back(fromHandle(h));
    }
    return out;
}

std::pair<int, int> NpcSystem::memoryUse(std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r) return {0, 0};
    const NpcPopulation& p = *kinds_[static_cast<std::size_t>(r->kind)];
    return {p.slots, std::popcount(p.memory.occupied(r->npc))};
}

}  // namespace deixis::game
