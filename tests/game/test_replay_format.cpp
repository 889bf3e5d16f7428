// Replay file format: round trip, compact input coding, and refusal of damaged files.
#include <catch2/catch.hpp>

#include "replay/replay.hpp"

using namespace deixis::game;

namespace {

Replay sampleReplay() {
    Replay r;
    r.header.buildId = "deixis test build";
    r.header.box2dMajor = 2;
    r.header.box2dMinor = 4;
    r.header.box2dRevision = 1;
    r.header.levelPath = "levels/tutorial.lvl";
    r.header.levelHash = 0x1122334455667788ull;
    r.header.brains = {{"assets/brains/grunt.pl", 42}, {"assets/brains/ghost.pl", 43}};
    r.header.seed = 7;
    r.initialHash = 0xABCDEF;
    for (int t = 0; t < 250; ++t) appendInput(r.inputs, TickInput{static_cast<std::uint8_t>((t / 7) % 9),
                                                                  static_cast<std::uint8_t>((t / 5) % 4)});
    appendInput(r.inputs, TickInput{});
    for (int t = 0; t < 99; ++t) appendInput(r.inputs, TickInput{3, 0});
    r.finalTick = 350;
    for (std::uint32_t c = 1; c <= 5; ++c)
        r.checkpoints.push_back({c * 0x9E3779B97F4A7C15ull, static_cast<std::uint16_t>(c * 4099)});
    r.snapshots.push_back({300, {{1, 0x1234}, {2, 0xFFFF}, {900, 0}}});
    r.snapshots.push_back({350, {{1, 0x4321}, {1000, 0x0101}}});
    r.finalHash = 0xFEEDFACE;
    r.outcome = ReplayOutcome::Died;
    r.score = 1250;
    return r;
}

}  // namespace

TEST_CASE("a replay survives encoding and parsing unchanged", "[replay]") {
    const Replay r = sampleReplay();
    const std::vector<std::uint8_t> bytes = encodeReplay(r);
    const ReplayParse p = parseReplay(bytes, "x.replay");
    REQUIRE(p.replay);
    CHECK(*p.replay == r);
    // Encoding is a pure function of the replay: the same replay gives the same bytes.
    CHECK(encodeReplay(*p.replay) == bytes);
}

TEST_CASE("the input cursor replays runs tick by tick and idles afterwards", "[replay]") {
    const Replay r = sampleReplay();
    InputCursor cursor(r.inputs);
    std::vector<InputRun> again;
    for (std::uint32_t t = 0; t < r.finalTick; ++t) appendInput(again, cursor.next());
    CHECK(again == r.inputs);
    CHECK(cursor.next() == TickInput{});
}

TEST_CASE("run-length coding costs one byte per short run and a few per long run", "[replay]") {
    std::vector<InputRun> runs;
    for (int i = 0; i < 100; ++i) appendInput(runs, TickInput{static_cast<std::uint8_t>(1 + i % 8), 0});
    CHECK(encodeInputs(runs).size() == 100);  // every tick differs: exactly one byte per tick
    runs.clear();
    for (int i = 0; i < 3600; ++i) appendInput(runs, TickInput{5, TickInput::kFire});
    CHECK(encodeInputs(runs).size() == 3);  // one record + two-byte length
}

TEST_CASE("quantize keeps only what the file can store", "[replay]") {
    CHECK(quantize(TickInput{9, 0}) == TickInput{0, 0});
    CHECK(quantize(TickInput{4, 0xFF}) == TickInput{4, TickInput::kFire | TickInput::kUse});
}

TEST_CASE("damaged replays are refused with the reason", "[replay]") {
    const std::vector<std::uint8_t> good = encodeReplay(sampleReplay());

    SECTION("wrong magic") {
        std::vector<std::uint8_t> b = good;
        b[0] = 'Q';
        const ReplayParse p = parseReplay(b, "bad.replay");
        CHECK_FALSE(p.replay);
        CHECK(p.kind == ReplayError::NotAReplay);
        CHECK(format(p.error) == "bad.replay: error: not a Deixis replay (bad magic)");
    }
    SECTION("another format version") {
        std::vector<std::uint8_t> b = good;
        b[8] = 99;
        const ReplayParse p = parseReplay(b, "old.replay");
        CHECK(p.kind == ReplayError::Version);
        CHECK_THAT(p.error.message, Catch::Contains("format version 99") && Catch::Contains("reads versions 1 to 3"));
    }
    SECTION("every truncation") {
        for (std::size_t n = 0; n < good.size(); ++n) {
            const ReplayParse p = parseReplay(std::span(good.data(), n), "cut.replay");
            REQUIRE_FALSE(p.replay);
            if (n >= 8) CHECK(p.kind == ReplayError::Truncated);
        }
    }
    SECTION("any flipped byte") {
        for (std::size_t i = 16; i < good.size(); ++i) {
            std::vector<std::uint8_t> b = good;
            b[i] ^= 0x10;
            const ReplayParse p = parseReplay(b, "flip.replay");
            REQUIRE_FALSE(p.replay);
            CHECK(p.kind != ReplayError::None);
        }
    }
    SECTION("trailing garbage") {
        std::vector<std::uint8_t> b = good;
        b.push_back(0);
        CHECK(parseReplay(b, "long.replay").kind == ReplayError::Corrupt);
    }
}

TEST_CASE("re-sealed random damage is refused or parsed, never a crash", "[replay]") {
    const std::vector<std::uint8_t> good = encodeReplay(sampleReplay());
    std::uint64_t state = 12345;  // a fixed LCG: the same damage on every run
    auto next = [&state]() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::uint32_t>(state >> 33);
    };
    int refused = 0;
    for (int round = 0; round < 3000; ++round) {
        std::vector<std::uint8_t> b = good;
        const int edits = 1 + static_cast<int>(next() % 4);
        for (int e = 0; e < edits; ++e) b[16 + next() % (b.size() - 24)] = static_cast<std::uint8_t>(next());
        // A tool that rewrites the checksum after editing gets past the seal; the structure checks remain.
        const std::uint64_t h = contentHash(std::span(b.data(), b.size() - 8));
        for (int i = 0; i < 8; ++i) b[b.size() - 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h >> (8 * i));
        const ReplayParse p = parseReplay(b, "fuzz.replay");
        if (!p.replay) {
            ++refused;
            CHECK(p.kind == ReplayError::Corrupt);
            CHECK_THAT(p.error.message, Catch::StartsWith("corrupt replay: ") && Catch::Contains(" at byte "));
            continue;
        }
        // Whatever parses is self-consistent: the inputs cover exactly the final tick.
        std::uint64_t ticks = 0;
        for (const InputRun& r : p.replay->inputs) ticks += r.count;
        CHECK(ticks == p.replay->finalTick);
        CHECK(p.replay->checkpoints.size() == p.replay->finalTick / p.replay->header.checkpointInterval);
    }
    CHECK(refused > 0);
}
