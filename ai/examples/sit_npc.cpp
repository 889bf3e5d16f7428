// sit_npc: a console NPC on the installed deixis::ai package, acting out the paper's sit-on-a-chair plan.
//
//   sit_npc BRAIN.pl      run the scripted scene below with that brain (sit.pl next to this file)
//
// One NPC, Ada, in a small room with two chairs. She is tired and wants to sit; the hero walks in,
// bumps her away from her chair once (a clobbered precondition: `goto` fires again with no extra
// rule), and leaves after she has rested. Every tick, in the order a game would run it:
//   sense: perception offers what she sees to working memory; the host writes one sensor mask per
//          predicate (bit i = true of the object in slot i);
//   think: the compiled rules run to closure, the goal network gives each behaviour its target slot;
//   act:   the arbiter shares her legs and gaze among the behaviours, the granted ones move her.
// The output is deterministic (integer grid, fixed formats): the test suite compares it exactly.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <deixis/ai/arbiter.hpp>
#include <deixis/ai/brain.hpp>
#include <deixis/ai/working_memory.hpp>

namespace ai = deixis::ai;

namespace {

constexpr int kSlots = 4;          // working-memory slots: two chairs and the hero fit
constexpr int kTicks = 16;
constexpr int kHeroArrives = 7;    // Ada has just sat down
constexpr int kHeroBumps = 8;      // before she has rested
constexpr int kHeroLeaves = 14;
constexpr int kRestTicks = 3;      // ticks seated in a row before Ada is no longer tired

struct Cell {
    int x = 0;
    int y = 0;  // grows southwards, like the rows of a map
};

int distance(Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }
int sign(int v) { return (v > 0) - (v < 0); }

const char* directionName(Cell d) {
    if (d.x > 0) return "E";
    if (d.x < 0) return "W";
    return d.y > 0 ? "S" : "N";
}

// One object in the room. Working memory stores its handle (0 would mean an empty slot).
struct Thing {
    ai::Handle handle = 0;
    const char* name = "";
    Cell at;
    bool chair = false;
    bool present = true;
};

// Ada's body and the facts about her that the rules read.
struct Body {
    Cell at{0, 0};
    Cell heading{1, 0};     // one of the four grid directions
    ai::Handle gaze = 0;    // what her eyes rest on: it stays there until a behaviour moves them
    ai::Handle seat = 0;    // the chair she sits on, 0 = standing
    bool tired = true;
    int seatedTicks = 0;
};

// Predicate indices of the sensors this host writes; -1 when the brain does not use one.
struct Sensors {
    int chair = -1, nearest = -1, hero = -1, visible = -1, near = -1, facingAway = -1, lookingAt = -1,
        sittingOn = -1, tired = -1;
};

Sensors findSensors(const ai::BrainSpec& spec) {
    return {spec.findPredicate("chair"),      spec.findPredicate("nearest"),    spec.findPredicate("hero"),
            spec.findPredicate("visible"),    spec.findPredicate("near"),       spec.findPredicate("facing_away"),
            spec.findPredicate("looking_at"), spec.findPredicate("sitting_on"), spec.findPredicate("tired")};
}

const Thing* thingOf(const std::vector<Thing>& things, ai::Handle h) {
    for (const Thing& t : things)
        if (t.handle == h) return &t;
    return nullptr;
}

// The host's half of sensing: one mask per sensor from the objects the slots hold.
void writeSensors(const ai::WorkingMemoryPool& memory, const std::vector<Thing>& things, const Body& ada,
                  const Sensors& id, ai::ScalarExecutor& exec) {
    ai::RuleMask chair = 0, nearest = 0, hero = 0, visible = 0, near = 0, facingAway = 0, lookingAt = 0,
                 sittingOn = 0;
    int nearestChair = -1, nearestDistance = 0;  // ties: the lower slot
    for (int s = 0; s < memory.slots(); ++s) {
        const Thing* t = thingOf(things, memory.handle(0, s));
        if (!t) continue;
        const ai::RuleMask bit = ai::RuleMask{1} << s;
        const Cell d{t->at.x - ada.at.x, t->at.y - ada.at.y};
        if (t->chair) chair |= bit;
        if (t->chair && (nearestChair < 0 || distance(ada.at, t->at) < nearestDistance)) {
            nearestChair = s;
            nearestDistance = distance(ada.at, t->at);
        }
        if (!t->chair) hero |= bit;  // the one hero is the nearest of its kind
        if (!t->chair) nearest |= bit;
        if (t->present) visible |= bit;
        if (distance(ada.at, t->at) == 1) near |= bit;
        if (ada.heading.x * d.x + ada.heading.y * d.y < 0) facingAway |= bit;
        if (ada.gaze == t->handle) lookingAt |= bit;
        if (ada.seat == t->handle) sittingOn |= bit;
    }
    if (nearestChair >= 0) nearest |= ai::RuleMask{1} << nearestChair;
    const std::pair<int, ai::RuleMask> masks[] = {
        {id.chair, chair}, {id.nearest, nearest},       {id.hero, hero},           {id.visible, visible},
        {id.near, near},   {id.facingAway, facingAway}, {id.lookingAt, lookingAt}, {id.sittingOn, sittingOn}};
    for (const auto& [p, m] : masks)
        if (p >= 0) exec.setMask(p, m);
    if (id.tired >= 0) exec.setNullary(id.tired, ada.tired);
}

// A chair fills its cell; the hero stays out of Ada's way.
bool blocked(const std::vector<Thing>& things, Cell c) {
    for (const Thing& t : things)
        if (t.chair && t.at.x == c.x && t.at.y == c.y) return true;
    return false;
}

// The leg behaviours: one grid step towards the target (along x first, around a chair in the way),
// a quarter turn clockwise, or sitting down.
void moveLegs(const std::string& behavior, const Thing* target, const std::vector<Thing>& things, Body& ada) {
    if (behavior == "goto" && target && distance(ada.at, target->at) > 1) {
        const Cell steps[] = {{sign(target->at.x - ada.at.x), 0}, {0, sign(target->at.y - ada.at.y)}};
        for (const Cell step : steps) {
            const Cell next{ada.at.x + step.x, ada.at.y + step.y};
            if ((step.x == 0 && step.y == 0) || blocked(things, next)) continue;
            ada.heading = step;
            ada.at = next;
            ada.seat = 0;
            break;
        }
    } else if (behavior == "turn_away") {
        ada.heading = {-ada.heading.y, ada.heading.x};
    } else if (behavior == "sit" && target) {
        ada.seat = target->handle;
    }
}

std::string slotName(const ai::WorkingMemoryPool& memory, const std::vector<Thing>& things, int slot) {
    const Thing* t = slot >= 0 ? thingOf(things, memory.handle(0, slot)) : nullptr;
    return t ? std::string(t->name) + "[" + std::to_string(slot) + "]" : "ahead";
}

bool readFile(const char* path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

// The library's per-NPC state for Ada (pools of one NPC) and the brain's indices the host needs.
struct Mind {
    explicit Mind(const ai::Brain& b)
        : brain(b), sensors(findSensors(b.spec)), memory({.npcs = 1, .slots = kSlots, .minWorth = 0.1f}),
          exec(b.program), scratch(b.goals->makeScratch()), masks(b.spec.predicates.size()),
          grants(b.spec.resources.size()), legs(b.spec.findResource("legs")), gaze(b.spec.findResource("gaze")) {
        ai::ArbiterDef def{.npcs = 1, .behaviors = static_cast<int>(b.spec.behaviors.size()), .resources = {}};
        for (const std::string& r : b.spec.resources) def.resources.push_back({r, 1});
        arbiter = ai::ArbiterPool(def);
    }
    const ai::Brain& brain;
    Sensors sensors;
    ai::WorkingMemoryPool memory;
    ai::ArbiterPool arbiter;
    ai::ScalarExecutor exec;
    ai::GoalScratch scratch;
    std::vector<ai::SlotMask> masks;       // one per predicate, after the closure
    std::vector<ai::ResourceGrant> grants; // one per resource, this tick
    int legs = -1, gaze = -1;              // resource indices, -1 when the brain uses none
};

// The scripted part of the scene: the hero comes, bumps Ada, goes.
void scriptEvents(ai::Tick tick, std::vector<Thing>& things, Body& ada) {
    if (tick == kHeroArrives) {
        things[2].present = true;
        std::printf("-- the hero walks in\n");
    }
    if (tick == kHeroBumps) {
        for (int i = 0; i < 2 && !blocked(things, {ada.at.x + 1, ada.at.y}); ++i) ++ada.at.x;
        ada.seat = 0;
        std::printf("-- the hero bumps Ada two cells east\n");
    }
    if (tick == kHeroLeaves) {
        things[2].present = false;
        std::printf("-- the hero leaves\n");
    }
}

// Sense and think: offer what she sees (in handle order), write the masks, run the closure, propagate
// the goals. Then every active behaviour asks for its resources at |strength| x declared priority
// (looking away, a negative `look`, points the gaze at nothing in particular) and the arbiter decides.
// Returns the tick's active behaviours as text.
std::string think(Mind& m, const std::vector<Thing>& things, const Body& ada, ai::Tick tick) {
    std::vector<ai::Appraisal> seen;
    for (const Thing& t : things)
        if (t.present) seen.push_back({t.handle, t.chair ? 0.5f : 1.0f, 0.0f});
    m.memory.offer(0, seen, tick);
    m.memory.acknowledge(0);  // every mask is written afresh below, so a new object inherits nothing
    writeSensors(m.memory, things, ada, m.sensors, m.exec);
    m.exec.run();
    for (std::size_t p = 0; p < m.masks.size(); ++p) m.masks[p] = m.exec.mask(static_cast<int>(p));
    const ai::GoalNetwork& goals = *m.brain.goals;
    goals.evaluate(m.masks.data(), nullptr, nullptr, m.scratch, m.memory.occupied(0));

    std::vector<ai::ResourceRequest> requests;
    std::string chosen;
    for (int b = 0; b < goals.behaviorCount(); ++b) {
        const ai::BehaviorDecl& decl = m.brain.spec.behaviors[static_cast<std::size_t>(b)];
        const ai::BehaviorChoice c = goals.best(m.scratch, b, m.memory.lastUsedRow(0));
        if (!c.active()) continue;
        const int slot = decl.name == "look" && c.strength < 0 ? -1 : c.slot;
        for (const ai::ResourceRequestDecl& r : decl.resources)
            requests.push_back({b, r.resource, std::fabs(c.strength) * static_cast<float>(r.priority), slot});
        char line[96];
        std::snprintf(line, sizeof line, "%s%s %s %+.3f", chosen.empty() ? "" : ", ", decl.name.c_str(),
                      slotName(m.memory, things, c.slot).c_str(), static_cast<double>(c.strength));
        chosen += line;
    }
    m.arbiter.arbitrate(0, requests, m.grants);
    return chosen.empty() ? "idle" : chosen;
}

// Name of the behaviour holding a resource this tick, "-" when it idles.
std::string holder(const Mind& m, int resource) {
    if (resource < 0 || m.grants[static_cast<std::size_t>(resource)].behavior < 0) return "-";
    return m.brain.spec.behaviors[static_cast<std::size_t>(m.grants[static_cast<std::size_t>(resource)].behavior)].name;
}

// Act: the granted behaviours move Ada's legs and eyes; a slot used as a target becomes recent.
void act(Mind& m, const std::vector<Thing>& things, Body& ada, ai::Tick tick) {
    for (const ai::ResourceGrant& g : m.grants)
        if (g.behavior >= 0 && g.slot >= 0) m.memory.markUsed(0, g.slot, tick);
    if (m.legs >= 0 && m.grants[static_cast<std::size_t>(m.legs)].behavior >= 0) {
        const ai::ResourceGrant& g = m.grants[static_cast<std::size_t>(m.legs)];
        moveLegs(m.brain.spec.behaviors[static_cast<std::size_t>(g.behavior)].name,
                 thingOf(things, g.slot >= 0 ? m.memory.handle(0, g.slot) : 0), things, ada);
    }
    if (m.gaze >= 0 && m.grants[static_cast<std::size_t>(m.gaze)].behavior >= 0) {
        const ai::ResourceGrant& g = m.grants[static_cast<std::size_t>(m.gaze)];
        ada.gaze = g.slot >= 0 ? m.memory.handle(0, g.slot) : 0;
    }
    ada.seatedTicks = ada.seat != 0 ? ada.seatedTicks + 1 : 0;
    if (ada.seatedTicks >= kRestTicks) ada.tired = false;
}

}  // namespace

int main(int argc, char** argv) {
    // --- Initialization: the brain, Ada's mind, the room ----------------------------------------------
    if (argc != 2) {
        std::fprintf(stderr, "usage: sit_npc BRAIN.pl\n");
        return 2;
    }
    std::string text;
    if (!readFile(argv[1], text)) {
        std::fprintf(stderr, "%s: error: cannot read the file\n", argv[1]);
        return 2;
    }
    ai::CompileOptions options;
    options.fileName = argv[1];
    const ai::Brain brain = ai::loadBrain(text, options, kSlots);
    for (const ai::Diagnostic& d : brain.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!brain.ok()) return 1;
    Mind mind(brain);
    std::vector<Thing> things = {{1, "chair_a", {6, 0}, true, true},
                                 {2, "chair_b", {1, 3}, true, true},
                                 {3, "hero", {5, 2}, false, false}};
    Body ada;
    std::printf("brain: %zu predicates, %zu rules, %zu behaviours, %zu resources, %d slots\n",
                brain.spec.predicates.size(), brain.program.rules.size(), brain.spec.behaviors.size(),
                brain.spec.resources.size(), kSlots);
    std::printf("columns: tick, Ada's cell and heading, tired or rested, who holds her legs and gaze,\n"
                "         each active behaviour with its target[slot] and strength\n");

    // --- Update and Draw, tick by tick: the state she acted on, who got her legs and eyes, her choices --
    for (ai::Tick tick = 0; tick < kTicks; ++tick) {
        scriptEvents(tick, things, ada);
        const std::string chosen = think(mind, things, ada, tick);
        std::printf("tick %2u  (%d,%d) %s %-6s  legs: %-9s gaze: %-5s  %s\n", tick, ada.at.x, ada.at.y,
                    directionName(ada.heading), ada.tired ? "tired" : "rested", holder(mind, mind.legs).c_str(),
                    holder(mind, mind.gaze).c_str(), chosen.c_str());
        act(mind, things, ada, tick);
    }
    const Thing* seat = thingOf(things, ada.seat);
    std::printf("end: Ada at (%d,%d) %s%s, %s\n", ada.at.x, ada.at.y, seat ? "sits on " : "is standing",
                seat ? seat->name : "", ada.tired ? "tired" : "rested");
    return 0;
}
