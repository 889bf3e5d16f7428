// `deixis brain check|eval` as a user runs them: exit codes, positioned stderr lines, exact closure output.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

Run deixis(const std::string& args) {
    // One directory per test process: CTest runs these test cases in parallel.
    std::string name = "rule-cli-";
    name += std::to_string(getpid());
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / name;
    fs::create_directories(dir);
    const std::string cmd = std::string(DEIXIS_EXE) + " " + args + " > " + (dir / "out").string() + " 2> " +
                            (dir / "err").string();
    Run r;
    int status = std::system(cmd.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out");
    r.err = slurp(dir / "err");
    fs::remove_all(dir);
    return r;
}

std::string fixture(const char* name) { return std::string(DEIXIS_SOURCE_DIR) + "/tests/brains/" + name; }

}  // namespace

TEST_CASE("cli: brain check accepts a valid brain and the shipped brains", "[rules][cli]") {
    Run r = deixis("brain check " + fixture("sit.pl"));
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(r.out.find("sit.pl: ok (") != std::string::npos);
    const fs::path shipped = fs::path(DEIXIS_SOURCE_DIR) / "assets" / "brains";
    if (fs::exists(shipped))
        for (const auto& e : fs::directory_iterator(shipped))
            if (e.path().extension() == ".pl") {
                Run s = deixis("brain check " + e.path().string());
                INFO(e.path().string() << ": " << s.err);
                CHECK(s.code == 0);
            }
}

TEST_CASE("cli: brain check reports positioned errors and exits 1", "[rules][cli]") {
    Run cyc = deixis("brain check " + fixture("bad_cycle.pl"));
    CHECK(cyc.code == 1);
    CHECK(cyc.err == fixture("bad_cycle.pl") +
                         ":3:23: error: recursion through negation: win/1 -> \\+ lose/1 -> win/1 (predicates on the "
                         "cycle: lose/1, win/1); the program is not stratified\n");
    Run syn = deixis("brain check " + fixture("bad_syntax.pl") + " " + fixture("sit.pl"));
    CHECK(syn.code == 1);
    CHECK(syn.err == fixture("bad_syntax.pl") +
                         ":3:1: error: expected an operator or '.', found 'flee' (missing '.' at the end of line 2?)\n" +
                         fixture("bad_syntax.pl") +
                         ":4:26: error: second variable Y in the clause: rules are over one variable (X at line 4:6)\n");
    CHECK(syn.out.find("sit.pl: ok") != std::string::npos);  // later files are still checked
}

TEST_CASE("cli: brain eval prints the sorted closure", "[rules][cli]") {
    for (const char* engine : {"", " --engine scalar", " --engine naive"}) {
        Run r = deixis("brain eval " + fixture("eval_rules.pl") + " " + fixture("eval_facts.pl") + engine);
        INFO("engine" << engine << ": " << r.err);
        CHECK(r.code == 0);
        CHECK(r.err.empty());
        CHECK(r.out == slurp(fixture("eval_expected.txt")));
    }
}

TEST_CASE("cli: brain eval errors: 1 for invalid input, 2 for usage and unreadable files", "[rules][cli]") {
    Run bad = deixis("brain eval " + fixture("eval_rules.pl") + " " + fixture("eval_bad_facts.pl"));
    CHECK(bad.code == 1);
    CHECK(bad.out.empty());
    CHECK(bad.err == fixture("eval_bad_facts.pl") + ":3:9: error: a fact must be ground: variable X\n" +
                         fixture("eval_bad_facts.pl") +
                         ":4:10: error: FACTS holds ground facts only, such as hero(o1). or afraid.\n");
    Run cyc = deixis("brain eval " + fixture("bad_cycle.pl") + " " + fixture("eval_facts.pl"));
    CHECK(cyc.code == 1);
    CHECK(cyc.err.find("recursion through negation: win/1 -> \\+ lose/1 -> win/1") != std::string::npos);
    Run missing = deixis("brain eval " + fixture("no_such_file.pl") + " " + fixture("eval_facts.pl"));
    CHECK(missing.code == 2);
    CHECK(missing.err.rfind(fixture("no_such_file.pl") + ": error: cannot read file", 0) == 0);
    CHECK(deixis("brain eval " + fixture("eval_rules.pl")).code == 2);
    CHECK(deixis("brain eval a b --engine fast").code == 2);
    CHECK(deixis("brain frobnicate").code == 2);
    Run help = deixis("brain --help");
    CHECK(help.code == 0);
    CHECK(help.out.find("sorted by the byte order of the whole line") != std::string::npos);
}
