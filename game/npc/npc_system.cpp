// The NPC system's population: installing brains, adopting and releasing monsters, the think phase, the hash.
#include "npc/npc_system.hpp"

#include <algorithm>

#include "npc_handles.hpp"

namespace deixis::game {

using ai::SlotMask;

NpcSystem::NpcSystem(const World& world, std::shared_ptr<const BrainSet> brains, NpcOptions options)
    : options_(options), brains_(std::move(brains)) {
    options_.senseInterval = std::clamp(options_.senseInterval, 1, 64);
    options_.scanInterval = std::clamp(options_.scanInterval, 1, 1024);
    options_.threads = std::clamp(options_.threads, 1, 16);
    options_.minParallelNpcs = std::max(options_.minParallelNpcs, 0);
    options_.scanInterval = (options_.scanInterval + options_.senseInterval - 1) / options_.senseInterval * options_.senseInterval;
    perception_ = world.params().perceptionRadius;
    coop_ = world.players() > 1;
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
    if (brains_)
        for (const auto& def : brains_->kinds)
            if (def) install(def);
    track(world);  // the level's own monsters, reported as the world's tick-0 events: they start at the first sense
}

NpcSystem::~NpcSystem() = default;

void NpcSystem::install(std::shared_ptr<const NpcBrainDef> def) {
    auto p = std::make_unique<NpcPopulation>();
    const NpcBrainDef& d = *def;
    p->def = std::move(def);
    p->slots = d.slots;
    p->stride = d.predicateCount();
    const ai::GoalNetwork& goals = *d.brain.goals;
    p->scratch = goals.makeScratch();
    for (std::size_t part = 0; part < parts_.size(); ++part) {
        ai::GoalScratch g = goals.makeScratch();
        for (auto* v : {&g.nodeStrength, &g.behaviorStrength}) padTail(*v);
        for (auto* v : {&g.nodeActive, &g.behaviorActive, &g.maskRow}) padTail(*v);
        p->partGoals.push_back(std::move(g));
    }
    ai::ArbiterDef ad;
    ad.behaviors = d.behaviorCount();
    for (int r = 0; r < static_cast<int>(d.brain.spec.resources.size()); ++r)
        ad.resources.push_back({d.brain.spec.resources[static_cast<std::size_t>(r)], r == d.gaze ? 4 : 1});
    p->arbiter = ai::ArbiterPool(ad);
    ai::WorkingMemoryDef wd;
    wd.slots = p->slots;
    wd.minWorth = 0.1f;
    p->memory = ai::WorkingMemoryPool(wd);
    for (std::size_t part = 0; part < parts_.size(); ++part) {
        ai::ArbiterPool::Scratch a = p->arbiter.makeScratch();
        padTail(a.priority);
        padTail(a.slot);
        p->partArbiter.push_back(std::move(a));
    }
    kinds_[static_cast<std::size_t>(d.kind)] = std::move(p);
}

void NpcSystem::grow(NpcPopulation& p, int capacity) {
    // Only when monsters outnumber every NPC index so far (a spawn): capacity doubles, so it is rare.
    const NpcBrainDef& d = p.brain();
    const int old = p.capacity;
    p.capacity = capacity;
    const auto n = static_cast<std::size_t>(capacity);
    const auto slots = static_cast<std::size_t>(p.slots);
    p.executor = std::make_unique<ai::BatchedExecutor>(d.brain.program, capacity, p.slots);
    p.sensors = p.executor->writer();
    p.memory.resize(capacity);
    p.arbiter.resize(capacity);
    p.entity.resize(n);
    p.used.resize(n, 0);
    p.masks.resize(n * static_cast<std::size_t>(p.stride), 0);
    p.functions = ai::FloatFunctions(capacity, p.slots, d.functionCount());  // rewritten every tick by sense
    p.choices.resize(n * static_cast<std::size_t>(d.behaviorCount()));
    p.grants.resize(n * static_cast<std::size_t>(p.arbiter.resources()));
    p.body.resize(n);
    p.visible.resize(n, 0);
    p.slot.resize(n * slots);
    // The new executor starts from zero masks; sensing only writes masks that change, so copy them over.
    for (int k = 0; k < old; ++k)
        if (p.used[static_cast<std::size_t>(k)])
            for (int pr : d.sensorsUsed)
                p.executor->setMask(k, pr, p.masks[static_cast<std::size_t>(k) * static_cast<std::size_t>(p.stride) + static_cast<std::size_t>(pr)]);
    for (int i = capacity - 1; i >= old; --i) p.freeList.push_back(i);
}

int NpcSystem::allocate(NpcPopulation& p, EntityId id, const World& world) {
    if (p.freeList.empty()) grow(p, std::max(64, p.capacity * 2));
    const int npc = p.freeList.back();
    p.freeList.pop_back();
    p.used[static_cast<std::size_t>(npc)] = 1;
    p.entity[static_cast<std::size_t>(npc)] = id;
    p.memory.clear(npc);
    p.memory.acknowledge(npc);
    p.arbiter.reset(npc);
    NpcBody body;
    body.position = world.positionAt(id.index);
    body.radius = world.radiusAt(id.index);
    body.startHealth = world.healthAt(id.index);
    body.health = body.startHealth;
    body.wanderDir = static_cast<std::uint8_t>((id.index * 5u + tick_) % 8u);
    p.body[static_cast<std::size_t>(npc)] = body;
    p.visible[static_cast<std::size_t>(npc)] = 0;
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.slots);
    for (int s = 0; s < p.slots; ++s) p.slot[s0 + static_cast<std::size_t>(s)] = SlotObject{};
    ++p.live;
    return npc;
}

void NpcSystem::release(NpcPopulation& p, int n) {
    p.used[static_cast<std::size_t>(n)] = 0;
    p.memory.clear(n);
    p.memory.acknowledge(n);
    p.visible[static_cast<std::size_t>(n)] = 0;
    std::fill_n(p.masks.begin() + static_cast<std::ptrdiff_t>(n) * p.stride, p.stride, SlotMask{0});
    for (int pr : p.brain().sensorsUsed) p.sensors.set(n, pr, 0);
    p.freeList.push_back(n);
    --p.live;
}

void NpcSystem::replaceBrain(std::shared_ptr<const NpcBrainDef> def) {
    const auto k = static_cast<std::size_t>(def->kind);
    std::unique_ptr<NpcPopulation> old = std::move(kinds_[k]);
    if (old) {
        // Keep the old brain's behavior totals under their names (its indices mean nothing to the new one).
        const NpcBrainDef& d = old->brain();
        for (int i = 0; i < d.behaviorCount(); ++i) {
            std::uint64_t n = 0;
            for (PartScratch& ps : parts_) {
                n += ps.ticks[k][static_cast<std::size_t>(i)];
                ps.ticks[k][static_cast<std::size_t>(i)] = 0;
            }
            retiredTicks_.emplace_back(d.brain.spec.behaviors[static_cast<std::size_t>(i)].name, n);
        }
    }
    install(std::move(def));
    if (!old || old->capacity == 0) return;
    // The same NPC indices for the same monsters (refs_ stay valid), the same memory and bodies.
    NpcPopulation& p = *kinds_[k];
    grow(p, old->capacity);
    p.freeList = std::move(old->freeList);
    p.entity = std::move(old->entity);
    p.used = std::move(old->used);
    p.body = std::move(old->body);
    p.visible = std::move(old->visible);
    p.slot = std::move(old->slot);
    p.memory = std::move(old->memory);
    p.live = old->live;
}

const NpcSystem::Ref* NpcSystem::ref(std::uint32_t entityIndex) const {
    if (entityIndex >= refs_.size()) return nullptr;
    const Ref& r = refs_[entityIndex];
    return r.kind >= 0 ? &r : nullptr;
}

void NpcSystem::track(const World& world) {
    // Noted now, applied at the next sense: a monster's mind starts with its first sense and ends at the
    // sense after its death, so the state hashed at the end of a tick is the one the tick thought with.
    for (const WorldEvent& e : world.events()) {
        if (e.kind == EventKind::BlockPushed) ++shovesNoted_;
        if (e.kind == EventKind::DamageDealt && e.cause == Cause::Melee && e.by.valid()) noteBlow(e.by, e.subject);
        if (e.subjectKind != EntityKind::Monster) continue;
        if (e.kind == EventKind::DamageDealt && e.byKind == EntityKind::Hero) {
            // Who hurt it, for hurt_by/1 and co-op appraisal (a bolt is credited to its shooter).
            const Ref* r = ref(e.subject.index);
            if (r && r->generation == e.subject.generation)
                kinds_[static_cast<std::size_t>(r->kind)]->body[static_cast<std::size_t>(r->npc)].hurtBy = e.by;
        }
        if (e.kind == EventKind::Died) {
            const Ref* r = ref(e.subject.index);
            if (r && r->generation == e.subject.generation) departures_.push_back({r->kind, r->npc});
        } else if (e.kind == EventKind::Spawned && kinds_[static_cast<std::size_t>(e.subjectMonster)]) {
            arrivals_.push_back(e.subject);
        }
    }
}

void NpcSystem::noteBlow(EntityId monster, EntityId target) {
    const Ref* r = ref(monster.index);
    if (!r || r->generation != monster.generation) return;
    kinds_[static_cast<std::size_t>(r->kind)]->body[static_cast<std::size_t>(r->npc)].struck = target;
}

void NpcSystem::applyPopulation(const World& world) {
    // Departures first, in (kind, NPC) order, so their indices are free for arrivals of the same tick;
    // then arrivals in id order. Which NPC index a monster gets is hashed: the order is part of the contract.
    std::sort(departures_.begin(), departures_.end());
    for (const Departure& d : departures_) {
        NpcPopulation& p = *kinds_[static_cast<std::size_t>(d.kind)];
        refs_[p.entity[static_cast<std::size_t>(d.npc)].index] = Ref{};
        release(p, d.npc);
    }
    departures_.clear();
    std::sort(arrivals_.begin(), arrivals_.end());
    for (const EntityId id : arrivals_) {
        if (!world.alive(id)) continue;  // born and killed in the same tick: it never thought
        if (id.index >= refs_.size()) refs_.resize(std::max<std::size_t>(id.index + 1, refs_.size() * 2));
        const auto kind = static_cast<std::size_t>(world.monsterKindAt(id.index));
        Ref& r = refs_[id.index];
        r.kind = static_cast<std::int8_t>(kind);
        r.npc = allocate(*kinds_[kind], id, world);
        r.generation = id.generation;
    }
    arrivals_.clear();
}

void NpcSystem::fanOut(const World& world, const std::function<void(int)>& job) {
    // Waking the workers costs tens of microseconds a phase: below a few hundred NPCs that is more than
    // the work, so the parts then run one after another here (the same parts, so the same results).
    const World::Lock lock(world);
    int live = 0;
    for (const auto& p : kinds_)
        if (p) live += p->live;
    if (live >= options_.minParallelNpcs) {
        pool_->run(job);
        return;
    }
    for (int part = 0; part < pool_->threads(); ++part) job(part);
}

TaskPool* NpcSystem::pool() const {
    int live = 0;
    for (const auto& p : kinds_)
        if (p) live += p->live;
    return pool_->threads() > 1 && live >= options_.minParallelNpcs ? pool_.get() : nullptr;
}

void NpcSystem::think(const World& world) {
    fanOut(world, [&](int part) { thinkRange(part); });
}

void NpcSystem::thinkRange(int part) {
    for (auto& pp : kinds_) {
        if (!pp || pp->live == 0) continue;
        NpcPopulation& p = *pp;
        // Parts split on executor blocks, so each one runs its own blocks' rules, then their goals.
        const auto [first, last] = TaskPool::range(p.capacity, part, pool_->threads(), ai::BatchedExecutor::kBatchBlock);
        if (first >= last) continue;
        p.executor->run(first, last);
        if (p.executor->laneBytes() == 1) {
            // Up to 8 slots the goals read the closure where the executor left it, a block at a time.
            for (int b = first; b < last; b += ai::BatchedExecutor::kBatchBlock) thinkBlock(p, part, b, std::min(last, b + ai::BatchedExecutor::kBatchBlock));
        } else {
            // Wider masks: an NPC-major copy of the derived masks first (unused NPCs' rows too: cheaper).
            p.executor->copyMasks(p.brain().derivedLive, p.masks.data(), static_cast<std::size_t>(p.stride), first, last);
            thinkBlock(p, part, first, last);
        }
    }
}

void NpcSystem::thinkBlock(NpcPopulation& p, int part, int first, int last) {
    const NpcBrainDef& d = p.brain();
    const auto f = static_cast<std::size_t>(first);
    ai::GoalBatch batch;
    batch.npcs = last - first;
    if (p.executor->laneBytes() == 1) {
        batch.byteMasks = p.executor->byteLanes(first / ai::BatchedExecutor::kBatchBlock);
        batch.byteMaskStride = ai::BatchedExecutor::kBatchBlock;
    } else {
        batch.masks = p.masks.data() + f * static_cast<std::size_t>(p.stride);
        batch.maskStride = static_cast<std::size_t>(p.stride);
    }
    batch.lastUsed = p.memory.lastUsedRow(first);
    batch.occupied = p.memory.occupiedRow() + f;  // goals about objects never land on empty slots
    if (d.functionCount() > 0) batch.functions = p.functions.row(first);
    batch.choices = p.choices.data() + f * static_cast<std::size_t>(d.behaviorCount());
    d.brain.goals->evaluateBatch(batch, p.partGoals[static_cast<std::size_t>(part)]);
}

template <typename H>
void NpcSystem::hashNpc(H& into, const NpcPopulation& p, int n) const {
    // On a local copy: the rows read below are words like the hasher's state, so through the reference
    // every step would store and reload it (a store-to-load round trip per word on the chain).
    H h = into;
    const NpcBody& body = p.body[static_cast<std::size_t>(n)];
    h.u32(p.entity[static_cast<std::size_t>(n)].index);
    h.u64(p.visible[static_cast<std::size_t>(n)]);
    h.u32(static_cast<std::uint32_t>(body.carrying) | static_cast<std::uint32_t>(body.wanderDir) << 8);
    h.i32(body.wanderTicks);
    h.i32(body.pushTicks);
    h.u32(body.struck.index);
    // Read only in co-op appraisal and by hurt_by/1: other runs keep their hashes.
    if (coop_ || p.brain().sensor[kSenseHurtBy] >= 0) h.u32(body.hurtBy.index);
    const ai::Handle* hr = p.memory.handleRow(n);
    const ai::Tick* lu = p.memory.lastUsedRow(n);
    for (int s = 0; s < p.slots; ++s) {
        h.u64(hr[s]);
        h.u32(lu[s]);
    }
    for (int r = 0; r < p.arbiter.resources(); ++r) h.i32(p.arbiter.holder(n, r));
    into = h;
}

void NpcSystem::hashInto(Hasher& h) const {
    // A chain through every record costs its length in dependent multiplies (about 1 ms at 20,000
    // NPCs, a quarter of the tick, on one core whatever the thread count). PerNpc hashes each record
    // on its own, every kind's in one run of the pool, and chains only the words: the same value for
    // any number of threads.
    if (options_.mindHash == MindHash::PerNpc) {
        std::size_t total = 0;
        for (const auto& pp : kinds_)
            if (pp) total += static_cast<std::size_t>(pp->capacity);
        mindWords_.resize(total);
        auto words = [&](int part, int parts) {
            std::size_t base = 0;
            for (const auto& pp : kinds_) {
                if (!pp) continue;
                const NpcPopulation& p = *pp;
                const auto [begin, end] = TaskPool::range(p.capacity, part, parts, 8);
                for (int n = begin; n < end; ++n) {
                    if (!p.used[static_cast<std::size_t>(n)]) continue;
                    LaneHasher e;
                    hashNpc(e, p, n);
                    mindWords_[base + static_cast<std::size_t>(n)] = e.value();
                }
                base += static_cast<std::size_t>(p.capacity);
            }
        };
        if (TaskPool* const pool = this->pool()) pool->run([&](int part) { words(part, pool->threads()); });
        else words(0, 1);
    }
    std::size_t base = 0;
    for (const auto& pp : kinds_) {
        if (!pp) continue;
        const NpcPopulation& p = *pp;
        h.u32(static_cast<std::uint32_t>(p.live));
        for (int n = 0; n < p.capacity; ++n) {
            if (!p.used[static_cast<std::size_t>(n)]) continue;
            if (options_.mindHash == MindHash::PerNpc) h.u64(mindWords_[base + static_cast<std::size_t>(n)]);
            else hashNpc(h, p, n);
        }
        base += static_cast<std::size_t>(p.capacity);
    }
    h.i32(shovesHeard_);
    h.i32(shoveWatch_);
    h.i32(shovesNoted_);
}

}  // namespace deixis::game
