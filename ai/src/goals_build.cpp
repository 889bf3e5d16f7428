// GoalNetwork::build: validation, topological order with cycle reporting, and the compiled tables.
#include "deixis/ai/goals.hpp"

#include <algorithm>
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

std::size_t at(int index) { return static_cast<std::size_t>(index); }

}  // namespace

/// The steps of GoalNetwork::build, in order, over one spec. Each step adds diagnostics or fills `net`.
struct GoalNetworkCompiler {
    const GoalNetworkSpec& spec;
    std::vector<Diagnostic>& diagnostics;
    int np = 0;                   // predicates
    std::vector<int> specOf;      // predicate -> index of the GoalPredicateSpec giving its preconditions, or -1
    std::vector<char> member;     // predicate -> 1 when it takes part in the network
    std::vector<int> indegree;    // Kahn's algorithm: parents of each predicate not yet ordered
    std::vector<std::vector<int>> parents;  // predicate -> goal predicates naming it as a precondition
    std::vector<int> order;       // topological order of the members

    GoalNetworkCompiler(const GoalNetworkSpec& s, std::vector<Diagnostic>& out) : spec(s), diagnostics(out) {}

    void fail(SourcePos pos, std::string message) {
        Diagnostic d;
        d.file = spec.file;
        d.line = pos.line;
        d.col = pos.col;
        d.severity = Severity::Error;
        d.message = std::move(message);
        diagnostics.push_back(std::move(d));
    }
    bool predicateOk(int p) const { return p >= 0 && p < np; }
    bool isNullary(int p) const { return p >= 0 && at(p) < spec.nullary.size() && spec.nullary[at(p)] != 0; }

    bool checkSizes() {
        if (spec.slots < 1 || spec.slots > kMaxSlots)
            fail({}, "working memory must have 1 to " + std::to_string(kMaxSlots) + " slots, not " +
                         std::to_string(spec.slots));
        if (spec.predicateCount < 0 || spec.behaviorCount < 0 || spec.functionCount < 0)
            fail({}, "negative predicate, behavior or function count");
        np = spec.predicateCount;
        return diagnostics.empty();
    }

    // Which spec (if any) gives each predicate its preconditions; which predicates are in the network.
    void collectGoals() {
        specOf.assign(at(np), -1);
        member.assign(at(np), 0);
        for (std::size_t g = 0; g < spec.goals.size(); ++g) {
            const GoalPredicateSpec& gs = spec.goals[g];
            if (!predicateOk(gs.predicate)) {
                fail(gs.pos, "goal predicate index " + std::to_string(gs.predicate) + " out of range");
                continue;
            }
            int& owner = specOf[at(gs.predicate)];
            if (owner >= 0) {
                const SourcePos first = spec.goals[at(owner)].pos;
                fail(gs.pos, "preconditions of '" + nameOf(spec, gs.predicate) + "' are declared twice (first at line " +
                                 std::to_string(first.line) + ")");
                continue;
            }
            owner = static_cast<int>(g);
            member[at(gs.predicate)] = 1;
            if (gs.behavior < -1 || gs.behavior >= spec.behaviorCount)
                fail(gs.pos, "behavior index " + std::to_string(gs.behavior) + " of '" + nameOf(spec, gs.predicate) +
                                 "' out of range");
            for (const Precondition& pre : gs.preconditions) {
                if (!predicateOk(pre.predicate)) {
                    fail(gs.pos, "precondition index " + std::to_string(pre.predicate) + " of '" +
                                     nameOf(spec, gs.predicate) + "' out of range");
                    continue;
                }
                member[at(pre.predicate)] = 1;
            }
        }
    }

    void collectAssertions() {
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
            member[at(as.predicate)] = 1;
        }
    }

    // Kahn's algorithm over edges goal -> precondition, smallest predicate index first (deterministic).
    // Returns false when some members are left over (a cycle).
    bool topologicalOrder() {
        indegree.assign(at(np), 0);
        parents.assign(at(np), {});
        for (const GoalPredicateSpec& gs : spec.goals)
            for (const Precondition& pre : gs.preconditions) {
                ++indegree[at(pre.predicate)];
                parents[at(pre.predicate)].push_back(gs.predicate);
            }
        std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
        int members = 0;
        for (int p = 0; p < np; ++p) {
            if (!member[at(p)]) continue;
            ++members;
            if (indegree[at(p)] == 0) ready.push(p);
        }
        order.reserve(at(members));
        while (!ready.empty()) {
            const int p = ready.top();
            ready.pop();
            order.push_back(p);
            const int g = specOf[at(p)];
            if (g < 0) continue;
            for (const Precondition& pre : spec.goals[at(g)].preconditions)
                if (--indegree[at(pre.predicate)] == 0) ready.push(pre.predicate);
        }
        return static_cast<int>(order.size()) == members;
    }

    // Every predicate left has a parent that is also left: walking parents from the smallest one must
    // revisit a predicate, and the walk between the two visits is a cycle.
    void reportCycle() {
        int start = -1;
        for (int p = 0; p < np && start < 0; ++p)
            if (member[at(p)] && indegree[at(p)] > 0) start = p;
        std::vector<int> walk;
        std::vector<int> seenAt(at(np), -1);
        int p = start;
        while (seenAt[at(p)] < 0) {
            seenAt[at(p)] = static_cast<int>(walk.size());
            walk.push_back(p);
            int next = -1;
            for (int q : parents[at(p)])
                if (indegree[at(q)] > 0 && (next < 0 || q < next)) next = q;
            p = next;
        }
        // walk[seenAt[p]..] follows parent edges; reversed it reads goal -> precondition -> ...
        std::vector<int> cycle(walk.begin() + seenAt[at(p)], walk.end());
        std::reverse(cycle.begin(), cycle.end());
        const auto low = std::min_element(cycle.begin(), cycle.end());
        std::rotate(cycle.begin(), low, cycle.end());
        std::string text;
        for (int q : cycle) text += nameOf(spec, q) + " -> ";
        text += nameOf(spec, cycle.front());
        const int g = specOf[at(cycle.front())];
        fail(g >= 0 ? spec.goals[at(g)].pos : SourcePos{}, "preconditions form a cycle: " + text);
    }

    // Nodes in topological order with their flattened preconditions.
    void fillNodes(GoalNetwork& net, std::vector<char>& used) const {
        net.nodePredicate_ = order;
        net.predicateNode_.assign(at(np), -1);
        for (std::size_t n = 0; n < order.size(); ++n) net.predicateNode_[at(order[n])] = static_cast<int>(n);
        for (int p : order) {
            GoalNetwork::Node node;
            node.predicate = p;
            node.firstPre = static_cast<int>(net.prePredicate_.size());
            used[at(p)] = 1;
            const int g = specOf[at(p)];
            if (g >= 0) {
                const GoalPredicateSpec& gs = spec.goals[at(g)];
                node.behavior = gs.behavior;
                for (const Precondition& pre : gs.preconditions) {
                    net.prePredicate_.push_back(pre.predicate);
                    net.preNode_.push_back(net.predicateNode_[at(pre.predicate)]);
                    net.preNegated_.push_back(pre.negated ? 1 : 0);
                }
                node.preCount = static_cast<int>(gs.preconditions.size());
            }
            net.nodes_.push_back(node);
        }
    }

    void fillAssertions(GoalNetwork& net, std::vector<char>& used) const {
        for (const GoalAssertionSpec& as : spec.assertions) {
            if (as.whenPredicate < 0) continue;  // host-asserted: only declares the predicate a goal
            GoalNetwork::Assertion a;
            a.node = net.predicateNode_[at(as.predicate)];
            a.strength = as.strength;
            a.whenPredicate = as.whenPredicate;
            a.whenNegated = as.whenNegated;
            a.scaleFunction = as.scaleFunction;
            a.self = isNullary(as.predicate);
            a.nullaryWhen = isNullary(as.whenPredicate);
            net.assertions_.push_back(a);
            used[at(as.whenPredicate)] = 1;
        }
    }

    // A child only receives strength from its parents' positive slots, with the precondition's sign; an
    // asserted goal brings its own (a scaled one may be 0 or either sign). So a node's sign class follows
    // from its incoming edges and goals alone.
    static void signClasses(detail::LaneProgram& lanes) {
        std::vector<int> positive(at(lanes.rows), 0);
        std::vector<int> negative(at(lanes.rows), 0);
        std::vector<int> unknown(at(lanes.rows), 0);
        for (const detail::LanePre& p : lanes.pres)
            if (p.childRow >= 0) ++(p.negated ? negative : positive)[at(p.childRow)];
        for (const detail::LaneAssertion& a : lanes.assertions) {
            if (a.scaleFunction >= 0) ++unknown[at(a.row)];
            else ++(a.strength > 0.0f ? positive : a.strength < 0.0f ? negative : unknown)[at(a.row)];
        }
        for (detail::LaneNode& n : lanes.nodes) {
            const std::size_t r = at(n.row);
            n.sign = unknown[r] > 0 ? 0 : negative[r] == 0 ? 1 : positive[r] == 0 ? -1 : 0;
        }
    }

    // evaluateBatch's tables: a lane row for every node from which strength can reach a behavior (decided
    // children first, i.e. in reverse topological order), preconditions pointing at their child's row.
    static void fillLanes(GoalNetwork& net) {
        detail::LaneProgram& lanes = net.lanes_;
        const std::size_t nodes = net.nodes_.size();
        std::vector<char> useful(nodes, 0);
        for (std::size_t n = nodes; n-- > 0;) {
            const GoalNetwork::Node& node = net.nodes_[n];
            bool u = node.behavior >= 0;
            for (int k = 0; k < node.preCount && !u; ++k) u = useful[at(net.preNode_[at(node.firstPre + k)])] != 0;
            useful[n] = u ? 1 : 0;
        }
        lanes.nodeRow.assign(nodes, -1);
        for (std::size_t n = 0; n < nodes; ++n)
            if (useful[n]) lanes.nodeRow[n] = lanes.rows++;
        for (std::size_t n = 0; n < nodes; ++n) {
            if (!useful[n]) continue;
            const GoalNetwork::Node& node = net.nodes_[n];
            detail::LaneNode ln;
            ln.predicate = node.predicate;
            ln.behavior = node.behavior;
            ln.row = lanes.nodeRow[n];
            ln.firstPre = static_cast<int>(lanes.pres.size());
            ln.preCount = node.preCount;
            for (int k = 0; k < node.preCount; ++k) {
                const std::size_t pk = at(node.firstPre + k);
                lanes.pres.push_back({net.prePredicate_[pk], lanes.nodeRow[at(net.preNode_[pk])], net.preNegated_[pk] != 0});
            }
            lanes.nodes.push_back(ln);
        }
        for (const GoalNetwork::Assertion& a : net.assertions_) {
            const int row = lanes.nodeRow[at(a.node)];
            if (row < 0) continue;  // strength that can reach no behavior
            lanes.assertions.push_back({row, a.strength, a.whenPredicate, a.scaleFunction, a.whenNegated, a.self,
                                        a.nullaryWhen});
        }
        signClasses(lanes);
        std::vector<int> sources(at(net.behaviorCount_), 0);
        for (const detail::LaneNode& ln : lanes.nodes)
            if (ln.behavior >= 0) ++sources[at(ln.behavior)];
        lanes.soleBehavior.assign(at(net.behaviorCount_), 0);
        for (detail::LaneNode& ln : lanes.nodes)
            if (ln.behavior >= 0 && sources[at(ln.behavior)] == 1) {
                ln.soleSource = true;
                lanes.soleBehavior[at(ln.behavior)] = 1;
            }
        std::vector<int> made;  // behaviors in the order evaluateBatch chooses them (goals_lanes.inl)
        for (const detail::LaneNode& ln : lanes.nodes)
            if (ln.soleSource) made.push_back(ln.behavior);
        for (int b = 0; b < net.behaviorCount_; ++b)
            if (!lanes.soleBehavior[at(b)]) made.push_back(b);
        lanes.listsMadeSorted = std::is_sorted(made.begin(), made.end());
        std::vector<char> read(at(net.predicateCount_), 0);
        for (const detail::LaneNode& ln : lanes.nodes) read[at(ln.predicate)] = 1;
        for (const detail::LanePre& lp : lanes.pres) read[at(lp.predicate)] = 1;
        for (const detail::LaneAssertion& la : lanes.assertions) read[at(la.whenPredicate)] = 1;
        for (int p = 0; p < net.predicateCount_; ++p)
            if (read[at(p)]) lanes.predicates.push_back(p);
    }

    GoalNetwork compile() const {
        GoalNetwork net;
        net.slots_ = spec.slots;
        net.predicateCount_ = np;
        net.behaviorCount_ = spec.behaviorCount;
        net.functionCount_ = spec.functionCount;
        std::vector<char> used(at(np), 0);
        fillNodes(net, used);
        fillAssertions(net, used);
        for (int p = 0; p < np; ++p)
            if (used[at(p)]) net.usedPredicates_.push_back(p);
        fillLanes(net);
        return net;
    }
};

GoalNetworkBuild GoalNetwork::build(const GoalNetworkSpec& spec) {
    GoalNetworkBuild out;
    GoalNetworkCompiler c(spec, out.diagnostics);
    if (!c.checkSizes()) return out;
    c.collectGoals();
    c.collectAssertions();
    if (!out.diagnostics.empty()) return out;
    if (!c.topologicalOrder()) {
        c.reportCycle();
        return out;
    }
    out.network = c.compile();
    return out;
}

}  // namespace deixis::ai
