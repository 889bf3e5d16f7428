// Oracle test: `deixis brain eval` must print exactly what SWI-Prolog (every predicate tabled) derives.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "deixis/ai/rules.hpp"
#include "test_rule_gen.hpp"
#include "test_spawn.hpp"

namespace fs = std::filesystem;
using namespace deixis;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += test::cat(l, "\n");
    return s;
}

std::string quoted(const fs::path& p) { return test::cat("'", p.string(), "'"); }

// One swipl process checks a whole range of seeds: each program is its own module file.
void runOracle(std::uint64_t firstSeed, int count) {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / test::cat("oracle-", std::to_string(firstSeed));
    fs::remove_all(dir);
    fs::create_directories(dir);

    std::string driver =
        ":- initialization(main, main).\n"
        "line(M, N/A, L) :- functor(G, N, A), call(M:G), format(string(L), \"~q.\", [G]).\n"
        "run(File, M, Preds, Out) :-\n"
        "    load_files(File, [silent(true)]),\n"
        "    findall(L, (member(P, Preds), line(M, P, L)), Ls0),\n"
        "    msort(Ls0, Ls),\n"
        "    setup_call_cleanup(open(Out, write, S), forall(member(L, Ls), (write(S, L), nl(S))), close(S)).\n"
        "main :-\n";
    std::vector<test::GenProgram> programs;
    for (int i = 0; i < count; ++i) {
        const std::uint64_t seed = firstSeed + static_cast<std::uint64_t>(i);
        test::GenProgram g = test::generateProgram(seed);
        const std::string stem = test::cat("s", std::to_string(seed));
        spit(dir / (stem + ".rules.pl"), g.rules);
        spit(dir / (stem + ".facts.pl"), g.facts);
        // The same program for SWI-Prolog: one module, every defined predicate tabled, the others dynamic
        // (no clauses: simply false, as in the closed world of brain eval).
        std::string swi = ":- module(m" + stem + ", []).\n";
        std::string list;
        for (std::size_t p = 0; p < g.predicates.size(); ++p) {
            const std::string ind = g.predicates[p].first + "/" + std::to_string(g.predicates[p].second);
            swi += (g.hasClauses[p] ? ":- table " : ":- dynamic ") + ind + ".\n";
            swi += ":- discontiguous " + ind + ".\n";
            list += (list.empty() ? "" : ", ") + ind;
        }
        swi += g.rules + g.facts;
        spit(dir / (stem + ".swi.pl"), swi);
        driver += "    run(" + quoted(dir / (stem + ".swi.pl")) + ", m" + stem + ", [" + list + "], " +
                  quoted(dir / (stem + ".swi.out")) + "),\n";
        programs.push_back(std::move(g));
    }
    driver += "    true.\n";
    spit(dir / "driver.pl", driver);

    deixis::testing::RunOptions toLog;  // stdout and stderr both into swipl.log, as `> log 2>&1`
    toLog.stdoutFile = toLog.stderrFile = dir.string() + "/swipl.log";
    INFO("swipl (swi-prolog-nox) is the oracle; log in " << dir.string() << "/swipl.log");
    REQUIRE(deixis::testing::run({"swipl", dir.string() + "/driver.pl"}, toLog) == 0);

    for (int i = 0; i < count; ++i) {
        const std::uint64_t seed = firstSeed + static_cast<std::uint64_t>(i);
        const std::string stem = (dir / test::cat("s", std::to_string(seed))).string();
        deixis::testing::RunOptions toFiles;
        toFiles.stdoutFile = stem + ".deixis.out";
        toFiles.stderrFile = stem + ".deixis.err";
        INFO("seed " << seed << ": files " << stem << ".*");
        REQUIRE(deixis::testing::run({DEIXIS_EXE, "brain", "eval", stem + ".rules.pl", stem + ".facts.pl"}, toFiles) == 0);
        const std::string ours = slurp(stem + ".deixis.out");
        const std::string theirs = slurp(stem + ".swi.out");
        REQUIRE(ours == theirs);
        // The in-process executors must agree with the command line (batched) bit for bit.
        const test::GenProgram& g = programs[static_cast<std::size_t>(i)];
        for (ai::EvalEngine e : {ai::EvalEngine::Scalar, ai::EvalEngine::Naive}) {
            ai::EvalResult r = ai::evalRulesAndFacts(g.rules, "rules.pl", g.facts, "facts.pl", e);
            REQUIRE(r.ok());
            REQUIRE(joinLines(r.lines) == theirs);
        }
    }
    fs::remove_all(dir);  // kept on failure for inspection (REQUIRE returns before this)
}

}  // namespace

TEST_CASE("oracle: brain eval equals SWI-Prolog tabling, seeds 0-99", "[oracle]") { runOracle(0, 100); }
TEST_CASE("oracle: brain eval equals SWI-Prolog tabling, seeds 100-199", "[oracle]") { runOracle(100, 100); }
TEST_CASE("oracle: brain eval equals SWI-Prolog tabling, seeds 200-299", "[oracle]") { runOracle(200, 100); }
TEST_CASE("oracle: brain eval equals SWI-Prolog tabling, seeds 300-399", "[oracle]") { runOracle(300, 100); }
TEST_CASE("oracle: brain eval equals SWI-Prolog tabling, seeds 400-499", "[oracle]") { runOracle(400, 100); }
TEST_CASE("oracle: brain eval equals SWI-Prolog tabling, seeds 500-599", "[oracle]") { runOracle(500, 100); }

TEST_CASE("oracle: the generator covers negation, recursion, nullary atoms and big universes", "[oracle]") {
    // Guards against a generator that silently stops producing the hard cases.
    int negation = 0, recursive = 0, nullary = 0, big = 0, disjunction = 0;
    for (std::uint64_t s = 0; s < 600; ++s) {
        test::GenProgram g = test::generateProgram(s);
        ai::CompileOptions opt;
        opt.evalMode = true;
        ai::CompiledBrain b = ai::compileBrain(g.rules, opt);
        REQUIRE(b.ok());
        negation += g.rules.find("\\+") != std::string::npos;
        disjunction += g.rules.find(';') != std::string::npos;
        big += g.objects > 200;
        bool rec = false;
        for (const ai::ProgramBlock& blk : b.program.blocks) rec = rec || blk.recursive;
        recursive += rec;
        bool nul = false;
        for (const ai::PredicateInfo& p : b.spec.predicates) nul = nul || p.arity == 0;
        nullary += nul;
    }
    CHECK(negation > 400);
    CHECK(recursive > 150);
    CHECK(nullary > 200);
    CHECK(big > 100);
    CHECK(disjunction > 50);
}
