// GoalNetwork::describe: the canonical text of a built network (equal texts = the same network).
#include "deixis/ai/goals.hpp"

#include <charconv>

namespace deixis::ai {

namespace {

std::string named(const std::vector<std::string>& names, int index, char fallback) {
    std::string out;
    if (index >= 0 && static_cast<std::size_t>(index) < names.size() && !names[static_cast<std::size_t>(index)].empty())
        out = names[static_cast<std::size_t>(index)];
    else
        out.assign(1, fallback).append(std::to_string(index));  // not `+`: GCC 12 warns falsely (-Wrestrict)
    out += '#';
    out += std::to_string(index);
    return out;
}

// The shortest decimal text that reads back as exactly this float (so equal text = equal bits).
std::string exact(float v) {
    char buf[64];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace

std::string GoalNetwork::describe(const std::vector<std::string>& predicateNames,
                                  const std::vector<std::string>& behaviorNames) const {
    auto pred = [&](int p) { return named(predicateNames, p, 'p'); };
    std::string out = "goal network: " + std::to_string(slots_) + " slots, " + std::to_string(predicateCount_) +
                      " predicates, " + std::to_string(behaviorCount_) + " behaviors, " +
                      std::to_string(functionCount_) + " functions, " + std::to_string(nodes_.size()) + " nodes, " +
                      std::to_string(assertions_.size()) + " asserted goals\n";
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
        const Node& node = nodes_[n];
        out += "node " + std::to_string(n) + ' ' + pred(node.predicate) + " behavior " +
               (node.behavior >= 0 ? named(behaviorNames, node.behavior, 'b') : std::string("none")) + " preconditions [";
        for (int k = 0; k < node.preCount; ++k) {
            const std::size_t pk = static_cast<std::size_t>(node.firstPre + k);
            if (k > 0) out += ", ";
            if (preNegated_[pk]) out += "\\+ ";
            out += pred(prePredicate_[pk]);
        }
        out += "]\n";
    }
    for (std::size_t i = 0; i < assertions_.size(); ++i) {
        const Assertion& a = assertions_[i];
        out += "goal " + std::to_string(i) + ' ' + pred(nodes_[static_cast<std::size_t>(a.node)].predicate);
        out += " strength " + exact(a.strength) + " when " + (a.whenNegated ? "\\+ " : "") + pred(a.whenPredicate);
        out += a.nullaryWhen ? " (nullary condition)" : " (unary condition)";
        out += a.self ? " self goal" : " object goal";
        out += " scale ";
        if (a.scaleFunction >= 0) {
            out += 'f';  // appended, not "f" + to_string: GCC 12 warns falsely (-Wrestrict)
            out += std::to_string(a.scaleFunction);
        } else {
            out += "none";
        }
        out += '\n';
    }
    return out;
}

std::string describe(const GoalNetwork& network, const std::vector<std::string>& predicateNames,
                     const std::vector<std::string>& behaviorNames) {
    return network.describe(predicateNames, behaviorNames);
}

}  // namespace deixis::ai
