// The role-passing NPC system: sync NPCs with monsters, sense into working memory, batched think, arbitrated act.
#include "npc/npc_system.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <span>

#include "deixis/ai/functions.hpp"
#include "deixis/ai/introspect.hpp"

namespace deixis::game {

using ai::Diagnostic;
using ai::Severity;
using ai::SlotMask;

const char* leafBehaviorName(LeafBehavior b) {
    static constexpr const char* kNames[kLeafBehaviorCount] = {"chase",  "flee",  "pickup", "wander",
                                                               "attack", "avoid", "push",   "look_at"};
    return kNames[static_cast<int>(b)];
}

namespace {

constexpr float kSteerGain = 0.35f;  // fraction of the velocity error corrected per tick
constexpr int kBreakTicks = 20;      // a sno-bee breaks an ice block after pushing it this long
constexpr int kMaxRequests = 64;

ai::Handle toHandle(EntityId id) { return ((static_cast<ai::Handle>(id.generation) << 32) | id.index) + 1; }
EntityId fromHandle(ai::Handle h) {
    const ai::Handle v = h - 1;
    return {static_cast<std::uint32_t>(v & 0xffffffffu), static_cast<std::uint32_t>(v >> 32)};
}

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
float len(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
Vec2 normalized(Vec2 a) {
    const float l = len(a);
    return l > 1e-6f ? Vec2{a.x / l, a.y / l} : Vec2{0, 0};
}
float dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

// Gives a per-part scratch vector 128 bytes of unused capacity after its elements, so the next heap
// block (often another part's scratch, allocated right after) never shares a cache line with the bytes
// this part writes for every NPC: without it, two cores writing neighbouring small vectors made the
// parallel phases slower than one thread.
template <class T>
void padTail(std::vector<T>& v) {
    std::vector<T> w;
    w.reserve(v.size() + 128 / sizeof(T) + 1);
    w.assign(v.begin(), v.end());
    v.swap(w);
}

bool leafByName(std::string_view name, LeafBehavior& out) {
    for (int i = 0; i < kLeafBehaviorCount; ++i)
        if (name == leafBehaviorName(static_cast<LeafBehavior>(i))) {
            out = static_cast<LeafBehavior>(i);
            return true;
        }
    return false;
}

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

}  // namespace

NpcSystem::NpcSystem(const World& world, NpcOptions options) : options_(options) {
    options_.senseInterval = std::clamp(options_.senseInterval, 1, 64);
    options_.scanInterval = std::clamp(options_.scanInterval, 1, 1024);
    options_.threads = std::clamp(options_.threads, 1, 16);
    options_.scanInterval = (options_.scanInterval + options_.senseInterval - 1) / options_.senseInterval * options_.senseInterval;
    perception_ = world.params().perceptionRadius;
    claimed_.reserve(64);
    pool_ = std::make_unique<TaskPool>(options_.threads);
    parts_.resize(static_cast<std::size_t>(pool_->threads()));
    for (PartScratch& ps : parts_) {
        ps.neighbors.reserve(1024);
        ps.offers.reserve(kMaxKept + 1);
        ps.kept.reserve(kMaxKept + 1);
        ps.requests.resize(kMaxRequests);
        padTail(ps.requests);
        ps.deferred.reserve(256);
    }
}

std::vector<Diagnostic> NpcSystem::addBrain(const World& world, const BrainSource& source) {
    ai::CompileOptions co;
    co.fileName = source.path;
    auto b = std::make_unique<NpcBrain>();
    b->kind = source.kind;
    b->file = source.path;
    b->compiled = ai::compileBrain(source.text, co);
    std::vector<Diagnostic> diags = b->compiled.diagnostics;
    if (!b->compiled.ok()) return diags;
    const ai::BrainSpec& spec = b->compiled.spec;
    auto err = [&](int line, int col, std::string msg) {
        diags.push_back({source.path, line, col, Severity::Error, std::move(msg)});
    };

    // Sensors and functions: every host-written name must be one the NPC system knows how to fill.
    b->sensor.fill(-1);
    std::string known;
    for (int s = 0; s < kSensorCount; ++s) known += std::string(s ? ", " : "") + sensorName(s);
    for (int p = 0; p < static_cast<int>(spec.predicates.size()); ++p) {
        const ai::PredicateInfo& info = spec.predicates[static_cast<std::size_t>(p)];
        if (info.kind == ai::PredicateKind::Function) {
            if (info.name != "distance" && info.name != "interest" && info.name != "valence")
                err(info.line, info.col, "unknown function " + info.name + "/1 (known: distance, interest, valence)");
            b->functionNames.push_back(info.name);
            continue;
        }
        if (info.kind != ai::PredicateKind::Sensory && info.kind != ai::PredicateKind::Nullary) continue;
        int found = -1;
        for (int s = 0; s < kSensorCount; ++s)
            if (info.name == sensorName(s)) found = s;
        if (found < 0) {
            err(info.line, info.col, "unknown sensor " + info.name + "/" + std::to_string(info.arity) + " (known: " + known + ")");
            continue;
        }
        const int want = sensorIsNullary(found) ? 0 : 1;
        if (info.arity != want) {
            err(info.line, info.col, "sensor " + info.name + " has arity " + std::to_string(want) + ", not " +
                                         std::to_string(info.arity));
            continue;
        }
        b->sensor[static_cast<std::size_t>(found)] = p;
        b->sensorsUsed.push_back(p);
        b->sensorWrites.emplace_back(found, p);
        if (!sensorIsNullary(found) && found <= kSenseGenerator) b->queryKinds |= kindBit(sensorKind(found));
    }
    if (b->sensor[kSenseBlocking] >= 0 || b->sensor[kSenseInPath] >= 0 || b->sensor[kSenseSliding] >= 0)
        b->queryKinds |= kindBit(EntityKind::Block);
    b->functionCount = static_cast<int>(b->functionNames.size());
    for (int p = 0; p < static_cast<int>(spec.predicates.size()); ++p) {
        const ai::PredicateInfo& info = spec.predicates[static_cast<std::size_t>(p)];
        if (info.kind == ai::PredicateKind::Derived && info.live) b->derivedLive.push_back(p);
    }

    // Behaviors and resources.
    if (spec.behaviors.size() > 32)  // one bit each in actNpc's held mask
        err(spec.behaviors[32].line, spec.behaviors[32].col, "a brain may declare at most 32 behaviors");
    for (const ai::BehaviorDecl& d : spec.behaviors) {
        LeafBehavior lb{};
        if (!leafByName(d.name, lb))
            err(d.line, d.col, "unknown behavior '" + d.name +
                                   "' (known: chase, flee, pickup, wander, attack, avoid, push, look_at)");
        b->leaf.push_back(lb);
    }
    for (int r = 0; r < static_cast<int>(spec.resources.size()); ++r) {
        const std::string& n = spec.resources[static_cast<std::size_t>(r)];
        if (n == "legs") b->legs = r;
        else if (n == "gaze") b->gaze = r;
        else if (n == "hands") b->hands = r;
        else err(0, 0, "unknown resource '" + n + "' (known: legs, gaze, hands)");
    }
    if (hasErrors(diags)) return diags;

    // Goal network: brain declarations -> airuntime's spec. goal(P, S, true) is expressed as "when the
    // always-zero extra column is false", so it reaches every slot without host-asserted goal arrays.
    const int np = static_cast<int>(spec.predicates.size());
    b->slots = std::clamp(world.params().wmSlots, 1, ai::kMaxSlots);
    b->stride = np + 1;
    ai::GoalNetworkSpec gs;
    gs.predicateCount = np + 1;
    gs.behaviorCount = static_cast<int>(spec.behaviors.size());
    gs.functionCount = 0;
    gs.slots = b->slots;
    gs.file = source.path;
    for (const ai::PredicateInfo& info : spec.predicates) {
        gs.predicateNames.push_back(info.name);
        gs.nullary.push_back(info.arity == 0 ? 1 : 0);  // goals on nullary predicates are self goals
    }
    gs.predicateNames.push_back("true");
    gs.nullary.push_back(1);
    std::vector<int> specOf(static_cast<std::size_t>(np), -1);
    auto goalSpec = [&](int p, ai::SourcePos pos) -> ai::GoalPredicateSpec& {
        int& g = specOf[static_cast<std::size_t>(p)];
        if (g < 0) {
            g = static_cast<int>(gs.goals.size());
            gs.goals.push_back({});
            gs.goals.back().predicate = p;
            gs.goals.back().pos = pos;
        }
        return gs.goals[static_cast<std::size_t>(g)];
    };
    for (const ai::PreconditionDecl& d : spec.preconditions) {
        ai::GoalPredicateSpec& g = goalSpec(d.predicate, {d.line, d.col});
        if (!g.preconditions.empty()) {
            err(d.line, d.col, "preconditions of '" + spec.predicates[static_cast<std::size_t>(d.predicate)].name +
                                   "' are declared twice");
            continue;
        }
        for (const ai::RuleLiteral& l : d.conditions) g.preconditions.push_back({l.predicate, l.negated});
    }
    for (int i = 0; i < static_cast<int>(spec.behaviors.size()); ++i) {
        const ai::BehaviorDecl& d = spec.behaviors[static_cast<std::size_t>(i)];
        ai::GoalPredicateSpec& g = goalSpec(d.achieves, {d.line, d.col});
        if (g.behavior >= 0) {
            err(d.line, d.col, "behaviors '" + spec.behaviors[static_cast<std::size_t>(g.behavior)].name + "' and '" +
                                   d.name + "' both achieve '" +
                                   spec.predicates[static_cast<std::size_t>(d.achieves)].name +
                                   "' (one behavior per predicate)");
            continue;
        }
        g.behavior = i;
    }
    for (const ai::GoalDecl& d : spec.goals) {
        ai::GoalAssertionSpec a;
        a.predicate = d.predicate;
        a.strength = static_cast<float>(d.strength);
        a.whenPredicate = d.when >= 0 ? d.when : np;
        a.whenNegated = d.when < 0;
        a.pos = {d.line, d.col};
        gs.assertions.push_back(a);
    }
    if (hasErrors(diags)) return diags;
    ai::GoalNetworkBuild built = ai::GoalNetwork::build(gs);
    for (const Diagnostic& d : built.diagnostics) diags.push_back(d);
    if (!built.network) return diags;
    b->goals = std::move(built.network);
    b->scratch = b->goals->makeScratch();
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        ai::GoalScratch g = b->goals->makeScratch();
        for (auto* v : {&g.nodeStrength, &g.behaviorStrength}) padTail(*v);
        for (auto* v : {&g.nodeActive, &g.behaviorActive, &g.maskRow}) padTail(*v);
        b->partGoals.push_back(std::move(g));
    }

    ai::ArbiterDef ad;
    ad.behaviors = static_cast<int>(spec.behaviors.size());
    for (int r = 0; r < static_cast<int>(spec.resources.size()); ++r)
        ad.resources.push_back({spec.resources[static_cast<std::size_t>(r)], r == b->gaze ? 4 : 1});
    b->arbiter = ai::ArbiterPool(ad);
    ai::WorkingMemoryDef wd;
    wd.slots = b->slots;
    wd.minWorth = 0.1f;
    b->memory = ai::WorkingMemoryPool(wd);
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        ai::ArbiterPool::Scratch a = b->arbiter.makeScratch();
        padTail(a.priority);
        padTail(a.slot);
        b->partArbiter.push_back(std::move(a));
    }
    brains_[static_cast<std::size_t>(source.kind)] = std::move(b);
    return diags;
}

void NpcSystem::grow(NpcBrain& b, int capacity) {
    // Only when monsters outnumber every NPC slot so far (a spawn): capacity doubles, so it is rare.
    const int old = b.capacity;
    b.capacity = capacity;
    const auto n = static_cast<std::size_t>(capacity);
    const auto slots = static_cast<std::size_t>(b.slots);
    b.executor = std::make_unique<ai::BatchedExecutor>(b.compiled.program, capacity, b.slots);
    b.memory.resize(capacity);
    b.arbiter.resize(capacity);
    b.entity.resize(n);
    b.used.resize(n, 0);
    b.masks.resize(n * static_cast<std::size_t>(b.stride), 0);
    b.choices.resize(n * b.leaf.size());
    b.grants.resize(n * static_cast<std::size_t>(b.arbiter.resources()));
    b.body.resize(n);
    b.visible.resize(n, 0);
    b.slot.resize(n * slots);
    // The new executor starts from zero masks; sensing only writes masks that change, so copy them over.
    for (int k = 0; k < old; ++k)
        if (b.used[static_cast<std::size_t>(k)])
            for (int p : b.sensorsUsed) b.executor->setMask(k, p, b.masks[static_cast<std::size_t>(k) * static_cast<std::size_t>(b.stride) + static_cast<std::size_t>(p)]);
    for (int i = capacity - 1; i >= old; --i) b.freeList.push_back(i);
}

int NpcSystem::allocate(NpcBrain& b, EntityId id, const World& world) {
    if (b.freeList.empty()) grow(b, std::max(64, b.capacity * 2));
    const int npc = b.freeList.back();
    b.freeList.pop_back();
    b.used[static_cast<std::size_t>(npc)] = 1;
    b.entity[static_cast<std::size_t>(npc)] = id;
    b.memory.clear(npc);
    b.memory.acknowledge(npc);
    b.arbiter.reset(npc);
    NpcBody body;
    body.position = world.positionAt(id.index);
    body.radius = world.radiusAt(id.index);
    body.startHealth = world.healthAt(id.index);
    body.health = body.startHealth;
    body.wanderDir = static_cast<std::uint8_t>((id.index * 5u + tick_) % 8u);
    b.body[static_cast<std::size_t>(npc)] = body;
    b.visible[static_cast<std::size_t>(npc)] = 0;
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.slots);
    for (int s = 0; s < b.slots; ++s) b.slot[s0 + static_cast<std::size_t>(s)] = SlotObject{};
    ++b.live;
    return npc;
}

const NpcSystem::Ref* NpcSystem::ref(std::uint32_t entityIndex) const {
    if (entityIndex >= refs_.size()) return nullptr;
    const Ref& r = refs_[entityIndex];
    return r.brain >= 0 ? &r : nullptr;
}

void NpcSystem::sync(const World& world) {
    // Steady state: the same monsters as last tick (one contiguous compare, no lookups per NPC).
    const std::vector<EntityId>& now = world.monsters();
    if (now.size() == known_.size() && std::equal(now.begin(), now.end(), known_.begin())) return;
    known_.assign(now.begin(), now.end());
    // Departures first (their slots free up for arrivals of the same tick), in NPC order.
    for (auto& bp : brains_) {
        if (!bp) continue;
        NpcBrain& b = *bp;
        for (int n = 0; n < b.capacity; ++n) {
            if (!b.used[static_cast<std::size_t>(n)]) continue;
            const EntityId id = b.entity[static_cast<std::size_t>(n)];
            if (world.alive(id)) continue;
            b.used[static_cast<std::size_t>(n)] = 0;
            b.memory.clear(n);
            b.memory.acknowledge(n);
            b.visible[static_cast<std::size_t>(n)] = 0;
            std::fill_n(b.masks.begin() + static_cast<std::ptrdiff_t>(n) * b.stride, b.stride, SlotMask{0});
            for (int p : b.sensorsUsed) b.executor->setMask(n, p, 0);
            b.freeList.push_back(n);
            --b.live;
            if (id.index < refs_.size()) refs_[id.index] = Ref{};
        }
    }
    for (const EntityId id : world.monsters()) {
        if (id.index >= refs_.size()) refs_.resize(std::max<std::size_t>(id.index + 1, refs_.size() * 2));
        Ref& r = refs_[id.index];
        if (r.brain >= 0 && r.generation == id.generation) continue;
        const auto kind = static_cast<std::size_t>(world.monsterKindAt(id.index));
        if (!brains_[kind]) continue;
        r.brain = static_cast<std::int8_t>(kind);
        r.npc = allocate(*brains_[kind], id, world);
        r.generation = id.generation;
    }
}

void NpcSystem::fanOut(const std::function<void(int)>& job) {
    // Waking the workers costs tens of microseconds a phase: below a few hundred NPCs that is more than
    // the work, so the parts then run one after another here (the same parts, so the same results).
    int live = 0;
    for (const auto& bp : brains_)
        if (bp) live += bp->live;
    if (live >= kParallelNpcs) {
        pool_->run(job);
        return;
    }
    for (int part = 0; part < pool_->threads(); ++part) job(part);
}

void NpcSystem::sense(const World& world) {
    tick_ = world.tickCount();
    const HeroView hero = world.hero();
    heroAlive_ = hero.alive;
    heroId_ = hero.id;
    heroPos_ = hero.position;
    heroPowered_ = hero.poweredTicks > 0;
    sync(world);
    // A shoved ice block is loud: NPCs that care about sliding blocks look around at once (event-driven,
    // so a block launched between two of their senses does not get a quarter second's head start).
    const bool shove = world.stats().blocksPushed != blocksPushed_;
    blocksPushed_ = world.stats().blocksPushed;
    // A block slides at block_speed until it hits something; watch for as long as it can take to cross the map.
    if (shove) shoveWatch_ = static_cast<std::int32_t>(static_cast<float>(std::max(world.width(), world.height())) /
                                                       std::max(0.5f, world.params().blockSpeed) * kTickRate) + 2;
    else if (shoveWatch_ > 0) --shoveWatch_;
    // First a tight gather of every NPC's body state, on this thread (the one that stepped the physics,
    // so the Box2D bodies are in its cache): the loads do not depend on each other, so the CPU overlaps
    // their misses, where the per-NPC passes would take them one at a time.
    for (auto& bp : brains_) {
        if (!bp || bp->live == 0) continue;
        NpcBrain& b = *bp;
        const bool hurt = b.sensor[kSenseHurt] >= 0;
        for (int n = 0; n < b.capacity; ++n) {
            if (!b.used[static_cast<std::size_t>(n)]) continue;
            NpcBody& body = b.body[static_cast<std::size_t>(n)];
            const std::uint32_t e = b.entity[static_cast<std::size_t>(n)].index;
            body.position = world.positionAt(e);
            body.velocity = world.velocityAt(e);
            if (hurt) body.health = world.healthAt(e);
        }
    }
    fanOut([&](int part) { senseRange(world, part, shove); });
}

void NpcSystem::senseRange(const World& world, int part, bool shove) {
    const auto k = static_cast<std::uint32_t>(options_.senseInterval);
    const auto scan = static_cast<std::uint32_t>(options_.scanInterval);
    PartScratch& ps = parts_[static_cast<std::size_t>(part)];
    for (auto& bp : brains_) {
        if (!bp || bp->live == 0) continue;
        NpcBrain& b = *bp;
        const auto [first, last] = TaskPool::range(b.capacity, part, pool_->threads());
        for (int n = first; n < last; ++n) {
            if (!b.used[static_cast<std::size_t>(n)]) continue;
            const NpcBody& body = b.body[static_cast<std::size_t>(n)];
            const std::uint32_t phase = static_cast<std::uint32_t>(n) + tick_;
            const bool alarmed = shove && b.sensor[kSenseInPath] >= 0;
            if (body.fresh || alarmed || phase % k == 0) fullSense(world, b, n, body.fresh || alarmed || phase % scan == 0, ps);
            updateMasks(world, b, n);
        }
    }
}

void NpcSystem::fullSense(const World& world, NpcBrain& b, int npc, bool scan, PartScratch& ps) {
    NpcBody& body = b.body[static_cast<std::size_t>(npc)];
    body.fresh = 0;
    const EntityId self = b.entity[static_cast<std::size_t>(npc)];
    // The hero is one known entity: its distance needs no tree query. Brains that perceive nothing else
    // (grunts, ghosts) skip the Box2D query altogether, which keeps their sensing cost independent of
    // how crowded the room is; the others query for their kinds only, and the hero joins the sorted list.
    const KindMask others = b.queryKinds & ~kindBit(EntityKind::Hero);
    if (others != 0 && scan) world.queryRadius(body.position, perception_, others, ps.neighbors);
    else ps.neighbors.clear();
    if ((b.queryKinds & kindBit(EntityKind::Hero)) && heroAlive_) {
        const float hd = len(sub(heroPos_, body.position));
        if (hd <= perception_) {
            const Neighbor hn{heroId_, EntityKind::Hero, hd};
            auto at = std::lower_bound(ps.neighbors.begin(), ps.neighbors.end(), hn, [](const Neighbor& a, const Neighbor& c) {
                return a.distance != c.distance ? a.distance < c.distance : a.id < c.id;
            });
            ps.neighbors.insert(at, hn);
        }
    }
    // Appraise everything in range, keep the kMaxKept most worth-while (ties: the query's distance/id order).
    ps.kept.clear();
    const std::size_t keep = static_cast<std::size_t>(std::min(kMaxKept, b.slots + 4));
    for (const Neighbor& nb : ps.neighbors) {
        if (nb.id == self) continue;
        const std::uint32_t flags = world.flagsAt(nb.id.index);
        const AppraisalValue a = appraise(b.kind, nb.kind, flags, nb.distance, perception_, heroPowered_);
        const float worth = a.interest + std::fabs(a.valence);
        if (worth < b.memory.minWorth()) continue;
        if (ps.kept.size() == keep) {
            const Candidate& last = ps.kept.back();
            if (worth <= last.interest + std::fabs(last.valence)) continue;
            ps.kept.pop_back();
        }
        Candidate c{nb.id, nb.kind, nb.distance, a.interest, a.valence, 0};
        auto at = ps.kept.end();
        while (at != ps.kept.begin()) {
            const Candidate& prev = *(at - 1);
            if (prev.interest + std::fabs(prev.valence) >= worth) break;
            --at;
        }
        ps.kept.insert(at, c);
    }
    // Sight: the gaze cone sees to the perception radius, the periphery only close by; walls, doors and
    // ice block the ray. The hero is also heard anywhere in range.
    ps.offers.clear();
    for (Candidate& c : ps.kept) {
        const Vec2 p = world.positionAt(c.id.index);
        const Vec2 d = sub(p, body.position);
        const bool inCone = c.distance <= kPeripheral * perception_ || dot(normalized(d), body.facing) >= kGazeCosine;
        // Stop the ray just short of the object (the end cell is the object's own, so this only matters
        // for the rare object that overlaps a cell edge).
        const float stop = c.distance > 1e-3f ? std::fmin(0.55f, 0.5f * c.distance) / c.distance : 0.0f;
        const Vec2 end{p.x - d.x * stop, p.y - d.y * stop};
        // The grid knows walls, doors and resting ice exactly; sliding ice is mid-cell and moving, so
        // where some slides near the line of sight, Box2D's ray cast decides.
        c.sight = inCone && gridLineOfSight(world.grid(), body.position, end) &&
                  (!world.slidingBlockNear(body.position, end, c.id.index) ||
                   world.lineOfSight(body.position, end, c.id.index));
        if (c.sight || c.kind == EntityKind::Hero) ps.offers.push_back({toHandle(c.id), c.interest, c.valence});
    }
    b.memory.offer(npc, ps.offers, tick_);
    // Refresh slot records: changed slots take their new object; every offered object updates its
    // position and visibility.
    const SlotMask changed = b.memory.changed(npc);
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.slots);
    for (int s = 0; s < b.slots; ++s) {
        SlotObject& so = b.slot[s0 + static_cast<std::size_t>(s)];
        const ai::Handle h = b.memory.handle(npc, s);
        if ((changed >> s) & 1u) {
            so = SlotObject{};
            if (h != 0) {
                so.id = fromHandle(h);
                if (world.alive(so.id)) {
                    so.kind = world.kindAt(so.id.index);
                    so.radius = world.radiusAt(so.id.index);
                    so.position = world.positionAt(so.id.index);
                    so.seenTick = tick_;
                }
            }
        }
        if (h != 0 && !world.alive(so.id)) {
            b.memory.forget(npc, s);
            so = SlotObject{};
        }
    }
    b.memory.acknowledge(npc);
    SlotMask vis = 0;
    for (const Candidate& c : ps.kept) {
        const int s = b.memory.find(npc, toHandle(c.id));
        if (s < 0) continue;
        SlotObject& so = b.slot[s0 + static_cast<std::size_t>(s)];
        so.position = world.positionAt(c.id.index);
        if (c.sight) {
            vis |= SlotMask{1} << s;
            so.seenTick = tick_;
        } else if (c.kind == EntityKind::Hero) {
            so.seenTick = tick_;  // heard: position known, not in sight
        }
    }
    if (!scan) {
        // Only the hero was looked at: everything else keeps its sighting from the last scan.
        SlotMask heroSlots = 0;
        for (int s = 0; s < b.slots; ++s)
            if (b.memory.handle(npc, s) != 0 && b.slot[s0 + static_cast<std::size_t>(s)].kind == EntityKind::Hero)
                heroSlots |= SlotMask{1} << s;
        vis |= b.visible[static_cast<std::size_t>(npc)] & ~heroSlots & b.memory.occupied(npc);
    }
    b.visible[static_cast<std::size_t>(npc)] = vis;
}

void NpcSystem::updateMasks(const World& world, NpcBrain& b, int npc) {
    NpcBody& body = b.body[static_cast<std::size_t>(npc)];
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.slots);
    const SlotMask occupied = b.memory.occupied(npc);
    // Zeroed two at a time on purpose: `= {}` compiles to `rep stos`, whose start-up alone cost a fifth
    // of this function (perf annotate); the pair loop becomes a few vector stores.
    SlotMask m[kSensorCount + 1];
    for (int s = 0; s < kSensorCount; s += 2) {
        m[s] = 0;
        m[s + 1] = 0;
    }
    const float far = kFarFraction * perception_;
    float nearestDist[kEntityKindCount];
    int nearestSlot[kEntityKindCount];
    for (int k = 0; k < kEntityKindCount; ++k) {
        nearestDist[k] = 1e30f;
        nearestSlot[k] = -1;
    }
    int heroSlot = -1;
    for (SlotMask rest = occupied; rest != 0; rest &= rest - 1) {
        const int s = std::countr_zero(rest);
        SlotObject& so = b.slot[s0 + static_cast<std::size_t>(s)];
        const SlotMask bit = SlotMask{1} << s;
        // Moving things are tracked every tick; treasure and resting blocks stay where they were seen.
        if (so.kind == EntityKind::Hero) {
            if (heroAlive_ && so.id == heroId_ && so.distance <= perception_) so.position = heroPos_;
            heroSlot = s;
        } else if (so.kind == EntityKind::Monster || (so.kind == EntityKind::Block && (shoveWatch_ > 0 || so.sliding))) {
            // Resting blocks only move when shoved: look them up only for a while after a shove.
            if (world.alive(so.id)) {
                so.sliding = (world.flagsAt(so.id.index) & kFlagSliding) ? 1 : 0;
                if (so.kind == EntityKind::Monster || so.sliding) {
                    so.position = world.positionAt(so.id.index);
                    so.velocity = world.velocityAt(so.id.index);
                } else {
                    so.velocity = {0, 0};
                }
            }
        }
        const Vec2 d = sub(so.position, body.position);
        so.distance = len(d);
        switch (so.kind) {
            case EntityKind::Hero: m[kSenseHero] |= bit; break;
            case EntityKind::Monster: m[kSenseMonster] |= bit; break;
            case EntityKind::Treasure: m[kSenseTreasure] |= bit; break;
            case EntityKind::Food: m[kSenseFood] |= bit; break;
            case EntityKind::Key: m[kSenseKey] |= bit; break;
            case EntityKind::Potion: m[kSensePotion] |= bit; break;
            case EntityKind::Block: m[kSenseBlock] |= bit; break;
            case EntityKind::Egg: m[kSenseEgg] |= bit; break;
            case EntityKind::Generator: m[kSenseGenerator] |= bit; break;
            default: break;
        }
        if (so.distance <= kNearDistance) m[kSenseNear] |= bit;
        if (so.distance <= body.radius + so.radius + kTouchSlack) m[kSenseTouching] |= bit;
        if (so.distance >= far) m[kSenseFar] |= bit;
        if (so.sliding) {
            m[kSenseSliding] |= bit;
            if (inSlidingPath(so.position, so.velocity, body.position, body.radius)) m[kSenseInPath] |= bit;
        }
        if (so.distance > 1e-4f && dot(d, body.facing) >= kGazeCosine * so.distance) m[kSenseWatched] |= bit;
        const int k = static_cast<int>(so.kind);
        if (so.distance < nearestDist[k]) {
            nearestDist[k] = so.distance;
            nearestSlot[k] = s;
        }
    }
    for (int k = 0; k < kEntityKindCount; ++k)
        if (nearestSlot[k] >= 0) m[kSenseNearest] |= SlotMask{1} << nearestSlot[k];
    m[kSenseVisible] = b.visible[static_cast<std::size_t>(npc)] & occupied;
    if (heroSlot >= 0) {
        SlotObject& so = b.slot[s0 + static_cast<std::size_t>(heroSlot)];
        const SlotMask bit = SlotMask{1} << heroSlot;
        const float heroDist = heroAlive_ ? len(sub(heroPos_, body.position)) : 1e30f;
        if (heroDist <= perception_) {
            m[kSenseHeard] |= bit;
            so.position = heroPos_;
            so.distance = heroDist;
            so.seenTick = tick_;
        } else if (!(m[kSenseVisible] & bit) &&
                   (tick_ - so.seenTick > kLostTicks || so.distance < 1.0f)) {
            m[kSenseLost] |= bit;
        }
        // A resting block is in the way when it lies between this NPC and the hero, close ahead.
        if (b.sensor[kSenseBlocking] >= 0 && so.distance > 1e-4f) {
            const Vec2 toHero = sub(so.position, body.position);
            for (int s = 0; s < b.slots; ++s) {
                const SlotObject& bo = b.slot[s0 + static_cast<std::size_t>(s)];
                if (!((m[kSenseBlock] >> s) & 1u) || bo.sliding || bo.distance > 1.8f || bo.distance >= so.distance)
                    continue;
                if (dot(sub(bo.position, body.position), toHero) >= 0.7f * bo.distance * so.distance)
                    m[kSenseBlocking] |= SlotMask{1} << s;
            }
        }
    }
    const bool seesHero = heroSlot >= 0 && (((m[kSenseVisible] | m[kSenseHeard]) >> heroSlot) & 1u);
    const bool seesLoot = (m[kSenseVisible] & (m[kSenseTreasure] | m[kSenseKey])) != 0;
    const bool nullary[kSensorCount - kFirstNullary] = {heroPowered_, body.carrying != 0,
                                                        body.health < body.startHealth, seesHero, seesLoot};
    for (int s = kFirstNullary; s < kSensorCount; ++s) m[s] = nullary[s - kFirstNullary] ? ~SlotMask{0} : 0;
    SlotMask* row = b.masks.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.stride);
    const SlotMask all = ai::allSlots(b.slots);
    for (const auto& [s, p] : b.sensorWrites) {
        const SlotMask v = m[s] & all;
        if (row[p] == v) continue;  // most masks do not change from one tick to the next
        row[p] = v;
        b.executor->setMask(npc, p, v);
    }
}

void NpcSystem::think(const World& world) {
    (void)world;
    fanOut([&](int part) { thinkRange(part); });
}

void NpcSystem::thinkRange(int part) {
    for (auto& bp : brains_) {
        if (!bp || bp->live == 0) continue;
        NpcBrain& b = *bp;
        // Parts split on executor blocks, so each one runs its own blocks' rules, then reads them back.
        const auto [first, last] = TaskPool::range(b.capacity, part, pool_->threads(), ai::BatchedExecutor::kBatchBlock);
        if (first >= last) continue;
        b.executor->run(first, last);
        // Unused NPCs' rows get their (meaningless) derived masks too: cheaper than skipping them.
        b.executor->copyMasks(b.derivedLive, b.masks.data(), static_cast<std::size_t>(b.stride), first, last);
        const auto f = static_cast<std::size_t>(first);
        ai::GoalBatch batch;
        batch.npcs = last - first;
        batch.masks = b.masks.data() + f * static_cast<std::size_t>(b.stride);
        batch.maskStride = static_cast<std::size_t>(b.stride);
        batch.lastUsed = b.memory.lastUsedRow(first);
        batch.occupied = b.memory.occupiedRow() + f;  // goals about objects never land on empty slots
        batch.choices = b.choices.data() + f * b.leaf.size();
        b.goals->evaluateBatch(batch, b.partGoals[static_cast<std::size_t>(part)]);
    }
}

void NpcSystem::updateHeroField(const World& world) {
    // Window half side: perception radius plus room to route round a pillar or a room's corner.
    heroField_.update(world, static_cast<int>(std::ceil(perception_)) + 8);
}

Vec2 NpcSystem::routeTo(const World& world, Vec2 from, Vec2 to, bool targetIsHero) {
    // Along the shared hero field around walls; straight when close or when the field has no answer.
    const Vec2 d = sub(to, from);
    if (!targetIsHero || len(d) < 1.2f) return normalized(d);
    const HeroField& f = heroField_;
    const CellPos c = World::cellOf(from);
    if (f.at(c.x, c.y) == HeroField::kUnreachable) return normalized(d);
    const CellPos n = f.downhill(world.grid(), c.x, c.y);
    if (n == c) return normalized(d);
    return normalized(sub(World::cellCenter(n), from));
}

void NpcSystem::steer(World& world, NpcBrain& b, int npc, Vec2 dir) {
    NpcBody& body = b.body[static_cast<std::size_t>(npc)];
    const float speed = world.monsterSpeed(b.kind);
    const Vec2 want{dir.x * speed, dir.y * speed};
    body.steer = {body.velocity.x + (want.x - body.velocity.x) * kSteerGain,
                  body.velocity.y + (want.y - body.velocity.y) * kSteerGain};
    body.steering = 1;  // written to the body at the end of act (nothing reads it before the step)
}

void NpcSystem::act(World& world) {
    // Serial first: the shared hero field (read by every part), then the parts, then in NPC order the
    // steps that draw on the world's one RNG or claim and kill things, exactly as a single pass would.
    claimed_.clear();
    updateHeroField(world);
    fanOut([&](int part) { actRange(world, part); });
    for (auto& bp : brains_) {
        if (!bp || bp->live == 0) continue;
        NpcBrain& b = *bp;
        for (PartScratch& ps : parts_) {
            for (const Deferred& d : ps.deferred)
                if (d.brain == static_cast<int>(b.kind)) finishNpc(world, b, d);
        }
    }
    writeBodies(world);
}

void NpcSystem::writeBodies(World& world) {
    // The steering and turning of every NPC in one tight pass on the calling thread: the writes do not
    // depend on each other, so their cache misses overlap (as the gather in sense does for the reads),
    // and the Box2D bodies stay in the cache of the core that steps the physics (a worker writing them
    // paid a cross-core transfer per body: five times slower, measured).
    for (auto& bp : brains_) {
        if (!bp || bp->live == 0) continue;
        NpcBrain& b = *bp;
        for (int n = 0; n < b.capacity; ++n) {
            NpcBody& body = b.body[static_cast<std::size_t>(n)];
            if (!b.used[static_cast<std::size_t>(n)]) continue;
            if (body.steering) world.setVelocity(b.entity[static_cast<std::size_t>(n)], body.steer);
            if (body.turned) world.setFacing(b.entity[static_cast<std::size_t>(n)], body.facing);
            body.steering = body.turned = 0;
        }
    }
}

void NpcSystem::actRange(World& world, int part) {
    PartScratch& ps = parts_[static_cast<std::size_t>(part)];
    ps.deferred.clear();
    for (auto& bp : brains_) {
        if (!bp || bp->live == 0) continue;
        NpcBrain& b = *bp;
        const auto [first, last] = TaskPool::range(b.capacity, part, pool_->threads());
        for (int n = first; n < last; ++n)
            if (b.used[static_cast<std::size_t>(n)]) actNpc(world, b, n, part, ps);
    }
}

void NpcSystem::actNpc(World& world, NpcBrain& b, int npc, int part, PartScratch& ps) {
    NpcBody& body = b.body[static_cast<std::size_t>(npc)];
    const EntityId self = b.entity[static_cast<std::size_t>(npc)];
    const int nb = static_cast<int>(b.leaf.size());
    const ai::BehaviorChoice* choice = b.choices.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(nb);
    const ai::BrainSpec& spec = b.compiled.spec;

    // Requests: each active behavior asks for its declared resources at |strength| x declared priority.
    // Fleeing and wandering point the gaze where they run (slot -1); the others at their target.
    std::vector<ai::ResourceRequest>& req = ps.requests;  // sized kMaxRequests once: no per-NPC initialization
    int nreq = 0;
    for (int i = 0; i < nb; ++i) {
        if (!choice[i].active()) continue;
        const LeafBehavior lb = b.leaf[static_cast<std::size_t>(i)];
        for (const ai::ResourceRequestDecl& r : spec.behaviors[static_cast<std::size_t>(i)].resources) {
            if (nreq == kMaxRequests) break;
            const bool lookAhead = r.resource == b.gaze && (lb == LeafBehavior::Flee || lb == LeafBehavior::Wander);
            req[static_cast<std::size_t>(nreq++)] = {i, r.resource,
                                                     std::fabs(choice[i].strength) * static_cast<float>(r.priority),
                                                     lookAhead ? -1 : choice[i].slot};
        }
    }
    const int nr = b.arbiter.resources();
    std::span<ai::ResourceGrant> grants(b.grants.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(nr),
                                        static_cast<std::size_t>(nr));
    b.arbiter.arbitrate(npc, std::span<const ai::ResourceRequest>(req.data(), static_cast<std::size_t>(nreq)), grants,
                        b.partArbiter[static_cast<std::size_t>(part)]);

    std::uint32_t heldMask = 0;  // behaviors holding something this tick
    for (int r = 0; r < nr; ++r) {
        const ai::ResourceGrant& g = grants[static_cast<std::size_t>(r)];
        if (g.behavior < 0) continue;
        heldMask |= 1u << g.behavior;
        if (g.slot >= 0) b.memory.touch(npc, g.slot, tick_);
    }
    for (int i = 0; i < nb; ++i)
        if ((heldMask >> i) & 1u) ++ps.ticks[static_cast<std::size_t>(b.kind)][static_cast<std::size_t>(i)];

    auto target = [&](int slot) { return slotTarget(world, b, npc, slot); };

    // Legs.
    bool pushing = false;
    bool reroll = false;
    if (b.legs >= 0 && grants[static_cast<std::size_t>(b.legs)].behavior >= 0) {
        const ai::ResourceGrant& g = grants[static_cast<std::size_t>(b.legs)];
        const LeafBehavior lb = b.leaf[static_cast<std::size_t>(g.behavior)];
        const SlotObject* t = target(g.slot);
        switch (lb) {
            case LeafBehavior::Chase:
                if (t) steer(world, b, npc, routeTo(world, body.position, t->position, t->kind == EntityKind::Hero && t->seenTick == tick_));
                break;
            case LeafBehavior::Attack:
            case LeafBehavior::Pickup:
            case LeafBehavior::LookAt:
                if (t) steer(world, b, npc, routeTo(world, body.position, t->position, false));
                break;
            case LeafBehavior::Push:
                if (t) {
                    steer(world, b, npc, normalized(sub(t->position, body.position)));
                    pushing = true;
                }
                break;
            case LeafBehavior::Flee:
                if (t) {
                    Vec2 away = normalized(sub(body.position, t->position));
                    if (t->kind == EntityKind::Hero) {
                        // Uphill on the hero field: away along corridors, not into the nearest wall.
                        const HeroField& f = heroField_;
                        const CellPos c = World::cellOf(body.position);
                        const CellPos u = f.uphill(world.grid(), c.x, c.y);
                        if (!(u == c)) {
                            const Vec2 up = normalized(sub(World::cellCenter(u), body.position));
                            away = normalized({up.x * 2.0f + away.x, up.y * 2.0f + away.y});
                        }
                    }
                    steer(world, b, npc, away);
                }
                break;
            case LeafBehavior::Avoid:
                if (t) {
                    // Sidestep out of the block's lane, to the side this NPC already is on.
                    const Vec2 u = normalized(t->velocity);
                    const Vec2 r = sub(body.position, t->position);
                    const float side = r.x * u.y - r.y * u.x;
                    const Vec2 perp = side >= 0 ? Vec2{u.y, -u.x} : Vec2{-u.y, u.x};
                    const CellPos c = World::cellOf(body.position);
                    const CellPos next = World::cellOf({body.position.x + perp.x, body.position.y + perp.y});
                    const bool open = world.grid().walkable(next.x, next.y) || next == c;
                    steer(world, b, npc, open ? perp : Vec2{-perp.x, -perp.y});
                }
                break;
            case LeafBehavior::Wander:
                // A new heading draws on the world's RNG, so it waits for the serial pass (finishNpc).
                if (--body.wanderTicks <= 0 || len(body.velocity) < 0.2f * world.monsterSpeed(b.kind)) reroll = true;
                else wander(world, b, npc);
                break;
        }
    } else if (b.legs >= 0) {
        steer(world, b, npc, {0, 0});  // nothing to do: come to rest instead of drifting on
    }

    // Hands (they claim and kill things) and new wander headings (the RNG) run later, in NPC order.
    const bool hands = b.hands >= 0 && grants[static_cast<std::size_t>(b.hands)].behavior >= 0;
    if (hands || reroll) ps.deferred.push_back({static_cast<int>(b.kind), npc, reroll, pushing});
    else if (!pushing) body.pushTicks = 0;

    // Gaze: look at the granted target, else where the body is going.
    Vec2 facing = body.facing;
    if (b.gaze >= 0 && grants[static_cast<std::size_t>(b.gaze)].behavior >= 0 &&
        grants[static_cast<std::size_t>(b.gaze)].slot >= 0) {
        if (const SlotObject* t = target(grants[static_cast<std::size_t>(b.gaze)].slot)) {
            const Vec2 d = normalized(sub(t->position, body.position));
            if (len(d) > 0) facing = d;
        }
    } else if (len(body.velocity) > 0.3f) {
        facing = normalized(body.velocity);
    }
    if (!(facing == body.facing)) {
        body.facing = facing;
        body.turned = 1;  // written with the steering at the end of act
    }
    const bool afraid = b.legs >= 0 && grants[static_cast<std::size_t>(b.legs)].behavior >= 0 &&
                        b.leaf[static_cast<std::size_t>(grants[static_cast<std::size_t>(b.legs)].behavior)] ==
                            LeafBehavior::Flee;
    // The afraid flag is this system's alone (the world never changes it): compare with what was last set.
    if (afraid != (body.afraid != 0)) {
        body.afraid = afraid ? 1 : 0;
        world.setFlags(self, afraid ? kFlagAfraid : 0, afraid ? 0 : kFlagAfraid);
    }
}

const SlotObject* NpcSystem::slotTarget(const World& world, const NpcBrain& b, int npc, int slot) {
    if (slot < 0 || slot >= b.slots) return nullptr;
    const SlotObject& so = b.slot[static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.slots) + static_cast<std::size_t>(slot)];
    return so.id.valid() && world.alive(so.id) ? &so : nullptr;
}

void NpcSystem::wander(World& world, NpcBrain& b, int npc) {
    const NpcBody& body = b.body[static_cast<std::size_t>(npc)];
    const Vec2 dn = normalized({static_cast<float>(kNeighbourDx[body.wanderDir]), static_cast<float>(kNeighbourDy[body.wanderDir])});
    steer(world, b, npc, {dn.x * 0.6f, dn.y * 0.6f});
}

void NpcSystem::finishNpc(World& world, NpcBrain& b, const Deferred& d) {
    const int npc = d.npc;
    NpcBody& body = b.body[static_cast<std::size_t>(npc)];
    if (d.reroll) {
        body.wanderDir = static_cast<std::uint8_t>(world.rng().below(8));
        body.wanderTicks = 60 + static_cast<std::int32_t>(world.rng().below(90));
        wander(world, b, npc);
    }
    // Hands: take loot within reach, or keep breaking the block being pushed.
    bool pushing = d.pushing;
    const auto nr = static_cast<std::size_t>(b.arbiter.resources());
    const ai::ResourceGrant* grants = b.grants.data() + static_cast<std::size_t>(npc) * nr;
    if (b.hands >= 0 && grants[b.hands].behavior >= 0) {
        const ai::ResourceGrant& g = grants[b.hands];
        const LeafBehavior lb = b.leaf[static_cast<std::size_t>(g.behavior)];
        const SlotObject* t = slotTarget(world, b, npc, g.slot);
        const bool reach = t && t->distance <= body.radius + t->radius + kTouchSlack + 0.1f;
        if (lb == LeafBehavior::Pickup && reach && !body.carrying &&
            std::find(claimed_.begin(), claimed_.end(), t->id.index) == claimed_.end()) {
            claimed_.push_back(t->id.index);
            world.requestKill(t->id);
            world.setFlags(b.entity[static_cast<std::size_t>(npc)], kFlagCarrying, 0);
            body.carrying = 1;
            ++lootStolen_;
        } else if (lb == LeafBehavior::Push && reach) {
            if (body.pushTarget != t->id.index) {
                body.pushTarget = t->id.index;
                body.pushTicks = 0;
            }
            if (++body.pushTicks >= kBreakTicks) {
                world.requestKill(t->id);
                body.pushTicks = 0;
                body.pushTarget = 0xffffffffu;
                ++blocksBroken_;
            }
            pushing = true;
        }
    }
    if (!pushing) body.pushTicks = 0;
}

void NpcSystem::hashInto(Hasher& h) const {
    for (const auto& bp : brains_) {
        if (!bp) continue;
        const NpcBrain& b = *bp;
        h.u32(static_cast<std::uint32_t>(b.live));
        for (int n = 0; n < b.capacity; ++n) {
            if (!b.used[static_cast<std::size_t>(n)]) continue;
            const NpcBody& body = b.body[static_cast<std::size_t>(n)];
            h.u32(b.entity[static_cast<std::size_t>(n)].index);
            h.u64(b.visible[static_cast<std::size_t>(n)]);
            h.u32(static_cast<std::uint32_t>(body.carrying) | static_cast<std::uint32_t>(body.wanderDir) << 8);
            h.i32(body.wanderTicks);
            h.i32(body.pushTicks);
            const ai::Handle* hr = b.memory.handleRow(n);
            const ai::Tick* lu = b.memory.lastUsedRow(n);
            for (int s = 0; s < b.slots; ++s) {
                h.u64(hr[s]);
                h.u32(lu[s]);
            }
            for (int r = 0; r < b.arbiter.resources(); ++r) h.i32(b.arbiter.holder(n, r));
        }
    }
    h.i32(blocksPushed_);
    h.i32(shoveWatch_);
    h.i32(lootStolen_);
    h.i32(blocksBroken_);
}

std::vector<std::pair<std::string, std::uint64_t>> NpcSystem::behaviorTicks() const {
    std::vector<std::pair<std::string, std::uint64_t>> out;
    for (const auto& bp : brains_) {
        if (!bp) continue;
        for (std::size_t i = 0; i < bp->leaf.size(); ++i) {
            const std::string name = bp->compiled.spec.behaviors[i].name;
            auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == name; });
            std::uint64_t n = 0;  // each part counts its own NPCs (no shared counter across cores)
            for (const PartScratch& ps : parts_) n += ps.ticks[static_cast<std::size_t>(bp->kind)][i];
            if (it == out.end()) out.emplace_back(name, n);
            else it->second += n;
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

struct Dump {
    ai::NpcView view;
    ai::NameTable names;
    ai::FloatFunctions functions;
};

// Goal strengths are recomputed for this one NPC (evaluateBatch keeps only the chosen targets).
bool makeDump(const NpcBrain& b, int npc, std::uint32_t tick, Dump& d) {
    const ai::BrainSpec& spec = b.compiled.spec;
    for (const ai::PredicateInfo& p : spec.predicates) d.names.predicates.push_back(p.name);
    for (const ai::BehaviorDecl& bd : spec.behaviors) d.names.behaviors.push_back(bd.name);
    d.names.resources = spec.resources;
    d.names.functions = b.functionNames;
    d.functions = ai::FloatFunctions(npc + 1, b.slots, b.functionCount, 0.0f);
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.slots);
    for (int f = 0; f < b.functionCount; ++f)
        for (int s = 0; s < b.slots; ++s) {
            const std::string& fn = b.functionNames[static_cast<std::size_t>(f)];
            float v = 0;
            if (b.memory.handle(npc, s) != 0) {
                if (fn == "distance") v = b.slot[s0 + static_cast<std::size_t>(s)].distance;
                else if (fn == "interest") v = b.memory.interest(npc, s);
                else v = b.memory.valence(npc, s);
            }
            d.functions.set(npc, f, s, v);
        }
    const SlotMask* row = b.masks.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(b.stride);
    b.goals->evaluate(row, nullptr, nullptr, b.scratch, b.memory.occupied(npc));
    d.view.npc = npc;
    d.view.tick = tick;
    d.view.memory = &b.memory;
    d.view.masks = std::span<const SlotMask>(row, static_cast<std::size_t>(b.stride - 1));
    d.view.goals = &*b.goals;
    d.view.scratch = &b.scratch;
    const auto nr = static_cast<std::size_t>(b.arbiter.resources());
    d.view.grants = std::span<const ai::ResourceGrant>(b.grants.data() + static_cast<std::size_t>(npc) * nr, nr);
    d.view.arbiter = &b.arbiter;
    d.view.functions = b.functionCount > 0 ? &d.functions : nullptr;
    return true;
}

}  // namespace

std::string NpcSystem::traceJson(const World& world, std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r || !world.aliveAt(entityIndex) || world.idAt(entityIndex).generation != r->generation) return {};
    const NpcBrain& b = *brains_[static_cast<std::size_t>(r->brain)];
    Dump d;
    makeDump(b, r->npc, tick_, d);
    const NpcBody& body = b.body[static_cast<std::size_t>(r->npc)];
    char head[256];
    std::snprintf(head, sizeof head, "{\"entity\":%u,\"kind\":\"%s\",\"position\":[%.9g,%.9g],\"carrying\":%s,\"mind\":",
                  entityIndex, monsterKindName(b.kind), static_cast<double>(body.position.x),
                  static_cast<double>(body.position.y), body.carrying ? "true" : "false");
    return std::string(head) + ai::dumpJson(d.view, d.names) + "}";
}

std::string NpcSystem::traceText(const World& world, std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r || !world.aliveAt(entityIndex) || world.idAt(entityIndex).generation != r->generation) return {};
    const NpcBrain& b = *brains_[static_cast<std::size_t>(r->brain)];
    Dump d;
    makeDump(b, r->npc, tick_, d);
    return std::string(monsterKindName(b.kind)) + " #" + std::to_string(entityIndex) + "\n" + ai::dumpText(d.view, d.names);
}

std::string NpcSystem::activeBehavior(std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r) return {};
    const NpcBrain& b = *brains_[static_cast<std::size_t>(r->brain)];
    const auto nr = static_cast<std::size_t>(b.arbiter.resources());
    const ai::ResourceGrant* g = b.grants.data() + static_cast<std::size_t>(r->npc) * nr;
    for (int res : {b.legs, b.hands, b.gaze})
        if (res >= 0 && g[res].behavior >= 0) return b.compiled.spec.behaviors[static_cast<std::size_t>(g[res].behavior)].name;
    return {};
}

std::vector<EntityId> NpcSystem::memoryOf(const World& world, std::uint32_t entityIndex) const {
    std::vector<EntityId> out;
    const Ref* r = ref(entityIndex);
    if (!r) return out;
    const NpcBrain& b = *brains_[static_cast<std::size_t>(r->brain)];
    for (int s = 0; s < b.slots; ++s) {
        const ai::Handle h = b.memory.handle(r->npc, s);
        if (h != 0 && world.alive(fromHandle(h))) out.push_back(fromHandle(h));
    }
    return out;
}

std::pair<int, int> NpcSystem::memoryUse(std::uint32_t entityIndex) const {
    const Ref* r = ref(entityIndex);
    if (!r) return {0, 0};
    const NpcBrain& b = *brains_[static_cast<std::size_t>(r->brain)];
    return {b.slots, std::popcount(b.memory.occupied(r->npc))};
}

std::vector<Diagnostic> installNpcBrains(World& world, const std::vector<BrainSource>& brains, const NpcOptions& options) {
    auto sys = std::make_unique<NpcSystem>(world, options);
    std::vector<Diagnostic> diags;
    for (const BrainSource& src : brains) {
        auto d = sys->addBrain(world, src);
        diags.insert(diags.end(), d.begin(), d.end());
    }
    if (hasErrors(diags)) return diags;
    world.setMonsterController(std::move(sys));
    return diags;
}

std::vector<Diagnostic> installLevelBrains(World& world, const NpcOptions& options) {
    BrainFiles files = loadBrainFiles(world.level());
    if (!files.ok()) return files.diagnostics;
    auto d = installNpcBrains(world, files.brains, options);
    files.diagnostics.insert(files.diagnostics.end(), d.begin(), d.end());
    return files.diagnostics;
}

const NpcSystem* npcSystemOf(const World& world) {
    return dynamic_cast<const NpcSystem*>(&world.monsterController());
}

}  // namespace deixis::game
