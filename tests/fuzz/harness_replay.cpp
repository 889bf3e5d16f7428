// Fuzz harnesses of the replay decoder (as given, and re-sealed so mutations reach the body) and input scripts.
#include <vector>

#include "harness.hpp"
#include "input/input_script.hpp"
#include "replay/replay.hpp"
#include "replay/replay_run.hpp"

namespace deixis::fuzz {

namespace {

constexpr std::string_view kReplayFile = "fuzz.replay";
constexpr std::string_view kScriptFile = "fuzz.input";
constexpr std::size_t kPreamble = 16;  // magic, version, flags, payload length (replay.hpp)
constexpr std::size_t kChecksum = 8;

/// What a decoded replay promises (replay.hpp): runs add up to the final tick, one checkpoint per K ticks,
/// digests in tick order with entities sorted by id, a not-yet-joined player's "absent" run only at the
/// start of player 2..N's stream and players joining in order; and encoding it gives bytes that decode
/// to it again.
void checkReplay(const game::Replay& r) {
    expect(r.players() >= 1 && r.players() <= game::kMaxPlayers, "a player count outside 1..4");
    for (int player = 0; player < r.players(); ++player) {
        std::uint64_t ticks = 0;
        const std::vector<game::InputRun>& runs = r.inputsOf(player);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const game::InputRun& run = runs[i];
            expect(run.count >= 1, "an input run of zero ticks");
            const bool absent = run.input.move == game::kAbsentMove && run.input.buttons == 0 && player > 0 && i == 0;
            expect(absent || (run.input.move <= game::TickInput::kMaxMove && run.input.buttons <= game::TickInput::kButtonMask),
                   "an input outside the quantized range");
            ticks += run.count;
        }
        expect(ticks == r.finalTick, "a player's input runs do not add up to the final tick");
        if (player > 1) expect(r.joinTick(player) >= r.joinTick(player - 1), "players joining out of order");
    }
    expect(r.startingPlayers() >= 1, "no player at tick 0");
    expect(r.header.checkpointInterval > 0 && r.checkpoints.size() == r.finalTick / r.header.checkpointInterval,
           "checkpoint count does not match final tick / interval");
    for (std::size_t i = 0; i < r.snapshots.size(); ++i) {
        const game::EntitySnapshot& s = r.snapshots[i];
        expect(s.tick <= r.finalTick && (i == 0 || r.snapshots[i - 1].tick < s.tick), "digests out of tick order");
        for (std::size_t e = 1; e < s.entities.size(); ++e)
            expect(s.entities[e - 1].id < s.entities[e].id, "digest entities not sorted by id");
    }
    // Refusals quote the header's strings (build id, level path): they must print cleanly too.
    const game::Compatibility c = game::checkCompatibility(r.header, {});
    if (!c.ok && !printableLine(c.message)) fail("a compatibility refusal does not print as one clean line: " + c.message);
    const std::vector<std::uint8_t> again = game::encodeReplay(r);
    const game::ReplayParse back = game::parseReplay(again, kReplayFile);
    if (!back.replay) fail("a decoded replay, encoded again, is refused: " + back.error.message);
    expect(*back.replay == r, "a decoded replay, encoded again, decodes to something else");
}

void parseOnce(std::span<const std::uint8_t> bytes) {
    const game::ReplayParse p = game::parseReplay(bytes, kReplayFile);
    if (p.replay) {
        expect(p.kind == game::ReplayError::None, "a replay together with an error kind");
        checkReplay(*p.replay);
        return;
    }
    expect(p.kind != game::ReplayError::None, "a refusal without an error kind");
    checkDiagnostics({p.error}, {}, kReplayFile);
}

}  // namespace

void fuzzReplay(std::span<const std::uint8_t> bytes) {
    parseOnce(bytes);
    // Most mutations break the checksum and stop there; sealing the bytes again (payload length and
    // checksum as the encoder writes them) lets them reach the header and body decoders.
    if (bytes.size() < kPreamble + kChecksum) return;
    std::vector<std::uint8_t> sealed(bytes.begin(), bytes.end());
    const std::size_t payload = sealed.size() - kPreamble - kChecksum;
    if (payload > 0xFFFFFFFFu) return;
    for (int i = 0; i < 4; ++i) sealed[12 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(payload >> (8 * i));
    const std::uint64_t sum = game::contentHash(std::span<const std::uint8_t>(sealed.data(), kPreamble + payload));
    for (int i = 0; i < 8; ++i) sealed[kPreamble + payload + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(sum >> (8 * i));
    parseOnce(sealed);
}

void fuzzInputScript(std::span<const std::uint8_t> bytes) {
    const std::string_view text = asText(bytes);
    const game::InputScript s = game::parseInputScript(text, kScriptFile);
    checkDiagnostics(s.errors, text, kScriptFile);
    expect(s.errors.empty() || s.runs.empty(), "runs despite errors");
    for (int player = 1; player < game::kMaxPlayers; ++player)
        expect(s.errors.empty() || s.runsOf(player).empty(), "another player's runs despite errors");
    expect(s.players() >= 1 && s.players() <= game::kMaxPlayers, "a script for a player outside 1..4");
    for (std::size_t i = 0; i < s.runs.size(); ++i) {
        const game::InputRun& run = s.runs[i];
        expect(run.count >= 1, "an input run of zero ticks");
        expect(run.input.move <= game::TickInput::kMaxMove && run.input.buttons <= game::TickInput::kButtonMask,
               "an input outside the quantized range");
        // Equal neighbours merge, so two in a row only when the first is full.
        expect(i == 0 || !(s.runs[i - 1].input == run.input) || s.runs[i - 1].count > 0xFFFFFFFFu - run.count,
               "two equal runs in a row that were not merged");
    }
    if (const std::string windows = asWindowsText(text); !windows.empty()) {
        const game::InputScript w = game::parseInputScript(windows, kScriptFile);
        expectSameDiagnostics(s.errors, w.errors, "input script with a BOM and CRLF");
        expect(w.runs == s.runs, "a BOM and CRLF change the runs");
    }
}

}  // namespace deixis::fuzz
