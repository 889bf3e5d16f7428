// The fuzz harnesses in the normal suite: every seed (the shipped files of targets.txt) and every
// regression input (tests/fuzz/regressions/<target>/) goes through its reader's harness and must hold.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "deixis/ai/rules.hpp"
#include "harness.hpp"
#include "replay/replay.hpp"

namespace fs = std::filesystem;
using deixis::fuzz::Target;

namespace {

const fs::path kSource = DEIXIS_SOURCE_DIR;

std::vector<std::uint8_t> readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Files matching `pattern` (relative to the source tree, `*` only in the last component), sorted.
std::vector<fs::path> glob(const std::string& pattern) {
    const fs::path p(pattern);
    const std::string name = p.filename().string();
    const std::size_t star = name.find('*');
    std::vector<fs::path> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(kSource / p.parent_path(), ec)) {
        const std::string n = e.path().filename().string();
        const bool match = star == std::string::npos
                               ? n == name
                               : n.size() >= name.size() - 1 && n.starts_with(name.substr(0, star)) &&
                                     n.ends_with(name.substr(star + 1));
        if (match && e.is_regular_file()) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// The seed globs of `target` from tests/fuzz/targets.txt.
std::vector<std::string> seedPatterns(std::string_view target) {
    std::ifstream in(kSource / "tests/fuzz/targets.txt");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string name;
        if (!(words >> name) || name[0] == '#' || name != target) continue;
        std::vector<std::string> out;
        for (std::string w; words >> w;) out.push_back(w);
        return out;
    }
    return {};
}

/// Runs every seed and regression input of `name`; returns how many ran.
int runCorpus(std::string_view name) {
    const Target* t = deixis::fuzz::findTarget(name);
    REQUIRE(t != nullptr);
    std::vector<fs::path> inputs;
    for (const std::string& pattern : seedPatterns(name))
        for (const fs::path& p : glob(pattern)) inputs.push_back(p);
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(kSource / "tests/fuzz/regressions" / std::string(name), ec))
        if (e.is_regular_file() && e.path().filename().string() != "README.md") inputs.push_back(e.path());
    for (const fs::path& p : inputs) {
        INFO(p.string());
        const std::vector<std::uint8_t> bytes = readBytes(p);
        CHECK_NOTHROW(t->run(bytes));
    }
    return static_cast<int>(inputs.size());
}

}  // namespace

TEST_CASE("every fuzz target of targets.txt has a harness, and every harness a line", "[fuzz]") {
    for (const Target& t : deixis::fuzz::targets()) {
        INFO(std::string(t.name));
        CHECK_FALSE(seedPatterns(t.name).empty());
    }
}

TEST_CASE("fuzz corpus: level seeds and regressions hold", "[fuzz]") { CHECK(runCorpus("level") >= 3); }
TEST_CASE("fuzz corpus: brain seeds and regressions hold", "[fuzz]") { CHECK(runCorpus("brain") >= 4); }
TEST_CASE("fuzz corpus: brain_eval seeds and regressions hold", "[fuzz]") { CHECK(runCorpus("brain_eval") >= 2); }
TEST_CASE("fuzz corpus: replay seeds and regressions hold", "[fuzz]") { CHECK(runCorpus("replay") >= 7); }
TEST_CASE("fuzz corpus: input_script seeds and regressions hold", "[fuzz]") { CHECK(runCorpus("input_script") >= 3); }
TEST_CASE("fuzz corpus: level_tmx seeds and regressions hold", "[fuzz][tiled]") { CHECK(runCorpus("level_tmx") >= 5); }
TEST_CASE("fuzz corpus: level_tmj seeds and regressions hold", "[fuzz][tiled]") { CHECK(runCorpus("level_tmj") >= 8); }

// What the regressions were: each input is now refused with a clear message instead of breaking a promise.
TEST_CASE("fuzz regressions: 64-bit lengths that wrapped a replay's counters are refused as corrupt", "[fuzz][replay]") {
    const fs::path dir = kSource / "tests/fuzz/regressions/replay";
    const deixis::game::ReplayParse runs = deixis::game::parseReplay(readBytes(dir / "run_length_wraps_total.replay"), "r");
    CHECK_FALSE(runs.replay.has_value());
    CHECK(runs.kind == deixis::game::ReplayError::Corrupt);
    CHECK_THAT(runs.error.message, Catch::Contains("runs exceed the final tick 10"));
    const deixis::game::ReplayParse ids = deixis::game::parseReplay(readBytes(dir / "entity_id_delta_wraps.replay"), "r");
    CHECK_FALSE(ids.replay.has_value());
    CHECK_THAT(ids.error.message, Catch::Contains("entity id: out of range"));
}

TEST_CASE("fuzz regressions: an arity too large for an int is an arity error, not undefined behaviour", "[fuzz][brain]") {
    deixis::ai::CompileOptions opt;
    opt.fileName = "b.pl";
    const deixis::ai::CompiledBrain b = deixis::ai::compileBrain(":- sensor(far/199999999999999999999).\n", opt);
    REQUIRE(b.diagnostics.size() == 1);
    CHECK(deixis::ai::format(b.diagnostics[0]) ==
          "b.pl:1:15: error: far/199999999999999999999: only unary and nullary predicates are supported");
}
