// GoalNetwork per NPC: strength propagation, targets, and evaluateBatch beyond 8 slots (build: goals_build.cpp).
#include "deixis/ai/goals.hpp"

#include "goals_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace deixis::ai {

int GoalNetwork::node(int predicate) const {
    if (predicate < 0 || predicate >= predicateCount_) return -1;
    return predicateNode_[static_cast<std::size_t>(predicate)];
}

int GoalNetwork::behaviorOf(int predicate) const {
    const int n = node(predicate);
    return n < 0 ? -1 : nodes_[static_cast<std::size_t>(n)].behavior;
}

GoalScratch GoalNetwork::makeScratch() const {
    GoalScratch s;
    s.nodeStrength.assign(nodes_.size() * static_cast<std::size_t>(slots_), 0.0f);
    s.behaviorStrength.assign(static_cast<std::size_t>(behaviorCount_) * static_cast<std::size_t>(slots_), 0.0f);
    s.nodeActive.assign(nodes_.size(), 0);
    s.behaviorActive.assign(static_cast<std::size_t>(behaviorCount_), 0);
    s.maskRow.assign(static_cast<std::size_t>(predicateCount_), 0);
    if (slots_ <= 8) {
        s.lanes.assign(detail::laneFloats(lanes_, behaviorCount_), 0.0f);
        s.laneNpcs.assign(static_cast<std::size_t>(lanes_.rows + behaviorCount_), 0);
        s.laneConstant.assign(static_cast<std::size_t>(lanes_.rows), 0);
        s.laneBytes.assign(detail::laneByteCount(lanes_, predicateCount_), 0);
        s.laneChoices.assign(static_cast<std::size_t>(kGoalLaneBlock) * static_cast<std::size_t>(behaviorCount_), BehaviorChoice{});
        s.laneList.assign(static_cast<std::size_t>(kGoalLaneBlock) * static_cast<std::size_t>(behaviorCount_), ActiveChoice{});
        s.laneListCount.assign(static_cast<std::size_t>(kGoalLaneBlock), 0);
    }
    return s;
}

namespace {

// Zero the slots the previous call wrote, restoring "0 outside the active mask" cheaply.
void clearActive(float* values, SlotMask* active, std::size_t rows, int slots) {
    for (std::size_t r = 0; r < rows; ++r) {
        for (SlotMask m = active[r]; m != 0; m &= m - 1)
            values[r * static_cast<std::size_t>(slots) + static_cast<std::size_t>(std::countr_zero(m))] = 0.0f;
        active[r] = 0;
    }
}

// target[i] += sign * s[i] for the slots in m. At 8 slots branch-free: the lanes outside m get + 0.0f (an AND
// with the lane table, not a multiply by 0, which would turn an overflowed inf into NaN there), which
// changes no nonzero value, and a zero is never a choice: both forms agree bit for bit with evaluateBatch.
template <int S>
inline void addMasked(float* target, const float* s, SlotMask m, float sign, int slots) {
    if constexpr (S == 8) {
        // Through local copies, so the compiler need not prove target and s distinct (they are: no
        // node feeds itself) and emits vector code.
        const std::uint32_t* lane = detail::kLaneMasks.lanes[m & 0xffu];
        float t[8];
        std::uint32_t v[8];
        std::copy(target, target + 8, t);
        for (int i = 0; i < 8; ++i) {
            const float x = s[i] * sign;
            std::memcpy(&v[i], &x, sizeof x);
            v[i] &= lane[i];
        }
        for (int i = 0; i < 8; ++i) {
            float x;
            std::memcpy(&x, &v[i], sizeof x);
            t[i] += x;
        }
        std::copy(t, t + 8, target);
    } else {
        (void)slots;
        for (; m != 0; m &= m - 1) {
            const int i = std::countr_zero(m);
            target[i] += s[i] * sign;
        }
    }
}

// Slots of a strength row that are > 0 and < 0 (only `active` ones can be nonzero).
template <int S>
inline void signs(const float* s, SlotMask active, SlotMask& positive, SlotMask& negative) {
    positive = 0;
    negative = 0;
    if constexpr (S == 8) {
        for (int i = 0; i < 8; ++i) {
            positive |= static_cast<SlotMask>(s[i] > 0.0f) << i;
            negative |= static_cast<SlotMask>(s[i] < 0.0f) << i;
        }
    } else {
        for (; active != 0; active &= active - 1) {
            const int i = std::countr_zero(active);
            positive |= static_cast<SlotMask>(s[i] > 0.0f) << i;
            negative |= static_cast<SlotMask>(s[i] < 0.0f) << i;
        }
    }
}

// Non-finite inputs (an "infinite" distance function, a NaN from the host) would poison a whole row
// through inf * 0; they count as no goal at all.
inline float finiteOrZero(float v) { return std::isfinite(v) ? v : 0.0f; }

}  // namespace

void GoalNetwork::propagate(const SlotMask* masks, const float* hostGoals, const float* functions,
                            SlotMask occupied, GoalScratch& scratch) const {
    if (slots_ == 8)
        propagateFor<8>(masks, hostGoals, functions, occupied, scratch);
    else
        propagateFor<0>(masks, hostGoals, functions, occupied, scratch);
}

template <int S>
void GoalNetwork::propagateFor(const SlotMask* masks, const float* hostGoals, const float* functions,
                               SlotMask occupied, GoalScratch& scratch) const {
    const int slots = S > 0 ? S : slots_;
    const SlotMask universe = allSlots(slots) & occupied;  // asserted goals land only on held objects
    float* ns = scratch.nodeStrength.data();
    float* bs = scratch.behaviorStrength.data();
    SlotMask* nodeActive = scratch.nodeActive.data();
    SlotMask* behaviorActive = scratch.behaviorActive.data();
    clearActive(ns, nodeActive, nodes_.size(), slots);
    clearActive(bs, behaviorActive, static_cast<std::size_t>(behaviorCount_), slots);

    if (hostGoals != nullptr) {
        for (std::size_t n = 0; n < nodes_.size(); ++n) {
            const float* in = hostGoals + n * static_cast<std::size_t>(slots);
            float* s = ns + n * static_cast<std::size_t>(slots);
            SlotMask active = 0;
            for (int i = 0; i < slots; ++i) {
                s[i] = finiteOrZero(in[i]);
                active |= static_cast<SlotMask>(s[i] != 0.0f) << i;
            }
            nodeActive[n] = active;
        }
    }

    // Brain-asserted goals, in declaration order (fixed summation order).
    for (const Assertion& a : assertions_) {
        SlotMask when = masks[a.whenPredicate];
        if (a.whenNegated) when = ~when;
        if (a.self) when = (when & (a.nullaryWhen ? allSlots(slots) : universe)) != 0 ? SlotMask{1} : 0;
        else when &= universe;
        nodeActive[a.node] |= when;
        float* target = ns + static_cast<std::ptrdiff_t>(a.node) * slots;
        const float* scale = (a.scaleFunction >= 0 && functions != nullptr)
                                 ? functions + static_cast<std::ptrdiff_t>(a.scaleFunction) * slots
                                 : nullptr;
        for (; when != 0; when &= when - 1) {
            const int i = std::countr_zero(when);
            target[i] += scale != nullptr ? finiteOrZero(a.strength * scale[i]) : a.strength;
        }
    }

    // Parents before preconditions: a node's strength is complete (all contributions summed) when visited.
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
        if (nodeActive[n] == 0) continue;
        const Node& node = nodes_[n];
        const float* s = ns + static_cast<std::ptrdiff_t>(n) * slots;
        SlotMask positive;
        SlotMask negative;
        signs<S>(s, nodeActive[n], positive, negative);
        const SlotMask holds = masks[node.predicate];
        SlotMask pending = positive & ~holds;        // want P, P false: walk the preconditions
        const SlotMask undo = negative & holds;      // want not-P, P true: the behavior undoes it
        for (int k = 0; k < node.preCount && pending != 0; ++k) {
            const std::size_t pk = static_cast<std::size_t>(node.firstPre + k);
            const SlotMask q = masks[prePredicate_[pk]];
            const bool negated = preNegated_[pk] != 0;
            const SlotMask unsatisfied = negated ? q : ~q;
            const SlotMask give = pending & unsatisfied;
            pending &= ~unsatisfied;
            const int child = preNode_[pk];
            nodeActive[child] |= give;
            addMasked<S>(ns + static_cast<std::ptrdiff_t>(child) * slots, s, give, negated ? -1.0f : 1.0f, slots);
        }
        if (node.behavior < 0) continue;
        const SlotMask fire = pending | undo;
        behaviorActive[node.behavior] |= fire;
        addMasked<S>(bs + static_cast<std::ptrdiff_t>(node.behavior) * slots, s, fire, 1.0f, slots);
    }
}

void GoalNetwork::evaluate(const SlotMask* masks, const float* hostGoals, const float* functions,
                           GoalScratch& scratch, SlotMask occupied) const {
    propagate(masks, hostGoals, functions, occupied, scratch);
}

std::span<const float> GoalNetwork::strength(const GoalScratch& scratch, int predicate) const {
    const int n = node(predicate);
    if (n < 0) return {};
    return {scratch.nodeStrength.data() + static_cast<std::ptrdiff_t>(n) * slots_, static_cast<std::size_t>(slots_)};
}

std::span<const float> GoalNetwork::behaviorStrength(const GoalScratch& scratch, int behavior) const {
    if (behavior < 0 || behavior >= behaviorCount_) return {};
    return {scratch.behaviorStrength.data() + static_cast<std::ptrdiff_t>(behavior) * slots_,
            static_cast<std::size_t>(slots_)};
}

namespace {

// Only slots in `active` can be nonzero. Scanning them in ascending order with strict comparisons makes
// ties go to the more recent slot, then to the lower index.
BehaviorChoice bestOf(const float* s, SlotMask active, const Tick* lastUsed) {
    BehaviorChoice best;
    float bestMag = 0.0f;
    for (; active != 0; active &= active - 1) {
        const int i = std::countr_zero(active);
        const float mag = std::fabs(s[i]);
        if (!(mag > 0.0f)) continue;  // contributions that summed to exactly 0
        bool better = best.slot < 0 || mag > bestMag;
        if (!better && mag == bestMag && lastUsed != nullptr) better = lastUsed[i] > lastUsed[best.slot];
        if (better) {
            best.slot = i;
            best.strength = s[i];
            bestMag = mag;
        }
    }
    return best;
}

}  // namespace

BehaviorChoice GoalNetwork::best(const GoalScratch& scratch, int behavior, const Tick* lastUsed) const {
    if (behavior < 0 || behavior >= behaviorCount_) return {};
    return bestOf(scratch.behaviorStrength.data() + static_cast<std::ptrdiff_t>(behavior) * slots_,
                  scratch.behaviorActive[static_cast<std::size_t>(behavior)], lastUsed);
}

void GoalNetwork::evaluateBatchPerNpc(const GoalBatch& batch, GoalScratch& scratch) const {
    const std::size_t slots = static_cast<std::size_t>(slots_);
    const std::size_t nodeRow = nodes_.size() * slots;
    const std::size_t functionRow = static_cast<std::size_t>(functionCount_) * slots;
    const std::size_t npcs = static_cast<std::size_t>(std::max(batch.npcs, 0));
    const std::size_t byteStride = batch.byteMaskStride != 0 ? batch.byteMaskStride : npcs;
    int listed = 0;  // compact output: entries written so far
    for (std::size_t n = 0; n < npcs; ++n) {
        const SlotMask* masks = nullptr;
        if (batch.masks != nullptr) {
            masks = batch.masks + n * batch.maskStride;
        } else {
            // Predicate-major bytes: widen only the predicates this network reads.
            for (int p : usedPredicates_)
                scratch.maskRow[static_cast<std::size_t>(p)] = batch.byteMasks[static_cast<std::size_t>(p) * byteStride + n];
            masks = scratch.maskRow.data();
        }
        propagate(masks, batch.hostGoals != nullptr ? batch.hostGoals + n * nodeRow : nullptr,
                  batch.functions != nullptr ? batch.functions + n * functionRow : nullptr,
                  batch.occupied != nullptr ? batch.occupied[n] : ~SlotMask{0}, scratch);
        const Tick* lastUsed = batch.lastUsed != nullptr ? batch.lastUsed + n * slots : nullptr;
        BehaviorChoice* out = batch.choices != nullptr ? batch.choices + n * static_cast<std::size_t>(behaviorCount_) : nullptr;
        for (int b = 0; b < behaviorCount_; ++b) {
            const SlotMask active = scratch.behaviorActive[static_cast<std::size_t>(b)];
            const BehaviorChoice c = active == 0 ? BehaviorChoice{}
                                                 : bestOf(scratch.behaviorStrength.data() + static_cast<std::size_t>(b) * slots, active, lastUsed);
            if (out != nullptr) out[b] = c;
            if (batch.active != nullptr && c.active()) batch.active[listed++] = ActiveChoice{b, c};
        }
        if (batch.active != nullptr) batch.activeEnd[n] = listed;
    }
}

void GoalNetwork::evaluateBatch(const GoalBatch& batch, GoalScratch& scratch) const {
    const bool compact = batch.active != nullptr && batch.activeEnd != nullptr;
    if ((batch.choices == nullptr && !compact) || (batch.masks == nullptr && batch.byteMasks == nullptr) || batch.npcs <= 0) return;
    if (!compact && (batch.active != nullptr || batch.activeEnd != nullptr)) return;  // half a compact output
    if (slots_ <= 8)
        detail::evaluateLanes(lanes_, *this, batch, scratch);
    else
        evaluateBatchPerNpc(batch, scratch);
}

}  // namespace deixis::ai
