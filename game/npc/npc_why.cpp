// `deixis why`: one monster's derivations, goal paths and resource grants after a tick, as text and JSON.
#include "npc/npc_why.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>
#include <vector>

#include "deixis/ai/provenance.hpp"
#include "npc_handles.hpp"

namespace deixis::game {

namespace {

using nlohmann::json;

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string metres(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f m", static_cast<double>(v));
    return buf;
}

/// Everything the explanation reads of one NPC, gathered once.
struct Mind {
    const World* world = nullptr;
    const NpcPopulation* p = nullptr;
    const NpcBrainDef* def = nullptr;
    int npc = 0;
    std::uint32_t entity = 0;
    std::uint32_t tick = 0;
    std::string file;  // the brain file as shown
    std::vector<ai::SlotMask> masks;
    ai::GoalScratch scratch;
    ai::SlotMask occupied = 0;
    ai::SlotMask visible = 0;

    const ai::BrainSpec& spec() const { return def->brain.spec; }
    const SlotObject& object(int slot) const {
        return p->slot[static_cast<std::size_t>(npc) * static_cast<std::size_t>(p->slots) + static_cast<std::size_t>(slot)];
    }
    const NpcBody& body() const { return p->body[static_cast<std::size_t>(npc)]; }
    bool held(int slot) const { return slot >= 0 && ((occupied >> slot) & 1u); }
    std::string at(int line) const { return file + ":" + std::to_string(line); }
    int sensorOf(int predicate) const {
        for (int s = 0; s < kSensorCount; ++s)
            if (def->sensor[static_cast<std::size_t>(s)] == predicate) return s;
        return -1;
    }
};

/// "hero #0", "grunt #17", "treasure #40".
std::string objectLabel(const Mind& m, const SlotObject& so) {
    std::string kind = entityKindName(so.kind);
    if (so.kind == EntityKind::Monster && m.world->alive(so.id)) kind = monsterKindName(m.world->monsterKindAt(so.id.index));
    return kind + " #" + std::to_string(so.id.index);
}

/// "slot 3 = grunt #17 at 4.2 m, visible" (what perception showed at this tick's sense).
std::string slotText(const Mind& m, int slot) {
    if (!m.held(slot)) return "slot " + std::to_string(slot) + " (empty)";
    const SlotObject& so = m.object(slot);
    std::string s = "slot " + std::to_string(slot) + " = " + objectLabel(m, so) + " at " + metres(so.distance);
    if ((m.visible >> slot) & 1u) s += ", visible";
    else if (so.seenTick + 1 < m.tick) s += " (as last seen, at tick " + std::to_string(so.seenTick) + ")";
    return s;
}

/// What the world showed for one sensor atom: the object in the slot and the fact the sensor tests.
std::string sensorNote(const Mind& m, ai::Atom a) {
    const int sensor = m.sensorOf(a.predicate);
    const float r = m.world->params().perceptionRadius;
    const NpcBody& body = m.body();
    const bool on = ai::atomTruth(m.masks, a);
    switch (sensor) {
        case kSenseHeroPowered: return on ? "the hero drank a potion and is powered" : "the hero is not powered";
        case kSenseCarrying: return on ? "it carries loot" : "it carries nothing";
        case kSenseHurt: return "health " + std::to_string(body.health) + " of " + std::to_string(body.startHealth);
        case kSenseSeesHero: return on ? "a slot holds the hero, in sight or heard" : "no slot holds the hero in sight or hearing";
        case kSenseSeesLoot: return on ? "a slot holds treasure or a key in sight" : "no treasure or key in sight";
        default: break;
    }
    if (a.slot < 0) return "written by the game";
    std::string s = slotText(m, a.slot);
    if (!m.held(a.slot)) return s;
    const SlotObject& so = m.object(a.slot);
    switch (sensor) {
        case kSenseVisible:
            s += (m.visible >> a.slot) & 1u ? " (in sight at the last full sense)" : " (not in sight at the last full sense)";
            break;
        case kSenseHeard: s += " (heard means within the " + metres(r) + " perception radius)"; break;
        case kSenseNear: s += " (near means within " + metres(kNearDistance) + ")"; break;
        case kSenseTouching: s += " (touching means within " + metres(body.radius + so.radius + kTouchSlack) + ")"; break;
        case kSenseFar: s += " (far means at least " + metres(kFarFraction * r) + " away)"; break;
        case kSenseLost: s += " (lost means unseen for " + std::to_string(kLostTicks) + " ticks, or its last place reached)"; break;
        case kSenseWatched: s += " (watched means inside its gaze cone)"; break;
        default: break;
    }
    return s;
}

const char* kindName(ai::ProofKind k) {
    switch (k) {
        case ai::ProofKind::Sensor: return "sensor";
        case ai::ProofKind::Rule: return "rule";
        case ai::ProofKind::Failed: return "failed";
        case ai::ProofKind::Undefined: return "undefined";
        case ai::ProofKind::Inconsistent: return "inconsistent";
    }
    return "sensor";
}

std::string ruleAt(const Mind& m, int rule) {
    const ai::Rule& r = m.def->brain.program.rules[static_cast<std::size_t>(rule)];
    return m.at(r.line);
}

json ruleJson(const Mind& m, int rule) {
    const ai::Rule& r = m.def->brain.program.rules[static_cast<std::size_t>(rule)];
    return {{"at", m.at(r.line)}, {"text", ai::ruleText(m.spec(), r)}};
}

json proofJson(const Mind& m, const ai::ProofNode& n, bool failedParent = false) {
    json j = {{"atom", ai::atomLabel(m.spec(), n.atom)}, {"negated", n.negated}, {"truth", n.truth},
              {"holds", n.holds()}, {"kind", kindName(n.kind)}, {"slot", n.atom.slot}};
    if (n.kind == ai::ProofKind::Sensor) j["world"] = sensorNote(m, n.atom);
    if (n.rule >= 0) j["rule"] = ruleJson(m, n.rule);
    if (failedParent) j["fails_rule"] = ruleJson(m, n.fromRule);  // the rule this literal made fail
    json also = json::array();
    for (int r : n.alsoBy) also.push_back(ruleJson(m, r));
    if (!also.empty()) j["also_by"] = also;
    if (n.repeated) j["repeated"] = true;
    json kids = json::array();
    for (const ai::ProofNode& c : n.children) kids.push_back(proofJson(m, c, n.kind == ai::ProofKind::Failed));
    j["children"] = kids;
    return j;
}

/// One node's line: `prey(0) true, by grunt.pl:19 prey(X) :- ...`, `\+ hero_powered holds (false): sensor ...`.
void proofText(const Mind& m, const ai::ProofNode& n, int depth, std::string& out, bool root) {
    const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
    std::string line = pad + ai::atomLabel(m.spec(), n.atom, n.negated);
    if (root) line += n.truth ? " is true" : " is false";
    else if (n.negated) line += std::string(n.holds() ? " holds" : " fails") + " (" + ai::atomLabel(m.spec(), n.atom) + (n.truth ? " true)" : " false)");
    else line += n.truth ? " true" : " false";
    switch (n.kind) {
        case ai::ProofKind::Sensor: line += ": sensor, " + sensorNote(m, n.atom); break;
        case ai::ProofKind::Rule:
            if (m.spec().predicates[static_cast<std::size_t>(n.atom.predicate)].name == "$true") line += " (always)";
            else if (n.rule >= 0) line += ", by " + ruleAt(m, n.rule) + "  " + ai::ruleText(m.spec(), m.def->brain.program.rules[static_cast<std::size_t>(n.rule)]);
            break;
        case ai::ProofKind::Failed: line += ", no rule for it holds"; break;
        case ai::ProofKind::Undefined: line += ": no rule defines it (always false)"; break;
        case ai::ProofKind::Inconsistent: line += " (the masks disagree with the rules: not this brain's closure)"; break;
    }
    if (n.repeated) line += " (explained above)";
    if (!n.alsoBy.empty()) {
        line += "; also by";
        for (int r : n.alsoBy) line += " " + ruleAt(m, r);
    }
    out += line + "\n";
    for (const ai::ProofNode& c : n.children) {
        if (n.kind == ai::ProofKind::Failed) {
            const ai::Rule& r = m.def->brain.program.rules[static_cast<std::size_t>(c.fromRule)];
            out += pad + "  rule " + m.at(r.line) + "  " + ai::ruleText(m.spec(), r) + "  fails at:\n";
            proofText(m, c, depth + 2, out, false);
        } else {
            proofText(m, c, depth + 1, out, false);
        }
    }
}

ai::ProofNode explain(const Mind& m, ai::Atom a) {
    return ai::explainAtom(m.spec(), m.def->brain.program, m.masks, m.p->slots, a);
}

std::string goalText(const Mind& m, const ai::GoalDecl& g) {
    const ai::BrainSpec& spec = m.spec();
    std::string s = "goal(" + ai::predicateLabel(spec, g.predicate) + ", " + number(g.strength) + ", ";
    if (g.when < 0) s += "host";
    else s += (g.whenNegated ? "\\+ " : "") + ai::predicateLabel(spec, g.when);
    if (g.scaleFunction >= 0)
        s += ", " + ai::predicateLabel(spec, spec.functions[static_cast<std::size_t>(g.scaleFunction)]);
    return s + ")";
}

const char* endName(ai::PathEnd e) {
    switch (e) {
        case ai::PathEnd::Reaches: return "reaches";
        case ai::PathEnd::NotAsserted: return "not_asserted";
        case ai::PathEnd::Satisfied: return "satisfied";
        case ai::PathEnd::Diverted: return "diverted";
        case ai::PathEnd::Undone: return "undone";
        case ai::PathEnd::Zero: return "zero";
    }
    return "not_asserted";
}

std::string stepAtom(const Mind& m, const ai::GoalStep& st, int slot) {
    return ai::atomLabel(m.spec(), {st.predicate, m.spec().predicates[static_cast<std::size_t>(st.predicate)].arity == 0 ? -1 : slot});
}

/// `goal(struck, 2, prey) grunt.pl:23 +2 -> struck(0) 2, false -> [near] near(0) 2, false -> chase`.
std::string pathText(const Mind& m, const ai::BehaviorExplanation& be, const ai::GoalPath& path) {
    const ai::BrainSpec& spec = m.spec();
    const ai::GoalDecl& g = spec.goals[static_cast<std::size_t>(path.goal)];
    std::string s = goalText(m, g) + " at " + m.at(g.line);
    if (path.end == ai::PathEnd::NotAsserted) {
        if (g.when < 0) return s + ": asserted by the host, which never does in this game";
        if (spec.predicates[static_cast<std::size_t>(g.predicate)].arity == 0 && be.slot != 0)
            return s + ": a self goal (slot 0 only)";
        if (!m.held(be.slot)) return s + ": not asserted, slot " + std::to_string(be.slot) + " is empty";
        if (path.condition.predicate >= 0)
            return s + ": " + ai::atomLabel(spec, path.condition, path.conditionNegated) + " holds, but its scale function is 0 there";
        return s + ": not asserted, its condition " +
               ai::atomLabel(spec, {g.when, spec.predicates[static_cast<std::size_t>(g.when)].arity == 0 ? -1 : be.slot}, g.whenNegated) +
               " does not hold";
    }
    s += " asserts " + number(path.contribution) + " (" + ai::atomLabel(spec, path.condition, path.conditionNegated) + " holds)";
    for (std::size_t i = 0; i < path.steps.size(); ++i) {
        const ai::GoalStep& st = path.steps[i];
        s += " -> ";
        if (st.precondition >= 0) s += std::string("precondition ") + (st.negated ? "\\+ " : "") + ai::predicateLabel(spec, st.predicate) + ": ";
        s += stepAtom(m, st, be.slot) + " strength " + number(st.strength) + (st.holds ? " (true)" : " (false)");
        if (static_cast<int>(i) == path.at) {
            switch (path.end) {
                case ai::PathEnd::Satisfied: return s + ": already achieved, stops here";
                case ai::PathEnd::Zero: return s + ": strengths cancel, stops here";
                case ai::PathEnd::Undone: return s + ": wanted false, so its own behaviour gets it";
                case ai::PathEnd::Diverted: {
                    const ai::PreconditionDecl* pre = nullptr;
                    for (const ai::PreconditionDecl& d : spec.preconditions)
                        if (d.predicate == st.predicate) pre = &d;
                    if (pre && path.divertedTo >= 0) {
                        const ai::RuleLiteral& c = pre->conditions[static_cast<std::size_t>(path.divertedTo)];
                        return s + ": goes to its unsatisfied precondition " + (c.negated ? "\\+ " : "") +
                               ai::predicateLabel(spec, c.predicate) + " first";
                    }
                    return s + ": goes elsewhere";
                }
                default: break;
            }
        }
    }
    return s + " -> " + spec.behaviors[static_cast<std::size_t>(be.behavior)].name;
}

json pathJson(const Mind& m, const ai::BehaviorExplanation& be, const ai::GoalPath& path) {
    const ai::GoalDecl& g = m.spec().goals[static_cast<std::size_t>(path.goal)];
    json steps = json::array();
    for (const ai::GoalStep& st : path.steps)
        steps.push_back({{"atom", stepAtom(m, st, be.slot)}, {"strength", st.strength}, {"holds", st.holds},
                         {"precondition", st.precondition}, {"negated", st.negated}});
    json j = {{"goal", goalText(m, g)}, {"at", m.at(g.line)}, {"contribution", path.contribution},
              {"end", endName(path.end)}, {"stop", path.at}, {"steps", steps}, {"text", pathText(m, be, path)}};
    j["condition"] = path.condition.predicate >= 0 ? json(ai::atomLabel(m.spec(), path.condition, path.conditionNegated)) : json(nullptr);
    return j;
}

/// One behaviour on one slot: its paths, the derivation of each condition that made a goal apply, and
/// (when it received strength) why the predicate it achieves is not achieved yet.
void behaviorPart(const Mind& m, int b, int slot, bool all, std::string& text, json& list) {
    const ai::BrainSpec& spec = m.spec();
    ai::GoalInputs in;
    in.spec = &spec;
    in.network = &*m.def->brain.goals;
    in.scratch = &m.scratch;
    in.masks = m.masks;
    in.occupied = m.occupied;
    in.functions = m.def->functionCount() > 0 ? m.p->functions.row(m.npc) : nullptr;
    in.lastUsed = m.p->memory.lastUsedRow(m.npc);
    const ai::BehaviorExplanation be = ai::explainBehavior(in, b, slot);
    const std::string& name = spec.behaviors[static_cast<std::size_t>(b)].name;
    // The choice the tick made (act has since marked the granted slots used, so a recomputed tie-break
    // could differ).
    const ai::BehaviorChoice& made = m.p->choices[static_cast<std::size_t>(m.npc) * static_cast<std::size_t>(m.def->behaviorCount()) +
                                                  static_cast<std::size_t>(b)];
    const bool chosen = made.active() && made.slot == slot;
    const int achieves = spec.behaviors[static_cast<std::size_t>(b)].achieves;
    const bool self = spec.predicates[static_cast<std::size_t>(achieves)].arity == 0;  // its slot means nothing
    text += "behaviour " + name + (self ? " (about the monster itself)" : " on " + slotText(m, slot)) + ": strength " + number(be.strength);
    text += chosen ? " (its target this tick)\n"
                   : made.active() ? " (its target this tick is slot " + std::to_string(made.slot) + ")\n"
                                        : " (inactive this tick)\n";
    json j = {{"behavior", name}, {"slot", slot}, {"self", self}, {"strength", be.strength}, {"chosen", chosen},
              {"target_slot", made.active() ? json(made.slot) : json(nullptr)}};
    json paths = json::array();
    json conditions = json::array();
    std::vector<int> explained;
    int hidden = 0;
    for (const ai::GoalPath& path : be.paths) {
        const bool reaches = path.end == ai::PathEnd::Reaches;
        if (!all && !reaches) {
            ++hidden;
            continue;
        }
        text += "  goal path: " + pathText(m, be, path) + "\n";
        paths.push_back(pathJson(m, be, path));
        // The condition that made the goal apply (or, when it did not, the atom that failed).
        const ai::GoalDecl& g = spec.goals[static_cast<std::size_t>(path.goal)];
        if (g.when < 0) continue;
        ai::Atom cond = path.condition;
        if (cond.predicate < 0) {
            if (spec.predicates[static_cast<std::size_t>(g.predicate)].arity == 0 && slot != 0) continue;
            cond = {g.when, spec.predicates[static_cast<std::size_t>(g.when)].arity == 0 ? -1 : slot};
        }
        const int key = cond.predicate * 65 + cond.slot + 1;
        if (std::find(explained.begin(), explained.end(), key) != explained.end()) continue;
        explained.push_back(key);
        const ai::ProofNode proof = explain(m, cond);
        std::string tree;
        proofText(m, proof, 3, tree, true);
        text += "    condition:\n" + tree;
        conditions.push_back(proofJson(m, proof));
    }
    j["paths"] = paths;
    j["conditions"] = conditions;
    const ai::Atom want{achieves, spec.predicates[static_cast<std::size_t>(achieves)].arity == 0 ? -1 : slot};
    if (be.strength != 0.0f) {
        const ai::ProofNode proof = explain(m, want);
        std::string tree;
        proofText(m, proof, 3, tree, true);
        text += std::string("    it ") + (be.strength > 0 ? "wants " : "wants to undo ") + ai::atomLabel(spec, want) + ", now:\n" + tree;
        j["achieves"] = proofJson(m, proof);
    }
    if (hidden > 0) text += "  (" + std::to_string(hidden) + " other goal path" + (hidden > 1 ? "s do" : " does") + " not reach it; --not lists them)\n";
    list.push_back(j);
}

/// Every resource: who holds it, for which slot and priority, and who asked for it and lost.
void resourcePart(const Mind& m, std::string& text, json& out) {
    const NpcPopulation& p = *m.p;
    const NpcBrainDef& d = *m.def;
    const ai::BrainSpec& spec = m.spec();
    const int nb = d.behaviorCount();
    std::vector<ai::ResourceRequest> req(static_cast<std::size_t>(std::max(1, nb)) * (spec.resources.size() + 1));
    const int nreq = resourceRequests(d, std::span<const ai::BehaviorChoice>(p.choices.data() + static_cast<std::size_t>(m.npc) * static_cast<std::size_t>(nb),
                                                                            static_cast<std::size_t>(nb)),
                                      req);
    const auto nr = static_cast<std::size_t>(p.arbiter.resources());
    const ai::ResourceGrant* grants = p.grants.data() + static_cast<std::size_t>(m.npc) * nr;
    text += "resources:\n";
    out = json::array();
    for (std::size_t r = 0; r < nr; ++r) {
        const ai::ResourceGrant& g = grants[r];
        const std::string& rname = spec.resources[r];
        json j = {{"resource", rname}};
        std::string line = "  " + rname + ": ";
        if (g.behavior < 0) {
            line += "idle (nobody asked)";
            j["holder"] = nullptr;
        } else {
            const std::string& bname = spec.behaviors[static_cast<std::size_t>(g.behavior)].name;
            line += bname + (g.slot >= 0 ? " (slot " + std::to_string(g.slot) + ", " : " (looking where it goes, ") +
                    "priority " + number(g.priority) + ", held " + std::to_string(p.arbiter.heldTicks(m.npc, static_cast<int>(r))) + " ticks)";
            j["holder"] = bname;
            j["slot"] = g.slot;
            j["priority"] = g.priority;
            j["held_ticks"] = p.arbiter.heldTicks(m.npc, static_cast<int>(r));
        }
        json lost = json::array();
        std::string lostText;
        for (int i = 0; i < nreq; ++i) {
            const ai::ResourceRequest& q = req[static_cast<std::size_t>(i)];
            if (q.resource != static_cast<int>(r) || q.behavior == g.behavior) continue;
            const std::string& bname = spec.behaviors[static_cast<std::size_t>(q.behavior)].name;
            const float credit = p.arbiter.credit(m.npc, static_cast<int>(r), q.behavior);
            lostText += (lostText.empty() ? "" : ", ") + bname + " (priority " + number(q.priority) + ", credit " + number(credit) + ")";
            lost.push_back({{"behavior", bname}, {"priority", q.priority}, {"credit", credit}});
        }
        if (!lostText.empty()) line += "; lost by " + lostText;
        j["lost"] = lost;
        text += line + "\n";
        out.push_back(j);
    }
}

/// The slots a behaviour is explained on: its target, or (inactive) every held slot (slot 0 when none).
std::vector<int> slotsFor(const Mind& m, const ai::BehaviorChoice& c) {
    if (c.active()) return {c.slot};
    std::vector<int> out;
    for (int s = 0; s < m.p->slots; ++s)
        if (m.held(s)) out.push_back(s);
    if (out.empty()) out.push_back(0);
    return out;
}

/// Reads one NPC's mind as the last tick left it; goal strengths are recomputed for it alone (evaluateBatch
/// keeps only the choices), as traces do.
void readMind(const NpcPopulation& pop, int npc, const World& world, std::uint32_t entityIndex, const WhyQuery& query,
              Mind& m) {
    m.world = &world;
    m.p = &pop;
    m.def = &pop.brain();
    m.npc = npc;
    m.entity = entityIndex;
    m.tick = world.tickCount();
    m.file = m.def->file;
    if (!query.relativeTo.empty()) {
        // Only path arithmetic: nothing is read from the disk here.
        const std::filesystem::path rel = std::filesystem::path(m.file).lexically_relative(query.relativeTo);
        if (!rel.empty() && *rel.begin() != "..") m.file = rel.generic_string();
    }
    for (int pr = 0; pr < pop.stride; ++pr) m.masks.push_back(pop.executor->mask(npc, pr));
    m.occupied = pop.memory.occupied(npc);
    m.visible = pop.visible[static_cast<std::size_t>(npc)] & m.occupied;
    const ai::GoalNetwork& goals = *m.def->brain.goals;
    m.scratch = goals.makeScratch();
    goals.evaluate(m.masks.data(), nullptr, m.def->functionCount() > 0 ? pop.functions.row(npc) : nullptr, m.scratch, m.occupied);
}

/// The heading and the working memory.
json memoryPart(const Mind& m, const WhyQuery& query, std::string& text) {
    text = std::string(monsterKindName(m.p->kind())) + " #" + std::to_string(m.entity) + " after tick " +
           std::to_string(m.tick) + " (brain " + m.file + ")\n";
    text += "memory:";
    json slots = json::array();
    for (int s = 0; s < m.p->slots; ++s) {
        if (!m.held(s)) continue;
        const SlotObject& so = m.object(s);
        text += " " + slotText(m, s) + ";";
        slots.push_back({{"slot", s}, {"object", objectLabel(m, so)}, {"entity", so.id.index}, {"kind", entityKindName(so.kind)},
                         {"distance", so.distance}, {"visible", ((m.visible >> s) & 1u) != 0}});
    }
    if (slots.empty()) text += " empty";
    else text.pop_back();
    text += "\n";
    const NpcBody& body = m.body();
    return {{"tick", m.tick}, {"entity", m.entity}, {"kind", monsterKindName(m.p->kind())}, {"brain", m.file},
            {"position", {body.position.x, body.position.y}}, {"memory", slots},
            {"query", {{"atom", query.atom.empty() ? json(nullptr) : json(query.atom)}, {"not", query.whyNot}}}};
}

/// ATOM: a behaviour by name (`chase`, `chase(0)`), else a predicate atom of the brain. False with `error`
/// set when it names nothing the brain has.
bool atomPart(const Mind& m, const WhyQuery& query, std::string& text, json& j, json& behaviors, std::string& error) {
    const ai::BrainSpec& spec = m.spec();
    const ai::BehaviorChoice* choice = m.p->choices.data() + static_cast<std::size_t>(m.npc) * static_cast<std::size_t>(m.def->behaviorCount());
    const std::string& t = query.atom;
    const std::size_t open = t.find('(');
    std::string name = t.substr(0, open);
    name = name.substr(0, name.find_last_not_of(' ') + 1);
    const int b = ai::findBehavior(spec, name);
    if (b < 0 || spec.findPredicate(name) >= 0) {
        const ai::AtomParse parsed = ai::parseAtom(spec, t, m.p->slots);
        if (!parsed.ok) {
            error = parsed.error;
            return false;
        }
        const ai::ProofNode proof = explain(m, parsed.atom);
        if (query.whyNot && proof.truth) text += ai::atomLabel(spec, parsed.atom) + " is true, not false: its proof\n";
        if (!query.whyNot && !proof.truth) text += ai::atomLabel(spec, parsed.atom) + " is false: what failed\n";
        proofText(m, proof, 0, text, true);
        j["atoms"] = json::array({proofJson(m, proof)});
        return true;
    }
    std::vector<int> on = slotsFor(m, choice[b]);
    if (open != std::string::npos) {
        std::string arg = t.substr(open + 1);
        if (!arg.empty() && arg.back() == ')') arg.pop_back();
        const bool digits = !arg.empty() && arg.size() <= 2 && std::all_of(arg.begin(), arg.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || std::stoi(arg) >= m.p->slots) {
            error = "atom '" + t + "': the argument must be a slot number 0.." + std::to_string(m.p->slots - 1);
            return false;
        }
        on = {std::stoi(arg)};
    }
    const bool active = choice[b].active() && (open == std::string::npos || choice[b].slot == on.front());
    if (query.whyNot && active) text += name + " is active, not inactive: why it is\n";
    if (!query.whyNot && !active) text += name + " is not active there: why not\n";
    for (int s : on) behaviorPart(m, b, s, !active || query.whyNot, text, behaviors);
    return true;
}

}  // namespace

WhyAnswer explainMonster(const NpcSystem& npcs, const World& world, std::uint32_t entityIndex, const WhyQuery& query) {
    WhyAnswer a;
    const auto [pop, npc] = npcs.mindOf(world, entityIndex);
    if (!pop) {
        a.error = world.aliveAt(entityIndex) ? "entity " + std::to_string(entityIndex) + " is a " +
                                                   entityKindName(world.kindAt(entityIndex)) + ", not a monster with a brain"
                                             : "no live monster with id " + std::to_string(entityIndex);
        return a;
    }
    Mind m;
    readMind(*pop, npc, world, entityIndex, query, m);
    std::string text;
    json j = memoryPart(m, query, text);
    json behaviors = json::array();
    if (!query.atom.empty()) {
        if (!atomPart(m, query, text, j, behaviors, a.error)) return a;
    } else {
        // The active behaviours, strongest first (as the arbiter sees them), or with --not the inactive ones.
        const std::size_t nb = static_cast<std::size_t>(m.def->behaviorCount());
        const ai::BehaviorChoice* choice = pop->choices.data() + static_cast<std::size_t>(npc) * nb;
        std::vector<int> order;
        for (std::size_t b = 0; b < nb; ++b)
            if (choice[b].active() != query.whyNot) order.push_back(static_cast<int>(b));
        std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
            return std::fabs(choice[x].strength) > std::fabs(choice[y].strength);
        });
        if (order.empty()) text += query.whyNot ? "every behaviour is active\n" : "no behaviour is active\n";
        for (int b : order)
            for (int s : slotsFor(m, choice[b])) behaviorPart(m, b, s, query.whyNot, text, behaviors);
    }
    j["behaviors"] = behaviors;
    json resources;
    resourcePart(m, text, resources);
    j["resources"] = resources;
    a.ok = true;
    a.text = std::move(text);
    a.json = j.dump();
    return a;
}

}  // namespace deixis::game
