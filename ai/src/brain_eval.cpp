// `brain eval`: the closure of a rule file over ground facts, 64 objects per chunk, printed as sorted atoms.
#include <algorithm>
#include <bit>
#include <map>

#include "rule_front.hpp"

namespace deixis::ai {
namespace {

constexpr const char* kFactsPrefix = "$facts:";  // hidden input predicate when a rule head also has facts
constexpr int kChunksPerPass = 64;               // 64 objects a chunk: 4096 objects evaluated at a time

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

/// FACTS after reading: each fact as (input register, object or -1 for nullary), the object universe in
/// order of first mention, and the problems found.
struct Facts {
    struct Fact {
        int predicate;
        int object;  // -1 for nullary
    };
    std::vector<Fact> parsed;
    std::vector<std::string> objects;
    std::vector<Diagnostic> diagnostics;
};

/// Reads ground facts `p(c).` or `q.` into `front`: each new name becomes a host-written predicate; a
/// predicate that also has rules gets its facts through a hidden input joined to it by one rule.
class FactReader {
public:
    FactReader(detail::Front& front, std::string_view rulesFile, std::string_view factsFile)
        : front_(front), rulesFile_(rulesFile), factsFile_(factsFile) {
        for (std::size_t i = 0; i < front.spec.predicates.size(); ++i)
            predIndex_[front.spec.predicates[i].name] = static_cast<int>(i);
        hasRules_.assign(front.spec.predicates.size(), false);
        for (const detail::SourceRule& r : front.rules) hasRules_[static_cast<std::size_t>(r.rule.head)] = true;
    }

    Facts read(std::string_view text) {
        detail::ReadResult factRead = detail::readClauses(text, factsFile_);
        out_.diagnostics = factRead.diagnostics;
        for (const detail::Term& t : factRead.clauses) add(t);
        return std::move(out_);
    }

private:
    void error(const detail::Term& t, std::string msg) {
        out_.diagnostics.push_back({std::string(factsFile_), t.line, t.col, Severity::Error, std::move(msg)});
    }

    void add(const detail::Term& t) {
        int arity = 0;
        if (t.kind == detail::Term::Kind::Compound && t.args.size() == 1 && t.name != ":-" && t.name != "\\+")
            arity = 1;
        else if (t.kind != detail::Term::Kind::Atom)
            return error(t, "FACTS holds ground facts only, such as hero(o1). or afraid.");
        const detail::Term* arg = arity ? &t.args[0] : nullptr;
        if (arg && arg->kind != detail::Term::Kind::Atom && arg->kind != detail::Term::Kind::Int &&
            arg->kind != detail::Term::Kind::Float)
            return error(*arg, arg->kind == detail::Term::Kind::Var ? "a fact must be ground: variable " + arg->name
                                                                    : std::string("a fact's argument must be a constant"));
        const int p = predicate(t, arity);
        if (p < 0) return;
        out_.parsed.push_back({inputOf(p, arity, t), arg ? object(*arg) : -1});
    }

    /// The predicate a fact names (created when new), or -1 after an arity error.
    int predicate(const detail::Term& t, int arity) {
        auto it = predIndex_.find(t.name);
        if (it != predIndex_.end()) {
            const PredicateInfo& info = front_.spec.predicates[static_cast<std::size_t>(it->second)];
            if (info.arity == arity) return it->second;
            error(t, "arity mismatch: " + detail::quoteAtom(t.name) + "/" + std::to_string(arity) + " here, but " +
                         detail::indicator(info) + " at " + std::string(rulesFile_) + ":" + std::to_string(info.line) +
                         ":" + std::to_string(info.col));
            return -1;
        }
        PredicateInfo info;
        info.name = t.name;
        info.arity = arity;
        info.kind = arity ? PredicateKind::Sensory : PredicateKind::Nullary;
        info.line = t.line;
        info.col = t.col;
        const int p = static_cast<int>(front_.spec.predicates.size());
        front_.spec.predicates.push_back(info);
        hasRules_.push_back(false);
        predIndex_[t.name] = p;
        return p;
    }

    /// The register a predicate's facts are written to.
    int inputOf(int p, int arity, const detail::Term& t) {
        if (auto it = inputOf_.find(p); it != inputOf_.end()) return it->second;
        if (!hasRules_[static_cast<std::size_t>(p)]) {
            front_.spec.predicates[static_cast<std::size_t>(p)].kind = arity ? PredicateKind::Sensory : PredicateKind::Nullary;
            return inputOf_[p] = p;
        }
        // Facts and rules for one predicate: the facts go to a hidden input, joined by a rule.
        PredicateInfo hidden = front_.spec.predicates[static_cast<std::size_t>(p)];
        hidden.name = kFactsPrefix + hidden.name;
        hidden.kind = arity ? PredicateKind::Sensory : PredicateKind::Nullary;
        const int h = static_cast<int>(front_.spec.predicates.size());
        front_.spec.predicates.push_back(hidden);
        hasRules_.push_back(false);
        detail::SourceRule join;
        join.rule.head = p;
        join.rule.body.push_back({h, false});
        join.literalPos.emplace_back(t.line, t.col);
        front_.rules.push_back(join);
        return inputOf_[p] = h;
    }

    int object(const detail::Term& arg) {
        std::string c = canonicalConstant(arg);
        if (auto o = objectIndex_.find(c); o != objectIndex_.end()) return o->second;
        const int obj = static_cast<int>(out_.objects.size());
        objectIndex_[c] = obj;
        out_.objects.push_back(std::move(c));
        return obj;
    }

    detail::Front& front_;
    std::string_view rulesFile_, factsFile_;
    std::map<std::string, int> predIndex_;
    std::vector<bool> hasRules_;
    std::map<int, int> inputOf_;  // predicate -> register written with its facts
    std::map<std::string, int> objectIndex_;
    Facts out_;
};

/// Masks of every predicate, chunk-minor: [p * chunks + c], 64 objects per chunk.
using ChunkMasks = std::vector<RuleMask>;

/// The closure of `in` (inputs set, everything else 0) computed by `engine`.
ChunkMasks closure(const Program& prog, const BrainSpec& spec, const ChunkMasks& in, int chunks, EvalEngine engine) {
    const std::size_t np = spec.predicates.size();
    const auto at = [chunks](std::size_t p, int c) { return p * static_cast<std::size_t>(chunks) + static_cast<std::size_t>(c); };
    auto isInput = [&](std::size_t p) {
        PredicateKind k = spec.predicates[p].kind;
        return k == PredicateKind::Sensory || k == PredicateKind::Nullary;
    };
    ChunkMasks result(np * static_cast<std::size_t>(chunks), 0);
    if (engine == EvalEngine::Batched) {
        BatchedExecutor ex(prog, chunks, 64);
        for (std::size_t p = 0; p < np; ++p)
            if (isInput(p))
                for (int c = 0; c < chunks; ++c) ex.setMask(c, static_cast<int>(p), in[at(p, c)]);
        ex.run();
        for (std::size_t p = 0; p < np; ++p)
            for (int c = 0; c < chunks; ++c) result[at(p, c)] = ex.mask(c, static_cast<int>(p));
        return result;
    }
    for (int c = 0; c < chunks; ++c) {
        ScalarExecutor sx(prog);
        NaiveExecutor nx(prog, 64);
        for (std::size_t p = 0; p < np; ++p)
            if (isInput(p)) {
                if (engine == EvalEngine::Scalar) sx.setMask(static_cast<int>(p), in[at(p, c)]);
                else nx.setMask(static_cast<int>(p), in[at(p, c)]);
            }
        if (engine == EvalEngine::Scalar) sx.run();
        else nx.run();
        for (std::size_t p = 0; p < np; ++p)
            result[at(p, c)] = engine == EvalEngine::Scalar ? sx.mask(static_cast<int>(p)) : nx.mask(static_cast<int>(p));
    }
    return result;
}

/// Appends every true atom of one pass's closure as `pred(obj).` (and, in the first pass, `pred.`).
/// The pass holds chunks [first, first + chunks); only set bits are visited, so the cost follows the
/// answer, not predicates x objects.
void appendClosureLines(const BrainSpec& spec, const ChunkMasks& result, const std::vector<std::string>& objects,
                        int first, int chunks, std::vector<std::string>& lines) {
    for (std::size_t p = 0; p < spec.predicates.size(); ++p) {
        const PredicateInfo& info = spec.predicates[p];
        // '$facts:p' inputs and the built-in '$true' are the compiler's; functions have no truth value.
        if (info.name.rfind('$', 0) == 0 || info.kind == PredicateKind::Function) continue;
        const RuleMask* row = result.data() + p * static_cast<std::size_t>(chunks);
        if (info.arity == 0) {
            if (first == 0 && (row[0] & 1u)) lines.push_back(detail::quoteAtom(info.name) + ".");
            continue;
        }
        for (int c = 0; c < chunks; ++c)
            for (RuleMask m = row[c]; m; m &= m - 1) {
                const std::size_t o = static_cast<std::size_t>(first + c) * 64 + static_cast<std::size_t>(std::countr_zero(m));
                if (o < objects.size()) lines.push_back(detail::quoteAtom(info.name) + "(" + objects[o] + ").");
            }
    }
}

}  // namespace

EvalResult evalRulesAndFacts(std::string_view rules, std::string_view rulesFile, std::string_view facts,
                             std::string_view factsFile, EvalEngine engine) {
    EvalResult out;
    CompileOptions opt;
    opt.fileName = std::string(rulesFile);
    opt.evalMode = true;
    detail::Front front = detail::checkClauses(detail::readClauses(rules, rulesFile), opt);
    const Facts read = FactReader(front, rulesFile, factsFile).read(facts);
    auto collect = [&] {
        out.diagnostics = front.diagnostics;
        out.diagnostics.insert(out.diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
        return out.ok();
    };
    if (!collect()) return out;
    const Program prog = detail::compileFront(front, opt);
    if (!collect()) return out;

    // Unary rules relate one object to itself only, so chunks of 64 objects are independent "NPCs", and
    // passes of kChunksPerPass chunks keep memory at predicates x 4096 objects however large FACTS is.
    const int chunks = std::max<int>(1, static_cast<int>((read.objects.size() + 63) / 64));
    std::vector<Facts::Fact> byObject = read.parsed;  // by object, nullary ones (-1) first: one slice per pass
    std::stable_sort(byObject.begin(), byObject.end(),
                     [](const Facts::Fact& x, const Facts::Fact& y) { return x.object < y.object; });
    const auto firstUnary = std::find_if(byObject.begin(), byObject.end(), [](const Facts::Fact& f) { return f.object >= 0; });
    auto next = firstUnary;
    const std::size_t np = front.spec.predicates.size();
    for (int first = 0; first < chunks; first += kChunksPerPass) {
        const int n = std::min(kChunksPerPass, chunks - first);
        ChunkMasks in(np * static_cast<std::size_t>(n), 0);
        auto row = [&](int predicate) { return in.data() + static_cast<std::size_t>(predicate) * static_cast<std::size_t>(n); };
        for (auto f = byObject.begin(); f != firstUnary; ++f) std::fill_n(row(f->predicate), n, ~RuleMask{0});
        for (; next != byObject.end() && next->object / 64 < first + n; ++next)
            row(next->predicate)[next->object / 64 - first] |= RuleMask{1} << (next->object % 64);
        appendClosureLines(front.spec, closure(prog, front.spec, in, n, engine), read.objects, first, n, out.lines);
    }
    std::sort(out.lines.begin(), out.lines.end());
    return out;
}

}  // namespace deixis::ai
