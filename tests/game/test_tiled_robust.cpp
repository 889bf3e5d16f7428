// Tiled readers on damaged maps: thousands of byte mutations never crash, and every rejection is positioned.
#include <catch2/catch.hpp>

#include "core/rng.hpp"
#include "tiled_fixture.hpp"

using namespace deixis::game;
using namespace deixis::game::testing;

namespace {

/// `text` with a few bytes replaced, inserted or deleted (own RNG: tests never touch a world's).
std::string mutate(const std::string& text, Rng& rng) {
    std::string t = text;
    const std::uint32_t edits = 1 + rng.below(4);
    static const char kBytes[] = "0123456789-.,\"<>/=:{}[] \nabcxyz\xff";
    for (std::uint32_t e = 0; e < edits && !t.empty(); ++e) {
        const std::size_t at = rng.below(static_cast<std::uint32_t>(t.size()));
        const char c = kBytes[rng.below(sizeof kBytes - 1)];
        switch (rng.below(3)) {
            case 0: t[at] = c; break;
            case 1: t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), c); break;
            default: t.erase(at, 1 + rng.below(8)); break;
        }
    }
    return t;
}

void survive(const std::string& original, const std::string& name, std::uint64_t seed) {
    Rng rng(seed);
    int accepted = 0, rejected = 0;
    for (int i = 0; i < 1500; ++i) {
        const std::string text = mutate(original, rng);
        const LevelParse p = parseLevelFile(text, fixturePath(name));
        if (p.level) {
            ++accepted;
            CHECK(p.level->width * p.level->height == static_cast<int>(p.level->tiles.size()));
            continue;
        }
        ++rejected;
        bool positioned = false, error = false;
        for (const deixis::ai::Diagnostic& d : p.diagnostics)
            if (d.severity == deixis::ai::Severity::Error) {
                error = true;
                positioned = positioned || d.line > 0;
            }
        INFO(formatted(p));
        CHECK(error);
        CHECK(positioned);
    }
    // Both outcomes happen: the mutations reach the parts that matter without always breaking the file.
    CHECK(accepted > 0);
    CHECK(rejected > 0);
}

}  // namespace

TEST_CASE("damaged TMX maps are refused with positioned errors or read, never crash", "[tiled][robust]") {
    survive(readSource("tests/levels/tiled_rich.tmx"), "damaged.tmx", 17);
}

TEST_CASE("damaged JSON maps are refused with positioned errors or read, never crash", "[tiled][robust]") {
    const Level rich = tiledLevel(readSource("tests/levels/tiled_rich.tmx"), "tiled_rich.tmx");
    survive(writeTmj(rich, "../../assets/tiled/deixis.tsx"), "damaged.json", 23);
}
