// GoalNetwork: validation, topological ordering with cycle reporting, and per-tick strength propagation.
#include "deixis/ai/goals.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <queue>

namespace deixis::ai {

namespace {

std::string nameOf(const GoalNetworkSpec& spec, int predicate) {
    const std::size_t p = static_cast<std::size_t>(predicate);
    if (predicate >= 0 && p < spec.predicateNames.size() && !spec.predicateNames[p].empty())
        return spec.predicateNames[p];
    std::string fallback = "p";  // built in two steps: GCC 12 warns falsely (-Wrestrict) on "p" + to_string
    fallback += std::to_string(predicate);
    return fallback;
}

Diagnostic error(const GoalNetworkSpec& spec, SourcePos pos, std::string message) {
    Diagnostic d;
    d.file = spec.file;
    d.line = pos.line;
    d.col = pos.col;
    d.severity = Severity::Error;
    d.message = std::move(message);
    return d;
}

}  // namespace

GoalNetworkBuild GoalNetwork::build(const GoalNetworkSpec& spec) {
    GoalNetworkBuild out;
    auto fail = [&](SourcePos pos, std::string message) { out.diagnostics.push_back(error(spec, pos, std::move(message))); };

    if (spec.slots < 1 || spec.slots > kMaxSlots)
        fail({}, "working memory must have 1 to " + std::to_string(kMaxSlots) + " slots, not " + std::to_string(spec.slots));
    if (spec.predicateCount < 0 || spec.behaviorCount < 0 || spec.functionCount < 0)
        fail({}, "negative predicate, behavior or function count");
    if (!out.diagnostics.empty()) return out;

    const int np = spec.predicateCount;
    auto predicateOk = [&](int p) { return p >= 0 && p < np; };

    // Which spec (if any) gives each predicate its preconditions; which predicates are in the network.
    std::vector<int> specOf(static_cast<std::size_t>(np), -1);
    std::vector<char> member(static_cast<std::size_t>(np), 0);
    for (std::size_t g = 0; g < spec.goals.size(); ++g) {
        const GoalPredicateSpec& gs = spec.goals[g];
        if (!predicateOk(gs.predicate)) {
            fail(gs.pos, "goal predicate index " + std::to_string(gs.predicate) + " out of range");
            continue;
        }
        int& owner = specOf[static_cast<std::size_t>(gs.predicate)];
        if (owner >= 0) {
            const SourcePos first = spec.goals[static_cast<std::size_t>(owner)].pos;
            fail(gs.pos, "preconditions of '" + nameOf(spec, gs.predicate) + "' are declared twice (first at line " +
                             std::to_string(first.line) + ")");
            continue;
        }
        owner = static_cast<int>(g);
        member[static_cast<std::size_t>(gs.predicate)] = 1;
        if (gs.behavior < -1 || gs.behavior >= spec.behaviorCount)
            fail(gs.pos, "behavior index " + std::to_string(gs.behavior) + " of '" + nameOf(spec, gs.predicate) +
                             "' out of range");
        for (const Precondition& pre : gs.preconditions) {
            if (!predicateOk(pre.predicate)) {
                fail(gs.pos, "precondition index " + std::to_string(pre.predicate) + " of '" +
                                 nameOf(spec, gs.predicate) + "' out of range");
                continue;
            }
            member[static_cast<std::size_t>(pre.predicate)] = 1;
        }
    }
    for (const GoalAssertionSpec& as : spec.assertions) {
        if (!predicateOk(as.predicate)) {
            fail(as.pos, "goal predicate index " + std::to_string(as.predicate) + " out of range");
            continue;
        }
        if (as.whenPredicate < -1 || as.whenPredicate >= np)
            fail(as.pos, "condition predicate index " + std::to_string(as.whenPredicate) + " out of range");
        if (as.scaleFunction < -1 || as.scaleFunction >= spec.functionCount)
            fail(as.pos, "function index " + std::to_string(as.scaleFunction) + " out of range");
        if (!std::isfinite(as.strength))
            fail(as.pos, "goal strength of '" + nameOf(spec, as.predicate) + "' is not a finite number");
        member[static_cast<std::size_t>(as.predicate)] = 1;
    }
    if (!out.diagnostics.empty()) return out;

    // Kahn's algorithm over edges goal -> precondition, smallest predicate index first (deterministic).
    std::vector<int> indegree(static_cast<std::size_t>(np), 0);
    std::vector<std::vector<int>> parents(static_cast<std::size_t>(np));
    for (const GoalPredicateSpec& gs : spec.goals)
        for (const Precondition& pre : gs.preconditions) {
            ++indegree[static_cast<std::size_t>(pre.predicate)];
            parents[static_cast<std::size_t>(pre.predicate)].push_back(gs.predicate);
        }
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    int members = 0;
    for (int p = 0; p < np; ++p) {
        if (!member[static_cast<std::size_t>(p)]) continue;
        ++members;
        if (indegree[static_cast<std::size_t>(p)] == 0) ready.push(p);
    }
    std::vector<int> order;
    order.reserve(static_cast<std::size_t>(members));
    while (!ready.empty()) {
        const int p = ready.top();
        ready.pop();
        order.push_back(p);
        const int g = specOf[static_cast<std::size_t>(p)];
        if (g < 0) continue;
        for (const Precondition& pre : spec.goals[static_cast<std::size_t>(g)].preconditions)
            if (--indegree[static_cast<std::size_t>(pre.predicate)] == 0) ready.push(pre.predicate);
    }

    if (static_cast<int>(order.size()) < members) {
        // Every predicate left has a parent that is also left: walking parents from the smallest one
        // must revisit a predicate, and the walk between the two visits is a cycle.
        int start = -1;
        for (int p = 0; p < np && start < 0; ++p)
            if (member[static_cast<std::size_t>(p)] && indegree[static_cast<std::size_t>(p)] > 0) start = p;
        std::vector<int> walk;
        std::vector<int> seenAt(static_cast<std::size_t>(np), -1);
        int p = start;
        while (seenAt[static_cast<std::size_t>(p)] < 0) {
            seenAt[static_cast<std::size_t>(p)] = static_cast<int>(walk.size());
            walk.push_back(p);
            int next = -1;
            for (int q : parents[static_cast<std::size_t>(p)])
                if (indegree[static_cast<std::size_t>(q)] > 0 && (next < 0 || q < next)) next = q;
            p = next;
        }
        // walk[seenAt[p]..] follows parent edges; reversed it reads goal -> precondition -> ...
        std::vector<int> cycle(walk.begin() + seenAt[static_cast<std::size_t>(p)], walk.end());
        std::reverse(cycle.begin(), cycle.end());
        const auto low = std::min_element(cycle.begin(), cycle.end());
        std::rotate(cycle.begin(), low, cycle.end());
        std::string text;
        for (int q : cycle) text += nameOf(spec, q) + " -> ";
        text += nameOf(spec, cycle.front());
        const int g = specOf[static_cast<std::size_t>(cycle.front())];
        fail(g >= 0 ? spec.goals[static_cast<std::size_t>(g)].pos : SourcePos{},
             "preconditions form a cycle: " + text);
        return out;
    }

    GoalNetwork net;
    net.slots_ = spec.slots;
    net.predicateCount_ = np;
    net.behaviorCount_ = spec.behaviorCount;
    net.functionCount_ = spec.functionCount;
    net.nodePredicate_ = order;
    net.predicateNode_.assign(static_cast<std::size_t>(np), -1);
    for (std::size_t n = 0; n < order.size(); ++n) net.predicateNode_[static_cast<std::size_t>(order[n])] = static_cast<int>(n);
    std::vector<char> used(static_cast<std::size_t>(np), 0);
    for (int p : order) {
        Node node;
        node.predicate = p;
        node.firstPre = static_cast<int>(net.prePredicate_.size());
        used[static_cast<std::size_t>(p)] = 1;
        const int g = specOf[static_cast<std::size_t>(p)];
        if (g >= 0) {
            const GoalPredicateSpec& gs = spec.goals[static_cast<std::size_t>(g)];
            node.behavior = gs.behavior;
            for (const Precondition& pre : gs.preconditions) {
                net.prePredicate_.push_back(pre.predicate);
                net.preNode_.push_back(net.predicateNode_[static_cast<std::size_t>(pre.predicate)]);
                net.preNegated_.push_back(pre.negated ? 1 : 0);
            }
            node.preCount = static_cast<int>(gs.preconditions.size());
        }
        net.nodes_.push_back(node);
    }
    for (const GoalAssertionSpec& as : spec.assertions) {
        if (as.whenPredicate < 0) continue;  // host-asserted: only declares the predicate a goal
        Assertion a;
        a.node = net.predicateNode_[static_cast<std::size_t>(as.predicate)];
        a.strength = as.strength;
        a.whenPredicate = as.whenPredicate;
        a.whenNegated = as.whenNegated;
        a.scaleFunction = as.scaleFunction;
        auto isNullary = [&](int q) { return q >= 0 && static_cast<std::size_t>(q) < spec.nullary.size() && spec.nullary[static_cast<std::size_t>(q)] != 0; };
        a.self = isNullary(as.predicate);
        a.nullaryWhen = isNullary(as.whenPredicate);
        net.assertions_.push_back(a);
        used[static_cast<std::size_t>(as.whenPredicate)] = 1;
    }
    for (int p = 0; p < np; ++p)
        if (used[static_cast<std::size_t>(p)]) net.usedPredicates_.push_back(p);
    out.network = std::move(net);
    return out;
}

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

// 1.0f/0.0f per lane for every 8-bit mask: at 8 slots, "add s where the mask is set" becomes a branch-free
// multiply-add over two 4-float vectors instead of a bit loop whose trip count the CPU cannot predict.
struct LaneTable {
    alignas(32) float lanes[256][8];
    constexpr LaneTable() : lanes{} {
        for (int m = 0; m < 256; ++m)
            for (int i = 0; i < 8; ++i) lanes[m][i] = ((m >> i) & 1) ? 1.0f : 0.0f;
    }
};
constexpr LaneTable kLanes;

// target[i] += sign * s[i] for the slots in m. Exact either way: x * 1 and x * 0 are exact, and t + 0 == t.
template <int S>
inline void addMasked(float* target, const float* s, SlotMask m, float sign, int slots) {
    if constexpr (S == 8) {
        // Through local copies, so the compiler need not prove target and s distinct (they are: no
        // node feeds itself) and emits two 4-float vector multiply-adds.
        const float* lane = kLanes.lanes[m & 0xffu];
        float t[8];
        float v[8];
        std::copy(target, target + 8, t);
        std::copy(s, s + 8, v);
        for (int i = 0; i < 8; ++i) t[i] += (v[i] * sign) * lane[i];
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

void GoalNetwork::evaluateBatch(const GoalBatch& batch, GoalScratch& scratch) const {
    if (batch.choices == nullptr || (batch.masks == nullptr && batch.byteMasks == nullptr)) return;
    const std::size_t slots = static_cast<std::size_t>(slots_);
    const std::size_t nodeRow = nodes_.size() * slots;
    const std::size_t functionRow = static_cast<std::size_t>(functionCount_) * slots;
    const std::size_t npcs = static_cast<std::size_t>(std::max(batch.npcs, 0));
    for (std::size_t n = 0; n < npcs; ++n) {
        const SlotMask* masks = nullptr;
        if (batch.masks != nullptr) {
            masks = batch.masks + n * batch.maskStride;
        } else {
            // Predicate-major bytes: widen only the predicates this network reads.
            for (int p : usedPredicates_)
                scratch.maskRow[static_cast<std::size_t>(p)] = batch.byteMasks[static_cast<std::size_t>(p) * npcs + n];
            masks = scratch.maskRow.data();
        }
        propagate(masks, batch.hostGoals != nullptr ? batch.hostGoals + n * nodeRow : nullptr,
                  batch.functions != nullptr ? batch.functions + n * functionRow : nullptr,
                  batch.occupied != nullptr ? batch.occupied[n] : ~SlotMask{0}, scratch);
        const Tick* lastUsed = batch.lastUsed != nullptr ? batch.lastUsed + n * slots : nullptr;
        BehaviorChoice* out = batch.choices + n * static_cast<std::size_t>(behaviorCount_);
        for (int b = 0; b < behaviorCount_; ++b) {
            const SlotMask active = scratch.behaviorActive[static_cast<std::size_t>(b)];
            out[b] = active == 0 ? BehaviorChoice{}
                                 : bestOf(scratch.behaviorStrength.data() + static_cast<std::size_t>(b) * slots, active, lastUsed);
        }
    }
}

}  // namespace deixis::ai
