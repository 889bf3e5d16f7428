// `brain eval`: the closure of a rule file over ground facts, 64 objects per chunk, printed as sorted atoms.
#include <algorithm>
#include <map>

#include "rule_front.hpp"

namespace deixis::ai {
namespace {

constexpr const char* kFactsPrefix = "$facts:";  // hidden input predicate when a rule head also has facts

// A constant as SWI-Prolog's writeq prints it (atoms quoted when needed, integers without leading zeros).
std::string canonicalConstant(const detail::Term& t) {
    if (t.kind == detail::Term::Kind::Atom) return detail::quoteAtom(t.name);
    if (t.kind == detail::Term::Kind::Int) {
        std::string s = t.name;
        bool neg = !s.empty() && s[0] == '-';
        std::string digits = s.substr(neg ? 1 : 0);
        std::size_t nz = digits.find_first_not_of('0');
        digits = nz == std::string::npos ? "0" : digits.substr(nz);
        return (neg && digits != "0" ? "-" : "") + digits;
    }
    return t.name;
}

}  // namespace

EvalResult evalRulesAndFacts(std::string_view rules, std::string_view rulesFile, std::string_view facts,
                             std::string_view factsFile, EvalEngine engine) {
    EvalResult out;
    CompileOptions opt;
    opt.fileName = std::string(rulesFile);
    opt.evalMode = true;
    detail::Front front = detail::checkClauses(detail::readClauses(rules, rulesFile), opt);

    // Facts: ground p(c) or q. Each new name becomes a host-written predicate.
    detail::ReadResult factRead = detail::readClauses(facts, factsFile);
    std::vector<Diagnostic> factDiags = factRead.diagnostics;
    auto factError = [&](const detail::Term& t, std::string msg) {
        factDiags.push_back({std::string(factsFile), t.line, t.col, Severity::Error, std::move(msg)});
    };
    std::map<std::string, int> predIndex;
    for (std::size_t i = 0; i < front.spec.predicates.size(); ++i)
        predIndex[front.spec.predicates[i].name] = static_cast<int>(i);
    std::vector<bool> hasRules(front.spec.predicates.size(), false);
    for (const detail::SourceRule& r : front.rules) hasRules[static_cast<std::size_t>(r.rule.head)] = true;

    struct Fact {
        int predicate;
        int object;  // -1 for nullary
    };
    std::vector<Fact> parsed;
    std::map<std::string, int> objectIndex;
    std::vector<std::string> objects;
    std::map<int, int> inputOf;  // predicate -> register written with its facts
    for (const detail::Term& t : factRead.clauses) {
        int arity = 0;
        if (t.kind == detail::Term::Kind::Compound && t.args.size() == 1 && t.name != ":-" && t.name != "\\+")
            arity = 1;
        else if (t.kind != detail::Term::Kind::Atom) {
            factError(t, "FACTS holds ground facts only, such as hero(o1). or afraid.");
            continue;
        }
        const detail::Term* arg = arity ? &t.args[0] : nullptr;
        if (arg && arg->kind != detail::Term::Kind::Atom && arg->kind != detail::Term::Kind::Int &&
            arg->kind != detail::Term::Kind::Float) {
            factError(*arg, arg->kind == detail::Term::Kind::Var ? "a fact must be ground: variable " + arg->name
                                                                 : std::string("a fact's argument must be a constant"));
            continue;
        }
        int p;
        auto it = predIndex.find(t.name);
        if (it == predIndex.end()) {
            PredicateInfo info;
            info.name = t.name;
            info.arity = arity;
            info.kind = arity ? PredicateKind::Sensory : PredicateKind::Nullary;
            info.line = t.line;
            info.col = t.col;
            p = static_cast<int>(front.spec.predicates.size());
            front.spec.predicates.push_back(info);
            hasRules.push_back(false);
            predIndex[t.name] = p;
        } else {
            p = it->second;
            const PredicateInfo& info = front.spec.predicates[static_cast<std::size_t>(p)];
            if (info.arity != arity) {
                factError(t, "arity mismatch: " + detail::quoteAtom(t.name) + "/" + std::to_string(arity) +
                                 " here, but " + detail::indicator(info) + " at " + std::string(rulesFile) + ":" +
                                 std::to_string(info.line) + ":" + std::to_string(info.col));
                continue;
            }
        }
        if (!inputOf.count(p)) {
            if (!hasRules[static_cast<std::size_t>(p)]) {
                front.spec.predicates[static_cast<std::size_t>(p)].kind =
                    arity ? PredicateKind::Sensory : PredicateKind::Nullary;
                inputOf[p] = p;
            } else {
                // Facts and rules for one predicate: the facts go to a hidden input, joined by a rule.
                PredicateInfo hidden = front.spec.predicates[static_cast<std::size_t>(p)];
                hidden.name = kFactsPrefix + hidden.name;
                hidden.kind = arity ? PredicateKind::Sensory : PredicateKind::Nullary;
                int h = static_cast<int>(front.spec.predicates.size());
                front.spec.predicates.push_back(hidden);
                hasRules.push_back(false);
                detail::SourceRule join;
                join.rule.head = p;
                join.rule.body.push_back({h, false});
                join.literalPos.emplace_back(t.line, t.col);
                front.rules.push_back(join);
                inputOf[p] = h;
            }
        }
        int obj = -1;
        if (arg) {
            std::string c = canonicalConstant(*arg);
            auto o = objectIndex.find(c);
            if (o == objectIndex.end()) {
                obj = static_cast<int>(objects.size());
                objectIndex[c] = obj;
                objects.push_back(c);
            } else {
                obj = o->second;
            }
        }
        parsed.push_back({inputOf[p], obj});
    }
    out.diagnostics = front.diagnostics;
    out.diagnostics.insert(out.diagnostics.end(), factDiags.begin(), factDiags.end());
    if (!out.ok()) return out;
    Program prog = detail::compileFront(front, opt);
    out.diagnostics = front.diagnostics;
    out.diagnostics.insert(out.diagnostics.end(), factDiags.begin(), factDiags.end());
    if (!out.ok()) return out;

    // Unary rules relate one object to itself only, so chunks of 64 objects are independent "NPCs".
    const int chunks = std::max<int>(1, static_cast<int>((objects.size() + 63) / 64));
    const std::size_t np = front.spec.predicates.size();
    std::vector<RuleMask> in(np * static_cast<std::size_t>(chunks), 0);
    for (const Fact& f : parsed) {
        if (f.object < 0) {
            for (int c = 0; c < chunks; ++c) in[static_cast<std::size_t>(f.predicate) * static_cast<std::size_t>(chunks) + static_cast<std::size_t>(c)] = ~RuleMask{0};
        } else {
            in[static_cast<std::size_t>(f.predicate) * static_cast<std::size_t>(chunks) + static_cast<std::size_t>(f.object / 64)] |=
                RuleMask{1} << (f.object % 64);
        }
    }
    std::vector<RuleMask> result(np * static_cast<std::size_t>(chunks), 0);
    auto at = [&](std::vector<RuleMask>& v, std::size_t p, int c) -> RuleMask& {
        return v[p * static_cast<std::size_t>(chunks) + static_cast<std::size_t>(c)];
    };
    auto isInput = [&](std::size_t p) {
        PredicateKind k = front.spec.predicates[p].kind;
        return k == PredicateKind::Sensory || k == PredicateKind::Nullary;
    };
    if (engine == EvalEngine::Batched) {
        BatchedExecutor ex(prog, chunks, 64);
        for (std::size_t p = 0; p < np; ++p)
            if (isInput(p))
                for (int c = 0; c < chunks; ++c) ex.setMask(c, static_cast<int>(p), at(in, p, c));
        ex.run();
        for (std::size_t p = 0; p < np; ++p)
            for (int c = 0; c < chunks; ++c) at(result, p, c) = ex.mask(c, static_cast<int>(p));
    } else {
        for (int c = 0; c < chunks; ++c) {
            ScalarExecutor sx(prog);
            NaiveExecutor nx(prog, 64);
            for (std::size_t p = 0; p < np; ++p)
                if (isInput(p)) {
                    if (engine == EvalEngine::Scalar) sx.setMask(static_cast<int>(p), at(in, p, c));
                    else nx.setMask(static_cast<int>(p), at(in, p, c));
                }
            if (engine == EvalEngine::Scalar) sx.run();
            else nx.run();
            for (std::size_t p = 0; p < np; ++p)
                at(result, p, c) = engine == EvalEngine::Scalar ? sx.mask(static_cast<int>(p)) : nx.mask(static_cast<int>(p));
        }
    }

    for (std::size_t p = 0; p < np; ++p) {
        const PredicateInfo& info = front.spec.predicates[p];
        // '$facts:p' inputs and the built-in '$true' are the compiler's; functions have no truth value.
        if (info.name.rfind('$', 0) == 0 || info.kind == PredicateKind::Function) continue;
        const std::string name = detail::quoteAtom(info.name);
        if (info.arity == 0) {
            if (at(result, p, 0) & 1u) out.lines.push_back(name + ".");
            continue;
        }
        for (std::size_t o = 0; o < objects.size(); ++o)
            if ((at(result, p, static_cast<int>(o / 64)) >> (o % 64)) & 1u)
                out.lines.push_back(name + "(" + objects[o] + ").");
    }
    std::sort(out.lines.begin(), out.lines.end());
    return out;
}

}  // namespace deixis::ai
