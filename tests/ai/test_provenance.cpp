// Provenance: proofs of true atoms, failures of false ones, and goal paths, on small crafted brains.
#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

#include "deixis/ai/brain.hpp"
#include "deixis/ai/provenance.hpp"

using namespace deixis::ai;

namespace {

/// A brain run to closure on given sensor masks (one NPC, 8 slots), as a host would leave it.
struct Closure {
    Brain brain;
    std::vector<RuleMask> masks;

    int p(const std::string& name) const { return brain.spec.findPredicate(name); }
    ProofNode why(const std::string& name, int slot) const {
        const int pr = p(name);
        return explainAtom(brain.spec, brain.program, masks, 8, {pr, brain.spec.predicates[static_cast<std::size_t>(pr)].arity ? slot : -1});
    }
    int line(int rule) const { return brain.program.rules[static_cast<std::size_t>(rule)].line; }
};

Closure closure(const std::string& text, const std::map<std::string, RuleMask>& sensors) {
    Closure c;
    c.brain = loadBrain(text, {}, 8);
    std::string errors;
    for (const Diagnostic& d : c.brain.diagnostics) errors += format(d) + "\n";
    INFO(errors);
    REQUIRE(c.brain.ok());
    ScalarExecutor ex(c.brain.program);
    for (const auto& [name, mask] : sensors) {
        const int pr = c.p(name);
        REQUIRE(pr >= 0);
        ex.setMask(pr, c.brain.spec.predicates[static_cast<std::size_t>(pr)].arity ? mask : (mask ? ~RuleMask{0} : 0));
    }
    ex.run();
    for (int pr = 0; pr < c.brain.program.numPredicates; ++pr) c.masks.push_back(ex.mask(pr) & allSlots(8));
    return c;
}

}  // namespace

TEST_CASE("a chain of three rules is proved rule by rule down to the sensors", "[provenance]") {
    const Closure c = closure(":- sensor([a/1, b/1, c/1]).\n"
                              "r1(X) :- a(X).\n"
                              "r2(X) :- r1(X), b(X).\n"
                              "r3(X) :- r2(X), c(X).\n",
                              {{"a", 0b100}, {"b", 0b100}, {"c", 0b110}});
    const ProofNode root = c.why("r3", 2);
    CHECK(root.truth);
    REQUIRE(root.kind == ProofKind::Rule);
    CHECK(c.line(root.rule) == 4);
    CHECK(ruleText(c.brain.spec, c.brain.program.rules[static_cast<std::size_t>(root.rule)]) == "r3(X) :- r2(X), c(X).");
    REQUIRE(root.children.size() == 2);
    const ProofNode& r2 = root.children[0];
    CHECK(atomLabel(c.brain.spec, r2.atom) == "r2(2)");
    REQUIRE(r2.kind == ProofKind::Rule);
    CHECK(c.line(r2.rule) == 3);
    CHECK(root.children[1].kind == ProofKind::Sensor);
    CHECK(atomLabel(c.brain.spec, root.children[1].atom) == "c(2)");
    REQUIRE(r2.children.size() == 2);
    const ProofNode& r1 = r2.children[0];
    REQUIRE(r1.kind == ProofKind::Rule);
    CHECK(c.line(r1.rule) == 2);
    REQUIRE(r1.children.size() == 1);
    CHECK(r1.children[0].kind == ProofKind::Sensor);
    CHECK(r1.children[0].truth);
    CHECK(atomLabel(c.brain.spec, r1.children[0].atom) == "a(2)");

    SECTION("--not on slot 1 names the first atom that failed, all the way down") {
        const ProofNode no = c.why("r3", 1);  // c holds on slot 1, but a and b do not
        CHECK_FALSE(no.truth);
        REQUIRE(no.kind == ProofKind::Failed);
        REQUIRE(no.children.size() == 1);
        CHECK(atomLabel(c.brain.spec, no.children[0].atom) == "r2(1)");
        REQUIRE(no.children[0].kind == ProofKind::Failed);
        const ProofNode& first = no.children[0].children.at(0);
        CHECK(atomLabel(c.brain.spec, first.atom) == "r1(1)");  // the first literal of r2's body fails first
        REQUIRE(first.children.size() == 1);
        CHECK(atomLabel(c.brain.spec, first.children[0].atom) == "a(1)");
        CHECK(first.children[0].kind == ProofKind::Sensor);
        CHECK_FALSE(first.children[0].truth);
    }
}

TEST_CASE("a negated body atom holds when its atom is false, and is what fails when it is true", "[provenance]") {
    const std::string brain = ":- sensor([a/1, q/1, hurt/0]).\n"
                              "p(X) :- a(X), \\+ q(X), \\+ hurt.\n";
    SECTION("true: each negated literal is shown with its false atom") {
        const Closure c = closure(brain, {{"a", 0b1}, {"q", 0}, {"hurt", 0}});
        const ProofNode root = c.why("p", 0);
        REQUIRE(root.kind == ProofKind::Rule);
        REQUIRE(root.children.size() == 3);
        CHECK(root.children[1].negated);
        CHECK_FALSE(root.children[1].truth);
        CHECK(root.children[1].holds());
        CHECK(atomLabel(c.brain.spec, root.children[2].atom, true) == "\\+ hurt");
        CHECK(root.children[2].atom.slot == -1);
    }
    SECTION("false: --not names the negated atom that was true") {
        const Closure c = closure(brain, {{"a", 0b1}, {"q", 0b1}, {"hurt", 0}});
        const ProofNode root = c.why("p", 0);
        CHECK_FALSE(root.truth);
        REQUIRE(root.kind == ProofKind::Failed);
        REQUIRE(root.children.size() == 1);
        const ProofNode& failed = root.children[0];
        CHECK(atomLabel(c.brain.spec, failed.atom, failed.negated) == "\\+ q(0)");
        CHECK(failed.truth);
        CHECK_FALSE(failed.holds());
        CHECK(failed.literal == 1);
    }
}

TEST_CASE("two rules for one head: the first whose body holds is the proof, the others are listed", "[provenance]") {
    const std::string brain = ":- sensor([a/1, b/1]).\n"
                              "h(X) :- a(X).\n"
                              "h(X) :- b(X).\n";
    SECTION("both hold: the first in file order, the second as also") {
        const Closure c = closure(brain, {{"a", 0b1}, {"b", 0b1}});
        const ProofNode root = c.why("h", 0);
        REQUIRE(root.kind == ProofKind::Rule);
        CHECK(c.line(root.rule) == 2);
        REQUIRE(root.alsoBy.size() == 1);
        CHECK(c.line(root.alsoBy[0]) == 3);
    }
    SECTION("only the second holds: it is the proof") {
        const Closure c = closure(brain, {{"a", 0}, {"b", 0b1}});
        const ProofNode root = c.why("h", 0);
        REQUIRE(root.kind == ProofKind::Rule);
        CHECK(c.line(root.rule) == 3);
        CHECK(root.alsoBy.empty());
    }
    SECTION("neither: --not shows each rule with its failing atom") {
        const Closure c = closure(brain, {{"a", 0}, {"b", 0}});
        const ProofNode root = c.why("h", 0);
        REQUIRE(root.kind == ProofKind::Failed);
        REQUIRE(root.children.size() == 2);
        CHECK(c.line(root.children[0].fromRule) == 2);
        CHECK(atomLabel(c.brain.spec, root.children[0].atom) == "a(0)");
        CHECK(c.line(root.children[1].fromRule) == 3);
        CHECK(atomLabel(c.brain.spec, root.children[1].atom) == "b(0)");
    }
}

TEST_CASE("positive recursion never proves an atom from itself", "[provenance]") {
    // The recursive rule comes first and its body holds (reach is true), but reach was derived by the base
    // rule: that is the proof, the recursive one only "also".
    const Closure c = closure(":- sensor([linked/1, near/1]).\n"
                              "reach(X) :- linked(X), reach(X).\n"
                              "reach(X) :- near(X).\n",
                              {{"linked", 0b1}, {"near", 0b1}});
    const ProofNode root = c.why("reach", 0);
    REQUIRE(root.kind == ProofKind::Rule);
    CHECK(c.line(root.rule) == 3);
    REQUIRE(root.alsoBy.size() == 1);
    CHECK(c.line(root.alsoBy[0]) == 2);
    const ProofNode no = c.why("reach", 1);
    REQUIRE(no.kind == ProofKind::Failed);
    CHECK(no.children.size() == 2);
}

TEST_CASE("an atom used twice in one proof is expanded once", "[provenance]") {
    const Closure c = closure(":- sensor([a/1]).\n"
                              "m(X) :- a(X).\n"
                              "l(X) :- m(X).\n"
                              "r(X) :- m(X).\n"
                              "top(X) :- l(X), r(X).\n",
                              {{"a", 0b1}});
    const ProofNode root = c.why("top", 0);
    REQUIRE(root.children.size() == 2);
    const ProofNode& first = root.children[0].children.at(0);
    const ProofNode& second = root.children[1].children.at(0);
    CHECK_FALSE(first.repeated);
    CHECK(first.children.size() == 1);
    CHECK(second.repeated);
    CHECK(second.children.empty());
}

TEST_CASE("parseAtom reads the atoms users type and says what is wrong with the rest", "[provenance]") {
    const Brain b = loadBrain(":- sensor([hero/1, near/1, hurt/0]).\n"
                              "prey(X) :- hero(X), \\+ hurt.\n"
                              "unused(X) :- hero(X).\n"
                              "goal(near, 1, prey).\n"
                              "behavior(chase, near, [resource(legs, 1)]).\n",
                              {}, 8);
    REQUIRE(b.ok());
    const AtomParse ok = parseAtom(b.spec, " prey( 3 ) ", 8);
    REQUIRE(ok.ok);
    CHECK(ok.atom.predicate == b.spec.findPredicate("prey"));
    CHECK(ok.atom.slot == 3);
    CHECK(parseAtom(b.spec, "hurt", 8).ok);
    CHECK(parseAtom(b.spec, "hurt", 8).atom.slot == -1);
    CHECK(parseAtom(b.spec, "flee(1)", 8).error == "unknown predicate 'flee' (not in this brain)");
    CHECK(parseAtom(b.spec, "prey", 8).error == "'prey' is about a slot: write prey(SLOT), SLOT 0..7");
    CHECK(parseAtom(b.spec, "hurt(0)", 8).error == "'hurt' is nullary: write it without a slot");
    CHECK(parseAtom(b.spec, "prey(8)", 8).error == "atom 'prey(8)': slot 8 is past the last slot (7)");
    CHECK(parseAtom(b.spec, "prey(x)", 8).error == "atom 'prey(x)': the argument must be a slot number 0..7");
    CHECK(parseAtom(b.spec, "prey(1", 8).error == "atom 'prey(1' lacks its closing ')'");
    CHECK(parseAtom(b.spec, "unused(0)", 8).error ==
          "'unused' is not computed by this brain: no goal, behaviour or output needs it");
    CHECK(findBehavior(b.spec, "chase") == 0);
    CHECK(findBehavior(b.spec, "flee") == -1);
}

namespace {

/// A behaviour's explanation after GoalNetwork::evaluate on the closure (every slot in `occupied` held).
BehaviorExplanation goalsOf(const Closure& c, const std::string& behavior, int slot, SlotMask occupied) {
    GoalScratch scratch = c.brain.goals->makeScratch();
    c.brain.goals->evaluate(c.masks.data(), nullptr, nullptr, scratch, occupied);
    GoalInputs in;
    in.spec = &c.brain.spec;
    in.network = &*c.brain.goals;
    in.scratch = &scratch;
    in.masks = c.masks;
    in.occupied = occupied;
    return explainBehavior(in, findBehavior(c.brain.spec, behavior), slot);
}

}  // namespace

TEST_CASE("a goal with a \\+ condition reaches its behaviour on the slots where the condition's atom is false",
          "[provenance][goals]") {
    const Closure c = closure(":- sensor([hero/1, friend/1, far/1]).\n"
                              "goal(far, 2.0, \\+ friend).\n"
                              "behavior(flee, far, [resource(legs, 1)]).\n",
                              {{"hero", 0b11}, {"friend", 0b01}, {"far", 0}});
    const BehaviorExplanation foe = goalsOf(c, "flee", 1, 0b11);
    CHECK(foe.strength == 2.0f);
    REQUIRE(foe.paths.size() == 1);
    CHECK(foe.paths[0].end == PathEnd::Reaches);
    CHECK(foe.paths[0].contribution == 2.0f);
    CHECK(foe.paths[0].conditionNegated);
    CHECK(atomLabel(c.brain.spec, foe.paths[0].condition, true) == "\\+ friend(1)");
    CHECK(foe.choice.slot == 1);
    const BehaviorExplanation pal = goalsOf(c, "flee", 0, 0b11);
    CHECK(pal.strength == 0.0f);
    REQUIRE(pal.paths.size() == 1);
    CHECK(pal.paths[0].end == PathEnd::NotAsserted);
    // An empty slot holds nobody: a negated condition is true there, but no goal lands on it.
    const BehaviorExplanation empty = goalsOf(c, "flee", 2, 0b11);
    CHECK(empty.paths[0].end == PathEnd::NotAsserted);
}

TEST_CASE("goal paths follow strength through preconditions and say where it stops", "[provenance][goals]") {
    const std::string brain = ":- sensor([hero/1, near/1, struck/1, hero_powered/0]).\n"
                              "prey(X) :- hero(X), \\+ hero_powered.\n"
                              "goal(struck, 2.0, prey).\n"
                              "precondition(struck, [near]).\n"
                              "behavior(chase, near, [resource(legs, 2)]).\n"
                              "behavior(attack, struck, [resource(legs, 3)]).\n";
    SECTION("not near yet: the goal on struck flows to its precondition near, which chase achieves") {
        const Closure c = closure(brain, {{"hero", 0b1}});
        const BehaviorExplanation be = goalsOf(c, "chase", 0, 0b1);
        REQUIRE(be.paths.size() == 1);
        const GoalPath& path = be.paths[0];
        CHECK(path.end == PathEnd::Reaches);
        REQUIRE(path.steps.size() == 2);
        CHECK(atomLabel(c.brain.spec, {path.steps[0].predicate, 0}) == "struck(0)");
        CHECK(path.steps[0].strength == 2.0f);
        CHECK(path.steps[1].precondition == 0);
        CHECK(path.steps[1].strength == 2.0f);
        CHECK_FALSE(path.steps[1].holds);
        CHECK(atomLabel(c.brain.spec, path.condition) == "prey(0)");
        CHECK(be.strength == 2.0f);
    }
    SECTION("near already: the path to chase stops at near, and attack gets the strength") {
        const Closure c = closure(brain, {{"hero", 0b1}, {"near", 0b1}});
        const BehaviorExplanation chase = goalsOf(c, "chase", 0, 0b1);
        REQUIRE(chase.paths.size() == 1);
        CHECK(chase.paths[0].end == PathEnd::Satisfied);
        CHECK(chase.paths[0].at == 1);
        CHECK(chase.strength == 0.0f);
        const BehaviorExplanation attack = goalsOf(c, "attack", 0, 0b1);
        REQUIRE(attack.paths.size() == 1);
        CHECK(attack.paths[0].end == PathEnd::Reaches);
    }
    SECTION("the hero powered: the condition prey(0) fails, so nothing is asserted") {
        const Closure c = closure(brain, {{"hero", 0b1}, {"hero_powered", 1}});
        const BehaviorExplanation be = goalsOf(c, "chase", 0, 0b1);
        REQUIRE(be.paths.size() == 1);
        CHECK(be.paths[0].end == PathEnd::NotAsserted);
        const ProofNode why = c.why("prey", 0);
        REQUIRE(why.kind == ProofKind::Failed);
        CHECK(atomLabel(c.brain.spec, why.children.at(0).atom, why.children.at(0).negated) == "\\+ hero_powered");
    }
}
