// Compiling brain files for the game: ai::loadBrain, then the game's checks of sensors, behaviors, resources.
#include "npc/npc_brain.hpp"

#include <algorithm>

namespace deixis::game {

using ai::Diagnostic;
using ai::Severity;

const char* leafBehaviorName(LeafBehavior b) {
    static constexpr const char* kNames[kLeafBehaviorCount] = {"chase",  "flee",  "pickup", "wander",
                                                               "attack", "avoid", "push",   "look_at"};
    return kNames[static_cast<int>(b)];
}

namespace {

EntityKind sensorKind(int s) {
    switch (s) {
        case kSenseHero: return EntityKind::Hero;
        case kSenseMonster: return EntityKind::Monster;
        case kSenseTreasure: return EntityKind::Treasure;
        case kSenseFood: return EntityKind::Food;
        case kSenseKey: return EntityKind::Key;
        case kSensePotion: return EntityKind::Potion;
        case kSenseBlock: return EntityKind::Block;
        case kSenseEgg: return EntityKind::Egg;
        default: return EntityKind::Generator;
    }
}

/// The game's checks, collected into `diags` (positioned at the declaration).
class BrainChecks {
public:
    BrainChecks(NpcBrainDef& def, std::vector<Diagnostic>& diags) : def_(def), spec_(def.brain.spec), diags_(diags) {}

    void run() {
        sensorsAndFunctions();
        behaviors();
        resources();
        hostGoals();
    }

private:
    void error(int line, int col, std::string msg) {
        diags_.push_back({def_.file, line, col, Severity::Error, std::move(msg)});
    }

    void sensorsAndFunctions() {
        def_.sensor.fill(-1);
        std::string known;
        for (int s = 0; s < kSensorCount; ++s) known += std::string(s ? ", " : "") + sensorName(s);
        for (int p = 0; p < static_cast<int>(spec_.predicates.size()); ++p) {
            const ai::PredicateInfo& info = spec_.predicates[static_cast<std::size_t>(p)];
            if (info.kind == ai::PredicateKind::Derived && info.live) def_.derivedLive.push_back(p);
            if (info.kind != ai::PredicateKind::Sensory && info.kind != ai::PredicateKind::Nullary) continue;
            int found = -1;
            for (int s = 0; s < kSensorCount; ++s)
                if (info.name == sensorName(s)) found = s;
            if (found < 0) {
                error(info.line, info.col, "unknown sensor " + info.name + "/" + std::to_string(info.arity) + " (known: " + known + ")");
                continue;
            }
            const int want = sensorIsNullary(found) ? 0 : 1;
            if (info.arity != want) {
                error(info.line, info.col, "sensor " + info.name + " has arity " + std::to_string(want) + ", not " +
                                               std::to_string(info.arity));
                continue;
            }
            def_.sensor[static_cast<std::size_t>(found)] = p;
            def_.sensorsUsed.push_back(p);
            def_.sensorWrites.emplace_back(found, p);
            if (!sensorIsNullary(found) && found <= kSenseGenerator) def_.queryKinds |= kindBit(sensorKind(found));
        }
        if (def_.sensor[kSenseBlocking] >= 0 || def_.sensor[kSenseInPath] >= 0 || def_.sensor[kSenseSliding] >= 0)
            def_.queryKinds |= kindBit(EntityKind::Block);
        // Functions, in declaration order (the order the goal network indexes them by).
        for (const int p : spec_.functions) {
            const ai::PredicateInfo& info = spec_.predicates[static_cast<std::size_t>(p)];
            if (info.name == "distance") def_.functions.push_back(NpcFunction::Distance);
            else if (info.name == "interest") def_.functions.push_back(NpcFunction::Interest);
            else if (info.name == "valence") def_.functions.push_back(NpcFunction::Valence);
            else error(info.line, info.col, "unknown function " + info.name + "/1 (known: distance, interest, valence)");
        }
    }

    void behaviors() {
        if (spec_.behaviors.size() > static_cast<std::size_t>(kMaxBehaviors)) {
            const ai::BehaviorDecl& d = spec_.behaviors[kMaxBehaviors];
            error(d.line, d.col, "a brain may declare at most " + std::to_string(kMaxBehaviors) + " behaviors");
        }
        for (const ai::BehaviorDecl& d : spec_.behaviors) {
            LeafBehavior lb = LeafBehavior::Wander;
            bool known = false;
            for (int i = 0; i < kLeafBehaviorCount && !known; ++i)
                if (d.name == leafBehaviorName(static_cast<LeafBehavior>(i))) {
                    lb = static_cast<LeafBehavior>(i);
                    known = true;
                }
            if (!known)
                error(d.line, d.col, "unknown behavior '" + d.name +
                                         "' (known: chase, flee, pickup, wander, attack, avoid, push, look_at)");
            def_.leaf.push_back(lb);
        }
    }

    void resources() {
        for (int r = 0; r < static_cast<int>(spec_.resources.size()); ++r) {
            const std::string& n = spec_.resources[static_cast<std::size_t>(r)];
            if (n == "legs") def_.legs = r;
            else if (n == "gaze") def_.gaze = r;
            else if (n == "hands") def_.hands = r;
            else error(firstUse(r).first, firstUse(r).second, "unknown resource '" + n + "' (known: legs, gaze, hands)");
        }
    }

    // Where resource r is first requested (resources carry no position of their own).
    std::pair<int, int> firstUse(int r) const {
        for (const ai::BehaviorDecl& d : spec_.behaviors)
            for (const ai::ResourceRequestDecl& q : d.resources)
                if (q.resource == r) return {d.line, d.col};
        return {0, 0};
    }

    void hostGoals() {
        for (const ai::GoalDecl& g : spec_.goals)
            if (g.when < 0)
                diags_.push_back({def_.file, g.line, g.col, Severity::Warning,
                                  "goal on '" + spec_.predicates[static_cast<std::size_t>(g.predicate)].name +
                                      "' is asserted by the host, and the game asserts no goals itself: it never "
                                      "fires (use a condition or `true`)"});
    }

    NpcBrainDef& def_;
    const ai::BrainSpec& spec_;
    std::vector<Diagnostic>& diags_;
};

}  // namespace

NpcBrainBuild compileNpcBrain(const BrainSource& source, int slots) {
    NpcBrainBuild out;
    auto def = std::make_shared<NpcBrainDef>();
    def->kind = source.kind;
    def->file = source.path;
    def->hash = source.hash;
    def->slots = std::clamp(slots, 1, ai::kMaxSlots);
    ai::CompileOptions options;
    options.fileName = source.path;
    def->brain = ai::loadBrain(source.text, options, def->slots);
    out.diagnostics = def->brain.diagnostics;
    if (!def->brain.ok()) return out;
    BrainChecks(*def, out.diagnostics).run();
    std::stable_sort(out.diagnostics.begin(), out.diagnostics.end(), [](const Diagnostic& x, const Diagnostic& y) {
        return x.line != y.line ? x.line < y.line : x.col < y.col;
    });
    if (!ai::hasErrors(out.diagnostics)) out.def = std::move(def);
    return out;
}

BrainSetBuild compileBrains(const std::vector<BrainSource>& sources, int slots) {
    BrainSetBuild out;
    auto set = std::make_shared<BrainSet>();
    for (const BrainSource& src : sources) {
        NpcBrainBuild b = compileNpcBrain(src, slots);
        out.diagnostics.insert(out.diagnostics.end(), b.diagnostics.begin(), b.diagnostics.end());
        set->kinds[static_cast<std::size_t>(src.kind)] = std::move(b.def);
    }
    if (!ai::hasErrors(out.diagnostics)) out.brains = std::move(set);
    return out;
}

}  // namespace deixis::game
