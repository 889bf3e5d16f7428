// Brain-file parser and checker: every diagnostic kind at its exact line:col, declarations, and the spec.
#include <catch2/catch.hpp>

#include <string>

#include "deixis/ai/rules.hpp"

using namespace deixis::ai;

namespace {

CompiledBrain compile(const std::string& text, bool eval = false) {
    CompileOptions opt;
    opt.fileName = "b.pl";
    opt.evalMode = eval;
    return compileBrain(text, opt);
}

// The one error of a file, formatted; fails the test if there is not exactly one.
std::string onlyError(const std::string& text, bool eval = false) {
    CompiledBrain b = compile(text, eval);
    std::vector<std::string> errors;
    for (const Diagnostic& d : b.diagnostics)
        if (d.severity == Severity::Error) errors.push_back(format(d));
    INFO(text);
    REQUIRE(errors.size() == 1);
    REQUIRE_FALSE(b.ok());
    return errors[0];
}

}  // namespace

TEST_CASE("rules: syntax errors carry the position of the offending token", "[rules][check]") {
    CHECK(onlyError("p(X) :- q(X)\nr(X) :- s(X).\n").rfind("b.pl:2:1: error: expected an operator or '.'", 0) == 0);
    CHECK(onlyError("p(X) :- q(X).\nr(X) :- s(X)") == "b.pl:2:13: error: missing '.' at the end of the clause");
    CHECK(onlyError("p(X) :- q(X,).\n").rfind("b.pl:1:13: error: unexpected ')'", 0) == 0);
    CHECK(onlyError("/* open\np(X) :- q(X).\n") == "b.pl:1:1: error: unterminated /* comment");
    CHECK(onlyError("p(X) :- 'q(X).\n").rfind("b.pl:1:9: error: unterminated quoted text", 0) == 0);
    CHECK(onlyError("p(X) :- q(X), \"s\".\n").rfind("b.pl:1:15: error: strings are not supported", 0) == 0);
    CHECK(onlyError("p([H|T]).\n").rfind("b.pl:1:5: error: list tails", 0) == 0);
}

TEST_CASE("rules: a syntax error does not hide errors in later clauses", "[rules][check]") {
    CompiledBrain b = compile("p(X) :- .\nq(X) :- r(X, Y).\n");
    REQUIRE(b.diagnostics.size() >= 2);
    CHECK(format(b.diagnostics[0]).rfind("b.pl:1:9: error:", 0) == 0);
    CHECK(format(b.diagnostics[1]).rfind("b.pl:2:9: error: r/2: only unary and nullary", 0) == 0);
}

TEST_CASE("rules: arity mismatch names both uses", "[rules][check]") {
    CHECK(onlyError("p(X) :- q(X).\nr :- q.\n") ==
          "b.pl:2:6: error: arity mismatch: q/0 used here, but q/1 at line 1:9");
    CHECK(onlyError("p(X) :- q(X, X).\n").rfind("b.pl:1:9: error: q/2: only unary and nullary predicates", 0) == 0);
}

TEST_CASE("rules: one variable per clause, no constants in rules", "[rules][check]") {
    CHECK(onlyError("p(X) :- q(X), r(Y).\n") ==
          "b.pl:1:17: error: second variable Y in the clause: rules are over one variable (X at line 1:3)");
    CHECK(onlyError("p(X) :- q(X), r(_).\n").find("b.pl:1:17: error: second variable _") == 0);
    CHECK(onlyError("p(X) :- q(X), r(chair7).\n").rfind("b.pl:1:17: error: constant argument chair7 in a rule body", 0) == 0);
    CHECK(onlyError("p(a) :- q(X).\n").rfind("b.pl:1:3: error: constant argument a in a rule head", 0) == 0);
    CHECK(onlyError("p(3).\n").rfind("b.pl:1:3: error: constant argument 3", 0) == 0);
    CHECK(onlyError("p(f(X)) :- q(X).\n").rfind("b.pl:1:3: error: compound argument f/1", 0) == 0);
}

TEST_CASE("rules: a nullary head cannot depend on a unary literal", "[rules][check]") {
    CHECK(onlyError("alarm :- enemy(X).\n").rfind("b.pl:1:10: error: nullary head alarm/0 cannot depend on unary enemy/1", 0) == 0);
}

TEST_CASE("rules: unsupported body constructs are rejected where they are", "[rules][check]") {
    CHECK(onlyError("p(X) :- q(X), X = a.\n").rfind("b.pl:1:17: error: '=' is not supported in rule bodies", 0) == 0);
    CHECK(onlyError("p(X) :- q(X), \\+ (r(X), s(X)).\n").rfind("b.pl:1:15: error: \\+ applies to one atom", 0) == 0);
    CHECK(onlyError("p(X) :- (q(X) -> r(X) ; s(X)).\n").rfind("b.pl:1:15: error: '->' is not supported", 0) == 0);
    CHECK(onlyError("X :- q(X).\n").rfind("b.pl:1:1: error: a variable cannot be the head", 0) == 0);
}

TEST_CASE("rules: recursion through negation is an error naming the cycle", "[rules][check]") {
    CHECK(onlyError("p(X) :- s(X), \\+ q(X).\nq(X) :- p(X).\n") ==
          "b.pl:1:18: error: recursion through negation: p/1 -> \\+ q/1 -> p/1 (predicates on the cycle: "
          "p/1, q/1); the program is not stratified");
    CHECK(onlyError("win(X) :- move(X), \\+ win(X).\n").find("win/1 -> \\+ win/1 (predicates on the cycle: win/1)") !=
          std::string::npos);
    // A longer cycle a -> b -> \+ c -> a, reported once with all three names.
    std::string e = onlyError("a(X) :- b(X).\nb(X) :- s(X), \\+ c(X).\nc(X) :- a(X).\n");
    CHECK(e.rfind("b.pl:2:18: error: recursion through negation: b/1 -> \\+ c/1 -> a/1 -> b/1", 0) == 0);
    CHECK(e.find("(predicates on the cycle: a/1, b/1, c/1)") != std::string::npos);
}

TEST_CASE("rules: positive recursion and negation across strata are fine", "[rules][check]") {
    CompiledBrain b = compile("a(X) :- b(X), c(X).\nb(X) :- a(X).\nb(X) :- s(X).\nd(X) :- s(X), \\+ a(X).\n");
    REQUIRE(b.ok());
    CHECK(b.diagnostics.empty());
}

TEST_CASE("rules: sensors, functions and rules do not mix", "[rules][check]") {
    CHECK(onlyError(":- sensor(hero/1).\nhero(X) :- enemy(X).\n") ==
          "b.pl:2:1: error: hero/1 is declared a sensor: the host writes it, so no rule may define it");
    CHECK(onlyError(":- function(distance/1).\n:- sensor(s/1).\nnear(X) :- s(X), distance(X).\n")
              .rfind("b.pl:3:18: error: distance/1 is a function", 0) == 0);
    CHECK(onlyError(":- sensor(q/1).\np(X) :- q(X).\n:- sensor(p/1).\n").rfind("b.pl:3:11: error: p/1 is defined by rules above", 0) == 0);
    CHECK(onlyError(":- sensor(p/2).\n").rfind("b.pl:2", 0) != 0);
    CHECK(onlyError(":- sensor(hero).\n").rfind("b.pl:1:11: error: sensor expects name/arity", 0) == 0);
}

TEST_CASE("rules: undefined predicates warn in a declared brain, are inputs in a plain rule file", "[rules][check]") {
    CompiledBrain declared = compile(":- sensor(hero/1).\nchase(X) :- hero(X), visble(X).\n");
    REQUIRE(declared.ok());
    REQUIRE(declared.diagnostics.size() == 1);
    CHECK(format(declared.diagnostics[0]).rfind("b.pl:2:22: warning: visble/1 is neither a sensor nor defined", 0) == 0);
    CHECK(declared.spec.predicates[static_cast<std::size_t>(declared.spec.findPredicate("visble"))].kind ==
          PredicateKind::Derived);

    CompiledBrain plain = compile("chase(X) :- hero(X), visible(X), \\+ afraid.\n");
    REQUIRE(plain.ok());
    CHECK(plain.diagnostics.empty());
    CHECK(plain.spec.predicates[static_cast<std::size_t>(plain.spec.findPredicate("hero"))].kind == PredicateKind::Sensory);
    CHECK(plain.spec.predicates[static_cast<std::size_t>(plain.spec.findPredicate("afraid"))].kind == PredicateKind::Nullary);
    CHECK(compile("chase(X) :- hero(X).\n", true).diagnostics.empty());
}

TEST_CASE("rules: comments, quoted atoms, disjunction and directives parse", "[rules][check]") {
    CompiledBrain b = compile(
        "% line comment\n"
        "/* block\n   comment */\n"
        ":- dynamic hero/1, visible/1.\n"
        ":- table 'big one'/1.\n"
        "'big one'(X) :- hero(X) ; visible(X). % trailing\n"
        "ok :- \\+ hurt, true.\n");
    INFO((b.diagnostics.empty() ? std::string() : format(b.diagnostics[0])));
    REQUIRE(b.ok());
    CHECK(b.diagnostics.empty());
    int big = b.spec.findPredicate("big one");
    REQUIRE(big >= 0);
    CHECK(b.program.rules.size() == 3);  // the `;` became two clauses
    CHECK(b.spec.predicates[static_cast<std::size_t>(big)].line == 6);
    CHECK(b.spec.predicates[static_cast<std::size_t>(big)].col == 1);
    CompiledBrain w = compile(":- frobnicate(1).\n");
    REQUIRE(w.diagnostics.size() == 1);
    CHECK(format(w.diagnostics[0]).rfind("b.pl:1:4: warning: unknown directive frobnicate/1 ignored", 0) == 0);
}

TEST_CASE("rules: declarations become a BrainSpec by index", "[rules][spec]") {
    CompiledBrain b = compile(
        ":- sensor([chair/1, near/1, facing_away/1, sitting_on/1]).\n"
        ":- sensor(tired/0).\n"
        ":- function(distance/1).\n"
        "wants_seat(X) :- chair(X), tired.\n"
        "goal(sitting_on, 2.5, wants_seat).\n"
        "goal(near, -0.5, true, distance).\n"
        "precondition(sitting_on, [near, \\+ facing_away]).\n"
        "behavior(goto, near, [resource(legs, 2)]).\n"
        "behavior(turn, facing_away, [resource(legs, 1), resource(gaze, 3)]).\n"
        "behavior(sit, sitting_on, []).\n");
    INFO((b.diagnostics.empty() ? std::string() : format(b.diagnostics[0])));
    REQUIRE(b.ok());
    CHECK(b.diagnostics.empty());
    const BrainSpec& s = b.spec;
    auto idx = [&](const char* n) { return s.findPredicate(n); };
    CHECK(s.predicates[static_cast<std::size_t>(idx("chair"))].kind == PredicateKind::Sensory);
    CHECK(s.predicates[static_cast<std::size_t>(idx("tired"))].kind == PredicateKind::Nullary);
    CHECK(s.predicates[static_cast<std::size_t>(idx("distance"))].kind == PredicateKind::Function);
    CHECK(s.predicates[static_cast<std::size_t>(idx("wants_seat"))].kind == PredicateKind::Derived);
    REQUIRE(s.goals.size() == 2);
    CHECK(s.goals[0].predicate == idx("sitting_on"));
    CHECK(s.goals[0].strength == 2.5);
    CHECK(s.goals[0].when == idx("wants_seat"));
    CHECK(s.goals[1].strength == -0.5);
    CHECK(s.goals[1].when == idx("$true"));
    CHECK(s.goals[1].scaleFunction == 0);
    REQUIRE(s.preconditions.size() == 1);
    REQUIRE(s.preconditions[0].conditions.size() == 2);
    CHECK(s.preconditions[0].conditions[0].predicate == idx("near"));
    CHECK_FALSE(s.preconditions[0].conditions[0].negated);
    CHECK(s.preconditions[0].conditions[1].predicate == idx("facing_away"));
    CHECK(s.preconditions[0].conditions[1].negated);
    REQUIRE(s.behaviors.size() == 3);
    CHECK(s.behaviors[1].name == "turn");
    CHECK(s.behaviors[1].achieves == idx("facing_away"));
    REQUIRE(s.resources == std::vector<std::string>{"legs", "gaze"});
    REQUIRE(s.behaviors[1].resources.size() == 2);
    CHECK(s.behaviors[1].resources[1].resource == 1);
    CHECK(s.behaviors[1].resources[1].priority == 3.0);
    CHECK(s.behaviors[2].resources.empty());
}

TEST_CASE("rules: malformed declarations are positioned errors", "[rules][spec]") {
    CHECK(onlyError("goal(near, strong, true).\n").rfind("b.pl:1:12: error: the goal's strength must be a number", 0) == 0);
    CHECK(onlyError("goal(near, 1, X).\n").rfind("b.pl:1:15: error: the goal's condition", 0) == 0);
    CHECK(onlyError("precondition(sit, near).\n").rfind("b.pl:1:19: error: the preconditions must be a list", 0) == 0);
    CHECK(onlyError("behavior(go, near, [legs]).\n").rfind("b.pl:1:21: error: expected resource(Name, Priority)", 0) == 0);
    CHECK(onlyError("behavior(go, near, []).\nbehavior(go, far, []).\n")
              .rfind("b.pl:2:10: error: behavior go is already declared at line 1:1", 0) == 0);
    CHECK(onlyError("behavior(go, near, []).\nbehavior(run, near, []).\n")
              .rfind("b.pl:2:15: error: near/1 is already achieved by behavior go", 0) == 0);
    CHECK(onlyError("precondition(sit, [near]).\nprecondition(sit, [far]).\n")
              .rfind("b.pl:2:1: error: preconditions of sit/1 are already declared at line 1:1", 0) == 0);
    CHECK(onlyError("goal(near, 1, true, speed).\n").rfind("b.pl:1:21: error: the goal's scale must be a declared function", 0) == 0);
}
