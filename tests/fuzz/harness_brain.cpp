// Fuzz harnesses of the brain compiler (what `brain check` runs, then every executor) and of `brain eval`.
#include <algorithm>

#include "deixis/ai/brain.hpp"
#include "harness.hpp"

namespace deixis::fuzz {

namespace {

constexpr std::string_view kBrainFile = "fuzz.pl";
constexpr std::string_view kRulesFile = "rules.pl";
constexpr std::string_view kFactsFile = "facts.pl";
constexpr int kSlots = 8;

/// Splits a brain_eval input into RULES and FACTS: the bytes after this line are the facts.
constexpr std::string_view kFactsMarker = "%% FACTS\n";

/// The rules `brain eval` inputs without a marker are facts for: recursion, negation, nullary heads, a
/// predicate with both rules and facts (the hidden input path).
constexpr std::string_view kDefaultRules =
    "reach(X) :- start(X).\n"
    "reach(X) :- link(X), reach(X).\n"
    "safe(X) :- reach(X), \\+ hero(X).\n"
    "flee(X) :- hero(X), \\+ safe(X) ; scared, visible(X).\n"
    "scared :- hurt, \\+ powered.\n"
    "start(X) :- door(X).\n";

/// splitmix64: the executors' inputs, derived from the bytes so a crash reproduces from its file.
struct Masks {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
};

bool isInput(const ai::PredicateInfo& p) {
    return p.kind == ai::PredicateKind::Sensory || p.kind == ai::PredicateKind::Nullary;
}

/// Runs the compiled program on inputs drawn from `seed` in all three executors: they must agree (the
/// naive one evaluates the rules directly, the others the compiled straight-line code).
void checkExecutors(const ai::Brain& b, std::uint64_t seed) {
    const ai::Program& prog = b.program;
    const std::size_t np = b.spec.predicates.size();
    expect(prog.numPredicates == static_cast<int>(np), "program and spec disagree on the predicate count");
    const ai::RuleMask low = (ai::RuleMask{1} << kSlots) - 1;
    ai::ScalarExecutor scalar(prog);
    ai::NaiveExecutor naive(prog, kSlots);
    ai::BatchedExecutor batched(prog, 2, kSlots);
    Masks rng{seed};
    std::vector<ai::SlotMask> masks(np, 0);
    for (std::size_t p = 0; p < np; ++p) {
        if (!isInput(b.spec.predicates[p])) continue;
        ai::RuleMask m = rng.next() & low;
        if (b.spec.predicates[p].kind == ai::PredicateKind::Nullary) m = (m & 1u) ? ~ai::RuleMask{0} : 0;
        const int i = static_cast<int>(p);
        scalar.setMask(i, m);
        naive.setMask(i, m);
        batched.setMask(1, i, m);
    }
    scalar.run();
    naive.run();
    batched.run();
    for (std::size_t p = 0; p < np; ++p) {
        const int i = static_cast<int>(p);
        const ai::RuleMask ref = naive.mask(i);
        if ((scalar.mask(i) & low) != ref) fail("scalar and naive executors disagree on " + b.spec.predicates[p].name);
        if (batched.mask(1, i) != ref) fail("batched and naive executors disagree on " + b.spec.predicates[p].name);
        masks[p] = ref;
    }
    (void)prog.dump(b.spec);
    if (!b.goals) return;
    ai::GoalScratch scratch = b.goals->makeScratch();
    b.goals->evaluate(masks.data(), nullptr, nullptr, scratch, low);
    for (int k = 0; k < b.goals->behaviorCount(); ++k) {
        const ai::BehaviorChoice c = b.goals->best(scratch, k, nullptr);
        expect(c.slot >= -1 && c.slot < kSlots, "a behaviour chose a slot that does not exist");
    }
}

std::uint64_t seedOf(std::string_view text) {
    std::uint64_t h = 14695981039346656037ull;
    for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h;
}

ai::Brain load(std::string_view text) {
    ai::CompileOptions opt;
    opt.fileName = std::string(kBrainFile);
    return ai::loadBrain(text, opt, kSlots);
}

}  // namespace

void fuzzBrain(std::span<const std::uint8_t> bytes) {
    const std::string_view text = asText(bytes);
    const ai::Brain b = load(text);
    checkDiagnostics(b.diagnostics, text, kBrainFile);
    if (b.ok()) checkExecutors(b, seedOf(text));
    if (const std::string windows = asWindowsText(text); !windows.empty() && text.find_first_of("'\"`") == text.npos) {
        const ai::Brain w = load(windows);  // quoted text could hold a line break, which CRLF changes
        expectSameDiagnostics(b.diagnostics, w.diagnostics, "brain with a BOM and CRLF");
    }
}

void fuzzBrainEval(std::span<const std::uint8_t> bytes) {
    const std::string_view text = asText(bytes);
    const std::size_t marker = text.find(kFactsMarker);
    const std::string_view rules = marker == text.npos ? kDefaultRules : text.substr(0, marker);
    const std::string_view facts = marker == text.npos ? text : text.substr(marker + kFactsMarker.size());
    const ai::EvalResult batched = ai::evalRulesAndFacts(rules, kRulesFile, facts, kFactsFile, ai::EvalEngine::Batched);
    for (const ai::Diagnostic& d : batched.diagnostics) {
        const bool inRules = d.file == kRulesFile;
        checkDiagnostics({d}, inRules ? rules : facts, inRules ? kRulesFile : kFactsFile);
    }
    expect(batched.ok() || batched.lines.empty(), "closure lines despite errors");
    expect(std::is_sorted(batched.lines.begin(), batched.lines.end()), "closure lines are not sorted");
    for (ai::EvalEngine e : {ai::EvalEngine::Scalar, ai::EvalEngine::Naive}) {
        const ai::EvalResult other = ai::evalRulesAndFacts(rules, kRulesFile, facts, kFactsFile, e);
        expect(other.lines == batched.lines, "brain eval engines disagree");
    }
    if (const std::string windows = asWindowsText(facts); !windows.empty() && facts.find_first_of("'\"`") == facts.npos) {
        const ai::EvalResult w = ai::evalRulesAndFacts(rules, kRulesFile, windows, kFactsFile, ai::EvalEngine::Batched);
        expectSameDiagnostics(batched.diagnostics, w.diagnostics, "facts with a BOM and CRLF");
        expect(w.lines == batched.lines, "a BOM and CRLF change the closure");
    }
}

}  // namespace deixis::fuzz
