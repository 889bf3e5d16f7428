// Provenance on demand: derivation trees of atoms and goal paths of behaviours from one NPC's masks.
#include "deixis/ai/provenance.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace deixis::ai {

namespace {

bool isNullary(const BrainSpec& spec, int predicate) {
    return spec.predicates[static_cast<std::size_t>(predicate)].arity == 0;
}

/// Builds one tree over one slot. Every atom of a unary rule's proof is about the root's slot or nullary,
/// so the predicate index alone identifies an atom of the tree.
class TreeBuilder {
public:
    TreeBuilder(const BrainSpec& spec, const Program& program, std::span<const RuleMask> masks, int slot)
        : spec_(spec), program_(program), masks_(masks), slot_(slot),
          visited_(spec.predicates.size(), false), rank_(spec.predicates.size(), -1),
          rulesOf_(spec.predicates.size()) {
        for (std::size_t r = 0; r < program.rules.size(); ++r) {
            const int head = program.rules[r].head;
            if (head >= 0 && static_cast<std::size_t>(head) < rulesOf_.size()) rulesOf_[static_cast<std::size_t>(head)].push_back(static_cast<int>(r));
        }
        // File order, whatever order the strata put the rules in: "the first rule" means the first one written.
        for (auto& list : rulesOf_)
            std::sort(list.begin(), list.end(), [&](int a, int b) {
                const Rule& x = program.rules[static_cast<std::size_t>(a)];
                const Rule& y = program.rules[static_cast<std::size_t>(b)];
                return x.line != y.line ? x.line < y.line : (x.col != y.col ? x.col < y.col : a < b);
            });
        computeRanks();
    }

    ProofNode build(int predicate, bool negated, int fromRule, int literal) {
        ProofNode n;
        n.atom = atomOf(predicate);
        n.negated = negated;
        n.fromRule = fromRule;
        n.literal = literal;
        n.truth = truth(predicate);
        if (predicate < 0 || static_cast<std::size_t>(predicate) >= spec_.predicates.size()) {
            n.kind = ProofKind::Undefined;
            return n;
        }
        const PredicateKind kind = spec_.predicates[static_cast<std::size_t>(predicate)].kind;
        if (kind != PredicateKind::Derived) {
            n.kind = ProofKind::Sensor;
            return n;
        }
        const std::vector<int>& rules = rulesOf_[static_cast<std::size_t>(predicate)];
        if (rules.empty()) {
            n.kind = n.truth ? ProofKind::Inconsistent : ProofKind::Undefined;
            return n;
        }
        n.kind = n.truth ? ProofKind::Rule : ProofKind::Failed;
        if (visited_[static_cast<std::size_t>(predicate)]) {
            n.repeated = true;
            n.kind = n.truth ? ProofKind::Rule : ProofKind::Failed;
            if (n.truth) n.rule = chooseRule(predicate);
            return n;
        }
        visited_[static_cast<std::size_t>(predicate)] = true;
        if (n.truth) prove(n, predicate, rules);
        else refute(n, rules);
        return n;
    }

private:
    Atom atomOf(int predicate) const {
        if (predicate < 0 || static_cast<std::size_t>(predicate) >= spec_.predicates.size()) return {predicate, slot_};
        return {predicate, isNullary(spec_, predicate) ? -1 : slot_};
    }
    bool truth(int predicate) const {
        if (predicate < 0 || static_cast<std::size_t>(predicate) >= masks_.size()) return false;
        return atomTruth(masks_, atomOf(predicate));
    }
    bool literalHolds(const RuleLiteral& l) const { return truth(l.predicate) != l.negated; }
    bool bodyHolds(const Rule& r) const {
        return std::all_of(r.body.begin(), r.body.end(), [&](const RuleLiteral& l) { return literalHolds(l); });
    }

    // The stage at which each true atom was first derived (host-written atoms at 0): a rule may prove its
    // head only from positive atoms of lower stages, so recursion never proves an atom from itself.
    // Negated literals are in lower strata (the program is stratified): their truth is final already.
    void computeRanks() {
        for (std::size_t p = 0; p < spec_.predicates.size(); ++p)
            if (spec_.predicates[p].kind != PredicateKind::Derived && truth(static_cast<int>(p))) rank_[p] = 0;
        for (bool changed = true; changed;) {
            changed = false;
            for (const Rule& r : program_.rules) {
                if (r.head < 0 || static_cast<std::size_t>(r.head) >= rank_.size()) continue;
                if (rank_[static_cast<std::size_t>(r.head)] >= 0 || !truth(r.head) || !bodyHolds(r)) continue;
                int stage = 0;
                bool ready = true;
                for (const RuleLiteral& l : r.body) {
                    if (l.negated) continue;
                    const int k = rank_[static_cast<std::size_t>(l.predicate)];
                    if (k < 0) ready = false;
                    stage = std::max(stage, k);
                }
                if (!ready) continue;
                rank_[static_cast<std::size_t>(r.head)] = stage + 1;
                changed = true;
            }
        }
    }

    // The first rule in file order whose body holds from atoms derived before the head; -1 when none.
    int chooseRule(int predicate) const {
        const int own = rank_[static_cast<std::size_t>(predicate)];
        if (own < 0) return -1;
        for (const int r : rulesOf_[static_cast<std::size_t>(predicate)]) {
            const Rule& rule = program_.rules[static_cast<std::size_t>(r)];
            if (!bodyHolds(rule)) continue;
            const bool founded = std::all_of(rule.body.begin(), rule.body.end(), [&](const RuleLiteral& l) {
                if (l.negated) return true;
                const int k = rank_[static_cast<std::size_t>(l.predicate)];
                return k >= 0 && k < own;
            });
            if (founded) return r;
        }
        return -1;
    }

    void prove(ProofNode& n, int predicate, const std::vector<int>& rules) {
        n.rule = chooseRule(predicate);
        if (n.rule < 0) {
            n.kind = ProofKind::Inconsistent;
            return;
        }
        for (const int r : rules)
            if (r != n.rule && bodyHolds(program_.rules[static_cast<std::size_t>(r)])) n.alsoBy.push_back(r);
        const Rule& rule = program_.rules[static_cast<std::size_t>(n.rule)];
        for (std::size_t i = 0; i < rule.body.size(); ++i)
            n.children.push_back(build(rule.body[i].predicate, rule.body[i].negated, n.rule, static_cast<int>(i)));
    }

    void refute(ProofNode& n, const std::vector<int>& rules) {
        for (const int r : rules) {
            const Rule& rule = program_.rules[static_cast<std::size_t>(r)];
            const auto failed = std::find_if(rule.body.begin(), rule.body.end(),
                                             [&](const RuleLiteral& l) { return !literalHolds(l); });
            if (failed == rule.body.end()) {
                // A rule whose body holds derives its head: a false head here means foreign masks.
                n.kind = ProofKind::Inconsistent;
                continue;
            }
            n.children.push_back(build(failed->predicate, failed->negated, r, static_cast<int>(failed - rule.body.begin())));
        }
    }

    const BrainSpec& spec_;
    const Program& program_;
    std::span<const RuleMask> masks_;
    int slot_;
    std::vector<bool> visited_;
    std::vector<int> rank_;
    std::vector<std::vector<int>> rulesOf_;
};

const PreconditionDecl* preconditionsOf(const BrainSpec& spec, int predicate) {
    for (const PreconditionDecl& d : spec.preconditions)
        if (d.predicate == predicate) return &d;
    return nullptr;
}

/// A static chain from a goal's predicate to a target predicate through precondition lists.
struct Link {
    int predicate;
    int precondition;  // index in the previous predicate's list, -1 first
    bool negated;
};

void chains(const BrainSpec& spec, int target, std::vector<Link>& path, std::vector<std::vector<Link>>& out,
            bool& truncated) {
    if (path.size() > spec.predicates.size()) return;  // the network rejects cycles; this only bounds foreign specs
    const Link& last = path.back();
    if (last.predicate == target) {
        if (static_cast<int>(out.size()) >= kMaxGoalPaths) {
            truncated = true;
            return;
        }
        out.push_back(path);
    }
    const PreconditionDecl* pre = preconditionsOf(spec, last.predicate);
    if (!pre) return;
    for (std::size_t k = 0; k < pre->conditions.size(); ++k) {
        path.push_back({pre->conditions[k].predicate, static_cast<int>(k), pre->conditions[k].negated});
        chains(spec, target, path, out, truncated);
        path.pop_back();
    }
}

bool bit(std::span<const SlotMask> masks, int predicate, int slot) {
    if (predicate < 0 || static_cast<std::size_t>(predicate) >= masks.size() || slot < 0 || slot >= 64) return false;
    return ((masks[static_cast<std::size_t>(predicate)] >> slot) & 1u) != 0;
}

/// Whether goal `d` asserts anything on `slot`, the atom that made it, and how much.
void assertion(const GoalInputs& in, const GoalDecl& d, int slot, GoalPath& path) {
    const BrainSpec& spec = *in.spec;
    path.conditionNegated = d.whenNegated;
    if (d.when < 0) return;  // host-asserted: the brain says nothing about where
    const int slots = in.network->slots();
    const bool self = isNullary(spec, d.predicate);
    const bool nullaryWhen = isNullary(spec, d.when);
    auto condition = [&](int s) { return bit(in.masks, d.when, s) != d.whenNegated; };
    if (self) {
        // A self goal lands on slot 0 whenever its condition holds (nullary), or holds of some held object.
        if (slot != 0) return;
        if (nullaryWhen) {
            if (!condition(0)) return;
            path.condition = {d.when, -1};
        } else {
            int found = -1;
            for (int s = 0; s < slots && found < 0; ++s)
                if (((in.occupied >> s) & 1u) && condition(s)) found = s;
            if (found < 0) return;
            path.condition = {d.when, found};
        }
    } else {
        if (!((in.occupied >> slot) & 1u) || !condition(slot)) return;
        path.condition = {d.when, nullaryWhen ? -1 : slot};
    }
    float value = static_cast<float>(d.strength);
    if (d.scaleFunction >= 0 && in.functions != nullptr) {
        value = value * in.functions[static_cast<std::size_t>(d.scaleFunction) * static_cast<std::size_t>(slots) +
                                     static_cast<std::size_t>(slot)];
        if (!std::isfinite(value)) value = 0.0f;
    }
    path.contribution = value;
}

/// Follows the strength down one chain exactly as GoalNetwork::evaluate routes it on `slot`.
void follow(const GoalInputs& in, GoalPath& path, int slot) {
    const BrainSpec& spec = *in.spec;
    for (std::size_t i = 0; i < path.steps.size(); ++i) {
        const GoalStep& step = path.steps[i];
        const bool last = i + 1 == path.steps.size();
        const int at = static_cast<int>(i);
        if (step.strength == 0.0f) {
            path.end = PathEnd::Zero;
            path.at = at;
            return;
        }
        if (step.strength < 0.0f) {
            path.end = !step.holds ? PathEnd::Satisfied : last ? PathEnd::Reaches : PathEnd::Undone;
            path.at = path.end == PathEnd::Reaches ? -1 : at;
            return;
        }
        if (step.holds) {
            path.end = PathEnd::Satisfied;
            path.at = at;
            return;
        }
        int first = -1;  // the first unsatisfied precondition takes the strength
        if (const PreconditionDecl* pre = preconditionsOf(spec, step.predicate))
            for (std::size_t k = 0; k < pre->conditions.size(); ++k) {
                const RuleLiteral& c = pre->conditions[k];
                const bool unsatisfied = bit(in.masks, c.predicate, slot) == c.negated;  // the literal fails
                if (unsatisfied) {
                    first = static_cast<int>(k);
                    break;
                }
            }
        if (last) {
            path.end = first < 0 ? PathEnd::Reaches : PathEnd::Diverted;
            path.at = first < 0 ? -1 : at;
            path.divertedTo = first;
            return;
        }
        const GoalStep& next = path.steps[i + 1];
        if (first == next.precondition) continue;
        const bool nextUnsatisfied = next.negated ? next.holds : !next.holds;
        if (!nextUnsatisfied) {
            path.end = PathEnd::Satisfied;
            path.at = at + 1;
        } else {
            path.end = PathEnd::Diverted;
            path.at = at;
            path.divertedTo = first;
        }
        return;
    }
}

}  // namespace

bool atomTruth(std::span<const RuleMask> masks, Atom atom) {
    if (atom.predicate < 0 || static_cast<std::size_t>(atom.predicate) >= masks.size()) return false;
    const int s = atom.slot < 0 ? 0 : atom.slot;
    if (s >= 64) return false;
    return ((masks[static_cast<std::size_t>(atom.predicate)] >> s) & 1u) != 0;
}

ProofNode explainAtom(const BrainSpec& spec, const Program& program, std::span<const RuleMask> masks, int slots,
                      Atom atom) {
    const int slot = std::clamp(atom.slot, 0, std::max(0, std::min(slots, kMaxRuleSlots) - 1));
    TreeBuilder builder(spec, program, masks.first(std::min(masks.size(), spec.predicates.size())), slot);
    return builder.build(atom.predicate, false, -1, -1);
}

AtomParse parseAtom(const BrainSpec& spec, std::string_view text, int slots) {
    AtomParse out;
    auto trim = [](std::string_view s) {
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
        return s;
    };
    text = trim(text);
    std::string_view name = text;
    int slot = -1;
    if (const std::size_t open = text.find('('); open != std::string_view::npos) {
        name = trim(text.substr(0, open));
        if (text.back() != ')') {
            out.error = "atom '" + std::string(text) + "' lacks its closing ')'";
            return out;
        }
        const std::string_view arg = trim(text.substr(open + 1, text.size() - open - 2));
        if (arg.empty() || arg.size() > 2 || !std::all_of(arg.begin(), arg.end(), [](char c) { return c >= '0' && c <= '9'; })) {
            out.error = "atom '" + std::string(text) + "': the argument must be a slot number 0.." + std::to_string(slots - 1);
            return out;
        }
        slot = std::stoi(std::string(arg));
        if (slot >= slots) {
            out.error = "atom '" + std::string(text) + "': slot " + std::to_string(slot) + " is past the last slot (" +
                        std::to_string(slots - 1) + ")";
            return out;
        }
    }
    const int p = name == "true" ? spec.findPredicate("$true") : spec.findPredicate(name);
    if (name.empty() || p < 0) {
        out.error = "unknown predicate '" + std::string(name) + "' (not in this brain)";
        return out;
    }
    const PredicateInfo& info = spec.predicates[static_cast<std::size_t>(p)];
    if (info.kind == PredicateKind::Function) {
        out.error = "'" + info.name + "' is a function (a number per slot), not a predicate";
        return out;
    }
    if (!info.live) {
        out.error = "'" + info.name + "' is not computed by this brain: no goal, behaviour or output needs it";
        return out;
    }
    if (info.arity == 1 && slot < 0) {
        out.error = "'" + info.name + "' is about a slot: write " + info.name + "(SLOT), SLOT 0.." + std::to_string(slots - 1);
        return out;
    }
    if (info.arity == 0 && slot >= 0) {
        out.error = "'" + info.name + "' is nullary: write it without a slot";
        return out;
    }
    out.atom = {p, slot};
    out.ok = true;
    return out;
}

std::string predicateLabel(const BrainSpec& spec, int predicate) {
    if (predicate < 0 || static_cast<std::size_t>(predicate) >= spec.predicates.size()) return "p" + std::to_string(predicate);
    const std::string& name = spec.predicates[static_cast<std::size_t>(predicate)].name;
    return name == "$true" ? "true" : name;
}

std::string atomLabel(const BrainSpec& spec, Atom atom, bool negated) {
    std::string s = negated ? "\\+ " : "";
    s += predicateLabel(spec, atom.predicate);
    if (atom.slot >= 0) s += "(" + std::to_string(atom.slot) + ")";
    return s;
}

std::string ruleText(const BrainSpec& spec, const Rule& rule) {
    auto literal = [&](int p, bool negated) {
        std::string s = negated ? "\\+ " : "";
        s += predicateLabel(spec, p);
        if (p >= 0 && static_cast<std::size_t>(p) < spec.predicates.size() && !isNullary(spec, p)) s += "(X)";
        return s;
    };
    std::string s = literal(rule.head, false);
    for (std::size_t i = 0; i < rule.body.size(); ++i)
        s += (i == 0 ? " :- " : ", ") + literal(rule.body[i].predicate, rule.body[i].negated);
    return s + ".";
}

BehaviorExplanation explainBehavior(const GoalInputs& in, int behavior, int slot) {
    BehaviorExplanation out;
    out.behavior = behavior;
    out.slot = slot;
    if (!in.spec || !in.network || !in.scratch || behavior < 0 ||
        static_cast<std::size_t>(behavior) >= in.spec->behaviors.size() || slot < 0 || slot >= in.network->slots())
        return out;
    const BrainSpec& spec = *in.spec;
    const std::span<const float> bs = in.network->behaviorStrength(*in.scratch, behavior);
    if (!bs.empty()) out.strength = bs[static_cast<std::size_t>(slot)];
    out.choice = in.network->best(*in.scratch, behavior, in.lastUsed);
    const int target = spec.behaviors[static_cast<std::size_t>(behavior)].achieves;
    for (std::size_t g = 0; g < spec.goals.size(); ++g) {
        std::vector<std::vector<Link>> found;
        std::vector<Link> start{{spec.goals[g].predicate, -1, false}};
        chains(spec, target, start, found, out.truncated);
        for (const std::vector<Link>& chain : found) {
            if (static_cast<int>(out.paths.size()) >= kMaxGoalPaths) {
                out.truncated = true;
                break;
            }
            GoalPath path;
            path.goal = static_cast<int>(g);
            for (const Link& l : chain) {
                GoalStep step;
                step.predicate = l.predicate;
                step.precondition = l.precondition;
                step.negated = l.negated;
                step.holds = bit(in.masks, l.predicate, slot);
                const std::span<const float> s = in.network->strength(*in.scratch, l.predicate);
                if (!s.empty()) step.strength = s[static_cast<std::size_t>(slot)];
                path.steps.push_back(step);
            }
            assertion(in, spec.goals[g], slot, path);
            if (path.contribution != 0.0f) follow(in, path, slot);
            out.paths.push_back(std::move(path));
        }
    }
    return out;
}

int findBehavior(const BrainSpec& spec, std::string_view name) {
    for (std::size_t b = 0; b < spec.behaviors.size(); ++b)
        if (spec.behaviors[b].name == name) return static_cast<int>(b);
    return -1;
}

}  // namespace deixis::ai
