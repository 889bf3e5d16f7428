// Replays against a live World: record then verify, tampered inputs, changed levels, truncation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "input/autopilot.hpp"
#include "replay/replay_run.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

using namespace deixis::game;

namespace {

constexpr const char* kArena = DEIXIS_SOURCE_DIR "/tests/replays/replay_arena.lvl";
constexpr std::uint32_t kTicks = 600;

std::string readText(const char* path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Level parse(const std::string& text) {
    LevelParse p = parseLevel(text, "replay_arena.lvl");
    REQUIRE(p.level);
    return *p.level;
}

// The run files of a level held in memory (its brains read and compiled), as play and record load them.
RunFiles filesOf(const Level& level, const std::string& bytes, const std::string& path = "tests/replays/replay_arena.lvl") {
    RunFilesLoad load = loadLevelBrains(level);
    REQUIRE(load.files);
    RunFiles files = std::move(*load.files);
    files.levelPath = path;
    files.levelBytes = bytes;
    return files;
}

std::shared_ptr<const BrainSet> brainsOf(const Level& level) { return filesOf(level, "").brains; }

// Records `ticks` of autopilot play the way `deixis record` does.
std::vector<std::uint8_t> record(const Level& level, const std::string& bytes, std::uint32_t ticks) {
    const RunFiles files = filesOf(level, bytes);
    Simulation sim(level, files.brains);
    Recorder rec(sim, files, files.levelPath);
    AutopilotState pilot;
    while (rec.ticks() < ticks && sim.outcome() == Outcome::Running) {
        sim.tick(rec.push(autopilot(sim.world(), pilot)));
        rec.afterTick(sim);
    }
    return rec.finish(sim);
}

Replay decode(const std::vector<std::uint8_t>& bytes) {
    ReplayParse p = parseReplay(bytes, "arena.replay");
    REQUIRE(p.replay);
    return *p.replay;
}

// Re-seals the checksum after a deliberate byte edit, as a malicious or careless tool would.
void reseal(std::vector<std::uint8_t>& bytes) {
    const std::size_t n = bytes.size() - 8;
    const std::uint64_t h = contentHash(std::span(bytes.data(), n));
    for (int i = 0; i < 8; ++i) bytes[n + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h >> (8 * i));
}

}  // namespace

TEST_CASE("a recording verifies in the same process", "[replay]") {
    const std::string text = readText(kArena);
    const Level level = parse(text);
    const std::vector<std::uint8_t> bytes = record(level, text, kTicks);
    const Replay replay = decode(bytes);
    REQUIRE(replay.finalTick == kTicks);
    CHECK(replay.checkpoints.size() == kTicks / kDefaultCheckpointInterval);
    CHECK(replay.header.levelHash == contentHash(text));

    ReplayRunner run(replay, level, brainsOf(level));
    run.run();
    const VerifyReport& r = run.report();
    CHECK(r.ok);
    CHECK(r.ticks == kTicks);
    CHECK(r.checkpoints == kTicks / kDefaultCheckpointInterval);
    CHECK(r.finalHash == replay.finalHash);
    // The autopilot moved and the monsters met it: the run is not an idle one.
    CHECK(replay.inputs.size() > 5);
    CHECK(bytes.size() < 2 * kTicks);
}

TEST_CASE("a replay's version says how its hashes take in the minds, and each verifies its own way", "[replay]") {
    // Format 3 hashes each monster's mind on its own (MindHash::PerNpc); 1 and 2 chained them. A file
    // keeps the version it was read in when written again, and the runner verifies it that way.
    const std::string text = readText(kArena);
    const Level level = parse(text);
    const std::vector<std::uint8_t> bytes = record(level, text, kTicks);
    REQUIRE(bytes[8] == 3);  // the version, little-endian, after the magic
    const Replay replay = decode(bytes);
    CHECK(replay.formatVersion == 3);
    CHECK(decode(encodeReplay(replay)) == replay);

    // The same file claiming version 2: its hashes are now read as chained ones and no longer agree.
    std::vector<std::uint8_t> claimed = bytes;
    claimed[8] = 2;
    reseal(claimed);
    const Replay old = decode(claimed);
    CHECK(old.formatVersion == 2);
    ReplayRunner wrong(old, level, brainsOf(level));
    wrong.run();
    CHECK_FALSE(wrong.report().ok);
    CHECK(wrong.report().mismatchTick == kDefaultCheckpointInterval);  // the first checkpoint: minds start at the first sense

    // An old file written again stays version 2 (its hashes were made chained).
    const std::vector<std::uint8_t> again = encodeReplay(old);
    CHECK(again[8] == 2);
    ReplayRunner right(replay, level, brainsOf(level));
    right.run();
    CHECK(right.report().ok);
}

TEST_CASE("flipping one input byte makes verify fail at the next checkpoint, naming the hero", "[replay]") {
    const std::string text = readText(kArena);
    const Level level = parse(text);
    std::vector<std::uint8_t> bytes = record(level, text, kTicks);
    const Replay original = decode(bytes);

    // Find the record that covers tick 200 and flip its move bits in the file itself.
    const std::uint32_t target = 200;
    std::uint32_t tick = 0;
    std::size_t record = 0;
    while (tick + original.inputs[record].count < target) tick += original.inputs[record++].count;
    const std::vector<std::uint8_t> stream = encodeInputs(original.inputs);
    const auto at = std::search(bytes.begin(), bytes.end(), stream.begin(), stream.end());
    REQUIRE(at != bytes.end());
    std::size_t offset = static_cast<std::size_t>(at - bytes.begin());
    for (std::size_t i = 0; i < record; ++i) offset += encodeInputs({original.inputs[i]}).size();
    const std::uint8_t move = bytes[offset] & 0x0F;
    bytes[offset] = static_cast<std::uint8_t>((bytes[offset] & 0xF0) | (move == 0 ? 5 : (move + 3) % 8 + 1));
    CHECK_FALSE(parseReplay(bytes, "flip.replay").replay);  // the checksum catches a bare flip
    reseal(bytes);
    const Replay tampered = decode(bytes);
    REQUIRE(tampered.inputs != original.inputs);

    ReplayRunner run(tampered, level, brainsOf(level));
    run.run();
    const VerifyReport& r = run.report();
    REQUIRE_FALSE(r.ok);
    // The run with the changed record diverges at its first tick; the first checkpoint after it fails.
    const std::uint32_t firstChanged = tick + 1;
    const std::uint32_t k = kDefaultCheckpointInterval;
    CHECK(r.mismatchTick == (firstChanged + k - 1) / k * k);
    CHECK(r.lastMatchTick == r.mismatchTick - k);
    CHECK(r.what == "state hash");
    // At the failing checkpoint itself the group digest already blames the hero.
    CHECK(r.groupsCompared);
    CHECK(r.heroDiffers);
    REQUIRE(r.diffed);
    const bool heroNamed = std::any_of(r.differences.begin(), r.differences.end(), [](const EntityDifference& d) {
        return !d.missing && d.now.kind == EntityKind::Hero && (d.position || d.velocity);
    });
    CHECK(heroNamed);
    CHECK_THAT(describe(r.differences.front()), Catch::Contains("entity ") && Catch::Contains("differ"));
}

TEST_CASE("a truncated recording is refused as truncated", "[replay]") {
    const std::string text = readText(kArena);
    const std::vector<std::uint8_t> bytes = record(parse(text), text, 120);
    const ReplayParse p = parseReplay(std::span(bytes.data(), bytes.size() / 2), "half.replay");
    CHECK_FALSE(p.replay);
    CHECK(p.kind == ReplayError::Truncated);
    CHECK_THAT(deixis::ai::format(p.error), Catch::StartsWith("half.replay: error: truncated replay"));
}

TEST_CASE("a changed level is refused, and forced it desyncs from the start", "[replay]") {
    const std::string text = readText(kArena);
    const Replay replay = decode(record(parse(text), text, 300));
    CHECK(checkCompatibility(replay.header, text).ok);

    // Move the grunt one tile east: same size, different world.
    std::string changed = text;
    const std::size_t g = changed.find("#  g ");
    REQUIRE(g != std::string::npos);
    changed.replace(g, 5, "#   g");
    const Compatibility c = checkCompatibility(replay.header, changed);
    CHECK_FALSE(c.ok);
    CHECK(c.forcible);
    CHECK_THAT(c.message, Catch::Contains("has changed since recording"));

    ReplayRunner run(replay, parse(changed), brainsOf(parse(changed)));
    run.run();
    CHECK_FALSE(run.report().ok);
    CHECK(run.report().mismatchTick == 0);
    CHECK(run.report().what == "initial state hash");
}

TEST_CASE("sanitizer builds accept Release recordings, other builds do not", "[replay]") {
    CHECK(comparableBuildId("deixis 0.1.0 GNU-12.2.0 x86_64 fp-contract=off+san") ==
          comparableBuildId("deixis 0.1.0 GNU-12.2.0 x86_64 fp-contract=off"));
    ReplayHeader h;
    h.buildId = "deixis 0.0.9 Clang-15 aarch64 fp-contract=fast";
    h.box2dMajor = 2;
    h.box2dMinor = 4;
    h.box2dRevision = 1;
    const Compatibility c = checkCompatibility(h, "");
    CHECK_FALSE(c.ok);
    CHECK_THAT(c.message, Catch::Contains("recorded by build 'deixis 0.0.9 Clang-15"));
}

TEST_CASE("recording plays the world on the quantized input it stores", "[replay]") {
    const std::string text = readText(kArena);
    const Level level = parse(text);
    const RunFiles files = filesOf(level, text, "arena");
    Simulation live(level, files.brains);
    Recorder rec(live, files, files.levelPath);
    // Out-of-range moves and unknown buttons are what a sloppy input source might produce.
    for (std::uint8_t t = 0; t < 120; ++t) {
        const TickInput raw{static_cast<std::uint8_t>(t % 12), static_cast<std::uint8_t>(t * 37)};
        live.tick(rec.push(raw));
        rec.afterTick(live);
    }
    const Replay replay = decode(rec.finish(live));
    ReplayRunner run(replay, level, files.brains);
    run.run();
    CHECK(run.report().ok);
    CHECK(run.report().finalHash == live.lastHash());
}
