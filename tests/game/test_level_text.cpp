// Level files as editors write them (byte-order mark, CRLF) and the numeric key ranges README documents.
#include <catch2/catch.hpp>

#include <sstream>

#include "sim_fixture.hpp"

using namespace deixis::game;
using deixis::ai::Diagnostic;

namespace {

struct KeyRow {
    std::string key, lo, hi;
};

/// The rows of levelKeyTable(): `| \`key\` | lo..hi | default | meaning |`.
std::vector<KeyRow> keyRows() {
    std::vector<KeyRow> rows;
    std::istringstream in(levelKeyTable());
    for (std::string line; std::getline(in, line);) {
        const std::size_t a = line.find('`'), b = line.find('`', a + 1);
        if (a == std::string::npos || b == std::string::npos) continue;
        const std::size_t r0 = line.find("| ", b) + 2, dots = line.find("..", r0), r1 = line.find(' ', dots);
        rows.push_back({line.substr(a + 1, b - a - 1), line.substr(r0, dots - r0), line.substr(dots + 2, r1 - dots - 2)});
    }
    return rows;
}

const char* const kMap = "map:\n###\n#@#\n###\n";

}  // namespace

TEST_CASE("a UTF-8 byte-order mark is neither part of the first key nor a column", "[level][text]") {
    const Level l = testing::levelFrom("\xEF\xBB\xBFname = Marked\nmap:\n###\n#@#\n###\n");
    CHECK(l.name == "Marked");
    // Errors on the first line sit where an editor shows them.
    const LevelParse p = parseLevel("\xEF\xBB\xBFspeeed = 3\nmap:\n###\n#@#\n###\n", "bom.lvl");
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].line == 1);
    CHECK(p.diagnostics[0].col == 1);
    CHECK(p.diagnostics[0].message.find("unknown key 'speeed'") == 0);
    const LevelParse q = parseLevel("\xEF\xBB\xBFhero_speed = fast\r\nmap:\r\n###\r\n#@#\r\n###\r\n", "bom.lvl");
    REQUIRE(q.diagnostics.size() == 1);
    CHECK(q.diagnostics[0].line == 1);
    CHECK(q.diagnostics[0].col == 14);
}

TEST_CASE("a Windows-saved level (BOM, CRLF) is the same level with errors at the same places", "[level][text]") {
    const std::string unix = "name = Room\nlegend * = treasure\nbrain.grunt = assets/brains/grunt.pl\nmap:\n#####\n#@*g#\n#####\n";
    std::string windows = "\xEF\xBB\xBF";
    for (char c : unix) windows += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const Level a = testing::levelFrom(unix), b = testing::levelFrom(windows);
    CHECK(a.name == b.name);
    CHECK(a.width == b.width);
    CHECK(a.tiles == b.tiles);
    CHECK(a.placements.size() == b.placements.size());
    CHECK(a.brains == b.brains);
    CHECK(a.brainPos[0].line == b.brainPos[0].line);
    CHECK(a.brainPos[0].col == b.brainPos[0].col);
}

TEST_CASE("every numeric key refuses values outside its range, naming the range at the value", "[level][text]") {
    const std::vector<KeyRow> rows = keyRows();
    REQUIRE(rows.size() >= 29);
    for (const KeyRow& row : rows) {
        INFO(row.key);
        // Just below the lower bound (or a negative seed), and far above the upper one.
        const std::string low = row.lo == "0" ? "-1" : row.lo.find('.') != std::string::npos ? "0.01" : "-2000000";
        for (const std::string& bad : {low, std::string("99999999999999999999")}) {
            if (row.key == "seed" && bad != low) continue;  // every u64 is a seed; 1e20 is not
            const LevelParse p = parseLevel(row.key + " = " + bad + "\n" + kMap, "range.lvl");
            REQUIRE(p.diagnostics.size() == 1);
            const Diagnostic& d = p.diagnostics[0];
            CHECK_FALSE(p.level.has_value());
            CHECK(d.line == 1);
            CHECK(d.col == static_cast<int>(row.key.size()) + 4);
            CHECK_THAT(d.message, Catch::Contains(row.lo + ".." + row.hi));
        }
        // Both bounds themselves are accepted.
        for (const std::string& ok : {row.lo, row.hi}) CHECK(parseLevel(row.key + " = " + ok + "\n" + kMap, "r.lvl").level);
    }
}

TEST_CASE("README's Levels section shows the key table the parser enforces", "[level][text][readme]") {
    const std::string readme = testing::readSource("README.md");
    REQUIRE_FALSE(readme.empty());
    INFO("paste this table into README.md's Levels section:\n" << levelKeyTable());
    CHECK(readme.find(levelKeyTable()) != std::string::npos);
}
