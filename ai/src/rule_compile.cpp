// Compiles checked rules: SCC stratification, dead-predicate removal, prefix sharing, flat word-op program.
#include <algorithm>
#include <functional>
#include <map>
#include <queue>

#include "rule_front.hpp"

namespace deixis::ai {

int BrainSpec::findPredicate(std::string_view name) const {
    for (std::size_t i = 0; i < predicates.size(); ++i)
        if (predicates[i].name == name) return static_cast<int>(i);
    return -1;
}

int BrainSpec::findResource(std::string_view name) const {
    for (std::size_t i = 0; i < resources.size(); ++i)
        if (resources[i] == name) return static_cast<int>(i);
    return -1;
}

std::string Program::dump(const BrainSpec& spec) const {
    auto reg = [&](std::uint32_t r) {
        if (r < spec.predicates.size()) return spec.predicates[r].name;
        std::string t = std::to_string(r);  // (not "t" + to_string: GCC 12 -Wrestrict false positive)
        t.insert(t.begin(), 't');
        return t;
    };
    std::string out;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const ProgramBlock& blk = blocks[b];
        if (blk.recursive) out += "repeat until no change {\n";
        for (std::uint32_t i = blk.firstInstr; i < blk.firstInstr + blk.numInstrs; ++i) {
            const Instr& in = instrs[i];
            out += (blk.recursive ? "  " : "") + reg(in.dst);
            if (in.clear) {
                out += " = 0\n";
                continue;
            }
            out += in.accumulate ? " |= " : " = ";
            std::string expr;
            for (int k = 0; k < in.numPositive + in.numNegative; ++k) {
                if (!expr.empty()) expr += " & ";
                if (k >= in.numPositive) expr += "~";
                expr += reg(operands[in.firstOperand + static_cast<std::uint32_t>(k)]);
            }
            out += (expr.empty() ? std::string("~0") : expr) + "\n";
        }
        if (blk.recursive) out += "}\n";
    }
    return out;
}

namespace detail {
namespace {

struct Edge {
    int to;
    bool negated;
    std::size_t rule;  // index into front.rules
    std::size_t lit;
};

// Tarjan's algorithm, iterative so a long chain of predicates cannot overflow the stack. Components come
// out callee-first, which is the evaluation order (a rule's body predicates are computed before its head).
std::vector<std::vector<int>> components(int n, const std::vector<std::vector<Edge>>& adj) {
    std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0);
    std::vector<bool> onStack(static_cast<std::size_t>(n), false);
    std::vector<int> stack;
    std::vector<std::vector<int>> out;
    int counter = 0;
    struct Frame {
        int v;
        std::size_t next;
    };
    for (int s = 0; s < n; ++s) {
        if (index[static_cast<std::size_t>(s)] >= 0) continue;
        std::vector<Frame> frames{{s, 0}};
        index[static_cast<std::size_t>(s)] = low[static_cast<std::size_t>(s)] = counter++;
        stack.push_back(s);
        onStack[static_cast<std::size_t>(s)] = true;
        while (!frames.empty()) {
            Frame& fr = frames.back();
            const auto& es = adj[static_cast<std::size_t>(fr.v)];
            if (fr.next < es.size()) {
                int w = es[fr.next++].to;
                auto uw = static_cast<std::size_t>(w);
                if (index[uw] < 0) {
                    index[uw] = low[uw] = counter++;
                    stack.push_back(w);
                    onStack[uw] = true;
                    frames.push_back({w, 0});
                } else if (onStack[uw]) {
                    low[static_cast<std::size_t>(fr.v)] = std::min(low[static_cast<std::size_t>(fr.v)], index[uw]);
                }
                continue;
            }
            int v = fr.v;
            auto uv = static_cast<std::size_t>(v);
            frames.pop_back();
            if (!frames.empty()) {
                auto up = static_cast<std::size_t>(frames.back().v);
                low[up] = std::min(low[up], low[uv]);
            }
            if (low[uv] == index[uv]) {
                std::vector<int> comp;
                int w;
                do {
                    w = stack.back();
                    stack.pop_back();
                    onStack[static_cast<std::size_t>(w)] = false;
                    comp.push_back(w);
                } while (w != v);
                std::sort(comp.begin(), comp.end());
                out.push_back(std::move(comp));
            }
        }
    }
    return out;
}

// Emits instructions for one block, sharing identical conjunction prefixes through temporaries.
class BlockEmitter {
public:
    BlockEmitter(Program& prog) : p_(prog) {}

    using Seq = std::vector<std::uint32_t>;  // literal codes: register * 2 + negated

    struct Item {
        std::uint32_t head;
        bool accumulate;
        Seq lits;
    };

    // Trie of literal sequences; a node is worth a temporary when >= 2 rules pass through it, it is
    // at least 2 literals deep, and the rules split there (else its child is the better share).
    void count(const std::vector<Item>& items) {
        if (nodes_.empty()) nodes_.assign(1, Node{});
        for (const Item& it : items) {
            int n = 0;
            nodes_[0].count++;
            for (std::uint32_t code : it.lits) {
                int c = child(n, code);
                n = c;
                nodes_[static_cast<std::size_t>(n)].count++;
            }
        }
    }

    // Emit items (all counted before); a shared prefix is emitted at its first use.
    void emit(const std::vector<Item>& items) {
        for (const Item& it : items) {
            // Walk the path, remembering the deepest shared node.
            int n = 0, sharedNode = -1;
            std::size_t sharedDepth = 0;
            for (std::size_t d = 0; d < it.lits.size(); ++d) {
                n = nodes_[static_cast<std::size_t>(n)].children.at(it.lits[d]);
                if (worthSharing(n, d + 1)) {
                    sharedNode = n;
                    sharedDepth = d + 1;
                }
            }
            Seq rest;
            if (sharedNode >= 0) rest.push_back(tempFor(sharedNode, it.lits, sharedDepth) * 2);
            rest.insert(rest.end(), it.lits.begin() + static_cast<std::ptrdiff_t>(sharedDepth), it.lits.end());
            conj(it.head, it.accumulate, rest);
        }
    }

    void clear(std::uint32_t dst) {
        Instr in;
        in.dst = dst;
        in.clear = true;
        in.firstOperand = static_cast<std::uint32_t>(p_.operands.size());
        p_.instrs.push_back(in);
    }

    int shared = 0;

private:
    struct Node {
        int count = 0;
        int parent = -1;
        std::size_t depth = 0;
        std::map<std::uint32_t, int> children;
        int temp = -1;  // register once emitted
    };

    int child(int n, std::uint32_t code) {
        auto& ch = nodes_[static_cast<std::size_t>(n)].children;
        auto it = ch.find(code);
        if (it != ch.end()) return it->second;
        int c = static_cast<int>(nodes_.size());
        Node nn;
        nn.parent = n;
        nn.depth = nodes_[static_cast<std::size_t>(n)].depth + 1;
        nodes_.push_back(nn);
        nodes_[static_cast<std::size_t>(n)].children[code] = c;
        return c;
    }

    bool worthSharing(int n, std::size_t depth) const {
        const Node& nd = nodes_[static_cast<std::size_t>(n)];
        if (depth < 2 || nd.count < 2) return false;
        for (const auto& [code, c] : nd.children)
            if (nodes_[static_cast<std::size_t>(c)].count == nd.count) return false;
        return true;
    }

    // Register holding the conjunction of lits[0, depth) (node n), emitting it on first use.
    std::uint32_t tempFor(int n, const Seq& lits, std::size_t depth) {
        Node& nd = nodes_[static_cast<std::size_t>(n)];
        if (nd.temp >= 0) return static_cast<std::uint32_t>(nd.temp);
        // Its own nearest shared ancestor.
        int a = nd.parent;
        std::size_t ad = depth - 1;
        while (a > 0 && !worthSharing(a, ad)) {
            a = nodes_[static_cast<std::size_t>(a)].parent;
            --ad;
        }
        Seq rest;
        if (a > 0) rest.push_back(tempFor(a, lits, ad) * 2);
        else ad = 0;
        rest.insert(rest.end(), lits.begin() + static_cast<std::ptrdiff_t>(ad),
                    lits.begin() + static_cast<std::ptrdiff_t>(depth));
        std::uint32_t t = newTemp();
        conj(t, false, rest);
        ++shared;
        nodes_[static_cast<std::size_t>(n)].temp = static_cast<int>(t);
        return t;
    }

    std::uint32_t newTemp() { return static_cast<std::uint32_t>(p_.numRegisters++); }

    // dst (|)= conjunction of codes, split through temporaries past kMaxInstrOperands.
    void conj(std::uint32_t dst, bool accumulate, Seq codes) {
        while (codes.size() > static_cast<std::size_t>(kMaxInstrOperands)) {
            Seq head(codes.begin(), codes.begin() + kMaxInstrOperands);
            std::uint32_t t = newTemp();
            conj(t, false, head);
            codes.erase(codes.begin(), codes.begin() + kMaxInstrOperands);
            codes.insert(codes.begin(), t * 2);
        }
        Instr in;
        in.dst = dst;
        in.accumulate = accumulate;
        in.firstOperand = static_cast<std::uint32_t>(p_.operands.size());
        for (std::uint32_t c : codes)
            if (!(c & 1u)) {
                p_.operands.push_back(c >> 1);
                ++in.numPositive;
            }
        for (std::uint32_t c : codes)
            if (c & 1u) {
                p_.operands.push_back(c >> 1);
                ++in.numNegative;
            }
        p_.instrs.push_back(in);
    }

    Program& p_;
    std::vector<Node> nodes_;
};

/// The predicate dependency graph (head -> body predicate) and its strongly connected components.
struct Graph {
    std::vector<std::vector<Edge>> adj;
    std::vector<std::vector<int>> comps;  // callee-first
    std::vector<int> compOf;              // predicate -> component
};

Graph dependencyGraph(const Front& front, int n) {
    Graph g;
    g.adj.resize(static_cast<std::size_t>(n));
    for (std::size_t r = 0; r < front.rules.size(); ++r) {
        const Rule& rule = front.rules[r].rule;
        for (std::size_t l = 0; l < rule.body.size(); ++l)
            g.adj[static_cast<std::size_t>(rule.head)].push_back({rule.body[l].predicate, rule.body[l].negated, r, l});
    }
    g.comps = components(n, g.adj);
    g.compOf.assign(static_cast<std::size_t>(n), -1);
    for (std::size_t c = 0; c < g.comps.size(); ++c)
        for (int v : g.comps[c]) g.compOf[static_cast<std::size_t>(v)] = static_cast<int>(c);
    return g;
}

/// "p/1 -> \+ q/1 -> p/1": the shortest path from the negated literal back to the head inside their
/// component (BFS), so the message names the whole cycle.
std::string negativeCycle(const BrainSpec& spec, const Graph& g, int head, int negated) {
    const int c = g.compOf[static_cast<std::size_t>(head)];
    std::vector<int> prev(spec.predicates.size(), -2);
    std::queue<int> q;
    q.push(negated);
    prev[static_cast<std::size_t>(negated)] = -1;
    while (!q.empty() && prev[static_cast<std::size_t>(head)] == -2) {
        int v = q.front();
        q.pop();
        for (const Edge& e : g.adj[static_cast<std::size_t>(v)])
            if (g.compOf[static_cast<std::size_t>(e.to)] == c && prev[static_cast<std::size_t>(e.to)] == -2) {
                prev[static_cast<std::size_t>(e.to)] = v;
                q.push(e.to);
            }
    }
    std::vector<int> path;
    for (int v = head; v != -1; v = prev[static_cast<std::size_t>(v)]) {
        path.push_back(v);
        if (v == negated) break;
    }
    // path = head <- ... <- negated reversed: negated ... head.
    std::reverse(path.begin(), path.end());
    std::string cycle = indicator(spec.predicates[static_cast<std::size_t>(head)]) + " -> \\+ ";
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (i) cycle += " -> ";
        cycle += indicator(spec.predicates[static_cast<std::size_t>(path[i])]);
    }
    return cycle;
}

/// Recursion through negation: one error per component, at its first negative literal in file order.
void reportNegativeCycles(Front& front, const Graph& g, const CompileOptions& options) {
    const BrainSpec& spec = front.spec;
    std::vector<bool> reported(g.comps.size(), false);
    for (const SourceRule& sr : front.rules) {
        for (std::size_t l = 0; l < sr.rule.body.size(); ++l) {
            const RuleLiteral& lit = sr.rule.body[l];
            const int c = g.compOf[static_cast<std::size_t>(sr.rule.head)];
            if (!lit.negated || g.compOf[static_cast<std::size_t>(lit.predicate)] != c || reported[static_cast<std::size_t>(c)])
                continue;
            reported[static_cast<std::size_t>(c)] = true;
            std::vector<std::string> names;
            for (int v : g.comps[static_cast<std::size_t>(c)])
                names.push_back(indicator(spec.predicates[static_cast<std::size_t>(v)]));
            std::sort(names.begin(), names.end());
            std::string members;
            for (const std::string& s : names) members += (members.empty() ? "" : ", ") + s;
            front.diagnostics.push_back({options.fileName, sr.literalPos[l].first, sr.literalPos[l].second,
                                         Severity::Error,
                                         "recursion through negation: " + negativeCycle(spec, g, sr.rule.head, lit.predicate) +
                                             " (predicates on the cycle: " + members + "); the program is not stratified"});
        }
    }
}

/// Live predicates: outputs, and everything they depend on. No declared consumer at all = everything is
/// live (a plain rule file, e.g. for benchmarks or `brain eval`).
std::vector<bool> livePredicates(const Front& front, const Graph& g, const CompileOptions& options) {
    const BrainSpec& spec = front.spec;
    const int n = static_cast<int>(spec.predicates.size());
    std::vector<bool> live(static_cast<std::size_t>(n), false);
    const bool anyRoot = !spec.goals.empty() || !spec.preconditions.empty() || !spec.behaviors.empty() ||
                         !front.outputs.empty();
    std::vector<int> work;
    auto mark = [&](int p) {
        if (p >= 0 && !live[static_cast<std::size_t>(p)]) {
            live[static_cast<std::size_t>(p)] = true;
            work.push_back(p);
        }
    };
    if (options.evalMode || !anyRoot) {
        for (int p = 0; p < n; ++p) mark(p);
    } else {
        for (const GoalDecl& goal : spec.goals) {
            mark(goal.predicate);
            mark(goal.when);
        }
        for (const PreconditionDecl& d : spec.preconditions) {
            mark(d.predicate);
            for (const RuleLiteral& l : d.conditions) mark(l.predicate);
        }
        for (const BehaviorDecl& b : spec.behaviors) mark(b.achieves);
        for (int o : front.outputs) mark(o);
        for (int p = 0; p < n; ++p)  // host-written inputs are live by definition
            if (spec.predicates[static_cast<std::size_t>(p)].kind != PredicateKind::Derived) mark(p);
    }
    while (!work.empty()) {
        int v = work.back();
        work.pop_back();
        for (const Edge& e : g.adj[static_cast<std::size_t>(v)]) mark(e.to);
    }
    return live;
}

/// Stratum of each component (negation edges +1), for peers that need a salience order.
std::vector<int> strata(const Graph& g) {
    std::vector<int> stratumOfComp(g.comps.size(), 0);
    for (std::size_t c = 0; c < g.comps.size(); ++c)
        for (int v : g.comps[c])
            for (const Edge& e : g.adj[static_cast<std::size_t>(v)]) {
                auto dc = static_cast<std::size_t>(g.compOf[static_cast<std::size_t>(e.to)]);
                if (dc != c) stratumOfComp[c] = std::max(stratumOfComp[c], stratumOfComp[dc] + (e.negated ? 1 : 0));
            }
    return stratumOfComp;
}

/// The live rules of every head, canonicalised: literals deduplicated and sorted (positives, then
/// negatives) so that equal conjunctions look equal; a rule with p and \+ p can never fire and is
/// dropped; duplicates too. `ruleIdx` keeps every live rule of a head, for Program::rules.
struct HeadBodies {
    std::vector<std::vector<BlockEmitter::Seq>> bodies;
    std::vector<std::vector<std::size_t>> ruleIdx;
};

HeadBodies canonicalBodies(const Front& front, const std::vector<bool>& live, Program& prog) {
    const std::size_t n = front.spec.predicates.size();
    HeadBodies out{std::vector<std::vector<BlockEmitter::Seq>>(n), std::vector<std::vector<std::size_t>>(n)};
    auto order = [](std::uint32_t a, std::uint32_t b) { return (a & 1u) != (b & 1u) ? (a & 1u) < (b & 1u) : a < b; };
    for (std::size_t r = 0; r < front.rules.size(); ++r) {
        const Rule& rule = front.rules[r].rule;
        if (!live[static_cast<std::size_t>(rule.head)]) {
            ++prog.deadRules;
            continue;
        }
        BlockEmitter::Seq s;
        for (const RuleLiteral& l : rule.body)
            s.push_back(static_cast<std::uint32_t>(l.predicate) * 2 + (l.negated ? 1u : 0u));
        std::sort(s.begin(), s.end(), order);
        s.erase(std::unique(s.begin(), s.end()), s.end());
        bool contradictory = false;
        for (std::uint32_t c : s)
            if ((c & 1u) && std::binary_search(s.begin(), s.end(), c & ~1u, order)) contradictory = true;
        auto& list = out.bodies[static_cast<std::size_t>(rule.head)];
        if (!contradictory && std::find(list.begin(), list.end(), s) == list.end()) list.push_back(std::move(s));
        out.ruleIdx[static_cast<std::size_t>(rule.head)].push_back(r);
    }
    return out;
}

/// What one component becomes: its derived live heads, whether it repeats to a fixpoint, its rule items.
struct CompPlan {
    std::vector<std::uint32_t> heads;
    bool recursive = false;
    std::vector<BlockEmitter::Item> items;
};

/// Emits one block per component with heads. Non-recursive components share one prefix trie across the
/// whole program: a prefix first used in block k only reads lower blocks, so it is final wherever it is
/// reused later. Recursive components get their own trie (their prefixes change from pass to pass).
void emitBlocks(const Front& front, const Graph& g, const std::vector<bool>& live, const HeadBodies& hb,
                const std::vector<int>& stratumOfComp, Program& prog) {
    const BrainSpec& spec = front.spec;
    std::vector<CompPlan> plans(g.comps.size());
    BlockEmitter global(prog);
    for (std::size_t c = 0; c < g.comps.size(); ++c) {
        CompPlan& plan = plans[c];
        for (int v : g.comps[c])
            if (live[static_cast<std::size_t>(v)] && spec.predicates[static_cast<std::size_t>(v)].kind == PredicateKind::Derived)
                plan.heads.push_back(static_cast<std::uint32_t>(v));
        plan.recursive = g.comps[c].size() > 1;
        for (const Edge& e : g.adj[static_cast<std::size_t>(g.comps[c][0])])
            if (e.to == g.comps[c][0]) plan.recursive = true;
        for (std::uint32_t h : plan.heads) {
            const auto& list = hb.bodies[h];
            for (std::size_t k = 0; k < list.size(); ++k) plan.items.push_back({h, plan.recursive || k > 0, list[k]});
        }
        if (!plan.recursive) global.count(plan.items);
    }
    for (std::size_t c = 0; c < g.comps.size(); ++c) {
        const CompPlan& plan = plans[c];
        if (plan.heads.empty()) continue;
        ProgramBlock blk;
        blk.firstInstr = static_cast<std::uint32_t>(prog.instrs.size());
        blk.recursive = plan.recursive;
        blk.heads = plan.heads;
        BlockEmitter local(prog);
        BlockEmitter& em = plan.recursive ? local : global;
        for (std::uint32_t h : plan.heads) {
            if (plan.recursive || hb.bodies[h].empty()) em.clear(h);
            for (std::size_t r : hb.ruleIdx[h]) {
                prog.rules.push_back(front.rules[r].rule);
                prog.ruleStratum.push_back(stratumOfComp[c]);
                prog.ruleBlock.push_back(static_cast<int>(prog.blocks.size()));
            }
        }
        if (plan.recursive) local.count(plan.items);
        em.emit(plan.items);
        if (plan.recursive) prog.sharedPrefixes += local.shared;
        blk.numInstrs = static_cast<std::uint32_t>(prog.instrs.size()) - blk.firstInstr;
        prog.blocks.push_back(std::move(blk));
    }
    prog.sharedPrefixes += global.shared;
}

}  // namespace

Program compileFront(Front& front, const CompileOptions& options) {
    Program prog;
    const int n = static_cast<int>(front.spec.predicates.size());
    prog.numPredicates = n;
    prog.numRegisters = n;
    const Graph g = dependencyGraph(front, n);
    reportNegativeCycles(front, g, options);
    if (hasErrors(front.diagnostics)) return prog;
    const std::vector<bool> live = livePredicates(front, g, options);
    for (int p = 0; p < n; ++p) front.spec.predicates[static_cast<std::size_t>(p)].live = live[static_cast<std::size_t>(p)];
    const HeadBodies hb = canonicalBodies(front, live, prog);
    emitBlocks(front, g, live, hb, strata(g), prog);
    return prog;
}

}  // namespace detail

CompiledBrain compileBrain(std::string_view source, const CompileOptions& options) {
    CompiledBrain out;
    detail::ReadResult read = detail::readClauses(source, options.fileName);
    detail::Front front = detail::checkClauses(read, options);
    // Stratify even after other errors (the clauses that failed are simply absent): report it all at once.
    out.program = detail::compileFront(front, options);
    if (hasErrors(front.diagnostics)) out.program = Program{};
    out.spec = std::move(front.spec);
    out.diagnostics = std::move(front.diagnostics);
    std::stable_sort(out.diagnostics.begin(), out.diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return a.line != b.line ? a.line < b.line : a.col < b.col;
    });
    return out;
}

}  // namespace deixis::ai
