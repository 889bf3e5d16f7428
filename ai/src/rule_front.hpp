// Private: the checked form of a brain file between the checker (rule_check.cpp) and the compiler (rule_compile.cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "deixis/ai/rules.hpp"
#include "rule_syntax.hpp"

namespace deixis::ai::detail {

/// A checked clause with the position of each body literal (for stratification errors).
struct SourceRule {
    Rule rule;
    std::vector<std::pair<int, int>> literalPos;  // line, col per body literal
};

/// Output of the checker: the predicate table, declarations and rules, with every problem found so far.
struct Front {
    BrainSpec spec;
    std::vector<SourceRule> rules;
    std::vector<int> outputs;          // predicates named by :- output(...)
    bool hasDeclarations = false;      // any sensor/function/output/goal/precondition/behavior
    std::vector<Diagnostic> diagnostics;
};

/// Classify and check every clause (rules, facts, directives, declarations).
Front checkClauses(const ReadResult& read, const CompileOptions& options);

/// Stratify, remove dead predicates and emit the flat program; appends errors (negative cycles).
Program compileFront(Front& front, const CompileOptions& options);

/// "name/arity", for messages.
std::string indicator(const PredicateInfo& p);

}  // namespace deixis::ai::detail
