// Turns a brain's goal/precondition/behavior declarations into GoalNetwork input, and loads a whole brain.
#include <algorithm>

#include "deixis/ai/brain.hpp"

namespace deixis::ai {

GoalNetworkSpec goalNetworkSpec(const BrainSpec& spec, int slots, std::string_view file) {
    GoalNetworkSpec g;
    g.predicateCount = static_cast<int>(spec.predicates.size());
    g.behaviorCount = static_cast<int>(spec.behaviors.size());
    g.functionCount = static_cast<int>(spec.functions.size());
    g.slots = slots;
    g.file = std::string(file);
    for (const PredicateInfo& p : spec.predicates) {
        g.predicateNames.push_back(p.name);
        g.nullary.push_back(p.arity == 0 ? 1 : 0);
    }
    // One GoalPredicateSpec per predicate that has preconditions or a behavior, in predicate order.
    for (int p = 0; p < g.predicateCount; ++p) {
        GoalPredicateSpec gp;
        gp.predicate = p;
        bool any = false;
        for (const PreconditionDecl& d : spec.preconditions)
            if (d.predicate == p) {
                for (const RuleLiteral& l : d.conditions) gp.preconditions.push_back({l.predicate, l.negated});
                gp.pos = {d.line, d.col};
                any = true;
            }
        for (std::size_t b = 0; b < spec.behaviors.size(); ++b)
            if (spec.behaviors[b].achieves == p) {
                gp.behavior = static_cast<int>(b);
                if (!any) gp.pos = {spec.behaviors[b].line, spec.behaviors[b].col};
                any = true;
            }
        if (any) g.goals.push_back(std::move(gp));
    }
    for (const GoalDecl& d : spec.goals) {
        GoalAssertionSpec a;
        a.predicate = d.predicate;
        a.strength = static_cast<float>(d.strength);
        a.whenPredicate = d.when;
        a.whenNegated = d.whenNegated;
        a.scaleFunction = d.scaleFunction;
        a.pos = {d.line, d.col};
        g.assertions.push_back(a);
    }
    return g;
}

Brain loadBrain(std::string_view source, const CompileOptions& options, int slots) {
    Brain b;
    CompiledBrain c = compileBrain(source, options);
    b.spec = std::move(c.spec);
    b.program = std::move(c.program);
    b.diagnostics = std::move(c.diagnostics);
    if (hasErrors(b.diagnostics)) return b;
    GoalNetworkBuild built = GoalNetwork::build(goalNetworkSpec(b.spec, slots, options.fileName));
    b.goals = std::move(built.network);
    for (Diagnostic& d : built.diagnostics) {
        if (d.file.empty()) d.file = options.fileName;
        b.diagnostics.push_back(std::move(d));
    }
    std::stable_sort(b.diagnostics.begin(), b.diagnostics.end(), [](const Diagnostic& x, const Diagnostic& y) {
        return x.line != y.line ? x.line < y.line : x.col < y.col;
    });
    return b;
}

std::string describeGoalNetwork(const Brain& brain) {
    if (!brain.goals) return {};
    std::vector<std::string> predicates, behaviors;
    for (const PredicateInfo& p : brain.spec.predicates) predicates.push_back(p.name);
    for (const BehaviorDecl& b : brain.spec.behaviors) behaviors.push_back(b.name);
    return brain.goals->describe(predicates, behaviors);
}

}  // namespace deixis::ai
