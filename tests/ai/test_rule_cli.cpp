// `deixis brain check|eval` as a user runs them: exit codes, positioned stderr lines, exact closure output.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_spawn.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// deixis with these arguments, its stdout and stderr captured.
Run runDeixis(const std::vector<std::string>& args) {
    std::vector<std::string> argv{DEIXIS_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    const deixis::testing::RunResult r = deixis::testing::capture(argv);
    return {r.code, r.out, r.err};
}

std::string fixture(const char* name) { return std::string(DEIXIS_SOURCE_DIR) + "/tests/brains/" + name; }

}  // namespace

TEST_CASE("cli: brain check accepts a valid brain and the shipped brains", "[rules][cli]") {
    Run r = runDeixis({"brain", "check", fixture("sit.pl")});
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(r.out.find("sit.pl: ok (") != std::string::npos);
    const fs::path shipped = fs::path(DEIXIS_SOURCE_DIR) / "assets" / "brains";
    if (fs::exists(shipped))
        for (const auto& e : fs::directory_iterator(shipped))
            if (e.path().extension() == ".pl") {
                Run s = runDeixis({"brain", "check", e.path().string()});
                INFO(e.path().string() << ": " << s.err);
                CHECK(s.code == 0);
            }
}

TEST_CASE("cli: brain check reports positioned errors and exits 1", "[rules][cli]") {
    Run cyc = runDeixis({"brain", "check", fixture("bad_cycle.pl")});
    CHECK(cyc.code == 1);
    CHECK(cyc.err == fixture("bad_cycle.pl") +
                         ":3:23: error: recursion through negation: win/1 -> \\+ lose/1 -> win/1 (predicates on the "
                         "cycle: lose/1, win/1); the program is not stratified\n");
    Run syn = runDeixis({"brain", "check", fixture("bad_syntax.pl"), fixture("sit.pl")});
    CHECK(syn.code == 1);
    CHECK(syn.err == fixture("bad_syntax.pl") +
                         ":3:1: error: expected an operator or '.', found 'flee' (missing '.' at the end of line 2?)\n" +
                         fixture("bad_syntax.pl") +
                         ":4:26: error: second variable Y in the clause: rules are over one variable (X at line 4:6)\n");
    CHECK(syn.out.find("sit.pl: ok") != std::string::npos);  // later files are still checked
}

TEST_CASE("cli: brain eval prints the sorted closure", "[rules][cli]") {
    for (const char* engine : {"", "scalar", "naive"}) {
        std::vector<std::string> args{"brain", "eval", fixture("eval_rules.pl"), fixture("eval_facts.pl")};
        if (*engine != '\0') args.insert(args.end(), {"--engine", engine});
        Run r = runDeixis(args);
        INFO("engine " << engine << ": " << r.err);
        CHECK(r.code == 0);
        CHECK(r.err.empty());
        CHECK(r.out == slurp(fixture("eval_expected.txt")));
    }
}

TEST_CASE("cli: brain eval errors: 1 for invalid input, 2 for usage and unreadable files", "[rules][cli]") {
    Run bad = runDeixis({"brain", "eval", fixture("eval_rules.pl"), fixture("eval_bad_facts.pl")});
    CHECK(bad.code == 1);
    CHECK(bad.out.empty());
    CHECK(bad.err == fixture("eval_bad_facts.pl") + ":3:9: error: a fact must be ground: variable X\n" +
                         fixture("eval_bad_facts.pl") +
                         ":4:10: error: FACTS holds ground facts only, such as hero(o1). or afraid.\n");
    Run cyc = runDeixis({"brain", "eval", fixture("bad_cycle.pl"), fixture("eval_facts.pl")});
    CHECK(cyc.code == 1);
    CHECK(cyc.err.find("recursion through negation: win/1 -> \\+ lose/1 -> win/1") != std::string::npos);
    Run missing = runDeixis({"brain", "eval", fixture("no_such_file.pl"), fixture("eval_facts.pl")});
    CHECK(missing.code == 2);
    CHECK(missing.err.rfind(fixture("no_such_file.pl") + ": error: cannot read file", 0) == 0);
    CHECK(runDeixis({"brain", "eval", fixture("eval_rules.pl")}).code == 2);
    CHECK(runDeixis({"brain", "eval", "a", "b", "--engine", "fast"}).code == 2);
    CHECK(runDeixis({"brain", "frobnicate"}).code == 2);
    Run help = runDeixis({"brain", "--help"});
    CHECK(help.code == 0);
    CHECK(help.out.find("sorted by the byte order of the whole line") != std::string::npos);
}
